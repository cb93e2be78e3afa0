#include "swarmbox/study/study.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "swarmbox/analysis/analysis_plan.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/study/sweep.hpp"

namespace swarmbox {
namespace {

bool is_number(const std::string& text, double& value) {
  const char* first = text.data();
  const auto parsed = std::from_chars(first, first + text.size(), value);
  return parsed.ec == std::errc() && parsed.ptr == first + text.size() && std::isfinite(value);
}

// the outcome columns follow the run's main analysis, whoever drives it
StudyKind kind_of(const World& world) {
  const std::string analysis = main_analysis(plan_analyses(world));
  if (analysis == "navigation") return StudyKind::navigation;
  if (analysis == "consensus") return StudyKind::consensus;
  if (analysis == "flocking") return StudyKind::flocking;
  return StudyKind::other;
}

const char* kind_name(StudyKind kind) {
  switch (kind) {
    case StudyKind::navigation:
      return "navigation";
    case StudyKind::consensus:
      return "consensus";
    case StudyKind::flocking:
      return "flocking";
    case StudyKind::other:
      break;
  }
  return "other";
}

// The columns, in the order sweep.csv has them: what every run has, the analysis' own, then the
// world's metrics (final, mean, min, max of each).
// The world's own metrics, then those its law declares (metric_names)
std::vector<std::string> own_metrics(const World& world) {
  std::vector<std::string> names;
  for (const WorldMetric& m : world.metrics) names.push_back(m.name);
  if (const auto* custom = std::get_if<CustomControllerSpec>(&world.controller))
    names.insert(names.end(), custom->metric_names.begin(), custom->metric_names.end());
  return names;
}

std::vector<Metric> metrics_of(StudyKind kind, const std::vector<std::string>& own) {
  std::vector<Metric> m{{"robots", "robots", false, true},
                        {"collisions", "collision episodes", false, true},
                        {"collided", "runs with a collision", true},
                        {"min_clearance", "min clearance [m]", false}};
  if (kind == StudyKind::navigation)
    m.insert(m.end(), {{"final_distance", "final distance to the goal [m]", false, true},
                       {"reached", "runs reaching the goal", true},
                       {"time_reached", "time all reached [s]", false, true}});
  if (kind == StudyKind::consensus)
    m.insert(m.end(), {{"lambda2", "λ₂", false, true},
                       {"rate_continuous", "predicted rate k·λ₂ [1/s]", false},
                       {"rate_discrete", "predicted rate, discrete [1/s]", false},
                       {"measured_rate", "measured rate, where comparable [1/s]", false},
                       {"rate_comparable", "runs with a comparable rate", true},
                       {"blocked_at", "blocked by contact at [m]", false, true},
                       {"split", "runs whose network split", true},
                       {"nothing_to_agree_on", "runs with nothing to agree on", true},
                       {"converged", "runs reaching consensus", true},
                       {"time_to_consensus", "time to consensus [s]", false, true},
                       {"final_disagreement", "final disagreement [m]", false, true}});
  if (kind == StudyKind::flocking)
    m.insert(m.end(), {{"min_separation", "min separation [m]", false, true},
                       {"min_separation_last_quarter", "min separation, last quarter [m]", false, true},
                       {"min_separation_final", "min separation at the end [m]", false, true},
                       {"packed_by_contact", "runs packed by contact", true},
                       {"cohesion_radius", "cohesion radius [m]", false, true},
                       {"final_components", "components at the end", false, true},
                       {"max_components", "most components", false, true},
                       {"fragmented", "runs ending fragmented", true},
                       {"final_velocity_disagreement", "final velocity disagreement [m/s]", false, true}});
  for (std::size_t k = 4; k < m.size(); ++k) m[k].group = 1;
  for (Metric& column : m)
    column.count = column.name == "robots" || column.name == "collisions" || column.name == "final_components" ||
                   column.name == "max_components";
  for (std::size_t u = 0; u < own.size(); ++u)
    for (const char* stat : kMetricStatistics) {
      const std::string& name = own[u];
      m.push_back({name + "_" + stat, name + ", " + stat});
      m.back().group = 2 + u;
    }
  return m;
}

// "robots[0].count" → "count", "controller.gamma" → "gamma": enough to name a value in a label
std::string short_key(const std::string& key) {
  const auto dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// one line per cell: newlines would break the line-per-run files
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back().push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back().push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back().push_back(c);
    }
  }
  return fields;
}

