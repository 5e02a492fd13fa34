// The run pictures (stereo/disparity_pictures.hpp), the HTML page builder (stereo/html_page.hpp) and the progress
// line (stereo/progress.hpp): the shared colour scale, the error bins against stereo::evaluate, the legend's room
// on small images, the page's escaping and structure, and the progress line's modes.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "stereo/cli.hpp"
#include "stereo/disparity_pictures.hpp"
#include "stereo/html_page.hpp"
#include "stereo/metrics.hpp"
#include "stereo/progress.hpp"
#include "test_support.hpp"

namespace {

stereo::DisparityMap rampMap(cv::Size size, int disparities) {
  stereo::DisparityMap m;
  m.value = cv::Mat1s(size, 0);
  m.valid = cv::Mat1b(size, 255);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) m.value(y, x) = static_cast<short>(x * disparities / size.width);
  m.valid(cv::Rect(0, 0, 10, size.height)).setTo(0);
  return m;
}

stereo::GroundTruth truthOf(const stereo::DisparityMap& m) {
  stereo::GroundTruth t;
  t.disparity = m.toFloat();
  t.known = m.valid.clone();
  t.disparity.setTo(0.0f, m.valid == 0);
  return t;
}

long long countColour(const cv::Mat3b& image, cv::Vec3b colour) {
  long long n = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) n += image(y, x) == colour;
  return n;
}

TEST(Pictures, RangeIsTheGroundTruthsWhenGivenElseZeroToDMinusOne) {
  const stereo::DisparityRange none = stereo::pictureRange(nullptr, 64);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 63.0);
  stereo::GroundTruth t;
  t.disparity = cv::Mat1f(4, 4, 100.0f);  // unknown pixels hold values that must not count
  t.known = cv::Mat1b(4, 4, std::uint8_t{0});
  t.disparity(1, 1) = 3.4f;
  t.disparity(2, 2) = 40.2f;
  t.known(1, 1) = t.known(2, 2) = 255;
  const stereo::DisparityRange r = stereo::pictureRange(&t, 64);
  EXPECT_EQ(r.low, 3.0);
  EXPECT_EQ(r.high, 41.0);
  t.known.setTo(0);
  EXPECT_EQ(stereo::pictureRange(&t, 16).high, 15.0) << "no known pixel: the D range";
}

TEST(Pictures, ModelAndGroundTruthShareOneColourScale) {
  // The same disparities as a map and as ground truth, on one range: the image parts of the two pictures are equal
  // pixel for pixel (only the legend's "invalid"/"unknown" line differs), and pixels without a value are black.
  const stereo::DisparityMap map = rampMap(cv::Size(320, 240), 32);
  const stereo::GroundTruth truth = truthOf(map);
  const stereo::DisparityRange range{0.0, 31.0};
  const cv::Mat3b a = stereo::disparityPicture(map, range, "same title");
  const cv::Mat3b b = stereo::groundTruthPicture(truth, range, "same title");
  ASSERT_EQ(a.rows, b.rows);
  const cv::Rect image(0, a.rows - 240, 320, 240);
  EXPECT_EQ(cv::norm(a(image), b(image), cv::NORM_INF), 0.0);
  EXPECT_EQ(countColour(a(image), cv::Vec3b(0, 0, 0)), 10 * 240) << "the invalid columns, black";
  // A different range changes the colours: the scale really is the one given.
  const cv::Mat3b c = stereo::disparityPicture(map, stereo::DisparityRange{0.0, 63.0}, "same title");
  EXPECT_GT(cv::norm(a(image), c(image), cv::NORM_INF), 0.0);
  EXPECT_GT(a.cols, 320 + 40) << "a colour bar beside the image";
}

TEST(Pictures, SmallImagesAreEnlargedSoTheLegendFits) {
  const stereo::DisparityMap map = rampMap(cv::Size(48, 32), 16);
  const cv::Mat3b p = stereo::disparityPicture(map, stereo::DisparityRange{0.0, 15.0}, "small");
  EXPECT_GE(p.rows, 240);
  const stereo::GroundTruth truth = truthOf(map);
  cv::Mat1b left(32, 48, std::uint8_t{128});
  const cv::Mat3b e = stereo::errorPicture(map, truth, left, "small");
  EXPECT_GE(e.rows, 240);
}

