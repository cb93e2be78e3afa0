#include "swarmbox/outputs/junit_xml.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "html_page.hpp"

namespace swarmbox {
namespace {

// HTML's escaping serves XML; XML 1.0 has no place for the other control characters
std::string escape(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r') c = ' ';
  return html::escape(text);
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", s);
  return text;
}

// its id within its file, as the pytest plugin names it: "crowded", "crowded[seed 3]"
std::string case_name(const ScenarioReport& s) {
  const std::string stem = std::filesystem::path(s.file).stem().string();
  return s.name.size() > s.file.size() && s.name.compare(0, s.file.size(), s.file) == 0
             ? stem + s.name.substr(s.file.size())
             : stem;
}

}  // namespace

bool is_junit_report(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(160, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"swarmbox test\"", 0) == 0;
}

bool ScenarioReport::passed() const {
  if (skipped || !error.empty()) return skipped;
  for (const CheckResult& c : checks)
    if (!c.passed) return false;
  return true;
}

std::string junit_xml(const std::vector<ScenarioReport>& scenarios, double seconds) {
  // the files in the order they first appear
  std::vector<std::string> files;
  std::map<std::string, std::vector<const ScenarioReport*>> by_file;
  for (const ScenarioReport& s : scenarios) {
    if (!by_file.count(s.file)) files.push_back(s.file);
    by_file[s.file].push_back(&s);
  }
  std::size_t failures = 0, errors = 0, skipped = 0;
  for (const ScenarioReport& s : scenarios) {
    skipped += s.skipped;
    errors += !s.error.empty();
    failures += !s.skipped && s.error.empty() && !s.passed();
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"swarmbox test\" tests=\"" + std::to_string(scenarios.size()) + "\" failures=\"" +
         std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\" skipped=\"" +
         std::to_string(skipped) + "\" time=\"" + seconds_text(seconds) + "\">\n";
  for (const std::string& file : files) {
    const auto& cases = by_file[file];
    std::size_t f = 0, e = 0, k = 0;
    double t = 0.0;
    for (const ScenarioReport* s : cases) {
      k += s->skipped;
      e += !s->error.empty();
      f += !s->skipped && s->error.empty() && !s->passed();
      t += s->seconds;
    }
    out += "  <testsuite name=\"" + escape(file) + "\" tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
           std::to_string(f) + "\" errors=\"" + std::to_string(e) + "\" skipped=\"" + std::to_string(k) +
           "\" time=\"" + seconds_text(t) + "\">\n";
    for (const ScenarioReport* s : cases) {
      // as pytest's: the class is the file, the case its id within it ("crowded[seed 3]")
      out += "    <testcase classname=\"" + escape(file) + "\" name=\"" + escape(case_name(*s)) + "\" time=\"" +
             seconds_text(s->seconds) + "\">\n";
      if (s->skipped) {
        out += "      <skipped message=\"the world has no expect: block\"/>\n";
      } else if (!s->error.empty()) {
        out += "      <error message=\"" + escape(s->error) + "\" type=\"run\">" + escape(s->error) + "</error>\n";
      } else if (!s->passed()) {
        std::string first, all;
        for (const CheckResult& c : s->checks) {
          if (c.passed) continue;
          if (first.empty()) first = c.name + ": " + c.message;
          all += c.name + ": " + c.message + "\n";
        }
        out += "      <failure message=\"" + escape(first) + "\" type=\"expectation\">" + escape(all) + "</failure>\n";
      }
      std::string lines;
      for (const CheckResult& c : s->checks)
        lines += std::string(c.passed ? "pass " : "FAIL ") + c.name + ": " + c.message + "\n";
      for (const std::string& v : s->verdicts) lines += v + "\n";
      for (const std::string& u : s->unchecked) lines += "unchecked: " + u + "\n";
      if (!lines.empty()) out += "      <system-out>" + escape(lines) + "</system-out>\n";
      out += "    </testcase>\n";
    }
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

}  // namespace swarmbox
