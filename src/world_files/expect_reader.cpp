#include "expect_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>

#include "suggest.hpp"

namespace swarmbox {
namespace {

// the metrics every run can be held to beside the world's own
const std::vector<std::string> kBuiltinMetrics = {"disagreement", "velocity_disagreement"};

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double read_positive(const YamlSource& src, MapReader& m, const char* key, bool allow_zero = false) {
  const YAML::Node v = m.required(key);
  const double x = read_finite(src, v, m.path_of(key));
  if (x < 0.0 || (!allow_zero && x == 0.0))
    src.fail(v, m.path_of(key), std::string("must be ") + (allow_zero ? "≥ 0" : "> 0") + ", got " + v.Scalar());
  return x;
}

std::optional<double> read_within(const YamlSource& src, MapReader& m) {
  if (!m.has("within")) return std::nullopt;
  return read_positive(src, m, "within");
}

Bound read_bound(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  MapReader m(src, node, path);
  Bound b;
  for (const char* key : {"at_most", "at_least"}) {
    const YAML::Node v = m.optional(key);
    if (!v.IsDefined()) continue;
    (std::string(key) == "at_most" ? b.at_most : b.at_least) = read_finite(src, v, m.path_of(key));
  }
  if (!b.at_most && !b.at_least) src.fail(node, path, "must give at_most, at_least or both");
  if (b.at_most && b.at_least && *b.at_least > *b.at_most)
    src.fail(node, path, "at_least is above at_most: no value can pass");
  m.finish();
  return b;
}

// robots: [0, 2] or the label of a robots: group
std::vector<std::size_t> read_robots(const YamlSource& src, const YAML::Node& node, const std::string& path,
                                     const World& world) {
  std::vector<std::size_t> robots;
  if (node.IsScalar() && !node.Scalar().empty() && !std::isdigit(static_cast<unsigned char>(node.Scalar()[0]))) {
    const std::string label = node.Scalar();
    for (std::size_t i = 0; i < world.robots.size(); ++i) {
      const auto g = static_cast<std::size_t>(world.robots[i].group);
      if (g < world.group_labels.size() && world.group_labels[g] == label) robots.push_back(i);
    }
    if (robots.empty()) {
      std::vector<std::string> labels;
      for (const std::string& l : world.group_labels)
        if (!l.empty()) labels.push_back(l);
      const std::string guess = nearest_word(label, labels);
      src.fail(node, path, "no robots: group is labelled '" + label + "'" +
                               (guess.empty() ? "" : " (did you mean '" + guess + "'?)") + "; give indices [0, 2] or a label");
    }
    return robots;
  }
  if (!node.IsSequence() || node.size() == 0)
    src.fail(node, path, "must be a list of robot indices or a group's label, got " + describe(node));
  for (std::size_t k = 0; k < node.size(); ++k) {
    const long long i = read_integer(src, node[k], index_path(path, k));
    if (i < 0 || static_cast<std::size_t>(i) >= world.robots.size())
      src.fail(node[k], index_path(path, k),
               "robot " + node[k].Scalar() + " does not exist (the world has " + std::to_string(world.robots.size()) +
                   " robots, 0 … " + std::to_string(world.robots.size() - 1) + ")");
    robots.push_back(static_cast<std::size_t>(i));
  }
  return robots;
}

// the goal tolerance a world's law already states, if any
std::optional<double> world_goal_tolerance(const World& world) {
  if (const auto* field = std::get_if<PotentialFieldSpec>(&world.controller)) return field->goal_tolerance;
  if (const auto* flock = std::get_if<FlockingSpec>(&world.controller); flock && flock->goal)
    return flock->goal->tolerance;
  if (const auto* g = std::get_if<GoToGoalSpec>(&world.controller)) return g->tolerance;
  if (const auto* p = std::get_if<GoToPoseSpec>(&world.controller)) return p->tolerance;
  return std::nullopt;
}

Expectation read_check(const YamlSource& src, const YAML::Node& entry, const std::string& path, const World& world) {
  const std::vector<std::string> kinds = {"no_collision", "min_clearance", "reach_goal", "consensus", "flock", "metric"};
  if (entry.IsMap() && entry.size() != 1)
    src.fail(entry, path, "must name one check: {reach_goal: {...}}, not " + describe(entry));
  // (a YAML::Node assigned to is the node it refers to, rewritten: bind each once)
  const YAML::Node name_node = entry.IsMap() ? entry.begin()->first : entry;
  const YAML::Node options = entry.IsMap() ? entry.begin()->second : YAML::Node(YAML::NodeType::Undefined);
  const std::string kind = read_choice(src, name_node, path, kinds);
  const std::string at = child_path(path, kind);
  Expectation e;
  e.where = src.where(entry, path);
  e.name = kind;
  const bool has_options = options.IsDefined() && !options.IsNull();
  if (kind == "no_collision") {
    e.kind = Expectation::Kind::no_collision;
    if (has_options) {
      MapReader m(src, options, at);
      const YAML::Node between = m.optional("between");
      if (between.IsDefined()) {
        const std::string what = read_choice(src, between, m.path_of("between"), {"robots", "obstacles", "walls"});
        e.robots_with_obstacles = what == "obstacles";
        e.robots_with_robots = what == "robots";
        e.robots_with_walls = what == "walls";
        if (what == "walls" && !has_walls(world))
          src.fail(between, m.path_of("between"), "the world has no walls to keep clear of: add arena: {x: [..], y: [..]}");
        e.name += " between " + what;
        if (what == "obstacles" && world.obstacles.empty())
          src.fail(between, m.path_of("between"), "the world has no obstacles to keep clear of");
      }
      m.finish();
    }
    return e;
  }
  if (!has_options) src.fail(entry, at, "needs its bounds: {" + kind + ": {...}} (docs/testing.md)");
  MapReader m(src, options, at);
  if (kind == "min_clearance") {
    e.kind = Expectation::Kind::min_clearance;
    e.bound.at_least = read_finite(src, m.required("at_least"), m.path_of("at_least"));
    e.name += " ≥ " + number_text(*e.bound.at_least) + " m";
  } else if (kind == "reach_goal") {
    e.kind = Expectation::Kind::reach_goal;
    const YAML::Node goal = m.optional("goal");
    if (goal.IsDefined()) e.goal = read_vec2(src, goal, m.path_of("goal"));
    if (!e.goal && !goal_of(world, 0))
      src.fail(entry, at, "the world has no goal to reach: give one, {reach_goal: {goal: [x, y], ...}}");
    const std::optional<double> fallback = world_goal_tolerance(world);
    if (m.has("tolerance") || !fallback)
      e.tolerance = read_positive(src, m, "tolerance");
    else
      e.tolerance = *fallback;
    if (const auto within = read_within(src, m)) e.within = *within;
    const YAML::Node robots = m.optional("robots");
    if (robots.IsDefined()) e.robots = read_robots(src, robots, m.path_of("robots"), world);
    e.name += std::isfinite(e.within) ? " within " + number_text(e.within) + " s" : "";
  } else if (kind == "consensus") {
    e.kind = Expectation::Kind::consensus;
    e.tolerance = read_positive(src, m, "tolerance");
    if (const auto within = read_within(src, m)) e.within = *within;
    e.name += std::isfinite(e.within) ? " within " + number_text(e.within) + " s" : "";
  } else if (kind == "flock") {
    e.kind = Expectation::Kind::flock;
    const YAML::Node connected = m.optional("connected");
    if (connected.IsDefined()) e.connected = read_bool(src, connected, m.path_of("connected"));
    if (e.connected && !world.network)
      src.fail(connected, m.path_of("connected"), "the world has no network to stay connected");
    const YAML::Node aligned = m.optional("aligned");
    if (aligned.IsDefined()) {
      MapReader a(src, aligned, m.path_of("aligned"));
      e.aligned = true;
      e.tolerance = read_positive(src, a, "tolerance");
      if (const auto within = read_within(src, a)) e.within = *within;
      a.finish();
    }
    if (!e.connected && !e.aligned) src.fail(options, at, "give connected: true, aligned: {tolerance, within}, or both");
    e.name += e.connected ? " connected" : "";
    if (e.aligned) e.name += std::string(e.connected ? "," : "") + " aligned" +
                             (std::isfinite(e.within) ? " within " + number_text(e.within) + " s" : "");
  } else {
    e.kind = Expectation::Kind::metric;
    const YAML::Node name = m.required("name");
    e.metric = read_string(src, name, m.path_of("name"));
    std::vector<std::string> known = kBuiltinMetrics;
    for (const WorldMetric& w : world.metrics) known.push_back(w.name);
    const bool law_may_report = std::holds_alternative<CustomControllerSpec>(world.controller);
    if (std::find(known.begin(), known.end(), e.metric) == known.end() && !law_may_report) {
      const std::string guess = nearest_word(e.metric, known);
      src.fail(name, m.path_of("name"),
               "the run measures no metric '" + e.metric + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                   "; it measures " + join(known, ", ") + " (list your own under metrics:)");
    }
    std::vector<std::string> given;
    for (const char* stat : {"final", "min", "max", "mean"})
      if (m.has(stat)) given.push_back(stat);
    if (given.size() != 1) src.fail(options, at, "give one of final, min, max, mean with its bound: {final: {at_most: x}}");
    e.statistic = given[0];
    e.bound = read_bound(src, m.optional(e.statistic), m.path_of(e.statistic));
    e.name += " " + e.metric + " " + e.statistic;
  }
  m.finish();
  return e;
}

}  // namespace

std::optional<ExpectSpec> read_expect(const YamlSource& src, const YAML::Node& node, const World& world) {
  if (!node.IsDefined() || node.IsNull()) return std::nullopt;
  ExpectSpec spec;
  const bool with_seeds = node.IsMap();  // {seeds, checks}, else the list of checks itself
  const std::string path = with_seeds ? "expect.checks" : "expect";
  std::optional<MapReader> block;
  if (with_seeds) {
    block.emplace(src, node, "expect");
    const YAML::Node seeds = block->optional("seeds");
    if (seeds.IsDefined()) spec.seeds = read_seeds(src, seeds, "expect.seeds");
  }
  // (bound once: a YAML::Node assigned to rewrites the node it refers to)
  const YAML::Node checks = with_seeds ? block->required("checks") : node;
  if (block) block->finish();
  if (checks.IsSequence() && checks.size() == 0)
    src.fail(checks, path, "is an empty list: a world that expects nothing has no expect: (give at least one check, "
                           "no_collision, {reach_goal: {...}}, ...)");
  if (!checks.IsSequence())
    src.fail(checks, path, "must be a list of checks (no_collision, {reach_goal: {...}}, ...), got " + describe(checks));
  for (std::size_t i = 0; i < checks.size(); ++i)
    spec.checks.push_back(read_check(src, checks[i], index_path(path, i), world));
  return spec;
}

}  // namespace swarmbox