TEST(Pictures, ErrorBinsAddUpToEvaluatesBadPixels) {
  cv::RNG rng(7);
  stereo::DisparityMap map = rampMap(cv::Size(64, 48), 32);
  stereo::GroundTruth truth = truthOf(rampMap(cv::Size(64, 48), 32));
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      truth.disparity(y, x) += static_cast<float>(rng.uniform(-6.0, 6.0));
      if (rng.uniform(0, 10) == 0) truth.known(y, x) = 0;
      if (rng.uniform(0, 10) == 0) map.valid(y, x) = 0;
    }
  const stereo::ErrorBins b = stereo::errorBins(map, truth);
  const stereo::Metrics m = stereo::evaluate(map.toFloat(), map.valid, truth);
  const long long evaluated = b.good + b.up_to_2 + b.up_to_4 + b.over_4;
  EXPECT_EQ(evaluated, m.evaluated_pixels);
  EXPECT_EQ(evaluated + b.no_output, m.region_pixels);
  EXPECT_EQ(evaluated + b.no_output + b.unknown, 64 * 48);
  EXPECT_DOUBLE_EQ(static_cast<double>(b.up_to_2 + b.up_to_4 + b.over_4) / evaluated, m.bad1);
  EXPECT_DOUBLE_EQ(static_cast<double>(b.up_to_4 + b.over_4) / evaluated, m.bad2);
  EXPECT_DOUBLE_EQ(static_cast<double>(b.over_4) / evaluated, m.bad4);
  EXPECT_GT(b.up_to_2 * b.up_to_4 * b.over_4 * b.no_output * b.unknown, 0) << "every bin used";
}

TEST(Pictures, ErrorPictureColoursEachBadPixelByItsBin) {
  // A 10 x 10 block 3 px off (orange) and a 5 x 4 block with no output (blue): exactly those pixels change to those
  // colours (the legend's swatches are in both pictures).
  const stereo::DisparityMap exact = rampMap(cv::Size(320, 240), 32);
  const stereo::GroundTruth truth = truthOf(exact);
  cv::Mat1b left(240, 320);
  cv::randu(left, 0, 255);
  stereo::DisparityMap wrong = exact;
  wrong.value = exact.value.clone();
  wrong.valid = exact.valid.clone();
  wrong.value(cv::Rect(100, 50, 10, 10)) += 3;
  wrong.valid(cv::Rect(200, 100, 5, 4)).setTo(0);
  const cv::Mat3b a = stereo::errorPicture(exact, truth, left, "t");
  const cv::Mat3b b = stereo::errorPicture(wrong, truth, left, "t");
  const cv::Vec3b orange(0, 140, 255), blue(230, 120, 0);
  EXPECT_EQ(countColour(b, orange) - countColour(a, orange), 100);
  EXPECT_EQ(countColour(b, blue) - countColour(a, blue), 20);
}

TEST(Pictures, RunPicturesWritesEachFileItListsAndNoOther) {
  const stereo_test::TempDir dir;
  const stereo::DisparityMap map = rampMap(cv::Size(96, 64), 16);
  const stereo::GroundTruth truth = truthOf(map);
  const cv::Mat1b left(64, 96, std::uint8_t{90});
  stereo::RunPictures p;
  p.left = &left;
  p.map = &map;
  p.map_title = "model";
  p.disparities = 16;
  {
    stereo::OutputStage stage(dir.file("map_only"));
    EXPECT_EQ(stereo::writeRunPictures(stage, p).size(), 1u) << "no ground truth, no StereoBM: disparity.png alone";
  }
  p.truth = &truth;
  p.stereobm = &map;
  std::vector<stereo::PictureFile> files;
  {
    stereo::OutputStage stage(dir.path().string());
    files = stereo::writeRunPictures(stage, p);
    stage.commit();
  }
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].file, "disparity.png");
  EXPECT_EQ(files[1].file, "gt.png");
  EXPECT_EQ(files[2].file, "error.png");
  EXPECT_EQ(files[3].file, "stereobm.png");
  for (const auto& f : files) EXPECT_FALSE(cv::imread(dir.file(f.file)).empty()) << f.file;
}

