// The hand-written PFM reader and writer: layout on disk, both byte orders, the Middlebury scale trap, and
// rejection (never undefined behaviour) of malformed files.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "stereo/errors.hpp"
#include "stereo/pfm.hpp"
#include "test_support.hpp"

namespace {

using stereo_test::TempDir;
using stereo_test::writeBytes;

std::string floatBytes(float value, bool little_endian) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  std::string out(4, '\0');
  for (int i = 0; i < 4; ++i) {
    const auto byte = static_cast<char>(bits >> (8 * i));
    out[little_endian ? i : 3 - i] = byte;
  }
  return out;
}

// A PFM built byte by byte: `rows_top_to_bottom` as the image is seen, stored bottom row first.
std::string buildPfm(const std::string& scale, const std::vector<std::vector<float>>& rows_top_to_bottom,
                     bool little_endian) {
  std::string file = "Pf\n" + std::to_string(rows_top_to_bottom.front().size()) + " " +
                     std::to_string(rows_top_to_bottom.size()) + "\n" + scale + "\n";
  for (auto row = rows_top_to_bottom.rbegin(); row != rows_top_to_bottom.rend(); ++row) {
    for (float v : *row) file += floatBytes(v, little_endian);
  }
  return file;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(Pfm, RoundTripKeepsEveryValueIncludingInfinity) {
  TempDir dir;
  cv::Mat1f image(3, 5);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) image(y, x) = 10.0f * y + x + 0.125f;
  }
  image(1, 2) = std::numeric_limits<float>::infinity();
  image(2, 4) = -7.75f;
  stereo::writePfm(dir.file("a.pfm"), image);
  const cv::Mat1f back = stereo::readPfm(dir.file("a.pfm"));
  ASSERT_EQ(back.size(), image.size());
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) EXPECT_EQ(back(y, x), image(y, x)) << "at " << x << "," << y;
  }
}

TEST(Pfm, WriterUsesLittleEndianScaleMinusOneAndBottomRowFirst) {
  TempDir dir;
  const cv::Mat1f image = (cv::Mat1f(2, 2) << 1.0f, 2.0f, 3.0f, 4.0f);
  stereo::writePfm(dir.file("w.pfm"), image);
  EXPECT_EQ(readAll(dir.file("w.pfm")), buildPfm("-1", {{1.0f, 2.0f}, {3.0f, 4.0f}}, true));
}

TEST(Pfm, ReadsBigEndianFileBuiltByHand) {
  TempDir dir;
  writeBytes(dir.file("be.pfm"), buildPfm("1.0", {{1.5f, -2.0f, 3.25f}, {100.0f, 0.0f, 42.0f}}, false));
  const cv::Mat1f image = stereo::readPfm(dir.file("be.pfm"));
  ASSERT_EQ(image.size(), cv::Size(3, 2));
  EXPECT_EQ(image(0, 0), 1.5f);
  EXPECT_EQ(image(0, 1), -2.0f);
  EXPECT_EQ(image(0, 2), 3.25f);
  EXPECT_EQ(image(1, 0), 100.0f);
  EXPECT_EQ(image(1, 1), 0.0f);
  EXPECT_EQ(image(1, 2), 42.0f);
}

// Middlebury writes the scale field as -1/255; OpenCV 4.6 multiplies by it, we must not.
TEST(Pfm, ScaleMagnitudeIsNotAMultiplier) {
  TempDir dir;
  const float inf = std::numeric_limits<float>::infinity();
  writeBytes(dir.file("mb.pfm"), buildPfm("-0.003922", {{63.04f, 12.5f}, {inf, 0.75f}}, true));
  const cv::Mat1f image = stereo::readPfm(dir.file("mb.pfm"));
  ASSERT_EQ(image.size(), cv::Size(2, 2));
  EXPECT_EQ(image(0, 0), 63.04f);
  EXPECT_EQ(image(0, 1), 12.5f);
  EXPECT_TRUE(std::isinf(image(1, 0)));
  EXPECT_EQ(image(1, 1), 0.75f);
  // A large positive magnitude is just "big-endian", not a factor either.
  writeBytes(dir.file("be255.pfm"), buildPfm("255", {{2.0f}}, false));
  EXPECT_EQ(stereo::readPfm(dir.file("be255.pfm"))(0, 0), 2.0f);
}

TEST(Pfm, AcceptsAnyWhitespaceBetweenHeaderTokens) {
  TempDir dir;
  const std::string data = floatBytes(5.0f, true) + floatBytes(6.0f, true);
  writeBytes(dir.file("ws.pfm"), "Pf  2\t1\r\n -1 " + data);
  const cv::Mat1f image = stereo::readPfm(dir.file("ws.pfm"));
  ASSERT_EQ(image.size(), cv::Size(2, 1));
  EXPECT_EQ(image(0, 0), 5.0f);
  EXPECT_EQ(image(0, 1), 6.0f);
}

struct MalformedCase {
  const char* name;
  std::string bytes;
  const char* message_part;  // a word the one-line message must contain
};

