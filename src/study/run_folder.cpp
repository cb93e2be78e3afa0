#include "swarmbox/study/run_folder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "swarmbox/world_files/text_file.hpp"
#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/outputs/trajectory_hdf5.hpp"
#include "swarmbox/world_files/world_loader.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxSummaryBytes = std::size_t{256} << 20;  // 100,000 robots write 25 MB

[[noreturn]] void unreadable(const fs::path& file, const std::string& why) {
  throw std::invalid_argument("cannot read the run in " + file.parent_path().string() + ": " + file.string() + ": " +
                              why);
}

std::ifstream open(const fs::path& file) {
  if (std::error_code ec; fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    unreadable(file, "not a regular file (a device, a pipe or a folder cannot be a run's file)");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    unreadable(file, file.filename() == "world.yaml"
                         ? "missing (runs keep the world they ran as world.yaml since swarmbox 0.3; run it again)"
                         : "missing");
  return in;
}

// One line of a run's CSV, at most kMaxLine characters (no run writes longer ones); false at the end.
constexpr std::streamsize kMaxLine = 1 << 16;
bool read_line(std::istream& in, std::string& line, const fs::path& file, std::int64_t number) {
  line.resize(static_cast<std::size_t>(kMaxLine) + 1);
  in.getline(line.data(), kMaxLine + 1);
  const std::streamsize n = in.gcount();
  if (in.fail() && !in.eof() && n >= kMaxLine)
    unreadable(file, "line " + std::to_string(number) + " is longer than " + std::to_string(kMaxLine) + " characters");
  if (n == 0 && in.fail()) return false;
  line.resize(static_cast<std::size_t>(n) - (in.eof() ? 0 : 1));  // gcount counts the newline it took
  in.clear(in.rdstate() & std::ios::eofbit);
  return true;
}

// The comma-separated numbers of one line; false when a field is not a number.
// `empty_is_nan`: an empty cell (a series not sampled at that row's time) reads as NaN
bool parse_fields(const std::string& line, std::vector<double>& fields, bool empty_is_nan = false) {
  fields.clear();
  const char* p = line.data();
  const char* const end = p + line.size();
  while (true) {
    const char* comma = std::find(p, end, ',');
    double v = NAN;
    if (p != comma || !empty_is_nan) {
      // to_chars writes "nan" and "inf"; from_chars reads them back, anything else is an error
      const auto r = std::from_chars(p, comma, v);
      if (r.ec != std::errc() || r.ptr != comma) return false;
    }
    fields.push_back(v);
    if (comma == end) return true;
    p = comma + 1;
  }
}

// trajectory.csv, thinned to at most max_samples times: its rows come grouped by step, robots in order.
Record read_trajectory(const fs::path& file, const World& world, std::size_t max_samples) {
  std::ifstream in = open(file);
  std::string line;
  if (!read_line(in, line, file, 1) || line != kTrajectoryHeader)
    unreadable(file, "the first line is not the header " + std::string(kTrajectoryHeader));
  const std::size_t n = world.robots.size();
  Record record(n);
  State state(n);
  Controls u(n);
  std::vector<double> f;
  std::int64_t line_number = 1, stride = 0, keep_every = 1, recorded = 0, current = -1;
  std::size_t robot = 0;
  bool keep = true;
  while (read_line(in, line, file, line_number + 1)) {
    ++line_number;
    const char* first = line.data();
    std::int64_t step = 0;
    const auto head = std::from_chars(first, first + line.size(), step);
    if (head.ec != std::errc()) unreadable(file, "line " + std::to_string(line_number) + " does not start with a step");
    if (step != current) {
      if (robot != 0) unreadable(file, "step " + std::to_string(current) + " has " + std::to_string(robot) + " rows");
      if (current >= 0 && stride == 0) {
        // the file's stride is the second step; with it, how many times it holds and which to keep
        stride = step;
        const std::int64_t times = world.time.steps / stride + 1 + (world.time.steps % stride ? 1 : 0);
        keep_every =
            std::max<std::int64_t>(1, (times + static_cast<std::int64_t>(max_samples) - 2) /
                                          std::max<std::int64_t>(1, static_cast<std::int64_t>(max_samples) - 1));
      }
      current = step;
      keep = recorded % keep_every == 0 || step == world.time.steps;
      ++recorded;
    }
    if (keep) {
      if (!parse_fields(line, f) || f.size() != 11)
        unreadable(file, "line " + std::to_string(line_number) + " is not 11 numbers");
      if (static_cast<std::size_t>(f[2]) != robot)
        unreadable(file, "line " + std::to_string(line_number) + ": expected robot " + std::to_string(robot));
      state.step = step;
      state.time = f[1];
      state.x[robot] = f[3];
      state.y[robot] = f[4];
      state.heading[robot] = f[5];
      state.speed[robot] = f[6];
      state.vx[robot] = f[7];
      state.vy[robot] = f[8];
    }
    if (++robot == n) {
      robot = 0;
      if (keep) record.observe(state, u);
    }
  }
  if (robot != 0 || record.samples() == 0)
    unreadable(file, "it ends in the middle of a step or holds none (" + std::to_string(n) + " robots per step)");
  return record;
}

std::map<std::string, std::vector<double>> read_metrics(const fs::path& file) {
  std::map<std::string, std::vector<double>> columns;
  if (!fs::exists(file)) return columns;
  std::ifstream in = open(file);
  std::string line;
  read_line(in, line, file, 1);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) {
    if (std::find(names.begin(), names.end(), name) != names.end())
      unreadable(file, "its header names the column " + name + " twice");
    names.push_back(name);
  }
  if (names.empty() || names[0] != "t") unreadable(file, "its header does not start with the time column t");
  std::vector<double> f;
  for (std::int64_t number = 2; read_line(in, line, file, number); ++number) {
    if (!parse_fields(line, f, true) || f.size() != names.size() || !std::isfinite(f[0]))
      unreadable(file, "line " + std::to_string(number) + " is not " + std::to_string(names.size()) + " numbers");
    for (std::size_t c = 0; c < names.size(); ++c) columns[names[c]].push_back(f[c]);
  }
  return columns;
}

