// Tests of the stereo_golden command-line tool, run as a separate process on small generated images: its PFM
// equals the library's result at every pixel, its metrics and JSON are right on a pair with a known answer, and
// every bad input gives exit status 2, one line on stderr and no output file.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "golden/opencv_sgbm.hpp"
#include "golden/sad.hpp"
#include "stereo/pfm.hpp"
#include "test_images.hpp"

namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int status = -1;
  std::string out, err;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

long long countLines(const std::string& text) {
  long long lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

// A fresh folder per test holding a 97x41 pair whose right view is the left view moved 5 pixels, a ground truth
// of 5 everywhere, and a pair of the wrong size; removed afterwards.
class GoldenCli : public ::testing::Test {
 protected:
  static constexpr int kShift = 5;

  void SetUp() override {
    const char* bin_dir = std::getenv("STEREO_BIN_DIR");
    ASSERT_NE(bin_dir, nullptr) << "STEREO_BIN_DIR is not set (stereo_add_gtest sets it)";
    binary_ = fs::path(bin_dir) / "stereo_golden";
    ASSERT_TRUE(fs::exists(binary_)) << binary_;

    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("stereo_golden_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);

    const auto pair = golden_test::shiftedPair({97, 41}, kShift, 21);
    left_ = (dir_ / "left.png").string();
    right_ = (dir_ / "right.png").string();
    ASSERT_TRUE(cv::imwrite(left_, pair.left));
    ASSERT_TRUE(cv::imwrite(right_, pair.right));
    small_ = (dir_ / "small.png").string();
    ASSERT_TRUE(cv::imwrite(small_, golden_test::randomImage({96, 41}, 3)));
    gt_pfm_ = (dir_ / "gt.pfm").string();
    stereo::writePfm(gt_pfm_, cv::Mat1f(41, 97, static_cast<float>(kShift)));
    gt_png_ = (dir_ / "gt.png").string();
    ASSERT_TRUE(cv::imwrite(gt_png_, cv::Mat1b(41, 97, static_cast<uchar>(4 * kShift))));
    out_ = dir_ / "out";
  }

  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // The tool started in `cwd` when given (else the test's folder).
  ToolRun run(const std::vector<std::string>& args, const fs::path& cwd = {}) const {
    std::string command = (cwd.empty() ? "" : "cd " + shellQuote(cwd.string()) + " && ") + shellQuote(binary_.string());
    for (const std::string& a : args) command += " " + shellQuote(a);
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    command += " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string());
    ToolRun r;
    const int raw = std::system(command.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readText(out);
    r.err = readText(err);
    return r;
  }

  std::vector<std::string> basic() const {
    return {"--left", left_, "--right", right_, "--window", "5", "--disparities", "16", "--out-dir", out_.string()};
  }

  // Exit 2, exactly one non-empty line on stderr, and nothing written to the output folder.
  void expectRejected(const std::vector<std::string>& args, const std::string& why) const {
    const ToolRun r = run(args);
    EXPECT_EQ(r.status, 2) << why << "\nstderr: " << r.err;
    EXPECT_EQ(countLines(r.err), 1) << why << "\nstderr: " << r.err;
    EXPECT_GT(r.err.size(), 1u) << why;
    EXPECT_FALSE(fs::exists(out_ / "disparity.pfm")) << why;
    if (fs::is_directory(out_)) {
      EXPECT_TRUE(fs::is_empty(out_)) << why << ": partial files left";
    }
  }

  fs::path binary_, dir_, out_;
  std::string left_, right_, small_, gt_pfm_, gt_png_;
};

TEST_F(GoldenCli, PfmEqualsTheLibraryAtEveryPixel) {
  const ToolRun r = run(basic());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_FALSE(r.out.empty());

  const cv::Mat1b left = cv::imread(left_, cv::IMREAD_GRAYSCALE), right = cv::imread(right_, cv::IMREAD_GRAYSCALE);
  const cv::Mat1f want = golden::computeSad(left, right, {5, 16}).toFloat();
  const cv::Mat1f got = stereo::readPfm((out_ / "disparity.pfm").string());
  ASSERT_EQ(got.size(), want.size());
  long long finite = 0;
  for (int y = 0; y < want.rows; ++y)
    for (int x = 0; x < want.cols; ++x) {
      if (std::isinf(want(y, x))) {
        ASSERT_TRUE(std::isinf(got(y, x)) && got(y, x) > 0) << "x=" << x << " y=" << y << " got " << got(y, x);
      } else {
        ASSERT_EQ(got(y, x), want(y, x)) << "x=" << x << " y=" << y;
        ++finite;
      }
    }
  EXPECT_EQ(finite, (41 - 4) * (97 - 2 - (15 + 2)));
  // Only the committed files remain (the map, its picture and report.html): no staging leftovers.
  EXPECT_EQ(std::distance(fs::directory_iterator(out_), fs::directory_iterator()), 3);
}

TEST_F(GoldenCli, MetricsAndJsonOnAKnownShift) {
  std::vector<std::string> args = basic();
  args.insert(args.end(), {"--gt", gt_pfm_, "--with-opencv", "--json", "result.json"});
  const ToolRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("bad1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("opencv"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out_ / "disparity_opencv.pfm"));

  const nlohmann::json j = nlohmann::json::parse(readText(out_ / "result.json"));
  const auto& golden_all = j.at("golden").at("metrics").at("all");
  const long long valid = (41 - 4) * (97 - 2 - (15 + 2));
  EXPECT_EQ(golden_all.at("region_pixels").get<long long>(), 97 * 41);
  EXPECT_EQ(golden_all.at("evaluated_pixels").get<long long>(), valid);
  EXPECT_DOUBLE_EQ(golden_all.at("coverage").get<double>(), static_cast<double>(valid) / (97 * 41));
  EXPECT_EQ(golden_all.at("bad05").get<double>(), 0.0);
  EXPECT_EQ(golden_all.at("avg_err").get<double>(), 0.0);
  EXPECT_EQ(j.at("window").get<int>(), 5);
  EXPECT_EQ(j.at("disparities").get<int>(), 16);
  const auto& bm_all = j.at("opencv").at("metrics").at("all");
  EXPECT_GT(bm_all.at("evaluated_pixels").get<long long>(), 0);
  EXPECT_EQ(bm_all.at("bad1").get<double>(), 0.0);  // StereoBM is within 1 px of a plain shift
}

// --with-opencv runs cv::StereoSGBM too: its PFM carries OpenCV's codes / 16 (the no-output code as +inf), its
// numbers sit in report.json's "opencv_sgbm", its picture and table row on the page, and the --sgbm-* options
// reach it (P1 and P2 follow --sgbm-block-size unless given).
TEST_F(GoldenCli, StereoSgbmBesideTheModel) {
  std::vector<std::string> args = basic();
  args.insert(args.end(), {"--gt", gt_pfm_, "--with-opencv", "--json", "result.json", "--sgbm-mode", "hh4",
                           "--sgbm-block-size", "3", "--sgbm-p2", "500", "--sgbm-uniqueness-ratio", "5",
                           "--sgbm-prefilter-cap", "63", "--sgbm-disp12-max-diff", "2"});
  const ToolRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("sgbm, all GT pixels"), std::string::npos) << r.out;

  golden::SgbmParams want_params = golden::SgbmParams::fromSad({5, 16});
  want_params.mode = golden::SgbmMode::kHH4;
  want_params.block_size = 3;
  want_params.p1 = golden::SgbmParams::p1For(3);
  want_params.p2 = 500;
  want_params.uniqueness_ratio = 5;
  want_params.prefilter_cap = 63;
  want_params.disp12_max_diff = 2;
  const nlohmann::json j = nlohmann::json::parse(readText(out_ / "result.json"));
  const nlohmann::json& sgbm = j.at("opencv_sgbm");
  EXPECT_EQ(sgbm.at("params").get<std::string>(), want_params.describe());
  EXPECT_GT(sgbm.at("seconds").get<double>(), 0.0);
  const auto& all = sgbm.at("metrics").at("all");
  EXPECT_EQ(all.at("region_pixels").get<long long>(), 97 * 41);
  EXPECT_GT(all.at("evaluated_pixels").get<long long>(), (97 - 16) * 41 * 8 / 10);
  EXPECT_LT(all.at("bad1").get<double>(), 0.02);  // a plain shift

  const cv::Mat1b left = cv::imread(left_, cv::IMREAD_GRAYSCALE), right = cv::imread(right_, cv::IMREAD_GRAYSCALE);
  const golden::SgbmResult want = golden::runStereoSGBM(left, right, want_params);
  const cv::Mat1f got = stereo::readPfm((out_ / "disparity_opencv_sgbm.pfm").string());
  ASSERT_EQ(got.size(), left.size());
  long long valid = 0;
  for (int y = 0; y < got.rows; ++y)
    for (int x = 0; x < got.cols; ++x) {
      if (!want.map.valid(y, x)) {
        ASSERT_TRUE(std::isinf(got(y, x))) << "x=" << x << " y=" << y << " got " << got(y, x);
      } else {
        ASSERT_EQ(got(y, x), want.map.value(y, x) / 16.0f) << "x=" << x << " y=" << y;
        ++valid;
      }
    }
  EXPECT_EQ(sgbm.at("valid_pixels").get<long long>(), valid);
  EXPECT_TRUE(fs::exists(out_ / "stereosgbm.png"));
  const std::string page = readText(out_ / "report.html");
  EXPECT_NE(page.find("<img src=\"stereosgbm.png\""), std::string::npos);
  EXPECT_NE(page.find("cv::StereoSGBM"), std::string::npos);
  EXPECT_NE(page.find("disparity_opencv_sgbm.pfm"), std::string::npos);
}

TEST_F(GoldenCli, MaskAddsMaskedMetrics) {
  // A mask selecting the left half of the image.
  cv::Mat1b mask(41, 97, static_cast<uchar>(0));
  mask.colRange(0, 48).setTo(255);
  const std::string mask_path = (dir_ / "nonocc.png").string();
  ASSERT_TRUE(cv::imwrite(mask_path, mask));
  // With --mask-kind, and without it: the kind is then read from the file's name, as stereo_tb reads it.
  for (const bool kind_given : {true, false}) {
    SCOPED_TRACE(kind_given ? "--mask-kind nonocc" : "kind from the name nonocc.png");
    const std::string json_path = (out_ / "m.json").string();
    std::vector<std::string> args = basic();
    args.insert(args.end(), {"--gt", gt_png_, "--gt-scale", "4", "--mask", mask_path, "--json", json_path});
    if (kind_given) args.insert(args.end(), {"--mask-kind", "nonocc"});
    const ToolRun r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(readText(json_path));
    EXPECT_EQ(j.at("mask").at("kind"), "nonocc");
    const auto& masked = j.at("golden").at("metrics").at("mask");
    EXPECT_EQ(masked.at("region_pixels").get<long long>(), 48 * 41);
    EXPECT_EQ(masked.at("evaluated_pixels").get<long long>(), (48 - 17) * (41 - 4));
    EXPECT_EQ(masked.at("bad05").get<double>(), 0.0);
  }
}

// As stereo_tb: without --out-dir no disparity file, picture or page is written anywhere (stereo_golden used to
// write them into the current folder); a bare --json name lands in the current folder.
TEST_F(GoldenCli, WritesNothingWithoutOutDir) {
  const fs::path cwd = dir_ / "cwd";
  fs::create_directories(cwd);
  std::vector<std::string> args = basic();
  args.resize(args.size() - 2);  // without --out-dir
  ToolRun r = run(args, cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_empty(cwd)) << fs::directory_iterator(cwd)->path();
  EXPECT_NE(r.out.find("wrote    nothing (--out-dir DIR writes"), std::string::npos) << r.out;
  args.insert(args.end(), {"--json", "r.json"});
  r = run(args, cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(cwd / "r.json"));
  EXPECT_EQ(std::distance(fs::directory_iterator(cwd), fs::directory_iterator()), 1);
}

TEST_F(GoldenCli, BadInputsExitTwoWithOneLineAndNoOutput) {
  const std::string missing = (dir_ / "missing.png").string();
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = basic();
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  auto replacing = [&](const std::string& flag, const std::string& value) {
    std::vector<std::string> args = basic();
    for (size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == flag) args[i + 1] = value;
    return args;
  };
  expectRejected(replacing("--left", missing), "missing left file");
  expectRejected(replacing("--right", missing), "missing right file");
  expectRejected(with({"--frobnicate"}), "unknown flag");
  expectRejected(replacing("--window", "4"), "even window");
  expectRejected(replacing("--window", "nine"), "non-numeric window");
  expectRejected(replacing("--disparities", "0"), "no disparities");
  expectRejected(replacing("--disparities", "93"), "image narrower than disparities + window");
  expectRejected(replacing("--right", small_), "mismatched sizes");
  expectRejected(with({"--gt", missing}), "missing ground truth");
  expectRejected(with({"--gt", gt_png_}), "8-bit ground truth without --gt-scale");
  expectRejected(with({"--gt", gt_png_, "--gt-scale", "0"}), "zero ground-truth scale");
  expectRejected(with({"--gt-scale", "4"}), "--gt-scale without --gt");
  expectRejected(with({"--gt", gt_pfm_, "--mask", small_, "--mask-kind", "nonocc"}), "mask of the wrong size");
  expectRejected(with({"--gt", gt_pfm_, "--mask", small_}), "mask whose name does not tell its kind, without --mask-kind");
  expectRejected(with({"--gt", gt_pfm_, "--mask", small_, "--mask-kind", "sideways"}), "unknown mask kind");
  expectRejected({"--left", left_}, "no right image");
  // cv::StereoSGBM's options: values OpenCV refuses or silently changes, and options with no effect.
  expectRejected(with({"--with-opencv", "--sgbm-block-size", "4"}), "even SGBM block size");
  expectRejected(with({"--with-opencv", "--sgbm-block-size", "five"}), "non-numeric SGBM block size");
  expectRejected(with({"--with-opencv", "--sgbm-mode", "MODE_HH"}), "unknown SGBM mode");
  expectRejected(with({"--with-opencv", "--sgbm-p1", "0"}), "SGBM P1 of 0");
  expectRejected(with({"--with-opencv", "--sgbm-p2", "200"}), "SGBM P2 not above P1");
  expectRejected(with({"--with-opencv", "--sgbm-prefilter-cap", "32"}), "even SGBM prefilter cap");
  expectRejected(with({"--with-opencv", "--sgbm-uniqueness-ratio", "-1"}), "negative SGBM uniqueness ratio");
  expectRejected(with({"--with-opencv", "--sgbm-disp12-max-diff", "0"}), "SGBM disp12MaxDiff 0 (OpenCV runs 1)");
  expectRejected(with({"--sgbm-p2", "900"}), "--sgbm-p2 without --with-opencv");

  // Out dir below a regular file cannot be created (a chmod-ed folder would not stop root).
  const fs::path blocker = dir_ / "a_file";
  std::ofstream(blocker) << "x";
  const ToolRun r = run(replacing("--out-dir", (blocker / "sub").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(blocker / "sub" / "disparity.pfm"));
}

TEST_F(GoldenCli, GtScaleHintNamesTheFlag) {
  std::vector<std::string> args = basic();
  args.insert(args.end(), {"--gt", gt_png_});
  const ToolRun r = run(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--gt-scale"), std::string::npos) << r.err;
}

}  // namespace