void PrintTo(const MalformedCase& c, std::ostream* os) { *os << c.name; }

class PfmMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(PfmMalformed, IsAnInputErrorNamingTheFile) {
  TempDir dir;
  const std::string path = dir.file(std::string(GetParam().name) + ".pfm");
  writeBytes(path, GetParam().bytes);
  try {
    stereo::readPfm(path);
    FAIL() << "accepted a malformed file";
  } catch (const stereo::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(GetParam().message_part), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message must be one line: " << what;
  }
}

const std::string kOnePixel = floatBytes(1.0f, true);

INSTANTIATE_TEST_SUITE_P(
    Cases, PfmMalformed,
    ::testing::Values(
        MalformedCase{"empty", "", "not a PFM"},
        MalformedCase{"magic_only", "Pf", "not a PFM"},
        MalformedCase{"pgm", "P5\n1 1\n255\n\x01", "not a PFM"},
        MalformedCase{"colour", "PF\n1 1\n-1\n" + kOnePixel + kOnePixel + kOnePixel, "colour"},
        MalformedCase{"no_height", "Pf\n1\n", "truncated header"},
        MalformedCase{"no_scale", "Pf\n1 1", "truncated header"},
        MalformedCase{"scale_at_eof", "Pf\n1 1\n-1", "truncated header"},
        MalformedCase{"zero_width", "Pf\n0 1\n-1\n", "positive"},
        MalformedCase{"negative_height", "Pf\n1 -3\n-1\n" + kOnePixel, "positive"},
        MalformedCase{"fractional_width", "Pf\n1.5 1\n-1\n" + kOnePixel, "not an integer"},
        MalformedCase{"overflowing_width", "Pf\n99999999999999999999999 1\n-1\n", "not an integer"},
        MalformedCase{"absurd_size", "Pf\n100000 100000\n-1\n" + kOnePixel, "absurdly large"},
        MalformedCase{"absurd_width", "Pf\n100000001 1\n-1\n" + kOnePixel, "absurdly large"},
        MalformedCase{"zero_scale", "Pf\n1 1\n0\n" + kOnePixel, "byte order"},
        MalformedCase{"nan_scale", "Pf\n1 1\nnan\n" + kOnePixel, "not a number"},
        MalformedCase{"text_scale", "Pf\n1 1\n-1x\n" + kOnePixel, "not a number"},
        MalformedCase{"truncated_data", "Pf\n2 2\n-1\n" + kOnePixel + kOnePixel + kOnePixel + "ab", "truncated"},
        MalformedCase{"no_data", "Pf\n2 2\n-1\n", "truncated"},
        MalformedCase{"trailing_bytes", "Pf\n1 1\n-1\n" + kOnePixel + "\n", "unexpected bytes"},
        MalformedCase{"endless_whitespace", "Pf" + std::string(5000, ' '), "longer than"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) { return std::string(info.param.name); });

TEST(Pfm, MissingFileAndFolderAreInputErrors) {
  TempDir dir;
  EXPECT_THROW(stereo::readPfm(dir.file("missing.pfm")), stereo::InputError);
  EXPECT_THROW(stereo::readPfm(dir.path().string()), stereo::InputError);
}

TEST(Pfm, WriteFailuresAreInputErrors) {
  TempDir dir;
  EXPECT_THROW(stereo::writePfm(dir.file("no/such/folder/x.pfm"), cv::Mat1f(2, 2, 0.0f)), stereo::InputError);
  EXPECT_THROW(stereo::writePfm(dir.file("empty.pfm"), cv::Mat1f()), stereo::InputError);
}

// Byte mutations of a valid file: the reader either returns an image of the declared size or throws
// InputError, never anything else (a cheap stand-in until the libFuzzer target runs).
TEST(Pfm, MutatedFilesEitherLoadOrThrowInputError) {
  TempDir dir;
  const std::string valid = buildPfm("-0.003922", {{1.0f, 2.0f, 3.0f}, {4.0f, 5.0f, 6.0f}}, true);
  std::mt19937 rng(12345);
  int loaded = 0, rejected = 0;
  for (int round = 0; round < 500; ++round) {
    std::string bytes = valid;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % bytes.size();
      switch (rng() % 3) {
        case 0: bytes[at] = static_cast<char>(rng()); break;
        case 1: bytes.erase(at, 1 + rng() % 3); break;
        default: bytes.insert(at, 1, "0123456789 \n-.Pfe"[rng() % 17]); break;
      }
      if (bytes.empty()) bytes = "P";
    }
    const std::string path = dir.file("m.pfm");
    writeBytes(path, bytes);
    try {
      const cv::Mat1f image = stereo::readPfm(path);
      ASSERT_GT(image.total(), 0u);
      ASSERT_LE(image.total() * 4 + 9, bytes.size());  // 9 = the shortest header, "Pf 1 1 1 "
      ++loaded;
    } catch (const stereo::InputError&) {
      ++rejected;
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 0);
}

}  // namespace