CsvRecords split_csv_records(const std::string& text) {
  CsvRecords out;
  std::size_t start = 0, line = 1;
  while (start < text.size()) {
    std::size_t end = start;
    bool quoted = false;
    for (; end < text.size() && (quoted || text[end] != '\n'); ++end)
      if (text[end] == '"') quoted = !quoted;
    if (end == text.size()) {
      out.unterminated = text.substr(start);
      break;
    }
    CsvRecord record{text.substr(start, end - start), line};
    line += 1 + static_cast<std::size_t>(std::count(record.text.begin(), record.text.end(), '\n'));
    out.records.push_back(std::move(record));
    start = end + 1;
  }
  return out;
}

Study::Study(std::string world_file, std::vector<Override> sets, StudySpec spec)
    : Study(world_file, read_world_text(world_file), std::move(sets), std::move(spec)) {}

Study::Study(std::string world_file, std::string world_text, std::vector<Override> sets, StudySpec spec)
    : world_file_(std::move(world_file)),
      world_text_(std::move(world_text)),
      sets_(std::move(sets)),
      spec_(std::move(spec)) {
  if (spec_.axes.empty()) throw WorldError(world_file_, "sweep", "a study needs at least one key to vary");
  for (const SweepSpec& axis : spec_.axes)
    if (axis.key == "seed" && !spec_.seeds.empty())
      throw WorldError(world_file_, "seed",
                       "the seed is varied and seeds are given too: each run's seed would be set twice, and "
                       "the same seeds counted under each value; vary the seed or give seeds, not both");
  base_ = world_from_yaml(world_text_, world_file_, sets_);
  for (const SweepSpec& axis : spec_.axes) {
    if (axis.values.empty()) throw WorldError(world_file_, axis.key, "no values to vary");
    for (const SweepSpec& other : spec_.axes)
      if (&other != &axis && other.key == axis.key)
        throw WorldError(world_file_, axis.key, axis.key + " is varied twice: give each key once, with all its values");
    grid_points_ *= axis.values.size();
    bool numeric = true;
    std::vector<double> numbers;
    for (std::size_t k = 0; k < axis.values.size(); ++k) {
      const std::string& v = axis.values[k];
      double x = 0.0;
      const bool number = is_number(v, x);
      numeric = numeric && number;
      numbers.push_back(x);
      // a value twice is one grid point counted twice: its n and interval would lie
      for (std::size_t j = 0; j < k; ++j) {
        double y = 0.0;
        if (axis.values[j] == v || (number && is_number(axis.values[j], y) && y == x))
          throw WorldError(world_file_, axis.key,
                           axis.key + " = " + v + " is given twice (as values " + std::to_string(j + 1) + " and " +
                               std::to_string(k + 1) + "): give each value once");
      }
    }
    numeric_.push_back(numeric);
    numbers_.push_back(std::move(numbers));
  }
  const World first = world(0);
  kind_ = kind_of(first);
  user_metrics_ = own_metrics(first);
  metrics_ = metrics_of(kind_, user_metrics_);
}

Study Study::from_description(const Json& d, const std::filesystem::path& file) {
  try {
    return from_json(d);
  } catch (const Json::exception& e) {
    throw std::invalid_argument(file.string() + " is not a study's description: " + e.what());
  }
}

Study Study::from_json(const Json& d) {
  StudySpec spec;
  for (const Json& a : d.at("axes"))
    spec.axes.push_back({a.at("key").get<std::string>(), a.at("values").get<std::vector<std::string>>(),
                         a.at("labels").get<std::vector<std::string>>()});
  spec.seeds = d.at("seeds").get<std::vector<std::uint64_t>>();
  std::vector<Override> sets;
  for (const Json& s : d.at("sets")) sets.push_back(parse_override(s.get<std::string>()));
  return Study(d.at("world").get<std::string>(), d.at("world_yaml").get<std::string>(), std::move(sets),
               std::move(spec));
}

double Study::x(std::size_t axis, std::size_t value) const {
  return numeric_[axis] ? numbers_[axis][value] : static_cast<double>(value);
}

std::string Study::value_label(std::size_t axis, std::size_t value) const {
  const SweepSpec& a = spec_.axes[axis];
  return a.labels.empty() ? a.values[value] : a.labels[value];
}

