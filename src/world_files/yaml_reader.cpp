#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_set>
#include <utility>

#include "number_expression.hpp"
#include "override.hpp"
#include "suggest.hpp"

namespace swarmbox {

namespace {

std::string location(const std::string& file, int line, int column) {
  if (line <= 0) return file;
  return file + ':' + std::to_string(line) + ':' + std::to_string(column);
}

}  // namespace

WorldError::WorldError(std::string where, std::string key_path, std::string problem)
    : std::runtime_error(where + ": " + (key_path.empty() ? "" : key_path + ": ") + problem),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)) {}

WorldError::WorldError(std::string file, int line, int column, std::string key_path, std::string problem)
    : WorldError(location(file, line, column), std::move(key_path), std::move(problem)) {
  file_ = std::move(file);
  line_ = line > 0 ? line : 0;
  column_ = line > 0 ? column : 0;
}

namespace {

// True when `path` is `prefix` or lies below it ("a.b" is below "a", "a[0]" too, "ab" is not).
bool is_under(const std::string& path, const std::string& prefix) {
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

// A plain (unquoted) scalar; quoted ones are strings even when they look like numbers.
bool is_plain_scalar(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() != "!";
}

}  // namespace

const std::string* YamlSource::override_for(const std::string& path) const {
  for (const auto& [key, text] : overrides_)
    if (is_under(path, key)) return &text;
  return nullptr;
}

std::string YamlSource::where(const YAML::Node& node, const std::string& path) const {
  if (const std::string* text = override_for(path)) return "--set " + *text;
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  return location(file_, mark.line + 1, mark.column + 1);
}

void YamlSource::fail(const YAML::Node& node, const std::string& path, const std::string& problem) const {
  if (const std::string* text = override_for(path)) throw WorldError("--set " + *text, path, problem);
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  throw WorldError(file_, mark.line + 1, mark.column + 1, path, problem);
}

void YamlSource::fail_at(const YAML::Node& node, const std::string& path, std::size_t offset,
                         const std::string& problem) const {
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  const int column = mark.column + 1 + static_cast<int>(offset);
  // a --set value is a document of its own: its marks count characters of the value
  if (const std::string* text = override_for(path))
    throw WorldError("--set " + *text, path,
                     problem + (mark.line == 0 ? " (character " + std::to_string(column) + " of the value)" : ""));
  throw WorldError(file_, mark.line + 1, column, path, problem);
}

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string index_path(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  if (node.IsNull()) return "null";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  if (node.Tag() == "!") return "the string \"" + node.Scalar() + "\"";
  return node.Scalar();
}

MapReader::MapReader(const YamlSource& source, const YAML::Node& node, std::string path)
    : source_(source), node_(node), path_(std::move(path)) {
  if (!node.IsMap()) source.fail(node, path_, "must be a mapping of keys to values, got " + describe(node));
  // yaml-cpp keeps duplicate keys and answers with the first: refuse them (a hash set: files with
  // tens of thousands of keys stay linear)
  std::unordered_set<std::string> seen;
  for (const auto& entry : node_) {
    const std::string& key = entry.first.Scalar();
    if (!seen.insert(key).second) source.fail(entry.first, path_of(key), "duplicate key");
  }
}

// Lookups go through a const node: yaml-cpp's non-const operator[] inserts the key it looks for.
bool MapReader::has(const std::string& key) const {
  return std::as_const(node_)[key].IsDefined();
}

YAML::Node MapReader::optional(const std::string& key) {
  known_.push_back(key);
  return std::as_const(node_)[key];
}

YAML::Node MapReader::required(const std::string& key) {
  YAML::Node value = optional(key);
  if (!value.IsDefined()) source_.fail(node_, path_of(key), "missing required key '" + key + "'");
  return value;
}

void MapReader::forbid(const std::string& key, const std::string& reason) {
  known_.push_back(key);
  if (has(key)) {
    for (const auto& entry : node_)
      if (entry.first.Scalar() == key) source_.fail(entry.first, path_of(key), reason);
  }
}

void MapReader::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::vector<std::string> known = known_;
    std::sort(known.begin(), known.end());
    known.erase(std::unique(known.begin(), known.end()), known.end());
    const std::string guess = nearest_word(key, known);
    source_.fail(entry.first, path_of(key),
                 "unknown key" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                     "; known keys here: " + join(known));
  }
}

