#include "html_page.hpp"

#include <filesystem>
#include <set>

namespace swarmbox::html {
namespace {

// Inline, so the page opens the same from the run folder, a CI artifact or a printout.
constexpr const char* kStyle = R"css(
:root { --ink: #1d232b; --muted: #5b6673; --rule: #d5dae0; --band: #f4f6f8; --accent: #2f5d8a; }
* { box-sizing: border-box; }
body { margin: 0 auto; max-width: 64rem; padding: 2rem 2.5rem 4rem; color: var(--ink);
  font: 15px/1.5 "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; background: #fff; }
header { border-bottom: 3px solid var(--accent); padding-bottom: 0.8rem; margin-bottom: 1.5rem; }
h1 { font-size: 1.7rem; margin: 0 0 0.3rem; font-weight: 600; }
.subtitle { color: var(--muted); margin: 0; }
h2 { font-size: 1.2rem; color: var(--accent); border-bottom: 1px solid var(--rule);
  padding-bottom: 0.2rem; margin: 2rem 0 0.8rem; }
h3 { font-size: 1rem; margin: 1.4rem 0 0.4rem; }
a { color: var(--accent); }
ul.lines { margin: 0; padding: 0; list-style: none; }
ul.lines li { padding: 0.45rem 0.8rem; margin: 0 0 0.4rem; border-left: 4px solid var(--accent);
  background: var(--band); }
ul.lines.warnings li { border-left-color: #c98a00; background: #fff7e0; }
p.none { color: var(--muted); font-style: italic; margin: 0; }
table { border-collapse: collapse; margin: 0 0 0.6rem; font-size: 0.85rem; }
th, td { border: 1px solid var(--rule); padding: 0.2rem 0.55rem; text-align: left; vertical-align: top; }
th { background: var(--band); font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.kv > tbody > tr > td:first-child { color: var(--muted); font-family: "DejaVu Sans Mono", monospace; white-space: nowrap; }
table.matrix td { border: none; padding: 0 0.4rem; text-align: right; font-variant-numeric: tabular-nums; }
.wide { overflow-x: auto; }
.wide table { font-size: 0.78rem; }
.note { color: var(--muted); font-size: 0.85rem; }
figure { margin: 0 0 1.5rem; }
figure img, figure video { display: block; max-width: 100%; height: auto; border: 1px solid var(--rule); }
figcaption { color: var(--muted); font-size: 0.85rem; margin-top: 0.3rem; }
pre { background: var(--band); border: 1px solid var(--rule); padding: 0.8rem 1rem; overflow-x: auto;
  font: 0.8rem/1.45 "DejaVu Sans Mono", monospace; }
ul.files { columns: 3; padding-left: 1.2rem; }
.print-only { display: none; }
@media print {
  @page { margin: 15mm; }
  body { max-width: none; padding: 0; font-size: 10.5pt; }
  a { color: inherit; text-decoration: none; }
  h2 { break-after: avoid; }
  figure { break-inside: avoid; }
  figure + figure { break-before: page; }
  figure img { width: 100%; }
  video, .screen-only { display: none; }
  .print-only { display: block; }
  pre { white-space: pre-wrap; overflow: visible; }
  .wide { overflow: visible; }
  .wide table { font-size: 7pt; }
  th, td { padding: 0.1rem 0.3rem; }
  table { break-inside: auto; }
  tr { break-inside: avoid; }
}
)css";

std::string caption(const std::string& name, const std::string& also) {
  std::string text = "<figcaption>" + escape(name);
  if (!also.empty()) text += " · <a href=\"" + escape(also) + "\">" + escape(also) + "</a>";
  return text + "</figcaption>";
}

}  // namespace

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

std::string section(const std::string& heading, const std::string& content, const std::string& id) {
  if (content.empty()) return "";
  const std::string anchor = id.empty() ? "" : " id=\"" + escape(id) + "\"";
  return "<section" + anchor + ">\n<h2>" + escape(heading) + "</h2>\n" + content + "</section>\n";
}

std::string figures(const std::vector<std::string>& names) {
  namespace fs = std::filesystem;
  std::set<std::string> pngs;
  for (const std::string& n : names)
    if (fs::path(n).extension() == ".png") pngs.insert(fs::path(n).replace_extension().string());
  std::string out;
  for (const std::string& n : names) {
    const fs::path p(n);
    const std::string stem = fs::path(p).replace_extension().string();
    std::string also;
    if (p.extension() == ".png") {
      for (const std::string& other : names)
        if (fs::path(other).extension() == ".svg" && fs::path(other).replace_extension().string() == stem) also = other;
    } else if (p.extension() != ".svg" || pngs.count(stem)) {
      continue;  // the SVG twin of a PNG is linked from the PNG's caption
    }
    out += "<figure><img src=\"" + escape(n) + "\" alt=\"" + escape(p.stem().string()) + "\">" + caption(n, also) +
           "</figure>\n";
  }
  return out;
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string out = "<div class=\"wide\"><table>\n<tr>";
  for (const std::string& h : header) out += "<th>" + escape(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + escape(cell) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table></div>\n";
}

}  // namespace swarmbox::html
