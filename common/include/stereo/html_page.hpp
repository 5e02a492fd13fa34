// A self-contained HTML report page: inline CSS, pictures referenced as files beside the page, bar charts as
// CSS, no script or style from the network. A small inline script checks on load that every picture decoded and
// that no script error happened, and writes the verdict into the page (<body data-render="ok"> or
// "broken: <what>"), which a reader sees as a line at the top and the browser test reads from the DOM.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "stereo/metrics.hpp"

namespace stereo {

// The command line as a shell would take it back: each argument single-quoted when it holds anything but
// letters, digits and -_./=:,+%@.
std::string commandLine(int argc, const char* const* argv);

// &, <, >, " and ' as entities.
std::string htmlEscape(const std::string& text);

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);

  void heading(const std::string& text);                 // a section heading (h2)
  void paragraph(const std::string& text);               // escaped text
  void preformatted(const std::string& text);            // escaped, monospace (a command line, a log)
  // A table; the first column is a row header. Cells are escaped text.
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  // A list of name: value lines (escaped), as a definition list.
  void facts(const std::vector<std::pair<std::string, std::string>>& items);
  // Pictures side by side: each file (relative to the page) with its caption; they wrap on a narrow window.
  struct Picture {
    std::string file, caption;
  };
  void pictures(const std::vector<Picture>& pictures);
  // A horizontal bar per line: `value` as a share of `capacity` (the bar is clamped to 100 %, the text is not),
  // red when above `capacity`. `unit` follows the numbers.
  struct Bar {
    std::string label;
    double value = 0.0;
    double capacity = 1.0;
    std::string note;  // shown after the figures (e.g. the share of the whole design)
  };
  void bars(const std::vector<Bar>& bars, const std::string& unit);
  // A list of warnings (escaped), highlighted; "none" when empty.
  void warnings(const std::vector<std::string>& warnings);

  // The accuracy table: one row per producer (e.g. model, golden, cv::StereoBM), Middlebury's figures in % / px.
  void accuracy(const std::vector<std::pair<std::string, Metrics>>& rows);

  std::string str() const;

 private:
  std::string title_;
  std::string body_;
};

}  // namespace stereo
