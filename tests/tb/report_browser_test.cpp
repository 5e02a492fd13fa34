// report.html as a reader sees it: stereo_tb writes it for a tiny pair with ground truth, headless Chromium
// (Debian's `chromium`) opens it from the folder, and the page's own load check (stereo/html_page.hpp) must have
// written data-render="ok" into the DOM Chromium dumps: every <img> decoded (naturalWidth > 0), no script error;
// and Chromium's log must hold no console message at all (the page logs nothing). The same check is seen failing
// on the same page with a picture removed and with a script error added. Skips when chromium is not installed.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "stereo/pfm.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;

// $STEREO_CHROMIUM, else chromium or chromium-browser on PATH; "" when none.
std::string findChromium() {
  if (const char* given = std::getenv("STEREO_CHROMIUM")) return given;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path == nullptr ? "" : path);
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    for (const char* name : {"chromium", "chromium-browser"})
      if (::access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
  return "";
}

struct PageView {
  int status = -1;
  std::string render;   // the body's data-render attribute in the dumped DOM ("" when absent)
  std::string console;  // Chromium's console lines
};

class ReportBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = findChromium();
    if (chromium_.empty()) GTEST_SKIP() << "chromium is not installed (tools/setup.sh installs it)";
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("stereo_report_browser_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 64 x 48 random texture, right = left moved by 3 pixels, ground truth 3 everywhere.
    cv::Mat1b left(48, 64);
    cv::randu(left, 0, 255);
    cv::Mat1b right(48, 64, std::uint8_t{0});
    left.colRange(3, 64).copyTo(right.colRange(0, 61));
    ASSERT_TRUE(cv::imwrite((dir_ / "l.png").string(), left));
    ASSERT_TRUE(cv::imwrite((dir_ / "r.png").string(), right));
    stereo::writePfm((dir_ / "gt.pfm").string(), cv::Mat1f(48, 64, 3.0f));
    const tooltest::ToolRun r =
        tooltest::runTool(tooltest::toolPath("stereo_tb"),
                          {"--left", (dir_ / "l.png").string(), "--right", (dir_ / "r.png").string(), "--gt",
                           (dir_ / "gt.pfm").string(), "--window", "5", "--disparities", "16", "--frames", "1",
                           "--out-dir", (dir_ / "out").string()},
                          dir_);
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    page_ = dir_ / "out" / "report.html";
    ASSERT_TRUE(fs::exists(page_));
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  PageView open() const {
    const fs::path dom = dir_ / "dom.html", log = dir_ / "chromium.log";
    const std::string command = "timeout 120 " + tooltest::shellQuote(chromium_) +
                                " --headless --disable-gpu --no-sandbox --no-first-run --user-data-dir=" +
                                tooltest::shellQuote((dir_ / "profile").string()) +
                                " --enable-logging=stderr --v=0 --dump-dom " +
                                tooltest::shellQuote("file://" + fs::absolute(page_).string()) + " >" +
                                tooltest::shellQuote(dom.string()) + " 2>" + tooltest::shellQuote(log.string()) +
                                " </dev/null";
    PageView v;
    const int raw = std::system(command.c_str());
    v.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    const std::string text = tooltest::readText(dom);
    const std::string key = "data-render=\"";
    const std::size_t at = text.find(key);
    if (at != std::string::npos) v.render = text.substr(at + key.size(), text.find('"', at + key.size()) - at - key.size());
    std::stringstream lines(tooltest::readText(log));
    std::string line;
    while (std::getline(lines, line))
      if (line.find(":CONSOLE") != std::string::npos) v.console += line + "\n";
    return v;
  }

  std::string chromium_;
  fs::path dir_, page_;
};

TEST_F(ReportBrowser, RendersWithEveryPictureLoadedAndNoConsoleMessage) {
  const std::string html = tooltest::readText(page_);
  int images = 0;
  for (std::size_t at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1)) ++images;
  EXPECT_EQ(images, 5) << "disparity, ground truth, error, StereoBM and StereoSGBM pictures";
  const PageView v = open();
  ASSERT_EQ(v.status, 0);
  EXPECT_EQ(v.render, "ok");
  EXPECT_EQ(v.console, "");
}

TEST_F(ReportBrowser, SeesAMissingPictureAndAScriptError) {
  fs::remove(dir_ / "out" / "gt.png");
  PageView v = open();
  ASSERT_EQ(v.status, 0);
  EXPECT_EQ(v.render.rfind("broken", 0), 0u) << v.render;
  EXPECT_NE(v.render.find("gt.png"), std::string::npos) << v.render;

  // The pictures back, a script error in the page instead: the check and Chromium's console both see it.
  std::string html = tooltest::readText(page_);
  html.insert(html.find("</body>"), "<script>noSuchFunction();</script>\n");
  std::ofstream(page_) << html;
  cv::imwrite((dir_ / "out" / "gt.png").string(), cv::Mat3b(8, 8, cv::Vec3b(0, 0, 0)));
  v = open();
  EXPECT_EQ(v.render.rfind("broken: script error", 0), 0u) << v.render;
  EXPECT_NE(v.console.find("noSuchFunction"), std::string::npos) << v.console;
}

}  // namespace
