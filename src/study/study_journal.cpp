// A study's rows read back from its folder: a finished study, a shard, or the journal of one
// interrupted. Everything is checked: a bad cell is an error naming the file, the line and the column.
#include "swarmbox/study/study_journal.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <stdexcept>

#include "swarmbox/world_files/text_file.hpp"

namespace swarmbox {
namespace fs = std::filesystem;

namespace {

// A file a study wrote, read back: a regular file of bounded size (never a device or a pipe)
std::string read_back(const fs::path& file, const char* what) {
  if (std::error_code ec; !fs::is_regular_file(file, ec))
    throw std::invalid_argument("cannot read " + std::string(what) + " " + file.string() +
                                (fs::exists(file, ec) ? ": not a regular file" : ": missing"));
  return read_text_file(file, std::size_t{4} << 30, what);
}

}  // namespace

std::vector<StudyRow> read_study_rows(const Study& study, const fs::path& csv) {
  const std::string text = read_back(csv, "the study's table");
  std::vector<StudyRow> rows;
  // a torn last record is the study stopping while writing it: that run runs again
  const std::vector<CsvRecord> records = split_csv_records(text).records;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const CsvRecord& record = records[r];
    if (r == 0) {
      if (record.text != study.csv_header())
        throw std::invalid_argument(csv.string() + ": its columns are not this study's (" + record.text.substr(0, 80) +
                                    "…)");
      continue;
    }
    try {
      rows.push_back(study.parse_csv_line(record.text));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(csv.string() + ":" + std::to_string(record.line) + ": " + e.what());
    }
  }
  return rows;
}

std::vector<StudyRow> read_study_folder(const Study& study, const fs::path& folder) {
  std::map<std::size_t, std::pair<int, double>> times;  // run → rank, wall time
  const fs::path timing_file = folder / "sweep_timing.csv";
  const std::string text = fs::exists(timing_file) ? read_back(timing_file, "the study's timings") : std::string();
  std::size_t start = text.find('\n'), line_number = 1;
  if (!text.empty() && text.substr(0, start) != "run,rank,wall_s")
    throw std::invalid_argument(timing_file.string() + ":1: its header is not run,rank,wall_s");
  while (start != std::string::npos && start + 1 < text.size()) {
    const std::size_t end = text.find('\n', start + 1);
    if (end == std::string::npos) break;  // torn: the study stopped while writing it
    const std::string line = text.substr(start + 1, end - start - 1);
    start = end;
    ++line_number;
    std::size_t run = 0;
    int rank = 0;
    double wall = 0.0;
    const char* p = line.data();
    const char* last = p + line.size();
    auto r = std::from_chars(p, last, run);
    bool ok = r.ec == std::errc() && r.ptr != last && *r.ptr == ',';
    if (ok) r = std::from_chars(r.ptr + 1, last, rank), ok = r.ec == std::errc() && r.ptr != last && *r.ptr == ',';
    if (ok) r = std::from_chars(r.ptr + 1, last, wall), ok = r.ec == std::errc() && r.ptr == last && wall >= 0.0;
    if (!ok || run >= study.size())
      throw std::invalid_argument(timing_file.string() + ":" + std::to_string(line_number) + ": '" + line +
                                  "' is not a run of this study, its rank and its wall time in seconds");
    times[run] = {rank, wall};
  }
  std::set<std::size_t> seen;
  std::vector<StudyRow> rows;
  std::map<std::size_t, std::string> first;  // a run journaled twice must say the same both times
  for (StudyRow& row : read_study_rows(study, folder / "sweep.csv")) {
    const auto [at, fresh] = first.try_emplace(row.index, study.csv_line(row));
    if (!fresh && at->second != study.csv_line(row))
      throw std::invalid_argument((folder / "sweep.csv").string() + ": run " + std::to_string(row.index) +
                                  " is there twice, with different results");
    if (!seen.insert(row.index).second) continue;
    if (const auto t = times.find(row.index); t != times.end()) std::tie(row.rank, row.wall_seconds) = t->second;
    rows.push_back(std::move(row));
  }
  return rows;
}

Json canonical_description(const Json& description) {
  // keys in one order (a study.json rewritten by another tool may order them its own way)
  return Json::parse(nlohmann::json::parse(description.dump()).dump());
}

Json study_identity(Json description) {
  if (description.is_object()) {
    description.erase("shard");
    description.erase("run_outputs");
  }
  return canonical_description(description);
}

namespace {
void differences(const Json& there, const Json& here, const std::string& prefix, std::vector<std::string>& out) {
  if (there.is_object() && here.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : there.items()) keys.insert(k);
    for (const auto& [k, v] : here.items()) keys.insert(k);
    for (const std::string& k : keys)
      differences(there.contains(k) ? there[k] : Json(), here.contains(k) ? here[k] : Json(), prefix + k + ".", out);
    return;
  }
  if (there.is_array() && here.is_array() && there.size() == here.size() && there != here) {
    for (std::size_t i = 0; i < there.size(); ++i)
      differences(there[i], here[i], prefix.substr(0, prefix.size() - 1) + "[" + std::to_string(i) + "].", out);
    return;
  }
  if (there == here) return;
  const std::string key = prefix.substr(0, prefix.size() - 1);
  const auto text = [](const Json& j) { return j.is_null() ? std::string("not given") : j.dump(); };
  const std::string a = text(there), b = text(here);
  out.push_back(a.size() + b.size() > 60 ? key + " differs" : key + " is " + a + " there and " + b + " here");
}
}  // namespace

std::string description_difference(const Json& there, const Json& here) {
  std::vector<std::string> parts;
  differences(there, here, "", parts);
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out.empty() ? "nothing differs" : out;
}

}  // namespace swarmbox
