// Bad input for the loaders beyond the malformed-file tables of the other eval tests: files cut short inside the
// image decoders, empty files in every loader, and scene-index numbers and paths out of range. Each is an
// InputError with one line naming the file, and (except where libpng speaks for itself) nothing else reaches
// stderr: the tools print exactly that line.
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/image_io.hpp"
#include "stereo/pfm.hpp"
#include "stereo/scenes.hpp"
#include "test_support.hpp"

namespace {

using stereo_test::TempDir;
using stereo_test::writeBytes;

// Runs load, which must throw InputError; returns its message, and fails unless the message is one line naming
// path.
template <typename Load>
std::string expectInputError(Load load, const std::string& path) {
  std::string what;
  try {
    load();
    ADD_FAILURE() << "accepted " << path;
  } catch (const stereo::InputError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
  return what;
}

// The same, and nothing may reach stderr on the way.
template <typename Load>
std::string expectQuietInputError(Load load, const std::string& path) {
  ::testing::internal::CaptureStderr();
  const std::string what = expectInputError(load, path);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "the loader wrote to stderr for " << path;
  return what;
}

TEST(LoaderBadInput, TruncatedImagesAreQuietInputErrors) {
  TempDir dir;
  // Headers that promise pixels the files do not hold: OpenCV's decoders fail inside imread.
  const std::string pgm = dir.file("cut.pgm");
  writeBytes(pgm, "P5\n8 4\n255\n\x01\x02\x03");
  expectQuietInputError([&] { stereo::loadGray(pgm); }, pgm);
  expectQuietInputError([&] { stereo::loadGroundTruth(pgm, 4.0); }, pgm);
  expectQuietInputError([&] { stereo::loadMask(pgm, stereo::MaskKind::kNonOccluded); }, pgm);

  const std::string ppm = dir.file("cut.ppm");
  writeBytes(ppm, "P6\n4 4\n255\n\x10\x20\x30\x40");
  expectQuietInputError([&] { stereo::loadGray(ppm); }, ppm);

  // A PNG cut after its header chunk. libpng itself prints "libpng error: Read Error" on the C stderr, which the
  // loader does not intercept: only the InputError is checked.
  cv::Mat1b image(16, 16, uchar{77});
  std::vector<uchar> png;
  ASSERT_TRUE(cv::imencode(".png", image, png));
  const std::string cut_png = dir.file("cut.png");
  writeBytes(cut_png, std::string(png.begin(), png.begin() + 40));
  expectInputError([&] { stereo::loadGray(cut_png); }, cut_png);
}

TEST(LoaderBadInput, EmptyFilesInEveryLoader) {
  TempDir dir;
  const std::string png = dir.file("empty.png"), pgm = dir.file("empty.pgm"), pfm = dir.file("empty.pfm"),
                    tsv = dir.file("scenes.tsv"), calib = dir.file("calib.txt");
  for (const std::string& f : {png, pgm, pfm, tsv, calib}) writeBytes(f, "");
  expectQuietInputError([&] { stereo::loadGray(png); }, png);
  expectQuietInputError([&] { stereo::loadGroundTruth(pgm, 1.0); }, pgm);
  expectQuietInputError([&] { stereo::loadGroundTruth(pfm, 1.0); }, pfm);
  expectQuietInputError([&] { stereo::loadMask(png, stereo::MaskKind::kAll); }, png);
  expectQuietInputError([&] { stereo::readPfm(pfm); }, pfm);
  expectQuietInputError([&] { stereo::readSceneIndex(tsv); }, tsv);
  expectQuietInputError([&] { stereo::readCalibNdisp(calib); }, calib);
}

TEST(LoaderBadInput, PfmGroundTruthWithWrongHeaderOrColour) {
  TempDir dir;
  const std::string pixel(4, '\0');
  const std::string colour = dir.file("colour.pfm");
  writeBytes(colour, "PF\n1 1\n-1\n" + pixel + pixel + pixel);
  EXPECT_NE(expectQuietInputError([&] { stereo::loadGroundTruth(colour, 1.0); }, colour).find("colour"),
            std::string::npos);
  // A PFM magic in a file named .png still goes to the PFM reader (content wins) and is rejected there.
  const std::string renamed = dir.file("looks_like.png");
  writeBytes(renamed, "Pf\n2 x\n-1\n" + pixel + pixel);
  expectQuietInputError([&] { stereo::loadGroundTruth(renamed, 1.0); }, renamed);
  const std::string text_scale = dir.file("scale.pfm");
  writeBytes(text_scale, "Pf\n1 1\nminus-one\n" + pixel);
  expectQuietInputError([&] { stereo::readPfm(text_scale); }, text_scale);
}

// Rows of a scenes.tsv with every column: one field replaced per case.
std::string indexWith(const std::string& column, const std::string& value) {
  const std::vector<std::string> names = {"scene",           "set",         "left",     "right",    "gt",
                                          "gt_scale",        "max_disp_px", "num_disparities",
                                          "nonocc_mask",     "all_mask",    "disc_mask"};
  const std::vector<std::string> values = {"alpha", "2003-Q", "im2.png",    "im6.png", "disp2.pgm", "4",
                                           "52.75", "64",     "nonocc.png", "all.png", "disc.png"};
  std::string header, row;
  for (std::size_t i = 0; i < names.size(); ++i) {
    header += (i ? "\t" : "") + names[i];
    row += (i ? "\t" : "") + (names[i] == column ? value : values[i]);
  }
  return header + "\n" + row + "\n";
}

TEST(LoaderBadInput, SceneIndexNumbersOutOfRange) {
  TempDir dir;
  const std::string tsv = dir.file("scenes.tsv");
  writeBytes(tsv, indexWith("set", "2003-Q"));
  ASSERT_EQ(stereo::readSceneIndex(tsv).size(), 1u) << "the unmodified row must load";
  const std::pair<const char*, const char*> cases[] = {
      {"num_disparities", "-16"}, {"num_disparities", "16.5"}, {"num_disparities", "99999999999"},
      {"max_disp_px", "-1"},      {"max_disp_px", "nan"},      {"max_disp_px", "inf"},
      {"gt_scale", "inf"},        {"gt_scale", "-4"},          {"gt_scale", "1e999"},
  };
  for (const auto& [column, value] : cases) {
    writeBytes(tsv, indexWith(column, value));
    SCOPED_TRACE(std::string(column) + " = " + value);
    expectQuietInputError([&] { stereo::readSceneIndex(tsv); }, tsv);
  }
}

TEST(LoaderBadInput, SceneIndexFilesMustStayInTheSceneFolder) {
  TempDir dir;
  const std::string tsv = dir.file("scenes.tsv");
  for (const auto& [column, value] : {std::pair<const char*, const char*>{"left", "/etc/hostname"},
                                      {"right", "../other/im6.png"},
                                      {"gt", "sub/../../disp2.pgm"},
                                      {"disc_mask", "/disc.png"}}) {
    writeBytes(tsv, indexWith(column, value));
    SCOPED_TRACE(std::string(column) + " = " + value);
    expectQuietInputError([&] { stereo::readSceneIndex(tsv); }, tsv);
  }
  // A sub-folder of the scene's folder is fine.
  writeBytes(tsv, indexWith("left", "quarter/im2.png"));
  EXPECT_EQ(stereo::readSceneIndex(tsv).front().left, (dir.path() / "alpha" / "quarter" / "im2.png").string());
}

TEST(LoaderBadInput, CalibNdispEdgeValues) {
  TempDir dir;
  const std::string calib = dir.file("calib.txt");
  for (const char* text : {"ndisp=\n", "ndisp=0\n", "ndisp=65537\n", "ndisp=1e3\n", "ndisp=+64\n", "ndisp 64\n"}) {
    writeBytes(calib, text);
    SCOPED_TRACE(text);
    expectQuietInputError([&] { stereo::readCalibNdisp(calib); }, calib);
  }
  writeBytes(calib, "ndisp=65536\n");
  EXPECT_EQ(stereo::readCalibNdisp(calib), 65536);
}

}  // namespace
