// The HTML report page: plain HTML with inline CSS, so that it opens from a folder without a server or network.
#include "stereo/html_page.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace stereo {

namespace {

const char* const kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
h2 { font-size: 1.15em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
pre { background: #f4f4f4; padding: 0.6em; white-space: pre-wrap; word-break: break-all; }
table { border-collapse: collapse; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
th { background: #f0f0f0; }
dl { display: grid; grid-template-columns: max-content auto; gap: 0.2em 1em; }
dt { font-weight: bold; }
dd { margin: 0; }
.pictures { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; }
figure img { max-width: 100%; border: 1px solid #ccc; }
figcaption { font-size: 0.9em; color: #555; }
.bar-row { display: grid; grid-template-columns: 14em 24em auto; gap: 0.8em; align-items: center; margin: 0.15em 0; }
.bar { background: #eee; height: 1em; border: 1px solid #bbb; }
.bar > div { background: #3a7bd5; height: 100%; }
.bar > div.over { background: #d53a3a; }
.warnings li { color: #8a4b00; }
#render-check { font-size: 0.85em; color: #777; }
#render-check.broken { color: #c00; font-weight: bold; }
)";

// Runs on load: every <img> must have decoded (naturalWidth > 0) and no script error may have happened. The verdict
// goes into body's data-render attribute and the #render-check line.
const char* const kRenderCheck = R"(
<script>
(function () {
  var problems = [];
  window.addEventListener('error', function (e) {
    problems.push(e.message ? 'script error: ' + e.message : 'failed to load ' + ((e.target && e.target.src) || '?'));
  }, true);
  window.addEventListener('load', function () {
    var images = document.images;
    for (var i = 0; i < images.length; ++i)
      if (!(images[i].complete && images[i].naturalWidth > 0)) problems.push('picture not loaded: ' + images[i].getAttribute('src'));
    var verdict = problems.length === 0 ? 'ok' : 'broken: ' + problems.join('; ');
    document.body.setAttribute('data-render', verdict);
    var line = document.getElementById('render-check');
    line.textContent = problems.length === 0 ? 'all ' + images.length + ' pictures loaded' : verdict;
    if (problems.length) line.className = 'broken';
  });
})();
</script>
)";

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, v == static_cast<long long>(v) && v < 1e15 ? "%.0f" : "%.3g", v);
  return text;
}

}  // namespace

std::string commandLine(int argc, const char* const* argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                             "0123456789-_./=:,+%@") == std::string::npos;
    if (i > 0) out += ' ';
    if (plain) {
      out += arg;
      continue;
    }
    out += '\'';
    for (const char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

void HtmlPage::heading(const std::string& text) { body_ += "<h2>" + htmlEscape(text) + "</h2>\n"; }

void HtmlPage::paragraph(const std::string& text) { body_ += "<p>" + htmlEscape(text) + "</p>\n"; }

void HtmlPage::preformatted(const std::string& text) { body_ += "<pre>" + htmlEscape(text) + "</pre>\n"; }

void HtmlPage::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<tr>";
  for (const std::string& h : header) body_ += "<th>" + htmlEscape(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i)
      body_ += (i == 0 ? "<th>" : "<td>") + htmlEscape(row[i]) + (i == 0 ? "</th>" : "</td>");
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::facts(const std::vector<std::pair<std::string, std::string>>& items) {
  body_ += "<dl>\n";
  for (const auto& [name, value] : items) body_ += "<dt>" + htmlEscape(name) + "</dt><dd>" + htmlEscape(value) + "</dd>\n";
  body_ += "</dl>\n";
}

void HtmlPage::pictures(const std::vector<Picture>& pictures) {
  body_ += "<div class=\"pictures\">\n";
  for (const Picture& p : pictures)
    body_ += "<figure><a href=\"" + htmlEscape(p.file) + "\"><img src=\"" + htmlEscape(p.file) + "\" alt=\"" +
             htmlEscape(p.caption) + "\"></a><figcaption>" + htmlEscape(p.caption) + " (" + htmlEscape(p.file) +
             ")</figcaption></figure>\n";
  body_ += "</div>\n";
}

void HtmlPage::bars(const std::vector<Bar>& bars, const std::string& unit) {
  for (const Bar& b : bars) {
    const double share = b.capacity > 0 ? b.value / b.capacity : 0.0;
    char width[32];
    std::snprintf(width, sizeof width, "%.1f", 100.0 * std::clamp(share, 0.0, 1.0));
    char percent[32];
    std::snprintf(percent, sizeof percent, "%.1f %%", 100.0 * share);
    body_ += "<div class=\"bar-row\"><span>" + htmlEscape(b.label) + "</span><div class=\"bar\"><div" +
             (share > 1.0 ? " class=\"over\"" : "") + " style=\"width:" + width + "%\"></div></div><span>" +
             number(b.value) + " of " + number(b.capacity) + " " + htmlEscape(unit) + " (" + percent + ")" +
             (b.note.empty() ? "" : ", " + htmlEscape(b.note)) + "</span></div>\n";
  }
}

void HtmlPage::warnings(const std::vector<std::string>& warnings) {
  if (warnings.empty()) {
    body_ += "<p>none</p>\n";
    return;
  }
  body_ += "<ul class=\"warnings\">\n";
  for (const std::string& w : warnings) body_ += "<li>" + htmlEscape(w) + "</li>\n";
  body_ += "</ul>\n";
}

void HtmlPage::accuracy(const std::vector<std::pair<std::string, Metrics>>& rows) {
  const auto pct = [](double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.2f %%", 100.0 * v);
    return std::string(t);
  };
  const auto px = [](double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", v);
    return std::string(t);
  };
  std::vector<std::vector<std::string>> cells;
  for (const auto& [label, m] : rows)
    cells.push_back({label, pct(m.bad05), pct(m.bad1), pct(m.bad2), pct(m.bad4), px(m.avg_err), px(m.rms),
                     pct(m.coverage), std::to_string(m.evaluated_pixels) + " / " + std::to_string(m.region_pixels)});
  table({"", "bad 0.5 px", "bad 1 px", "bad 2 px", "bad 4 px", "avg err [px]", "rms [px]", "coverage",
         "evaluated / ground-truth pixels"},
        cells);
}

std::string HtmlPage::str() const {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + htmlEscape(title_) +
         "</title>\n<style>" + kStyle + "</style>\n" + kRenderCheck + "</head>\n<body>\n<h1>" + htmlEscape(title_) +
         "</h1>\n<p id=\"render-check\">checking the pictures&hellip;</p>\n" + body_ + "</body>\n</html>\n";
}

}  // namespace stereo
