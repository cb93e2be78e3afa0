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
                         ? "missing (a run's folder keeps the world it ran as world.yaml; is this a run's folder?)"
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

// A number as the file writes it (shortest round trip): 1.0000001, not 1.000000
std::string as_written(double v) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

// The leading `count` comma-separated numbers of a line (step, t, robot: what every row is checked
// for, kept or not); false when one is not a number.
bool parse_leading(const std::string& line, double* out, int count) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (int k = 0; k < count; ++k) {
    const char* comma = std::find(p, end, ',');
    const auto r = std::from_chars(p, comma, out[k]);
    if (r.ec != std::errc() || r.ptr != comma || comma == end) return false;
    p = comma + 1;
  }
  return true;
}

// trajectory.csv, thinned to at most max_samples times: its rows come grouped by step, robots in
// order, steps increasing. Every row is checked for its step, time and robot (a row swapped, a step
// written twice or a robot column of zeros is refused wherever it is); the kept rows are read whole.
Record read_trajectory(const fs::path& file, const TrajectoryShape& shape, std::size_t max_samples) {
  std::ifstream in = open(file);
  std::string line;
  if (!read_line(in, line, file, 1) || line != kTrajectoryHeader)
    unreadable(file, "the first line is not the header " + std::string(kTrajectoryHeader));
  const std::size_t n = shape.robots;
  Record record(n);
  State state(n);
  Controls u(n);
  std::vector<double> f;
  std::int64_t line_number = 1, first = -1, stride = 0, keep_every = 1, recorded = 0, current = -1;
  double current_time = 0.0;
  std::size_t robot = 0;
  bool keep = true;
  const auto refuse = [&](const std::string& why) { unreadable(file, "line " + std::to_string(line_number) + ": " + why); };
  while (read_line(in, line, file, line_number + 1)) {
    ++line_number;
    double lead[3];
    if (!parse_leading(line, lead, 3)) refuse("it does not start with a step, a time and a robot");
    // to_chars writes only digits, '.', '-', 'e' and commas for finite numbers: an 'n' is "nan" or
    // "inf", which no run writes (it stops at its first non-finite number)
    if (line.find_first_of("nN") != std::string::npos) refuse("it holds a number that is not finite (nan or inf)");
    const double step_field = lead[0], time = lead[1], robot_field = lead[2];
    if (!(step_field >= 0 && step_field <= static_cast<double>(shape.last_step)) || step_field != std::floor(step_field))
      refuse("the step " + as_written(step_field) + " is not a step from 0 to the run's last, " +
             std::to_string(shape.last_step));
    const auto step = static_cast<std::int64_t>(step_field);
    if (robot == 0) {  // a step begins
      if (current >= 0 && step <= current)
        refuse("step " + std::to_string(step) + " after step " + std::to_string(current) +
               ": a step is written twice or out of order");
      if (!std::isfinite(time) || (current >= 0 && !(time > current_time)))
        refuse("its time " + as_written(time) + " is not finite and later than the step before's");
      if (current >= 0 && stride == 0) {
        // the file's stride is between its first two steps; with it, how many times it holds and which to keep
        stride = step - first;
        const std::int64_t span = shape.last_step - first;
        const std::int64_t times = span / stride + 1 + (span % stride ? 1 : 0);
        keep_every =
            std::max<std::int64_t>(1, (times + static_cast<std::int64_t>(max_samples) - 2) /
                                          std::max<std::int64_t>(1, static_cast<std::int64_t>(max_samples) - 1));
      }
      if (first < 0) first = step;
      current = step;
      current_time = time;
      keep = recorded % keep_every == 0 || step == shape.last_step;
      ++recorded;
    } else if (step != current) {
      refuse("step " + std::to_string(current) + " has " + std::to_string(robot) + " rows, not one per robot (" +
             std::to_string(n) + ")");
    } else if (time != current_time) {
      refuse("its time differs from the other rows of step " + std::to_string(step));
    }
    if (robot_field != static_cast<double>(robot))
      refuse("robot " + as_written(robot_field) + " where robot " + std::to_string(robot) +
             " comes (rows go robot by robot, 0 to " + std::to_string(n - 1) + ")");
    if (keep) {
      if (!parse_fields(line, f) || f.size() != 11) refuse("it is not 11 numbers");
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

namespace {
Json read_summary(const fs::path& folder) {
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
  return summary;
}
}  // namespace

RunOnDisk read_run_header(const fs::path& folder) {
  if (!fs::is_directory(folder))
    throw std::invalid_argument("cannot read the run in " + folder.string() + ": not a folder");
  const fs::path world_file = folder / "world.yaml";
  open(world_file);  // a clear message when it is missing
  World world = load_world(world_file.string());
  Json summary = read_summary(folder);
  return {folder, std::move(world), std::move(summary), Record(0), {}};
}

RunOnDisk read_run_folder(const fs::path& folder, std::size_t max_samples) {
  RunOnDisk header = read_run_header(folder);
  World& world = header.world;
  const Json& summary = header.summary;
  // trajectory.csv, or trajectory.h5 when the run wrote only that (--format hdf5)
  const bool csv = fs::exists(folder / "trajectory.csv") || !fs::exists(folder / "trajectory.h5");
  const TrajectoryShape shape{world.robots.size(), world.time.steps, speed_is_velocity_norm(world)};
  Record record = csv ? read_trajectory(folder / "trajectory.csv", shape, max_samples)
                      : read_trajectory_hdf5(folder / "trajectory.h5", shape, max_samples);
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

std::size_t check_run_files(const fs::path& folder, const fs::path& trajectory) {
  if (!fs::is_directory(folder))
    throw std::invalid_argument("cannot read the run in " + folder.string() + ": not a folder");
  const Json summary = read_summary(folder);
  const fs::path summary_file = folder / "summary.json";
  const auto whole = [&](const Json& j) { return j.is_number_unsigned() || (j.is_number_integer() && j.get<std::int64_t>() >= 0); };
  if (!summary.contains("robots") || !summary["robots"].is_object() || !summary["robots"].contains("count") ||
      !whole(summary["robots"]["count"]) || summary["robots"]["count"].get<std::size_t>() == 0)
    unreadable(summary_file, "robots.count is not a number of robots (is this a swarmbox run's summary.json?)");
  if (!summary.contains("steps") || !whole(summary["steps"]))
    unreadable(summary_file, "steps is not a number of steps (is this a swarmbox run's summary.json?)");
  const TrajectoryShape shape{summary["robots"]["count"].get<std::size_t>(), summary["steps"].get<std::int64_t>(), true};
  // every row is checked whatever is kept: two samples keep the reading light
  if (trajectory.extension() == ".h5")
    read_trajectory_hdf5(trajectory, shape, 2);
  else
    read_trajectory(trajectory, shape, 2);
  read_metrics(folder / "metrics.csv");
  return shape.robots;
}

}  // namespace swarmbox
