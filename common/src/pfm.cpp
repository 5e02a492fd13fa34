// Portable Float Map reader and writer. Written by hand because OpenCV 4.6 multiplies the data by the scale
// field's magnitude (Middlebury writes -1/255); here that field only gives the byte order. The reader must be
// safe on any input (it is fuzzed): every size is checked against the file before anything is allocated.
#include "stereo/pfm.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "stereo/errors.hpp"

namespace stereo {

namespace fs = std::filesystem;

namespace {

// Larger images than this are treated as a corrupt header rather than an attempt to allocate gigabytes.
constexpr long long kMaxPixels = 100'000'000;
// The header is three short tokens; this bound only stops a file of whitespace from being scanned forever.
constexpr std::size_t kMaxHeaderBytes = 1024;

[[noreturn]] void fail(const std::string& path, const std::string& fault) {
  throw InputError("'" + path + "': " + fault);
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

struct PfmHeader {
  int width = 0;
  int height = 0;
  bool little_endian = true;
  std::size_t data_offset = 0;
};

// Walks the header text token by token; `head` holds at most kMaxHeaderBytes from the start of the file.
class HeaderScanner {
 public:
  HeaderScanner(const std::string& path, std::string_view head, bool whole_file)
      : path_(path), head_(head), whole_file_(whole_file) {}

  std::string_view next(const char* what) {
    while (pos_ < head_.size() && isSpace(head_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < head_.size() && !isSpace(head_[pos_])) ++pos_;
    // A token that runs into the end of what we read is either cut off by the end of the file or absurdly long.
    if (pos_ == head_.size()) {
      if (whole_file_) fail(path_, std::string("truncated header: no data after the ") + what);
      fail(path_, "malformed header: longer than " + std::to_string(kMaxHeaderBytes) + " bytes");
    }
    return head_.substr(start, pos_ - start);
  }
  // The format ends the header with exactly one whitespace byte after the scale; the data follows it.
  std::size_t dataOffset() const { return pos_ + 1; }

 private:
  const std::string& path_;
  std::string_view head_;
  bool whole_file_;
  std::size_t pos_ = 2;  // after the "Pf" magic, which the caller has checked
};

int parseSize(const std::string& path, std::string_view token, const char* what) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size())
    fail(path, std::string("malformed header: ") + what + " '" + std::string(token) + "' is not an integer");
  if (value <= 0) fail(path, std::string("malformed header: ") + what + " must be positive");
  if (value > kMaxPixels) fail(path, std::string("malformed header: ") + what + " is absurdly large");
  return static_cast<int>(value);
}

PfmHeader parseHeader(const std::string& path, std::string_view head, bool whole_file) {
  if (head.size() < 3 || head[0] != 'P' || !isSpace(head[2]) || (head[1] != 'f' && head[1] != 'F'))
    fail(path, "not a PFM file (expected the 'Pf' header)");
  if (head[1] == 'F') fail(path, "colour PFM ('PF') is not supported, expected single-channel 'Pf'");

  HeaderScanner scan(path, head, whole_file);
  PfmHeader header;
  header.width = parseSize(path, scan.next("width"), "width");
  header.height = parseSize(path, scan.next("height"), "height");
  if (static_cast<long long>(header.width) * header.height > kMaxPixels)
    fail(path, "malformed header: " + std::to_string(header.width) + "x" + std::to_string(header.height) +
                   " is absurdly large");

  const std::string_view scale_token = scan.next("scale");
  double scale = 0.0;
  const auto [end, ec] = std::from_chars(scale_token.data(), scale_token.data() + scale_token.size(), scale);
  if (ec != std::errc() || end != scale_token.data() + scale_token.size() || !std::isfinite(scale))
    fail(path, "malformed header: scale '" + std::string(scale_token) + "' is not a number");
  if (scale == 0.0) fail(path, "malformed header: scale 0 gives no byte order");
  // Only the sign carries meaning (negative = little-endian); the magnitude is not a multiplier.
  header.little_endian = scale < 0.0;
  header.data_offset = scan.dataOffset();
  return header;
}

float decodeFloat(const unsigned char* b, bool little_endian) {
  // Assembled arithmetically, so the result does not depend on the host's byte order.
  const std::uint32_t bits =
      little_endian ? (std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 |
                       std::uint32_t{b[3]} << 24)
                    : (std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 | std::uint32_t{b[1]} << 16 |
                       std::uint32_t{b[0]} << 24);
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace

cv::Mat1f readPfm(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, "file not found");
  if (!fs::is_regular_file(path, ec)) fail(path, "not a regular file");
  const std::uintmax_t file_size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read file size (" + ec.message() + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open file");

  std::string head(kMaxHeaderBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const bool whole_file = head.size() == file_size;
  const PfmHeader header = parseHeader(path, head, whole_file);

  const std::uintmax_t pixels = static_cast<std::uintmax_t>(header.width) * header.height;
  const std::uintmax_t expected = pixels * sizeof(float);
  const std::uintmax_t available = file_size > header.data_offset ? file_size - header.data_offset : 0;
  if (available < expected)
    fail(path, "truncated: " + std::to_string(expected) + " bytes of pixel data expected, " +
                   std::to_string(available) + " found");
  if (available > expected)
    fail(path, std::to_string(available - expected) + " unexpected bytes after the pixel data");

  std::vector<unsigned char> data(static_cast<std::size_t>(expected));
  in.clear();
  in.seekg(static_cast<std::streamoff>(header.data_offset));
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()));
  if (static_cast<std::uintmax_t>(in.gcount()) != expected) fail(path, "truncated while reading pixel data");

  cv::Mat1f image(header.height, header.width);
  const std::size_t row_bytes = static_cast<std::size_t>(header.width) * sizeof(float);
  for (int file_row = 0; file_row < header.height; ++file_row) {
    // PFM stores the bottom row first.
    float* out = image[header.height - 1 - file_row];
    const unsigned char* src = data.data() + static_cast<std::size_t>(file_row) * row_bytes;
    for (int x = 0; x < header.width; ++x) out[x] = decodeFloat(src + sizeof(float) * x, header.little_endian);
  }
  return image;
}

void writePfm(const std::string& path, const cv::Mat1f& image) {
  if (image.empty()) fail(path, "cannot write an empty image as PFM");
  std::vector<unsigned char> data;
  data.reserve(image.total() * sizeof(float));
  for (int y = image.rows - 1; y >= 0; --y) {
    const float* row = image[y];
    for (int x = 0; x < image.cols; ++x) {
      std::uint32_t bits = 0;
      std::memcpy(&bits, &row[x], sizeof bits);
      for (int byte = 0; byte < 4; ++byte) data.push_back(static_cast<unsigned char>(bits >> (8 * byte)));
    }
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(path, "cannot open for writing");
  out << "Pf\n" << image.cols << ' ' << image.rows << "\n-1\n";
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  out.close();
  if (!out) fail(path, "write failed");
}

}  // namespace stereo
