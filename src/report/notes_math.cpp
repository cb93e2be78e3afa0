#include "notes_math.hpp"

#include <cctype>
#include <stdexcept>

#include "swarmbox/report/tex_mathml.hpp"

namespace swarmbox {
namespace {

// private-use characters: nothing a student writes, and the Markdown parser leaves them alone
const std::string kOpen = "\xEE\x80\x80";   // U+E000
const std::string kClose = "\xEE\x80\x81";  // U+E001

std::string token(std::size_t k) {
  return kOpen + std::to_string(k) + kClose;
}

// "notes.md:12:5" for a byte offset into the text
std::string where(const std::string& text, std::size_t offset, const std::string& file) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;  // count characters, not UTF-8 continuation bytes
    }
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

bool fence_at(const std::string& text, std::size_t line_start) {
  std::size_t i = line_start;
  while (i < text.size() && i - line_start < 3 && text[i] == ' ') ++i;
  return text.compare(i, 3, "```") == 0 || text.compare(i, 3, "~~~") == 0;
}

}  // namespace

NotesMath extract_math(const std::string& text, const std::string& file) {
  NotesMath out;
  bool in_fence = false;
  std::size_t i = 0;
  const auto formula = [&](std::size_t open, std::size_t body, std::size_t end, bool display) {
    const std::string tex = text.substr(body, end - body);
    try {
      out.html.push_back(tex_to_mathml(tex, display));
    } catch (const EquationError& e) {
      throw std::invalid_argument(where(text, body + e.offset(), file) + ": the formula " + (display ? "$$" : "$") + "…" +
                                  (display ? "$$" : "$") + " at " + where(text, open, file) + ": " + e.what());
    }
    out.markdown += token(out.html.size() - 1);
  };
  while (i < text.size()) {
    const bool line_start = i == 0 || text[i - 1] == '\n';
    if (line_start && fence_at(text, i)) in_fence = !in_fence;
    if (in_fence) {  // copy the line as it is
      const std::size_t eol = text.find('\n', i);
      const std::size_t next = eol == std::string::npos ? text.size() : eol + 1;
      out.markdown.append(text, i, next - i);
      i = next;
      continue;
    }
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == '$') {  // an escaped dollar stays Markdown's
      out.markdown.append(text, i, 2);
      i += 2;
    } else if (c == '`') {  // a code span: up to the same run of backticks
      std::size_t run = i;
      while (run < text.size() && text[run] == '`') ++run;
      const std::string ticks = text.substr(i, run - i);
      const std::size_t close = text.find(ticks, run);
      const std::size_t end = close == std::string::npos ? run : close + ticks.size();
      out.markdown.append(text, i, end - i);
      i = end;
    } else if (c == '$' && i + 1 < text.size() && text[i + 1] == '$') {
      const std::size_t close = text.find("$$", i + 2);
      if (close == std::string::npos)
        throw std::invalid_argument(where(text, i, file) + ": a $$ formula is never closed (a dollar sign is \\$)");
      formula(i, i + 2, close, true);
      i = close + 2;
    } else if (c == '$' && i + 1 < text.size() && text[i + 1] != ' ' && text[i + 1] != '\n') {
      // inline: the closing $ is not after a space nor before a digit, within the paragraph
      std::size_t close = std::string::npos;
      for (std::size_t j = i + 1; j < text.size(); ++j) {
        if (text[j] == '\n' && j + 1 < text.size() && text[j + 1] == '\n') break;  // the paragraph ends
        if (text[j] == '`') break;                                                 // code begins
        if (text[j] != '$' || text[j - 1] == '\\') continue;
        if (text[j - 1] != ' ' && !(j + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[j + 1])))) {
          close = j;
          break;
        }
      }
      if (close == std::string::npos) {  // a lone dollar: text
        out.markdown += c;
        ++i;
      } else {
        formula(i, i + 1, close, false);
        i = close + 1;
      }
    } else {
      out.markdown += c;
      ++i;
    }
  }
  return out;
}

std::string restore_math(std::string html, const std::vector<std::string>& formulas) {
  for (std::size_t at = html.find(kOpen); at != std::string::npos; at = html.find(kOpen, at)) {
    const std::size_t close = html.find(kClose, at);
    if (close == std::string::npos) break;
    const std::string digits = html.substr(at + kOpen.size(), close - at - kOpen.size());
    const bool number = !digits.empty() && digits.size() < 10 &&
                        digits.find_first_not_of("0123456789") == std::string::npos;
    const std::size_t k = number ? std::stoul(digits) : formulas.size();
    const std::string& math = k < formulas.size() ? formulas[k] : std::string();
    html.replace(at, close + kClose.size() - at, math);
    at += math.size();
  }
  return html;
}

}  // namespace swarmbox