namespace {

// A plain scalar that is not a YAML number, read as arithmetic (`pi/4`); an error past its first
// character points at the offending one, anything else is simply not a number.
double read_expression(const YamlSource& src, const YAML::Node& node, const std::string& path,
                       const std::string& expected) {
  const NumberExpression e = evaluate_number_expression(node.Scalar());
  if (e.ok) return e.value;
  if (e.error_at == 0) src.fail(node, path, "must be " + expected + ", got " + describe(node));
  src.fail_at(node, path, e.error_at, e.problem + " in '" + node.Scalar() + "'");
}

}  // namespace

double read_number(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  double value = 0.0;
  if (!is_plain_scalar(node)) src.fail(node, path, "must be a number, got " + describe(node));
  if (YAML::convert<double>::decode(node, value)) return value;
  return read_expression(src, node, path, "a number");
}

double read_finite(const YamlSource& src, const YAML::Node& node, const std::string& path, bool allow_infinity) {
  const double value = read_number(src, node, path);
  if (std::isnan(value)) src.fail(node, path, "must be a number, got NaN");
  if (std::isinf(value) && !allow_infinity) src.fail(node, path, "must be finite, got " + node.Scalar());
  return value;
}

long long read_integer(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  long long value = 0;
  if (!is_plain_scalar(node)) src.fail(node, path, "must be an integer, got " + describe(node));
  if (YAML::convert<long long>::decode(node, value)) return value;
  // arithmetic that comes out whole, e.g. 10*10; the bound keeps the conversion defined
  const double d = read_expression(src, node, path, "an integer");
  if (!(d == std::floor(d) && std::fabs(d) < 9.0e15))
    src.fail(node, path, "must be an integer, got " + describe(node) + " = " + std::to_string(d));
  return static_cast<long long>(d);
}

std::string read_string(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) src.fail(node, path, "must be text, got " + describe(node));
  return node.Scalar();
}

bool read_bool(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  bool value = false;
  if (!is_plain_scalar(node) || !YAML::convert<bool>::decode(node, value))
    src.fail(node, path, "must be true or false, got " + describe(node));
  return value;
}

std::string read_choice(const YamlSource& src, const YAML::Node& node, const std::string& path,
                        const std::vector<std::string>& choices) {
  if (!node.IsScalar()) src.fail(node, path, "must be one of " + join(choices, " | ") + ", got " + describe(node));
  const std::string word = node.Scalar();
  if (std::find(choices.begin(), choices.end(), word) != choices.end()) return word;
  const std::string guess = nearest_word(word, choices);
  src.fail(node, path,
           "must be one of " + join(choices, " | ") + ", got '" + word + "'" +
               (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
}

Vec2 read_vec2(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence() || node.size() != 2)
    src.fail(node, path,
             "must be a point [x, y], got " + describe(node) +
                 (node.IsSequence() ? " of " + std::to_string(node.size()) + " items" : ""));
  return {read_finite(src, node[0], index_path(path, 0)), read_finite(src, node[1], index_path(path, 1))};
}

// seeds: 1:30 (from 1 to 30), or a list [1, 5, 9]
std::vector<std::uint64_t> read_seeds(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) {
    std::vector<std::uint64_t> seeds;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const long long s = read_integer(src, node[i], index_path(path, i));
      if (s < 0) src.fail(node[i], index_path(path, i), "must be ≥ 0, got " + node[i].Scalar());
      // a seed twice would count one start as two samples: n and the intervals would lie
      for (std::size_t j = 0; j < i; ++j)
        if (seeds[j] == static_cast<std::uint64_t>(s))
          src.fail(node[i], index_path(path, i),
                   "seed " + std::to_string(s) + " is given twice (as " + index_path(path, j) +
                       " too): each seed is one sample; give it once");
      seeds.push_back(static_cast<std::uint64_t>(s));
    }
    if (seeds.empty()) src.fail(node, path, "must not be empty");
    return seeds;
  }
  if (!node.IsScalar()) src.fail(node, path, "must be FIRST:LAST or a list of seeds, got " + describe(node));
  try {
    return parse_seeds(node.Scalar());
  } catch (const std::invalid_argument& e) {
    src.fail(node, path, e.what());
  }
}

}  // namespace swarmbox
