// The sweep's plain parts: --vary lists split at their top-level commas, and run folder names.
#include <algorithm>
#include <cctype>

#include "swarmbox/study/sweep.hpp"

namespace swarmbox {
namespace {

// The pieces of a list at its top-level commas (outside [], {}, () and quotes).
std::vector<std::string> split_top_level(const std::string& list, const std::string& what, const std::string& key) {
  std::vector<std::string> items;
  std::string current, closers;
  char quote = 0;
  for (char c : list) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{' || c == '(') {
      closers.push_back(c == '[' ? ']' : c == '{' ? '}' : ')');
    } else if (c == ']' || c == '}' || c == ')') {
      if (closers.empty() || closers.back() != c)
        throw WorldError(what, key, std::string("unbalanced '") + c + "' in the list of values");
      closers.pop_back();
    } else if (c == ',' && closers.empty()) {
      items.push_back(current);
      current.clear();
      continue;
    }
    current.push_back(c);
  }
  if (quote || !closers.empty()) throw WorldError(what, key, "an unclosed bracket or quote in the list of values");
  items.push_back(current);
  for (std::string& item : items) {
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    if (item.empty()) throw WorldError(what, key, "empty value in the list");
  }
  return items;
}

}  // namespace

SweepSpec parse_vary(const std::string& text, const std::string& labels) {
  const Override o = parse_override(text);
  SweepSpec spec{o.key, split_top_level(o.value, "--vary " + text, o.key), {}};
  if (!labels.empty()) {
    spec.labels = split_top_level(labels, "--labels " + labels, o.key);
    if (spec.labels.size() != spec.values.size())
      throw WorldError(
          "--labels " + labels, o.key,
          std::to_string(spec.labels.size()) + " labels for " + std::to_string(spec.values.size()) + " values");
  }
  return spec;
}

std::string variant_folder(std::size_t index, std::size_t count, const std::string& label) {
  const std::size_t digits = std::to_string(count > 0 ? count - 1 : 0).size();
  std::string name = std::to_string(index);
  name.insert(0, digits - std::min(digits, name.size()), '0');
  std::string safe;
  for (char c : label) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
    if (keep)
      safe.push_back(c);
    else if (!safe.empty() && safe.back() != '_')
      safe.push_back('_');
    if (safe.size() >= 48) break;
  }
  while (!safe.empty() && (safe.back() == '_' || safe.back() == '.')) safe.pop_back();
  return name + "_" + (safe.empty() ? std::string("value") : safe);
}

}  // namespace swarmbox
