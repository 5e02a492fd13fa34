// Tests of the make_scene tool: the files it writes, its refusal of bad input (exit 2, one line, nothing
// written), and that it regenerates the committed default scene data/scenes/default bit for bit.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "stereo/pfm.hpp"
#include "stereo/scenes.hpp"

namespace {

namespace fs = std::filesystem;

const char* const kSceneFiles[] = {"im0.png", "im1.png", "disp0GT.pfm", "disp1GT.pfm", "mask0nocc.png", "calib.txt"};

std::string envValue(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

struct ToolRun {
  int status;
  std::string err;
};

// Runs make_scene with args (already quoted for the shell), capturing stderr.
ToolRun runMakeScene(const std::string& args, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt";
  const std::string command = "'" + envValue("STEREO_BIN_DIR") + "/make_scene' " + args + " >/dev/null 2>'" +
                              err.string() + "'";
  const int raw = std::system(command.c_str());
  std::ifstream in(err);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text};
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class MakeScene : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(envValue("STEREO_BIN_DIR").empty()) << "STEREO_BIN_DIR is not set (run through ctest)";
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    scratch_ = fs::temp_directory_path() / ("make_scene_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
  }
  void TearDown() override { fs::remove_all(scratch_); }

  void expectUsageError(const std::string& args, const fs::path& out_dir) {
    const ToolRun run = runMakeScene(args, scratch_);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_EQ(run.err.rfind("make_scene: ", 0), 0u) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(out_dir)) << args;
  }

  fs::path scratch_;
};

TEST_F(MakeScene, WritesEveryFileOfA2014Folder) {
  const fs::path out = scratch_ / "scene";
  const ToolRun run = runMakeScene("--out-dir '" + out.string() + "' --width 333 --height 97 --seed 7", scratch_);
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* file : kSceneFiles) EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 6) << "stray files left";
  const cv::Mat left = cv::imread((out / "im0.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(left.size(), cv::Size(333, 97));
  EXPECT_EQ(left.type(), CV_8UC1);
  EXPECT_EQ(stereo::readPfm((out / "disp0GT.pfm").string()).size(), cv::Size(333, 97));
  EXPECT_EQ(stereo::readCalibNdisp((out / "calib.txt").string()), 48);
}

TEST_F(MakeScene, IntegerDisparitiesFlagSetsIsint) {
  const fs::path out = scratch_ / "scene";
  ASSERT_EQ(runMakeScene("--out-dir '" + out.string() + "' --integer-disparities", scratch_).status, 0);
  EXPECT_NE(readText(out / "calib.txt").find("isint=1\n"), std::string::npos);
}

TEST_F(MakeScene, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = scratch_ / "scene";
  const std::string dir = " --out-dir '" + out.string() + "'";
  expectUsageError("--width 0" + dir, out);
  expectUsageError("--width abc" + dir, out);
  expectUsageError("--height 20x" + dir, out);
  expectUsageError("--max-disparity 400" + dir, out);
  expectUsageError("--layers 2 --slanted 3" + dir, out);
  expectUsageError("--integer-disparities --slanted 2" + dir, out);
  expectUsageError("--no-such-option" + dir, out);
  expectUsageError("--width 64", out);  // --out-dir is required

  // A folder that cannot be created: its parent is a regular file (unwritable even for root).
  const fs::path blocker = scratch_ / "file";
  std::ofstream(blocker) << "x";
  expectUsageError("--out-dir '" + (blocker / "scene").string() + "'", blocker / "scene");
  EXPECT_EQ(readText(blocker), "x");
}

TEST_F(MakeScene, HelpExitsZero) { EXPECT_EQ(runMakeScene("--help", scratch_).status, 0); }

// The committed default scene is regenerated with the command its README gives (the line that starts with
// "make_scene "), into a scratch folder, and must come out identical: proof that the generator is
// deterministic and the committed files are its output.
TEST_F(MakeScene, RegeneratesTheCommittedDefaultScene) {
  const fs::path committed = fs::path(envValue("STEREO_SOURCE_DIR")) / "data" / "scenes" / "default";
  std::istringstream readme(readText(committed / "README.md"));
  std::string line, command;
  while (std::getline(readme, line))
    if (line.rfind("make_scene ", 0) == 0) command = line;
  ASSERT_FALSE(command.empty()) << "no 'make_scene ...' line in " << (committed / "README.md");

  std::istringstream words(command.substr(std::string("make_scene ").size()));
  std::vector<std::string> args;
  for (std::string word; words >> word;) args.push_back(word);
  std::string rewritten;
  bool saw_out_dir = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out-dir" && i + 1 < args.size()) {
      ++i;
      saw_out_dir = true;
      continue;
    }
    rewritten += " " + args[i];
  }
  ASSERT_TRUE(saw_out_dir) << command;
  const fs::path out = scratch_ / "default";
  const ToolRun run = runMakeScene("--out-dir '" + out.string() + "'" + rewritten, scratch_);
  ASSERT_EQ(run.status, 0) << run.err;

  for (const char* png : {"im0.png", "im1.png", "mask0nocc.png"}) {
    const cv::Mat want = cv::imread((committed / png).string(), cv::IMREAD_UNCHANGED);
    const cv::Mat got = cv::imread((out / png).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(want.empty()) << png;
    ASSERT_EQ(got.size(), want.size()) << png;
    ASSERT_EQ(got.type(), want.type()) << png;
    EXPECT_EQ(cv::countNonZero(got != want), 0) << png;
  }
  for (const char* exact : {"disp0GT.pfm", "disp1GT.pfm", "calib.txt"})
    EXPECT_TRUE(readText(committed / exact) == readText(out / exact)) << exact << " differs";

  const cv::Mat1f gt = stereo::readPfm((committed / "disp0GT.pfm").string());
  double lo = 0, hi = 0;
  cv::minMaxLoc(gt, &lo, &hi);
  EXPECT_EQ(gt.size(), cv::Size(320, 240));
  EXPECT_LT(hi, 64.0) << "the default scene must fit 64 disparities";
}

}  // namespace
