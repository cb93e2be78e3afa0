#include "swarmbox/world_files/text_file.hpp"

#include <fstream>
#include <stdexcept>

namespace swarmbox {

std::string read_text_file(const std::filesystem::path& file, std::size_t limit, const char* what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot open " + std::string(what) + " " + file.string());
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit)
      throw std::invalid_argument(std::string(what) + " " + file.string() + " is larger than " +
                                  std::to_string(limit >> 20) + " MiB, the most swarmbox reads: is it the right file?");
  }
  if (in.bad()) throw std::invalid_argument("cannot read " + std::string(what) + " " + file.string());
  return text;
}

ControlCharacter find_control_character(const std::string& text) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) return {i + 1, line, column, c};
    if (c == '\n') ++line, column = 1;
    else if ((c & 0xC0) != 0x80) ++column;  // a column per character, not per byte
  }
  return {};
}

Utf8Error find_invalid_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  int line = 1, column = 1;
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    std::size_t length = 0;
    unsigned min = 0, code = 0;
    if (c < 0x80) {
      length = 1;
    } else if ((c & 0xE0) == 0xC0) {
      length = 2, min = 0x80, code = c & 0x1Fu;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3, min = 0x800, code = c & 0x0Fu;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4, min = 0x10000, code = c & 0x07u;
    }
    bool ok = length > 0 && i + length <= n;
    for (std::size_t k = 1; ok && k < length; ++k) {
      ok = (s[i + k] & 0xC0) == 0x80;
      code = (code << 6) | (s[i + k] & 0x3Fu);
    }
    // overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8 either
    if (ok && length > 1) ok = code >= min && code <= 0x10FFFF && !(code >= 0xD800 && code <= 0xDFFF);
    if (!ok) return {i + 1, line, column};
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
  return {};
}

}  // namespace swarmbox
