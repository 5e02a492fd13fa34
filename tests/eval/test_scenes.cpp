// The scene index, recognition of downloaded Middlebury folders per layout (small hand-written images), calib.txt
// parsing and the shared-folder lookup.
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "stereo/errors.hpp"
#include "stereo/pfm.hpp"
#include "stereo/scenes.hpp"
#include "test_support.hpp"

namespace {

using stereo_test::TempDir;
using stereo_test::writeBytes;
using stereo_test::writeImage;
namespace fs = std::filesystem;

const std::string kHeader =
    "scene\tset\tleft\tright\tgt\tgt_scale\tmax_disp_px\tnum_disparities\tnonocc_mask\tall_mask\tdisc_mask\n";

TEST(SceneIndex, ReadsRowsAndBuildsPathsInsideTheSceneFolders) {
  TempDir dir;
  writeBytes(dir.sub("teddy") / "disp6.pgm", "right-view truth");
  writeBytes(dir.file("scenes.tsv"),
             kHeader + "tsukuba\t2001\tscene1.row3.col3.ppm\tscene1.row3.col4.ppm\ttruedisp.row3.col3.pgm"
                       "\t16\t14.00\t16\tnonocc.png\tall.png\tdisc.png\n"
                       "\n"
                       "teddy\t2003-Q\tim2.png\tim6.png\tdisp2.pgm\t4\t52.75\t64\tnonocc.png\tall.png\tdisc.png\r\n"
                       "Art\t2005-third\tview1.png\tview5.png\tdisp1.png\t3\t74.67\t80\t-\t-\t-\n"
                       "Adirondack-Q\t2014-Q\tim0.png\tim1.png\tdisp0GT.pfm\t1\t63.04\t64\tmask0nocc.png\t-\t-\n");
  const std::vector<stereo::Scene> scenes = stereo::readSceneIndex(dir.file("scenes.tsv"));
  ASSERT_EQ(scenes.size(), 4u);
  const stereo::Scene& tsukuba = scenes[0];
  EXPECT_EQ(tsukuba.name, "tsukuba");
  EXPECT_EQ(tsukuba.set, "2001");
  EXPECT_EQ(tsukuba.left, (dir.path() / "tsukuba" / "scene1.row3.col3.ppm").string());
  EXPECT_EQ(tsukuba.right, (dir.path() / "tsukuba" / "scene1.row3.col4.ppm").string());
  EXPECT_EQ(tsukuba.gt, (dir.path() / "tsukuba" / "truedisp.row3.col3.pgm").string());
  EXPECT_EQ(tsukuba.gt_right, "");  // tsukuba publishes no right-view truth
  EXPECT_EQ(tsukuba.gt_scale, 16.0);
  EXPECT_EQ(tsukuba.max_disp_px, 14.0);
  EXPECT_EQ(tsukuba.num_disparities, 16);
  EXPECT_EQ(tsukuba.disc_mask, (dir.path() / "tsukuba" / "disc.png").string());
  EXPECT_EQ(tsukuba.mask_kind, "2003");

  const stereo::Scene& teddy = scenes[1];
  EXPECT_EQ(teddy.gt_right, (dir.path() / "teddy" / "disp6.pgm").string());
  EXPECT_EQ(teddy.disc_mask, (dir.path() / "teddy" / "disc.png").string());  // CRLF stripped
  EXPECT_EQ(teddy.gt_scale, 4.0);

  const stereo::Scene& art = scenes[2];
  EXPECT_EQ(art.nonocc_mask, "");
  EXPECT_EQ(art.all_mask, "");
  EXPECT_EQ(art.mask_kind, "");
  EXPECT_EQ(art.gt_right, "");  // disp5.png is not in the folder
  EXPECT_DOUBLE_EQ(art.max_disp_px, 74.67);

  const stereo::Scene& adirondack = scenes[3];
  EXPECT_EQ(adirondack.nonocc_mask, (dir.path() / "Adirondack-Q" / "mask0nocc.png").string());
  EXPECT_EQ(adirondack.mask_kind, "2014");
}

TEST(SceneIndex, ColumnsAreFoundByNameAndOptionalOnesMayBeMissing) {
  TempDir dir;
  writeBytes(dir.file("s.tsv"), "gt_scale\tgt\tright\tleft\tscene\nn8\tdisp2.pgm\tim6.png\tim2.png\tvenus\n");
  EXPECT_THROW(stereo::readSceneIndex(dir.file("s.tsv")), stereo::InputError);  // "n8" is not a number
  writeBytes(dir.file("s.tsv"), "gt_scale\tgt\tright\tleft\tscene\n8\tdisp2.pgm\tim6.png\tim2.png\tvenus\n");
  const std::vector<stereo::Scene> scenes = stereo::readSceneIndex(dir.file("s.tsv"));
  ASSERT_EQ(scenes.size(), 1u);
  EXPECT_EQ(scenes[0].left, (dir.path() / "venus" / "im2.png").string());
  EXPECT_EQ(scenes[0].gt_scale, 8.0);
  EXPECT_EQ(scenes[0].num_disparities, 0);
  EXPECT_EQ(scenes[0].mask_kind, "");
}

struct IndexCase {
  const char* name;
  std::string text;
};

void PrintTo(const IndexCase& c, std::ostream* os) { *os << c.name; }

class SceneIndexMalformed : public ::testing::TestWithParam<IndexCase> {};

TEST_P(SceneIndexMalformed, IsAnInputErrorNamingTheFile) {
  TempDir dir;
  writeBytes(dir.file("scenes.tsv"), GetParam().text);
  try {
    stereo::readSceneIndex(dir.file("scenes.tsv"));
    FAIL() << "accepted a malformed index";
  } catch (const stereo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scenes.tsv"), std::string::npos) << e.what();
  }
}

std::string row(const std::string& scene, const std::string& left, const std::string& scale,
                const std::string& ndisp) {
  return scene + "\t2003-Q\t" + left + "\tim6.png\tdisp2.pgm\t" + scale + "\t52.75\t" + ndisp + "\t-\t-\t-\n";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneIndexMalformed,
    ::testing::Values(IndexCase{"empty_file", ""},
                      IndexCase{"header_only", kHeader},
                      IndexCase{"no_gt_scale_column", "scene\tleft\tright\tgt\nteddy\tim2.png\tim6.png\t-\n"},
                      IndexCase{"repeated_column", "scene\tscene\tleft\tright\tgt\tgt_scale\n"},
                      IndexCase{"too_few_fields", kHeader + "teddy\t2003-Q\tim2.png\tim6.png\tdisp2.pgm\t4\n"},
                      IndexCase{"zero_scale", kHeader + row("teddy", "im2.png", "0", "64")},
                      IndexCase{"scale_not_a_number", kHeader + row("teddy", "im2.png", "x4", "64")},
                      IndexCase{"gt_without_scale", kHeader + row("teddy", "im2.png", "-", "64")},
                      IndexCase{"ndisp_not_multiple_of_16", kHeader + row("teddy", "im2.png", "4", "60")},
                      IndexCase{"no_left_image", kHeader + row("teddy", "-", "4", "64")},
                      IndexCase{"scene_not_a_folder_name", kHeader + row("a/b", "im2.png", "4", "64")},
                      IndexCase{"scene_listed_twice", kHeader + row("t", "im2.png", "4", "64") +
                                                          row("t", "im2.png", "4", "64")}),
    [](const ::testing::TestParamInfo<IndexCase>& info) { return std::string(info.param.name); });

TEST(SceneIndex, MissingFileIsAnInputError) {
  EXPECT_THROW(stereo::readSceneIndex("/nonexistent/scenes.tsv"), stereo::InputError);
}

// Small stand-ins for downloaded folders: grey images of the published width, ground truth as published.
void writePair(const fs::path& dir, const char* left, const char* right, int width, int height = 4) {
  writeImage(dir / left, cv::Mat3b(height, width, cv::Vec3b(50, 100, 150)));
  writeImage(dir / right, cv::Mat3b(height, width, cv::Vec3b(60, 110, 160)));
}

// Ground truth whose largest known disparity is max_disp pixels at the given scale (0 elsewhere = unknown).
void writeIntegerTruth(const fs::path& file, int width, int height, double scale, double max_disp) {
  cv::Mat1b gt(height, width, uchar{0});
  gt(0, 1) = static_cast<uchar>(scale);
  gt(1, 2) = static_cast<uchar>(max_disp * scale);
  writeImage(file, gt);
}

TEST(MiddleburyFolder, Tsukuba2001LayoutHasScale16) {
  TempDir dir;
  const fs::path f = dir.sub("tsukuba");
  writePair(f, "scene1.row3.col3.ppm", "scene1.row3.col4.ppm", 12);
  writeIntegerTruth(f / "truedisp.row3.col3.pgm", 12, 4, 16, 14);
  for (const char* mask : {"nonocc.png", "all.png", "disc.png"}) writeImage(f / mask, cv::Mat1b(4, 12, uchar{255}));
  const stereo::Scene s = stereo::openMiddleburyFolder(f.string());
  EXPECT_EQ(s.name, "tsukuba");
  EXPECT_EQ(s.set, "2001");
  EXPECT_EQ(s.left, (f / "scene1.row3.col3.ppm").string());
  EXPECT_EQ(s.right, (f / "scene1.row3.col4.ppm").string());
  EXPECT_EQ(s.gt, (f / "truedisp.row3.col3.pgm").string());
  EXPECT_EQ(s.gt_right, "");
  EXPECT_EQ(s.gt_scale, 16.0);
  EXPECT_EQ(s.max_disp_px, 14.0);
  EXPECT_EQ(s.num_disparities, 16);
  EXPECT_EQ(s.nonocc_mask, (f / "nonocc.png").string());
  EXPECT_EQ(s.all_mask, (f / "all.png").string());
  EXPECT_EQ(s.disc_mask, (f / "disc.png").string());
  EXPECT_EQ(s.mask_kind, "2003");
}

TEST(MiddleburyFolder, VenusWidthMeans2001Scale8) {
  TempDir dir;
  const fs::path f = dir.sub("venus");
  writePair(f, "im2.ppm", "im6.ppm", 434);
  writeIntegerTruth(f / "disp2.pgm", 434, 4, 8, 19.75);
  writeIntegerTruth(f / "disp6.pgm", 434, 4, 8, 19.75);
  const stereo::Scene s = stereo::openMiddleburyFolder(f.string() + "/");  // trailing slash: same name
  EXPECT_EQ(s.name, "venus");
  EXPECT_EQ(s.set, "2001");
  EXPECT_EQ(s.left, (f / "im2.ppm").string());
  EXPECT_EQ(s.gt_scale, 8.0);
  EXPECT_EQ(s.gt_right, (f / "disp6.pgm").string());
  EXPECT_EQ(s.max_disp_px, 19.75);
  EXPECT_EQ(s.num_disparities, 32);
  EXPECT_EQ(s.mask_kind, "");
}

// Every layout of the 2001 set, as its download names the files (the views each scene ships beside the pair
// included, so the loader must pick the right two), at the scene's published width: the pair, the left and
// right ground truth, the scale (16 for Tsukuba, 8 for the rest) and the masks where the folder has them.
struct Layout2001 {
  const char* scene;
  int width;
  std::vector<const char*> views;  // every image the folder holds
  const char* left;
  const char* right;
  const char* gt;
  const char* gt_right;  // "" when the scene publishes none
  double scale;
  bool masks;  // nonocc/all/disc.png beside it (the newer evaluation's, as for tsukuba and venus)
};

void PrintTo(const Layout2001& c, std::ostream* os) { *os << c.scene; }

class MiddleburyFolder2001 : public ::testing::TestWithParam<Layout2001> {};

TEST_P(MiddleburyFolder2001, PicksThePairTheTruthTheScaleAndTheMasks) {
  const Layout2001& c = GetParam();
  TempDir dir;
  const fs::path f = dir.sub(c.scene);
  constexpr int kHeight = 4;
  // Each view a different grey, so a wrong pick would also show in the pixels.
  int grey = 10;
  for (const char* view : c.views) {
    const std::string name(view);
    if (name.size() > 4 && name.substr(name.size() - 4) == ".pgm")
      writeImage(f / view, cv::Mat1b(kHeight, c.width, static_cast<uchar>(grey)));
    else
      writeImage(f / view, cv::Mat3b(kHeight, c.width, cv::Vec3b(static_cast<uchar>(grey), 0, 0)));
    grey += 20;
  }
  const double max_disp = 15.5;  // 248 at x16, within 8 bits
  writeIntegerTruth(f / c.gt, c.width, kHeight, c.scale, max_disp);
  if (*c.gt_right) writeIntegerTruth(f / c.gt_right, c.width, kHeight, c.scale, max_disp);
  if (c.masks)
    for (const char* mask : {"nonocc.png", "all.png", "disc.png"})
      writeImage(f / mask, cv::Mat1b(kHeight, c.width, uchar{255}));

  const stereo::Scene s = stereo::openScene(f.string());
  EXPECT_EQ(s.name, c.scene);
  EXPECT_EQ(s.set, "2001");
  EXPECT_EQ(s.layout, "middlebury");
  EXPECT_EQ(s.left, (f / c.left).string());
  EXPECT_EQ(s.right, (f / c.right).string());
  EXPECT_EQ(s.gt, (f / c.gt).string());
  EXPECT_EQ(s.gt_right, *c.gt_right ? (f / c.gt_right).string() : "");
  EXPECT_EQ(s.gt_scale, c.scale);
  // The largest value / the scale: a wrong scale would give another disparity.
  EXPECT_DOUBLE_EQ(s.max_disp_px, max_disp);
  EXPECT_EQ(s.num_disparities, 16);
  EXPECT_EQ(s.nonocc_mask, c.masks ? (f / "nonocc.png").string() : "");
  EXPECT_EQ(s.all_mask, c.masks ? (f / "all.png").string() : "");
  EXPECT_EQ(s.disc_mask, c.masks ? (f / "disc.png").string() : "");
  EXPECT_EQ(s.mask_kind, c.masks ? "2003" : "");
  const std::optional<stereo::SceneMask> mask = stereo::publishedMask(s);
  EXPECT_EQ(mask.has_value(), c.masks);
  if (mask) {
    EXPECT_EQ(mask->kind, stereo::MaskKind::kNonOccluded);
  }
}

const std::vector<const char*> kNineViews = {"im0.ppm", "im1.ppm", "im2.ppm", "im3.ppm", "im4.ppm",
                                             "im5.ppm", "im6.ppm", "im7.ppm", "im8.ppm"};

INSTANTIATE_TEST_SUITE_P(
    Scenes, MiddleburyFolder2001,
    ::testing::Values(
        Layout2001{"tsukuba", 384,
                   {"scene1.row3.col1.ppm", "scene1.row3.col2.ppm", "scene1.row3.col3.ppm", "scene1.row3.col4.ppm",
                    "scene1.row3.col5.ppm"},
                   "scene1.row3.col3.ppm", "scene1.row3.col4.ppm", "truedisp.row3.col3.pgm", "", 16.0, true},
        Layout2001{"sawtooth", 434, kNineViews, "im2.ppm", "im6.ppm", "disp2.pgm", "disp6.pgm", 8.0, false},
        Layout2001{"venus", 434, kNineViews, "im2.ppm", "im6.ppm", "disp2.pgm", "disp6.pgm", 8.0, true},
        Layout2001{"bull", 433, kNineViews, "im2.ppm", "im6.ppm", "disp2.pgm", "disp6.pgm", 8.0, false},
        Layout2001{"poster", 435, kNineViews, "im2.ppm", "im6.ppm", "disp2.pgm", "disp6.pgm", 8.0, false},
        Layout2001{"barn1", 432, kNineViews, "im2.ppm", "im6.ppm", "disp2.pgm", "disp6.pgm", 8.0, false},
        Layout2001{"barn2", 430, kNineViews, "im2.ppm", "im6.ppm", "disp2.pgm", "disp6.pgm", 8.0, false},
        Layout2001{"map", 284, {"im0.pgm", "im1.pgm"}, "im0.pgm", "im1.pgm", "disp0.pgm", "disp1.pgm", 8.0, false}),
    [](const ::testing::TestParamInfo<Layout2001>& info) { return std::string(info.param.scene); });

TEST(MiddleburyFolder, MapWithoutItsTruthIsNotAScene) {
  // im0/im1.pgm alone are no layout; the message lists what a folder needs, Map's files among them.
  TempDir dir;
  const fs::path f = dir.sub("map");
  writeImage(f / "im0.pgm", cv::Mat1b(4, 284, uchar{10}));
  writeImage(f / "im1.pgm", cv::Mat1b(4, 284, uchar{30}));
  try {
    stereo::openScene(f.string());
    FAIL() << "accepted a folder without ground truth";
  } catch (const stereo::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not a scene folder"), std::string::npos) << what;
    EXPECT_NE(what.find("im0/im1.pgm + disp0.pgm"), std::string::npos) << what;
    EXPECT_NE(what.find("truedisp.row3.col3.pgm"), std::string::npos) << what;
    EXPECT_NE(what.find("KITTI"), std::string::npos) << what;
  }
}

TEST(MiddleburyFolder, Quarter2003WidthMeansScale4AndFullMeans1) {
  TempDir dir;
  const fs::path q = dir.sub("teddy");
  writePair(q, "im2.png", "im6.png", 450);
  writeIntegerTruth(q / "disp2.pgm", 450, 4, 4, 52.75);
  writeImage(q / "nonocc.png", cv::Mat1b(4, 450, uchar{255}));
  const stereo::Scene quarter = stereo::openMiddleburyFolder(q.string());
  EXPECT_EQ(quarter.set, "2003-Q");
  EXPECT_EQ(quarter.left, (q / "im2.png").string());
  EXPECT_EQ(quarter.gt_scale, 4.0);
  EXPECT_EQ(quarter.max_disp_px, 52.75);
  EXPECT_EQ(quarter.num_disparities, 64);
  EXPECT_EQ(quarter.nonocc_mask, (q / "nonocc.png").string());
  EXPECT_EQ(quarter.all_mask, "");
  EXPECT_EQ(quarter.mask_kind, "2003");
  const stereo::Scene overridden = stereo::openMiddleburyFolder(q.string(), 1.0);  // the caller's scale wins
  EXPECT_EQ(overridden.gt_scale, 1.0);
  EXPECT_EQ(overridden.set, "2003-Q");
  EXPECT_EQ(overridden.max_disp_px, 4 * 52.75);

  const fs::path full = dir.sub("teddyF");
  writePair(full, "im2.png", "im6.png", 1800, 2);
  writeIntegerTruth(full / "disp2.pgm", 1800, 2, 1, 200);
  const stereo::Scene s = stereo::openMiddleburyFolder(full.string());
  EXPECT_EQ(s.set, "2003-F");
  EXPECT_EQ(s.gt_scale, 1.0);
  EXPECT_EQ(s.num_disparities, 208);
}

TEST(MiddleburyFolder, UnknownWidthNeedsAnExplicitScale) {
  TempDir dir;
  const fs::path f = dir.sub("odd");
  writePair(f, "im2.png", "im6.png", 100);
  writeIntegerTruth(f / "disp2.pgm", 100, 4, 2, 10);
  try {
    stereo::openMiddleburyFolder(f.string());
    FAIL() << "guessed a scale for an unpublished width";
  } catch (const stereo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--gt-scale"), std::string::npos) << e.what();
  }
  const stereo::Scene s = stereo::openMiddleburyFolder(f.string(), 2.0);
  EXPECT_EQ(s.gt_scale, 2.0);
  EXPECT_EQ(s.set, "2001/2003");
  EXPECT_EQ(s.max_disp_px, 10.0);
  EXPECT_THROW(stereo::openMiddleburyFolder(f.string(), 0.0), stereo::InputError);
}

TEST(MiddleburyFolder, Sets2005And2006ScaleByWidth) {
  TempDir dir;
  struct Case {
    int width;
    double scale;
    const char* set;
  };
  for (const Case& c : {Case{463, 3.0, "2005/2006-third"}, Case{413, 3.0, "2005/2006-third"},
                        Case{695, 2.0, "2005/2006-half"}, Case{1390, 1.0, "2005/2006-full"}}) {
    const fs::path f = dir.sub("Art" + std::to_string(c.width));
    writePair(f, "view1.png", "view5.png", c.width, 3);
    writeIntegerTruth(f / "disp1.png", c.width, 3, c.scale, 70);
    writeIntegerTruth(f / "disp5.png", c.width, 3, c.scale, 70);
    const stereo::Scene s = stereo::openMiddleburyFolder(f.string());
    EXPECT_EQ(s.gt_scale, c.scale) << c.width;
    EXPECT_EQ(s.set, c.set) << c.width;
    EXPECT_EQ(s.left, (f / "view1.png").string());
    EXPECT_EQ(s.gt, (f / "disp1.png").string());
    EXPECT_EQ(s.gt_right, (f / "disp5.png").string());
    EXPECT_NEAR(s.max_disp_px, 70.0, 1e-4);
    EXPECT_EQ(s.num_disparities, 80);
    EXPECT_EQ(s.mask_kind, "");
  }
  const fs::path odd = dir.sub("Art500");
  writePair(odd, "view1.png", "view5.png", 500, 3);
  writeIntegerTruth(odd / "disp1.png", 500, 3, 3, 70);
  EXPECT_THROW(stereo::openMiddleburyFolder(odd.string()), stereo::InputError);
}

TEST(MiddleburyFolder, MiddEval3LayoutReadsCalibAndMask) {
  TempDir dir;
  const fs::path f = dir.sub("Adirondack-Q");
  writePair(f, "im0.png", "im1.png", 20, 3);
  cv::Mat1f gt(3, 20, std::numeric_limits<float>::infinity());
  gt(1, 4) = 63.04f;
  gt(2, 5) = 8.0f;
  stereo::writePfm((f / "disp0GT.pfm").string(), gt);
  stereo::writePfm((f / "disp1GT.pfm").string(), gt);
  writeImage(f / "mask0nocc.png", cv::Mat1b(3, 20, uchar{255}));
  writeBytes(f / "calib.txt", "cam0=[1 0 2; 0 1 3; 0 0 1]\n width= 20\n ndisp= 73\n isint=0\n");
  const stereo::Scene s = stereo::openMiddleburyFolder(f.string());
  EXPECT_EQ(s.name, "Adirondack-Q");
  EXPECT_EQ(s.set, "2014");
  EXPECT_EQ(s.left, (f / "im0.png").string());
  EXPECT_EQ(s.right, (f / "im1.png").string());
  EXPECT_EQ(s.gt, (f / "disp0GT.pfm").string());
  EXPECT_EQ(s.gt_right, (f / "disp1GT.pfm").string());
  EXPECT_EQ(s.gt_scale, 1.0);
  EXPECT_FLOAT_EQ(static_cast<float>(s.max_disp_px), 63.04f);
  EXPECT_EQ(s.num_disparities, 80);  // ndisp 73 rounded up to a multiple of 16
  EXPECT_EQ(s.nonocc_mask, (f / "mask0nocc.png").string());
  EXPECT_EQ(s.mask_kind, "2014");
}

TEST(MiddleburyFolder, MiddEval3TestSceneWithoutTruth) {
  TempDir dir;
  const fs::path f = dir.sub("Australia");
  writePair(f, "im0.png", "im1.png", 20, 3);
  writeBytes(f / "calib.txt", "ndisp=40\n");
  const stereo::Scene s = stereo::openMiddleburyFolder(f.string());
  EXPECT_EQ(s.gt, "");
  EXPECT_EQ(s.num_disparities, 48);
  EXPECT_EQ(s.max_disp_px, 0.0);
}

TEST(MiddleburyFolder, ImplausibleTruthIsAnInputError) {
  TempDir dir;
  const fs::path f = dir.sub("corrupt");
  writePair(f, "im0.png", "im1.png", 4, 2);
  stereo::writePfm((f / "disp0GT.pfm").string(), cv::Mat1f(2, 4, 3e30f));
  EXPECT_THROW(stereo::openMiddleburyFolder(f.string()), stereo::InputError);
}

TEST(MiddleburyFolder, RejectsUnknownFoldersAndInconsistentFiles) {
  TempDir dir;
  EXPECT_THROW(stereo::openMiddleburyFolder(dir.file("missing")), stereo::InputError);
  const fs::path empty = dir.sub("empty");
  writeImage(empty / "im2.png", cv::Mat1b(4, 450, uchar{1}));  // no right image, no truth
  EXPECT_THROW(stereo::openMiddleburyFolder(empty.string()), stereo::InputError);

  const fs::path sizes = dir.sub("sizes");
  writeImage(sizes / "im2.png", cv::Mat1b(4, 450, uchar{1}));
  writeImage(sizes / "im6.png", cv::Mat1b(5, 450, uchar{1}));
  writeIntegerTruth(sizes / "disp2.pgm", 450, 4, 4, 10);
  EXPECT_THROW(stereo::openMiddleburyFolder(sizes.string()), stereo::InputError);

  const fs::path gt_size = dir.sub("gt_size");
  writePair(gt_size, "im2.png", "im6.png", 450);
  writeIntegerTruth(gt_size / "disp2.pgm", 449, 4, 4, 10);
  EXPECT_THROW(stereo::openMiddleburyFolder(gt_size.string()), stereo::InputError);
}

TEST(Calib, NdispToleratesStraySpaces) {
  TempDir dir;
  const auto ndisp_of = [&](const std::string& text) {
    writeBytes(dir.file("calib.txt"), text);
    return stereo::readCalibNdisp(dir.file("calib.txt"));
  };
  EXPECT_EQ(ndisp_of("cam0=[1 0 0]\n doffs= 53.271 \n ndisp= 73\n isint=0\n"), 73);
  EXPECT_EQ(ndisp_of(" ndisp=70 \n"), 70);
  EXPECT_EQ(ndisp_of("ndisp =  290\r\nvmin=8\r\n"), 290);
  EXPECT_EQ(ndisp_of("ndisparity=5\nndisp=64"), 64);  // only the exact key counts; no final newline needed
}

TEST(Calib, MissingOrMalformedNdispIsAnInputError) {
  TempDir dir;
  writeBytes(dir.file("calib.txt"), "width=718\nheight=496\n");
  EXPECT_THROW(stereo::readCalibNdisp(dir.file("calib.txt")), stereo::InputError);
  writeBytes(dir.file("calib.txt"), "ndisp= 7x3\n");
  EXPECT_THROW(stereo::readCalibNdisp(dir.file("calib.txt")), stereo::InputError);
  writeBytes(dir.file("calib.txt"), "ndisp= -4\n");
  EXPECT_THROW(stereo::readCalibNdisp(dir.file("calib.txt")), stereo::InputError);
  writeBytes(dir.file("calib.txt"), "ndisp=2147483647\n");
  EXPECT_THROW(stereo::readCalibNdisp(dir.file("calib.txt")), stereo::InputError);
  EXPECT_THROW(stereo::readCalibNdisp(dir.file("missing.txt")), stereo::InputError);
}

// The environment variable wins when it points at a folder with a scenes.tsv, and is skipped otherwise.
TEST(SharedMiddlebury, EnvironmentVariableOverridesTheSourceTree) {
  TempDir dir;
  const char* old = std::getenv("STEREO_MIDDLEBURY_DIR");
  const std::string saved = old ? old : "";
  writeBytes(dir.file("scenes.tsv"), kHeader);
  ::setenv("STEREO_MIDDLEBURY_DIR", dir.path().c_str(), 1);
  const std::optional<std::string> found = stereo::findSharedMiddlebury();
  const fs::path without = dir.sub("without");
  ::setenv("STEREO_MIDDLEBURY_DIR", without.c_str(), 1);
  const std::optional<std::string> fallback = stereo::findSharedMiddlebury();
  if (old) {
    ::setenv("STEREO_MIDDLEBURY_DIR", saved.c_str(), 1);
  } else {
    ::unsetenv("STEREO_MIDDLEBURY_DIR");
  }
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(fs::canonical(*found), fs::canonical(dir.path()));
  if (fallback) {
    EXPECT_NE(fs::canonical(*fallback), fs::canonical(without));
  }
}

}  // namespace
