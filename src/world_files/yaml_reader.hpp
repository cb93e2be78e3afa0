#pragma once
// Typed, located reading of a YAML tree. Every read knows its key path, so every error names the
// file, line, column and key; a mapping rejects the keys nobody asked for.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "swarmbox/world_files/world_error.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {

/// The file being read and the key paths that --set replaced (their nodes have no line in it).
class YamlSource {
 public:
  YamlSource(std::string file, std::vector<std::pair<std::string, std::string>> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  /// Throws WorldError located at `node` (or at the --set that supplied it).
  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& problem) const;
  /// The same, pointing at the character `offset` places into the node's scalar (an arithmetic error).
  [[noreturn]] void fail_at(const YAML::Node& node, const std::string& path, std::size_t offset,
                            const std::string& problem) const;
  /// Where a node is, as "file:line:column" or "--set KEY=VALUE".
  std::string where(const YAML::Node& node, const std::string& path) const;
  const std::string& file() const { return file_; }

 private:
  const std::string* override_for(const std::string& path) const;  // the "KEY=VALUE" that set path
  std::string file_;
  std::vector<std::pair<std::string, std::string>> overrides_;  // (key path, "KEY=VALUE")
};

/// A key path one level down: "a" + "b" → "a.b"; "" + "b" → "b".
std::string child_path(const std::string& path, const std::string& key);
std::string index_path(const std::string& path, std::size_t index);

/// Reads one YAML mapping. Call finish() after the last read: keys never asked for are rejected,
/// with the nearest known key suggested.
class MapReader {
 public:
  MapReader(const YamlSource& source, const YAML::Node& node, std::string path);

  bool has(const std::string& key) const;
  /// The value at key (an undefined node when absent); marks the key as known.
  YAML::Node optional(const std::string& key);
  /// The value at key; absent is an error located at this mapping.
  YAML::Node required(const std::string& key);
  /// Declares a key that exists in the schema but is wrong here: present is an error saying why.
  void forbid(const std::string& key, const std::string& reason);
  void finish() const;

  std::string path_of(const std::string& key) const { return child_path(path_, key); }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  const YamlSource& source() const { return source_; }

 private:
  const YamlSource& source_;
  YAML::Node node_;
  std::string path_;
  std::vector<std::string> known_;
};

// Scalars. Each throws a located WorldError on a wrong type or value. Numbers may be written with
// pi and arithmetic (number_expression.hpp): `pi/4`, `-3*pi/4`, `1e-3*5`.
double read_number(const YamlSource& src, const YAML::Node& node, const std::string& path);
/// A number that is neither NaN nor ±∞ (unless allow_infinity).
double read_finite(const YamlSource& src, const YAML::Node& node, const std::string& path, bool allow_infinity = false);
long long read_integer(const YamlSource& src, const YAML::Node& node, const std::string& path);
std::string read_string(const YamlSource& src, const YAML::Node& node, const std::string& path);
bool read_bool(const YamlSource& src, const YAML::Node& node, const std::string& path);
/// One of the given words; a near miss is suggested.
std::string read_choice(const YamlSource& src, const YAML::Node& node, const std::string& path,
                        const std::vector<std::string>& choices);
Vec2 read_vec2(const YamlSource& src, const YAML::Node& node, const std::string& path);

/// Seeds: FIRST:LAST (from FIRST to LAST) or a list [1, 5, 9], each ≥ 0, none twice.
std::vector<std::uint64_t> read_seeds(const YamlSource& src, const YAML::Node& node, const std::string& path);

/// A short, quoted rendering of a node for messages: `-1`, `"abc"`, `a mapping`.
std::string describe(const YAML::Node& node);

}  // namespace swarmbox
