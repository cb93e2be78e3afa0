#include "report_style.hpp"

#include <cctype>

namespace swarmbox {
namespace {

// A CSS string of any text: every ASCII character but letters, digits, space and . , - as a CSS
// escape, so nothing in it can end the string or the <style> element (UTF-8 beyond ASCII is safe).
std::string css_string(const std::string& text) {
  static const char* hex = "0123456789abcdef";
  std::string out = "\"";
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x80 || std::isalnum(u) || c == ' ' || c == '.' || c == ',' || c == '-') {
      out += c;
    } else {
      out += '\\';
      out += hex[u >> 4];
      out += hex[u & 15];
      out += ' ';
    }
  }
  return out + "\"";
}

}  // namespace

std::string report_stylesheet(const std::string& footer) {
  return R"css(@page {
  size: A4;
  margin: 14mm 15mm 16mm 15mm;
  @bottom-left { content: )css" + css_string(footer) + R"css(; font: 7.5pt "DejaVu Sans", sans-serif; color: #555; }
  @bottom-right { content: "page " counter(page) " of " counter(pages); font: 7.5pt "DejaVu Sans", sans-serif; color: #555; }
}
html { background: #fff; }
body { font: 9.5pt/1.38 "DejaVu Serif", serif; color: #111; margin: 0; }
@media screen { body { max-width: 185mm; margin: 8mm auto 16mm; padding: 0 6mm; } }
@media print { .screen-only { display: none; } }
footer.screen-only { margin-top: 8mm; font: 8pt "DejaVu Sans", sans-serif; color: #555; }
header.title { margin: 0 0 3mm; }
h1 { font: bold 17pt/1.2 "DejaVu Serif", serif; margin: 0 0 1.5mm; }
p.authors { font-size: 11pt; margin: 0; }
span.n { font-size: 85%; color: #444; white-space: nowrap; }
p.meta { font: 8.5pt "DejaVu Sans", sans-serif; color: #444; margin: 0.8mm 0 0; }
ol.contents { font-size: 9pt; margin: 2mm 0 0; padding-left: 6mm; }
h2 { font: bold 12pt/1.25 "DejaVu Sans", sans-serif; margin: 5mm 0 1.5mm; break-after: avoid; }
h3 { font: bold 10pt/1.25 "DejaVu Sans", sans-serif; margin: 3.5mm 0 1mm; break-after: avoid; }
h4, h5, h6 { font: bold 9pt "DejaVu Sans", sans-serif; margin: 2mm 0 0.5mm; break-after: avoid; }
p { margin: 1mm 0; }
p.setting, p.law { margin: 0.8mm 0; }
div.equation { margin: 1.2mm 0; text-align: center; break-inside: avoid; }
math { font-size: 108%; }
ul.verdicts, ul.warnings { margin: 1mm 0 1.5mm; padding-left: 5mm; }
ul.warnings li { color: #8a4b00; }
table.data { border-collapse: collapse; font: 8pt/1.3 "DejaVu Sans", sans-serif; margin: 1.5mm 0; break-inside: avoid;
             max-width: 100%; }
table.data td { overflow-wrap: break-word; }  /* a long word wraps rather than run past its column */
table.data td.num, table.num td { overflow-wrap: normal; white-space: nowrap; }  /* never a number */
table.pairs td:nth-child(odd) { padding-right: 1mm; }
table.data caption { text-align: left; font-weight: bold; padding-bottom: 0.6mm; caption-side: top; }
table.results { break-inside: auto; }
table.data th, table.data td { padding: 0.35mm 2mm 0.35mm 0; border-bottom: 0.4pt solid #ccc; text-align: left; vertical-align: top; }
table.data tr:first-child th { border-bottom: 0.8pt solid #666; }
table.num td, td.num { font-variant-numeric: tabular-nums; }
table.kv th { font-weight: normal; color: #333; }
table.params td.sym { min-width: 12mm; }
table.matrix td { text-align: right; padding: 0.2mm 2mm; border: 0; }
div.figures { display: grid; grid-template-columns: 1fr 1fr; gap: 2.5mm 4mm; margin: 2mm 0; }
figure { margin: 0; break-inside: avoid; }
figure.wide { grid-column: 1 / -1; }
figure img { width: 100%; display: block; }
figcaption { font: 7.5pt/1.3 "DejaVu Sans", sans-serif; margin-top: 0.8mm; color: #222; }
div.notes { margin: 1.5mm 0 2mm; }
div.notes img.own { max-width: 100%; }
div.notes pre, div.notes code { font: 8pt "DejaVu Sans Mono", monospace; background: #f4f4f4; }
section.appendix { margin-top: 6mm; }
section.appendix div.tables { columns: 2; column-gap: 6mm; }
section.appendix table.data { font-size: 7pt; break-inside: avoid; }
section.appendix ul.verdicts { font-size: 7.5pt; }
p.note { font: 7.5pt "DejaVu Sans", sans-serif; color: #555; }
a { color: #0b4a8b; text-decoration: none; }
)css";
}

}  // namespace swarmbox
