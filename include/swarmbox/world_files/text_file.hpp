#pragma once
// Text read from disk as inputs are: bounded in size (a world is never /dev/zero) and valid UTF-8
// (every output quotes it: JSON, HTML, SVG, Python strings).
#include <cstddef>
#include <filesystem>
#include <string>

namespace swarmbox {

/// The largest world file read: far above any world written by hand or listing 10⁶ robots.
constexpr std::size_t kMaxWorldFileBytes = std::size_t{64} << 20;

/// The whole file, or std::invalid_argument naming it when it cannot be opened or holds more than
/// `limit` bytes (read at most limit + 1 bytes, so endless files stop too).
std::string read_text_file(const std::filesystem::path& file, std::size_t limit, const char* what);

/// Where `text` stops being UTF-8: 0 when it is valid, else the byte offset + 1 of the first bad
/// byte, with its line and column (from 1).
struct Utf8Error {
  std::size_t offset = 0;  ///< 0: no error
  int line = 0, column = 0;
};
Utf8Error find_invalid_utf8(const std::string& text);

/// The first control character (a byte under 0x20 other than tab, newline and carriage return,
/// or 0x7F) and where it is; offset 0 (and code 0) when there is none.
struct ControlCharacter {
  std::size_t offset = 0;  ///< 1-based byte offset
  int line = 0, column = 0;
  int code = 0;
};
ControlCharacter find_control_character(const std::string& text);

}  // namespace swarmbox
