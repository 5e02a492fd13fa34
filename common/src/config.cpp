#include "stereo/config.hpp"

#include <cctype>
#include <string>

namespace stereo {

namespace {
std::string str(int v) { return std::to_string(v); }
}  // namespace

std::string sgmPathsName(unsigned mask) {
  std::string name;
  for (int i = 0; i < sgm_path::kCount; ++i)
    if ((mask & sgm_path::kOrder[i]) != 0u) name += (name.empty() ? "" : ",") + std::string(sgm_path::kNames[i]);
  return name;
}

unsigned parseSgmPaths(const std::string& text) {
  std::string upper;
  for (char ch : text) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (upper == "ALL") return sgm_path::kAll;
  unsigned mask = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = upper.find(',', start);
    const std::string item = upper.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    unsigned bit = 0;
    for (int i = 0; i < sgm_path::kCount; ++i)
      if (item == sgm_path::kNames[i]) bit = sgm_path::kOrder[i];
    if (bit == 0u)
      throw ConfigError("sgm-paths: '" + item + "' is not a path (a comma-separated subset of L, TL, T, TR, or all)" +
                        (text.empty() ? std::string(": the list is empty") : std::string()));
    if ((mask & bit) != 0u) throw ConfigError("sgm-paths: " + item + " is given twice in '" + text + "'");
    mask |= bit;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return mask;
}

void SadConfig::validate() const {
  const int min_window = sgm() ? kMinSgmWindow : Limits::kMinWindow;
  if (window < min_window || window > Limits::kMaxWindow || window % 2 == 0)
    throw ConfigError("window must be odd and in [" + str(min_window) + ", " + str(Limits::kMaxWindow) + "], got " +
                      str(window) + (window == 1 ? " (a 1-pixel window needs --aggregation sgm)" : ""));
  if (disparities < Limits::kMinDisparities || disparities > Limits::kMaxDisparities)
    throw ConfigError("disparities must be in [" + str(Limits::kMinDisparities) + ", " +
                      str(Limits::kMaxDisparities) + "], got " + str(disparities));
  if (cost != CostFunction::kSad && cost != CostFunction::kCensus)
    throw ConfigError("cost must be sad or census, got " + str(static_cast<int>(cost)));
  if (census() && (census_window < kMinCensusWindow || census_window > kMaxCensusWindow || census_window % 2 == 0))
    throw ConfigError("census-window must be odd and in [" + str(kMinCensusWindow) + ", " + str(kMaxCensusWindow) +
                      "], got " + str(census_window));
  if (lr_check < kOff) throw ConfigError("lr-check must be >= 0, got " + str(lr_check));
  if (median != kOff && median != kMedianSize)
    throw ConfigError("median must be " + str(kMedianSize) + " (a 3x3 median), got " + str(median));
  if (aggregation != Aggregation::kBox && aggregation != Aggregation::kSgm)
    throw ConfigError("aggregation must be box or sgm, got " + str(static_cast<int>(aggregation)));
  if (sgm()) {
    if (sgm_paths == 0u || (sgm_paths & ~sgm_path::kAll) != 0u)
      throw ConfigError("sgm-paths must be a non-empty subset of L, TL, T, TR, got mask " + str(static_cast<int>(sgm_paths)));
    if (sgm_p1 < 0) throw ConfigError("sgm-p1 must be >= 0, got " + str(sgm_p1));
    if (sgm_p2 <= sgm_p1 || sgm_p2 > kMaxSgmP2)
      throw ConfigError("sgm-p2 must be in (sgm-p1 = " + str(sgm_p1) + ", " + str(kMaxSgmP2) + "], got " + str(sgm_p2));
  }
}

void SadConfig::validateFrame(int width, int height) const {
  validate();
  if (width <= 0 || height <= 0) throw ConfigError("image is empty");
  if (census()) {
    // The census valid region: rows [r + k, H - r - k), columns [D - 1 + r + k, W - r - k), k = c / 2.
    if (width < minWidth())
      throw ConfigError("image width " + str(width) + " is narrower than disparities + window + census-window - 1 = " +
                        str(minWidth()));
    if (height < minHeight())
      throw ConfigError("image height " + str(height) + " is smaller than window + census-window - 1 = " +
                        str(minHeight()));
  }
  if (width < minWidth())
    throw ConfigError("image width " + str(width) + " is narrower than disparities + window = " + str(minWidth()));
  if (height < minHeight())
    throw ConfigError("image height " + str(height) + " is smaller than the window " + str(window));
  if (width > Limits::kMaxLineWidth || height > Limits::kMaxHeight)
    throw ConfigError("image " + str(width) + "x" + str(height) + " exceeds the design's counter range " +
                      str(Limits::kMaxLineWidth) + "x" + str(Limits::kMaxHeight));
}

void PipelineConfig::validate() const {
  sad.validate();
  if (openCvMode()) {
    const BmConfig b = bmConfig();
    b.validate();
    if (b.prefilter != BmPrefilter::kXSobel)
      throw ConfigError("the hardware implements the xsobel prefilter only (normalized runs in stereo_golden)");
    if (sad.sgm()) throw ConfigError("aggregation sgm applies to --mode sad only");
  }
  if (parallel_units < 1 || parallel_units > sad.disparities || sad.disparities % parallel_units != 0)
    throw ConfigError("parallel-units must divide disparities (" + str(sad.disparities) + "), got " +
                      str(parallel_units));
  if (max_width < sad.minWidth() || max_width > Limits::kMaxLineWidth)
    throw ConfigError("max-width must be in [disparities + window = " + str(sad.minWidth()) + ", " +
                      str(Limits::kMaxLineWidth) + "], got " + str(max_width));
}

void PipelineConfig::validateFrame(int width, int height) const {
  validate();
  if (openCvMode())
    bmConfig().validateFrame(width, height);
  else
    sad.validateFrame(width, height);
  if (width > max_width)
    throw ConfigError("image width " + str(width) + " exceeds the line buffers' maximum width " + str(max_width));
  if (width < sgmMinWidth())
    throw ConfigError("image width " + str(width) + " is below " + str(sgmMinWidth()) +
                      ", the narrowest frame the SGM row paths' memories take at D / P = " + str(sweeps()));
}

std::string PipelineConfig::describeMatching() const {
  const auto onOff = [](bool on, int value) { return on ? str(value) : std::string("off"); };
  std::string d =
      std::string(openCvMode() ? "opencv-bm" : "sad") + " w" + str(sad.window) + " D" + str(sad.disparities);
  if (!openCvMode()) {
    d += std::string(" cost ") + sad.costName();
    if (sad.census()) d += " c" + str(sad.census_window);
    if (sad.sgm())
      d += " sgm " + sgmPathsName(sad.sgm_paths) + " p1 " + str(sad.sgm_p1) + " p2 " + str(sad.sgm_p2);
    return d + " lr " + onOff(sad.lrCheck(), sad.lr_check) + " median " + onOff(sad.medianFilter(), sad.median) +
           (sad.holeFill() ? " fill" : "");
  }
  const BmConfig b = bmConfig();
  d += b.prefilter == BmPrefilter::kXSobel ? std::string(" prefilter xsobel")
                                            : " prefilter normalized " + str(b.prefilter_size);
  return d + " cap " + str(b.prefilter_cap) + " texture " + str(b.texture_threshold) + " uniqueness " +
         str(b.uniqueness_ratio) + " lr " + onOff(b.leftRightCheck(), b.disp12_max_diff) + " speckle " +
         (b.speckleFilter() ? str(b.speckle_window_size) + "/" + str(b.speckle_range) : std::string("off"));
}

std::string PipelineConfig::describe() const {
  return describeMatching() + " P" + str(parallel_units) + " mw" + str(max_width);
}

}  // namespace stereo