// What compare reads of a run's summary.json, checked before anything is drawn from it
void check_summary(const fs::path& file, const Json& s) {
  const auto wrong = [&](const std::string& key, const char* expected) {
    unreadable(file, key + " is not " + expected + " (is this a swarmbox run's summary.json?)");
  };
  const auto number_or_null = [](const Json& j) { return j.is_number() || j.is_null(); };
  if (!s.is_object()) unreadable(file, "it is not a JSON object (is this a swarmbox run's summary.json?)");
  if (!s.contains("collisions") || !s["collisions"].is_object()) wrong("collisions", "an object");
  if (!s.contains("min_clearance") || !number_or_null(s["min_clearance"])) wrong("min_clearance", "a number");
  for (const char* key : {"flocking", "goal"})
    if (s.contains(key) && !s[key].is_object()) wrong(key, "an object");
  if (!s.contains("consensus")) return;
  const Json& c = s["consensus"];
  if (!c.is_object()) wrong("consensus", "an object");
  if (!c.contains("predicted") || !c["predicted"].is_object()) wrong("consensus.predicted", "an object");
  if (!c.contains("measured") || !c["measured"].is_object()) wrong("consensus.measured", "an object");
  const Json& p = c["predicted"];
  const Json& m = c["measured"];
  if (!p.contains("points") || !p["points"].is_array()) wrong("consensus.predicted.points", "a list of points");
  for (const Json& point : p["points"])
    if (!point.is_array() || point.size() != 2 || !point[0].is_number() || !point[1].is_number())
      wrong("consensus.predicted.points", "a list of [x, y] points");
  if (!p.contains("rate_discrete") || !number_or_null(p["rate_discrete"]))
    wrong("consensus.predicted.rate_discrete", "a number");
  if (!m.contains("rate") || !number_or_null(m["rate"])) wrong("consensus.measured.rate", "a number");
  if (m.contains("rate_comparable") && !m["rate_comparable"].is_boolean())
    wrong("consensus.measured.rate_comparable", "true or false");
  if (!m.contains("fit_window") ||
      !(m["fit_window"].is_null() || (m["fit_window"].is_array() && m["fit_window"].size() == 2 &&
                                      number_or_null(m["fit_window"][0]) && number_or_null(m["fit_window"][1]))))
    wrong("consensus.measured.fit_window", "[from, to]");
}

}  // namespace

RunOnDisk read_run_header(const fs::path& folder) {
  if (!fs::is_directory(folder))
    throw std::invalid_argument("cannot read the run in " + folder.string() + ": not a folder");
  const fs::path world_file = folder / "world.yaml";
  open(world_file);  // a clear message when it is missing
  World world = load_world(world_file.string());
  Json summary;
  try {
    open(folder / "summary.json");  // a clear message when it is missing
    summary = Json::parse(read_text_file(folder / "summary.json", kMaxSummaryBytes, "the run's summary"));
  } catch (const Json::exception& e) {
    unreadable(folder / "summary.json", e.what());
  } catch (const std::invalid_argument& e) {
    unreadable(folder / "summary.json", e.what());
  }
  check_summary(folder / "summary.json", summary);
  return {folder, std::move(world), std::move(summary), Record(0), {}};
}

RunOnDisk read_run_folder(const fs::path& folder, std::size_t max_samples) {
  RunOnDisk header = read_run_header(folder);
  World& world = header.world;
  const Json& summary = header.summary;
  // trajectory.csv, or trajectory.h5 when the run wrote only that (--format hdf5)
  const bool csv = fs::exists(folder / "trajectory.csv") || !fs::exists(folder / "trajectory.h5");
  Record record = csv ? read_trajectory(folder / "trajectory.csv", world, max_samples)
                      : read_trajectory_hdf5(folder / "trajectory.h5", world, max_samples);
  auto metrics = read_metrics(folder / "metrics.csv");
  // the column compare draws for the run's analysis
  const char* needed = summary.contains("consensus")  ? "disagreement"
                       : summary.contains("flocking") ? "velocity_disagreement"
                                                      : nullptr;
  if (needed && !metrics.empty() && !metrics.count(needed))
    unreadable(folder / "metrics.csv", std::string("it has no column ") + needed + ", which a run with the " +
                                           (summary.contains("consensus") ? "consensus" : "flocking") +
                                           " analysis has");
  header.record = std::move(record);
  header.metrics = std::move(metrics);
  return header;
}

}  // namespace swarmbox