// A stage that is never committed leaves nothing: no staged file, and no folder it created itself (an existing
// folder, or one holding anything, stays).
TEST(OutputStage, AnUncommittedStageRemovesTheFolderItCreated) {
  const stereo_test::TempDir dir;
  namespace fs = std::filesystem;
  {
    stereo::OutputStage stage(dir.file("fresh"));
    std::FILE* f = std::fopen(stage.stage("a.txt").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
    EXPECT_TRUE(fs::is_directory(dir.file("fresh")));
  }
  EXPECT_FALSE(fs::exists(dir.file("fresh")));
  {
    stereo::OutputStage stage(dir.file("kept"));
    std::FILE* f = std::fopen(stage.stage("a.txt").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
    stage.commit();
  }
  EXPECT_TRUE(fs::exists(dir.file("kept/a.txt")));
  { stereo::OutputStage stage(dir.file("kept")); }  // existed before: stays, with its file
  EXPECT_TRUE(fs::exists(dir.file("kept/a.txt")));
  fs::create_directories(dir.file("empty_before"));
  { stereo::OutputStage stage(dir.file("empty_before")); }
  EXPECT_TRUE(fs::is_directory(dir.file("empty_before")));
}

TEST(HtmlPage, EscapesTextAndQuotesTheCommandLine) {
  EXPECT_EQ(stereo::htmlEscape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
  const char* argv[] = {"stereo_tb", "--left", "my file.png", "--gt-scale=4", "it's"};
  EXPECT_EQ(stereo::commandLine(5, argv), "stereo_tb --left 'my file.png' --gt-scale=4 'it'\\''s'");
}

TEST(HtmlPage, HoldsThePicturesTheLoadCheckAndClampedBars) {
  stereo::HtmlPage page("t <1>");
  page.pictures({{"disparity.png", "model"}});
  page.bars({{"LEs", 150.0, 100.0, ""}, {"M4K", 20.0, 100.0, ""}}, "units");
  page.warnings({"ground truth <beyond> D"});
  const std::string html = page.str();
  EXPECT_NE(html.find("<title>t &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"disparity.png\""), std::string::npos);
  EXPECT_NE(html.find("naturalWidth"), std::string::npos) << "the load check";
  EXPECT_NE(html.find("data-render"), std::string::npos);
  EXPECT_NE(html.find("class=\"over\" style=\"width:100.0%\""), std::string::npos) << "150 % drawn full, in red";
  EXPECT_NE(html.find("(150.0 %)"), std::string::npos) << "and its text says 150 %";
  EXPECT_NE(html.find("style=\"width:20.0%\""), std::string::npos);
  EXPECT_NE(html.find("ground truth &lt;beyond&gt; D"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos) << "nothing from the network";
}

std::string readBack(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, f) != nullptr) s += buffer;
  return s;
}

TEST(Progress, DescribesPercentageAndTimeLeft) {
  EXPECT_EQ(stereo::Progress::describe(5, 10, 10.0), " 50 %, 0:10 left");
  EXPECT_EQ(stereo::Progress::describe(1, 4, 90.0), " 25 %, 4:30 left");
  EXPECT_EQ(stereo::Progress::describe(0, 10, 3.0), "  0 %, 0:03 elapsed") << "no estimate before 1 %";
  EXPECT_EQ(stereo::Progress::describe(0, 1, 0.2), "  0 %");
  EXPECT_EQ(stereo::Progress::describe(10, 10, 3.0), "100 %");
}

TEST(Progress, LinesWhenAlwaysAndNothingWhenNeverOrAutoOffATerminal) {
  for (const stereo::ProgressMode mode : {stereo::ProgressMode::kAlways, stereo::ProgressMode::kNever,
                                          stereo::ProgressMode::kAuto}) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    {
      stereo::Progress p("tool", mode, f, 0.0);
      p.start("simulation", 200, "pixels");
      p.update(50);
      p.update(100);
      p.finish();
    }
    const std::string text = readBack(f);
    std::fclose(f);
    if (mode == stereo::ProgressMode::kAlways) {
      EXPECT_NE(text.find("tool: simulation  25 %"), std::string::npos) << text;
      EXPECT_NE(text.find("(100 of 200 pixels)"), std::string::npos) << text;
      EXPECT_NE(text.find("tool: simulation done in"), std::string::npos) << text;
      EXPECT_EQ(text.find('\r'), std::string::npos) << "not a terminal: whole lines";
    } else {
      EXPECT_EQ(text, "") << "mode " << static_cast<int>(mode);
    }
  }
  EXPECT_EQ(stereo::parseProgressMode("always"), stereo::ProgressMode::kAlways);
  EXPECT_THROW(stereo::parseProgressMode("sometimes"), std::invalid_argument);
}

}  // namespace
