// stereo_golden on bad input that stereo_golden_cli_test.cpp does not cover: unreadable or malformed ground truth
// (truncated PFM, wrong header, colour PFM, wrong size, empty file, a folder), empty or undecodable images,
// numbers that are not numbers, negative or overflowing, and command lines CLI11 must refuse. Each must give
// exit status 2, exactly one line on stderr (naming the file when a file is at fault) and no output file; a crash
// or exit status 3 (internal error) fails the test.
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "../support/tool_run.hpp"
#include "stereo/pfm.hpp"
#include "test_images.hpp"

namespace {

namespace fs = std::filesystem;

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

// Little-endian float bytes, as a PFM with a negative scale stores them.
std::string floatBytes(float value, int count) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  std::string one(4, '\0');
  for (int i = 0; i < 4; ++i) one[i] = static_cast<char>(bits >> (8 * i));
  std::string all;
  for (int i = 0; i < count; ++i) all += one;
  return all;
}

// A 61x23 pair shifted by 3 pixels, and a place for the files each test makes; removed afterwards.
class GoldenBadInput : public ::testing::Test {
 protected:
  static constexpr int kWidth = 61, kHeight = 23;

  void SetUp() override {
    binary_ = tooltest::toolPath("stereo_golden");
    ASSERT_FALSE(binary_.empty()) << "STEREO_BIN_DIR is not set (stereo_add_gtest sets it)";
    ASSERT_TRUE(fs::exists(binary_)) << binary_;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("stereo_golden_bad_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto pair = golden_test::shiftedPair({kWidth, kHeight}, 3, 7);
    left_ = file("left.png");
    right_ = file("right.png");
    ASSERT_TRUE(cv::imwrite(left_, pair.left));
    ASSERT_TRUE(cv::imwrite(right_, pair.right));
    out_ = dir_ / "out";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  std::vector<std::string> basic() const {
    return {"--left", left_, "--right", right_, "--window", "5", "--disparities", "16", "--out-dir", out_.string()};
  }
  std::vector<std::string> with(const std::vector<std::string>& extra) const {
    std::vector<std::string> args = basic();
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  std::vector<std::string> replacing(const std::string& flag, const std::string& value) const {
    std::vector<std::string> args = basic();
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == flag) args[i + 1] = value;
    return args;
  }

  // Exit 2, one line on stderr that contains `must_name` (when given), and nothing in the output folder.
  void expectRejected(const std::vector<std::string>& args, const std::string& why,
                      const std::string& must_name = "") const {
    const tooltest::ToolRun r = tooltest::runTool(binary_, args, dir_);
    EXPECT_EQ(r.status, 2) << why << "\nstderr: " << r.err;
    EXPECT_EQ(tooltest::countLines(r.err), 1) << why << "\nstderr: " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << why << ": " << r.err;
    if (!must_name.empty()) {
      EXPECT_NE(r.err.find(must_name), std::string::npos) << why << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(out_ / "disparity.pfm")) << why;
    if (fs::is_directory(out_)) {
      EXPECT_TRUE(fs::is_empty(out_)) << why << ": partial files left";
    }
  }

  fs::path binary_, dir_, out_;
  std::string left_, right_;
};

TEST_F(GoldenBadInput, GroundTruthUnreadableOrMalformed) {
  const std::string pixels = floatBytes(3.0f, kWidth * kHeight);
  const std::string header = "Pf\n" + std::to_string(kWidth) + " " + std::to_string(kHeight) + "\n-1\n";

  const std::string truncated = file("truncated.pfm");
  writeBytes(truncated, header + pixels.substr(0, pixels.size() - 5));
  expectRejected(with({"--gt", truncated}), "truncated PFM", truncated);

  const std::string header_only = file("header_only.pfm");
  writeBytes(header_only, header);
  expectRejected(with({"--gt", header_only}), "PFM without pixel data", header_only);

  const std::string bad_header = file("bad_header.pfm");
  writeBytes(bad_header, "Pf\n" + std::to_string(kWidth) + " rows\n-1\n" + pixels);
  expectRejected(with({"--gt", bad_header}), "PFM whose height is not a number", bad_header);

  const std::string colour = file("colour.pfm");
  writeBytes(colour, "PF\n" + std::to_string(kWidth) + " " + std::to_string(kHeight) + "\n-1\n" + pixels + pixels +
                         pixels);
  expectRejected(with({"--gt", colour}), "colour PFM", colour);

  const std::string empty = file("empty.pfm");
  writeBytes(empty, "");
  expectRejected(with({"--gt", empty}), "empty PFM", empty);

  const std::string junk_png = file("junk.png");
  writeBytes(junk_png, "not a PNG at all");
  expectRejected(with({"--gt", junk_png, "--gt-scale", "4"}), "undecodable 8-bit ground truth", junk_png);

  expectRejected(with({"--gt", dir_.string(), "--gt-scale", "4"}), "a folder as ground truth");
}

TEST_F(GoldenBadInput, GroundTruthOfTheWrongSize) {
  const std::string narrow = file("narrow.pfm");
  stereo::writePfm(narrow, cv::Mat1f(kHeight, kWidth - 1, 3.0f));
  expectRejected(with({"--gt", narrow}), "PFM one column short", narrow);

  const std::string tall = file("tall.png");
  ASSERT_TRUE(cv::imwrite(tall, cv::Mat1b(kHeight + 1, kWidth, uchar{12})));
  expectRejected(with({"--gt", tall, "--gt-scale", "4"}), "8-bit ground truth one row too many", tall);
}

TEST_F(GoldenBadInput, EmptyOrUndecodableImages) {
  const std::string empty = file("empty.png");
  writeBytes(empty, "");
  expectRejected(replacing("--left", empty), "empty left image file", empty);
  expectRejected(replacing("--right", empty), "empty right image file", empty);

  const std::string text = file("text.png");
  writeBytes(text, "P5\n61 23\n255\n");  // a PGM header with no pixels behind it
  expectRejected(replacing("--left", text), "truncated PGM as left image", text);

  expectRejected(replacing("--right", dir_.string()), "a folder as right image");
}

TEST_F(GoldenBadInput, NumbersThatAreNotNumbersOrOutOfRange) {
  expectRejected(replacing("--disparities", "sixteen"), "non-numeric disparities");
  expectRejected(replacing("--window", "5.5"), "fractional window");
  expectRejected(replacing("--window", ""), "empty window");
  expectRejected(replacing("--window", "-5"), "negative window");
  expectRejected(replacing("--disparities", "-16"), "negative disparities");
  expectRejected(replacing("--window", "99999999999999999999"), "window overflowing an int");
  expectRejected(replacing("--disparities", "2147483648"), "disparities overflowing an int");

  const std::string gt = file("gt.png");
  ASSERT_TRUE(cv::imwrite(gt, cv::Mat1b(kHeight, kWidth, uchar{12})));
  expectRejected(with({"--gt", gt, "--gt-scale", "four"}), "non-numeric ground-truth scale");
  expectRejected(with({"--gt", gt, "--gt-scale", "-4"}), "negative ground-truth scale");
  expectRejected(with({"--gt", gt, "--gt-scale", "nan"}), "NaN ground-truth scale");
  expectRejected(with({"--gt", gt, "--gt-scale", "inf"}), "infinite ground-truth scale");
}

TEST_F(GoldenBadInput, CommandLinesCli11MustRefuse) {
  expectRejected(with({"-x"}), "unknown short flag");
  expectRejected(with({"--Window", "5"}), "flag in the wrong case");
  expectRejected(with({"stray.png"}), "stray positional argument");
  expectRejected(with({"--window"}), "flag without its value at the end");
  expectRejected(with({"--with-opencv=maybe"}), "value for a flag that takes none");
  expectRejected({}, "no arguments at all");
  expectRejected(replacing("--left", ""), "empty left file name");
  expectRejected(with({"--gt", "", "--gt-scale", "4"}), "empty ground-truth file name");
}

TEST_F(GoldenBadInput, HelpExitsZeroAndListsTheOptions) {
  const tooltest::ToolRun r = tooltest::runTool(binary_, {"--help"}, dir_);
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* flag : {"--left", "--right", "--gt", "--window", "--disparities", "--out-dir"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag << " missing from --help:\n" << r.out;
  EXPECT_FALSE(fs::exists(out_));
}

}  // namespace