StudyRun Study::run(std::size_t index) const {
  StudyRun r;
  r.index = index;
  r.grid_point = index / seeds_per_point();
  r.values.resize(spec_.axes.size());
  std::size_t rest = r.grid_point;
  for (std::size_t a = spec_.axes.size(); a-- > 0;) {
    r.values[a] = rest % spec_.axes[a].values.size();
    rest /= spec_.axes[a].values.size();
  }
  r.overrides = sets_;
  const bool plain = spec_.axes.size() == 1 && spec_.seeds.empty();  // a one-key sweep: labels as before
  for (std::size_t a = 0; a < spec_.axes.size(); ++a) {
    r.overrides.push_back({spec_.axes[a].key, spec_.axes[a].values[r.values[a]]});
    if (!r.label.empty()) r.label += " · ";
    r.label += plain ? value_label(a, r.values[a]) : short_key(spec_.axes[a].key) + " " + value_label(a, r.values[a]);
  }
  if (!spec_.seeds.empty()) {
    r.seed = spec_.seeds[index % spec_.seeds.size()];
    r.overrides.push_back({"seed", std::to_string(*r.seed)});
    r.label += " · seed " + std::to_string(*r.seed);
  }
  r.folder = variant_folder(index, size(), r.label);
  return r;
}

World Study::world(std::size_t index) const {
  return world_from_yaml(world_text_, world_file_, run(index).overrides);
}

void Study::validate() const {
  // a --set the sweep's values replace would be recorded in study.json and change nothing
  for (const Override& set : sets_)
    for (const SweepSpec& axis : spec_.axes) {
      const std::string& k = axis.key;
      const bool inside = set.key == k || (set.key.size() > k.size() && set.key.compare(0, k.size(), k) == 0 &&
                                           (set.key[k.size()] == '.' || set.key[k.size()] == '['));
      if (inside)
        throw WorldError(world_file_, k,
                         "--set " + set.text() + " and the swept key " + k + " name the same value: every run takes "
                         "the sweep's, so the --set would change nothing; drop one");
    }
  // one identity per sample: the grid point's document as the reader takes it (however each value
  // was spelled) and its seed. Two runs of one sample would count it twice: n and intervals lie.
  std::map<std::pair<std::string, std::uint64_t>, std::size_t> first;
  for (std::size_t g = 0; g < grid_points_; ++g) {
    const World w = world(g * seeds_per_point());
    for (std::size_t k = 0; k < std::max<std::size_t>(1, spec_.seeds.size()); ++k) {
      const std::uint64_t seed = spec_.seeds.empty() ? w.seed : spec_.seeds[k];
      const auto [at, fresh] = first.emplace(std::pair{w.sample_identity, seed}, g);
      if (fresh) continue;
      const std::size_t earlier = at->second * seeds_per_point() + k, later = g * seeds_per_point() + k;
      throw WorldError(world_file_, spec_.axes.front().key,
                       "runs " + std::to_string(earlier) + " (" + run(earlier).label + ") and " +
                           std::to_string(later) + " (" + run(later).label +
                           ") are the same world with the same seed: one sample counted twice would fake n and the "
                           "intervals; give each value once");
    }
  }
}

Json Study::description() const {
  Json axes = Json::array();
  for (const SweepSpec& a : spec_.axes) axes.push_back({{"key", a.key}, {"values", a.values}, {"labels", a.labels}});
  Json sets = Json::array();
  for (const Override& o : sets_) sets.push_back(o.text());
  return Json{{"world", world_file_},
              {"world_yaml", world_text_},
              {"sets", sets},
              {"axes", axes},
              {"seeds", spec_.seeds},
              {"runs", size()},
              {"grid_points", grid_points_},
              {"kind", kind_name(kind_)}};
}

std::string Study::csv_header() const {
  std::string out = "run";
  for (const SweepSpec& a : spec_.axes) out += ',' + csv_field(a.key);
  out += ",seed,label,folder";
  for (const Metric& m : metrics_) out += ',' + m.name;
  return out + ",error,verdict";
}

std::string Study::csv_line(const StudyRow& row) const {
  const StudyRun r = run(row.index);
  std::string out = std::to_string(row.index);
  for (std::size_t a = 0; a < spec_.axes.size(); ++a) out += ',' + csv_field(spec_.axes[a].values[r.values[a]]);
  out += ',' + row.seed + ',' + csv_field(r.label) + ',' + (row.has_folder ? csv_field(r.folder) : std::string());
  for (std::size_t m = 0; m < metrics_.size(); ++m)
    out += ',' + (m < row.metrics.size() ? csv_field(row.metrics[m]) : std::string());
  return out + ',' + csv_field(one_line(row.error)) + ',' + csv_field(one_line(row.verdict));
}

