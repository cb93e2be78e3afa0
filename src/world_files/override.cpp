#include "override.hpp"

#include <cctype>
#include <charconv>
#include <set>
#include <stdexcept>
#include <variant>
#include <vector>

namespace swarmbox {
namespace {

using Step = std::variant<std::string, std::size_t>;  // a mapping key or a list index

[[noreturn]] void bad(const Override& o, const std::string& problem) {
  throw WorldError("--set " + o.text(), o.key, problem);
}

std::vector<Step> parse_key(const Override& o) {
  std::vector<Step> steps;
  const std::string& k = o.key;
  std::size_t i = 0;
  while (i < k.size()) {
    if (k[i] == '[') {
      const std::size_t close = k.find(']', i);
      if (close == std::string::npos || close == i + 1) bad(o, "expected an index like [0]");
      const std::string digits = k.substr(i + 1, close - i - 1);
      for (char c : digits)
        if (!std::isdigit(static_cast<unsigned char>(c))) bad(o, "list index '" + digits + "' is not a number");
      if (digits.size() > 9) bad(o, "list index " + digits + " is out of any list's range");
      steps.emplace_back(static_cast<std::size_t>(std::stoull(digits)));
      i = close + 1;
      if (i < k.size() && k[i] == '.') ++i;
      continue;
    }
    std::size_t end = i;
    while (end < k.size() && k[end] != '.' && k[end] != '[') ++end;
    if (end == i) bad(o, "empty key name");
    steps.emplace_back(k.substr(i, end - i));
    i = end;
    if (i < k.size() && k[i] == '.') {
      ++i;
      if (i == k.size()) bad(o, "key ends with '.'");
    }
  }
  return steps;
}

std::string path_of(const std::vector<Step>& steps) {
  std::string path;
  for (const Step& s : steps) {
    if (const auto* key = std::get_if<std::string>(&s)) {
      if (!path.empty()) path += '.';
      path += *key;
    } else {
      path += '[';
      path += std::to_string(std::get<std::size_t>(s));
      path += ']';
    }
  }
  return path;
}

}  // namespace

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  const auto number = [&](const std::string& piece) {
    std::uint64_t v = 0;
    const char* end = piece.data() + piece.size();
    const auto parsed = std::from_chars(piece.data(), end, v);
    if (piece.empty() || parsed.ec != std::errc() || parsed.ptr != end)
      throw std::invalid_argument("seeds must be FIRST:LAST or S1,S2,... with whole numbers ≥ 0, got '" + text + "'");
    return v;
  };
  std::vector<std::uint64_t> seeds;
  if (const auto colon = text.find(':'); colon != std::string::npos) {
    const std::uint64_t first = number(text.substr(0, colon)), last = number(text.substr(colon + 1));
    if (last < first) throw std::invalid_argument("seeds " + text + ": LAST is below FIRST");
    if (last - first >= 10'000'000) throw std::invalid_argument("seeds " + text + ": more than 10 million seeds");
    for (std::uint64_t s = first; s <= last; ++s) seeds.push_back(s);
    return seeds;
  }
  std::set<std::uint64_t> seen;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    seeds.push_back(number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    // a seed twice would count one start as two samples: n and the intervals would lie
    if (!seen.insert(seeds.back()).second)
      throw std::invalid_argument("seeds " + text + ": seed " + std::to_string(seeds.back()) +
                                  " is given twice (each seed is one sample: give it once)");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return seeds;
}

Override parse_override(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) throw WorldError("--set " + assignment, "", "expected KEY=VALUE");
  Override o{assignment.substr(0, eq), assignment.substr(eq + 1)};
  if (o.key.empty()) throw WorldError("--set " + assignment, "", "expected KEY=VALUE, the key is empty");
  return o;
}

namespace {

// Where a YAML comment starts in the value ('#' at the start or after a blank, outside quotes),
// or npos: what follows it would be dropped without a word ("leader #1" read as "leader")
std::size_t comment_at(const std::string& text) {
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      if (i == 0 || std::string(" \t[{,:").find(text[i - 1]) != std::string::npos) quote = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      return i;
    }
  }
  return std::string::npos;
}

}  // namespace

std::string apply_override(YAML::Node& root, const Override& o) {
  const std::vector<Step> steps = parse_key(o);
  if (const std::size_t at = comment_at(o.value); at != std::string::npos)
    bad(o, "the value is read as YAML, where '" + o.value.substr(at) +
               "' is a comment and would be dropped: quote the whole value to keep it, e.g. " + o.key + "='\"" +
               o.value + "\"'");
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    bad(o, "the value is not valid YAML: " + e.msg);
  }

  // walk to the parent of the last step; yaml-cpp Nodes are handles, so writes land in root
  YAML::Node node = root;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const bool last = n + 1 == steps.size();
    const std::string here = path_of({steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(n + 1)});
    if (const auto* key = std::get_if<std::string>(&steps[n])) {
      if (node.IsDefined() && !node.IsNull() && !node.IsMap())
        bad(o, "cannot set '" + *key + "': " +
                   (n == 0 ? std::string("the world")
                           : path_of({steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(n)})) +
                   " is not a mapping");
      if (last) {
        node[*key] = value;
      } else {
        YAML::Node next = node[*key];  // creates the key when absent
        if (!next.IsDefined() || next.IsNull()) node[*key] = YAML::Node(YAML::NodeType::Map);
        node.reset(node[*key]);
      }
    } else {
      const std::size_t index = std::get<std::size_t>(steps[n]);
      if (!node.IsSequence()) bad(o, here + ": not a list");
      if (index >= node.size())
        bad(o, here + ": index out of range (the list has " + std::to_string(node.size()) + " items)");
      if (last) {
        node[index] = value;
      } else {
        YAML::Node next = node[index];
        node.reset(next);
      }
    }
  }
  return path_of(steps);
}

}  // namespace swarmbox