StudyRow Study::parse_csv_line(const std::string& line) const {
  const std::vector<std::string> f = split_csv_line(line);
  const std::size_t axes = spec_.axes.size(), expected = 1 + axes + 3 + metrics_.size() + 2;
  if (f.size() != expected)
    throw std::invalid_argument("a row of " + std::to_string(f.size()) + " fields where this study's have " +
                                std::to_string(expected));
  StudyRow row;
  std::size_t index = 0;
  const auto parsed = std::from_chars(f[0].data(), f[0].data() + f[0].size(), index);
  if (parsed.ec != std::errc() || parsed.ptr != f[0].data() + f[0].size() || index >= size())
    throw std::invalid_argument("run '" + f[0] + "' is not one of this study's " + std::to_string(size()) + " runs");
  row.index = index;
  const StudyRun r = run(index);
  for (std::size_t a = 0; a < axes; ++a)
    if (f[1 + a] != spec_.axes[a].values[r.values[a]])
      throw std::invalid_argument("run " + f[0] + " has " + spec_.axes[a].key + " = " + f[1 + a] + ", this study's " +
                                  spec_.axes[a].values[r.values[a]]);
  row.seed = f[1 + axes];
  std::uint64_t seed = 0;
  if (const auto s = std::from_chars(row.seed.data(), row.seed.data() + row.seed.size(), seed);
      row.seed.empty() || s.ec != std::errc() || s.ptr != row.seed.data() + row.seed.size())
    throw std::invalid_argument("run " + f[0] + ", column seed: '" + row.seed + "' is not a seed");
  // the seed the run takes: the study's, or else its world's (the base's, unless the seed is swept)
  const std::uint64_t expected_seed = r.seed ? *r.seed : seed_swept() ? world(index).seed : base_.seed;
  if (seed != expected_seed)
    throw std::invalid_argument("run " + f[0] + " has seed " + row.seed + ", this study's " +
                                std::to_string(expected_seed));
  if (f[2 + axes] != r.label)
    throw std::invalid_argument("run " + f[0] + ", column label: '" + f[2 + axes] + "', this study's '" + r.label + "'");
  row.has_folder = !f[3 + axes].empty();
  if (row.has_folder && f[3 + axes] != r.folder)
    throw std::invalid_argument("run " + f[0] + ", column folder: '" + f[3 + axes] + "', this study's '" + r.folder +
                                "'");
  row.metrics.assign(f.begin() + static_cast<long>(4 + axes),
                     f.begin() + static_cast<long>(4 + axes + metrics_.size()));
  row.error = f[expected - 2];
  row.verdict = f[expected - 1];
  check_metric_cells(row, f[0]);
  return row;
}

// every cell the statistics read, by its column's kind: a flag, a count, a number, or empty where
// the run measured nothing. A run that failed measures nothing; one that did not writes group 0
// whole, and every flag and count of any other group it wrote.
void Study::check_metric_cells(const StudyRow& row, const std::string& run) const {
  std::set<std::size_t> written{0};
  if (row.error.empty())
    for (std::size_t m = 0; m < metrics_.size(); ++m)
      if (!row.metrics[m].empty()) written.insert(metrics_[m].group);
  for (std::size_t m = 0; m < metrics_.size(); ++m) {
    const Metric& column = metrics_[m];
    const std::string& cell = row.metrics[m];
    const std::string where = "run " + run + ", column " + column.name + ": ";
    if (!row.error.empty()) {
      if (!cell.empty()) throw std::invalid_argument(where + "'" + cell + "' beside an error (a failed run measures nothing)");
      continue;
    }
    if (cell.empty()) {
      if ((column.flag || column.count) && written.count(column.group))
        throw std::invalid_argument(where + "blank, where every run that did not fail writes " +
                                    (column.flag ? "true or false" : "a count"));
      continue;
    }
    double v = 0.0;
    std::uint64_t whole = 0;
    const auto counted = std::from_chars(cell.data(), cell.data() + cell.size(), whole);
    const bool ok = column.flag    ? cell == "true" || cell == "false"
                    : column.count ? counted.ec == std::errc() && counted.ptr == cell.data() + cell.size()
                                   : is_number(cell, v) && std::isfinite(v);
    if (!ok)
      throw std::invalid_argument(where + "'" + cell + "' is not " +
                                  (column.flag    ? "true or false"
                                   : column.count ? "a count (a whole number, 0 or more)"
                                                  : "a number"));
  }
}

bool Study::seed_swept() const {
  return std::any_of(spec_.axes.begin(), spec_.axes.end(), [](const SweepSpec& a) { return a.key == "seed"; });
}

}  // namespace swarmbox
