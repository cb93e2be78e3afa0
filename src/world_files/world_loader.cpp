#include "swarmbox/world_files/world_loader.hpp"

#include <yaml-cpp/depthguard.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "controller_params_impl.hpp"
#include "controller_readers.hpp"
#include "expect_reader.hpp"
#include "report_reader.hpp"
#include "swarmbox/report/tex_mathml.hpp"
#include "initial_conditions.hpp"
#include "network_reader.hpp"
#include "override.hpp"
#include "safety_reader.hpp"
#include "suggest.hpp"
#include "swarmbox/analysis/analysis.hpp"
#include "swarmbox/controller.hpp"
#include "swarmbox/metric.hpp"
#include "swarmbox/world_files/text_file.hpp"
#include "number_expression.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {
namespace {

// ---- time, physics, obstacles ----------------------------------------------------------------

TimeSpec read_time(const YamlSource& src, const YAML::Node& node) {
  MapReader m(src, node, "time");
  TimeSpec t;
  const YAML::Node dt = m.required("dt"), duration = m.required("duration");
  t.dt = read_finite(src, dt, m.path_of("dt"));
  if (t.dt <= 0.0) src.fail(dt, m.path_of("dt"), "must be > 0, got " + dt.Scalar());
  t.duration = read_finite(src, duration, m.path_of("duration"));
  if (t.duration <= 0.0) src.fail(duration, m.path_of("duration"), "must be > 0, got " + duration.Scalar());
  m.finish();
  // steps = round(duration / dt)
  const double steps = std::round(t.duration / t.dt);
  if (steps < 1.0) src.fail(duration, m.path_of("duration"), "is shorter than half a step (dt = " + dt.Scalar() + ")");
  if (steps > 1e12) src.fail(duration, m.path_of("duration"), "gives more than 10^12 steps");
  t.steps = static_cast<std::int64_t>(steps);
  return t;
}

// `walls: [{from: [x, y], to: [x, y]}, ...]`: segments of length > 0
std::vector<WallSegment> read_walls(const YamlSource& src, const YAML::Node& node) {
  std::vector<WallSegment> walls;
  if (!node.IsDefined() || node.IsNull()) return walls;
  if (!node.IsSequence()) src.fail(node, "walls", "must be a list of {from: [x, y], to: [x, y]}, got " + describe(node));
  for (std::size_t w = 0; w < node.size(); ++w) {
    MapReader m(src, node[w], index_path("walls", w));
    const YAML::Node from = m.required("from");
    WallSegment wall{read_vec2(src, from, m.path_of("from")), read_vec2(src, m.required("to"), m.path_of("to")), false};
    m.finish();
    if (!(norm(wall.to - wall.from) > 0.0))
      src.fail(node[w], index_path("walls", w), "a wall of zero length: from and to are the same point");
    walls.push_back(wall);
  }
  return walls;
}

std::vector<Obstacle> read_obstacles(const YamlSource& src, const YAML::Node& node) {
  std::vector<Obstacle> obstacles;
  if (!node.IsDefined() || node.IsNull()) return obstacles;
  if (!node.IsSequence()) src.fail(node, "obstacles", "must be a list of {center, radius}, got " + describe(node));
  for (std::size_t j = 0; j < node.size(); ++j) {
    MapReader m(src, node[j], index_path("obstacles", j));
    Obstacle o;
    o.center = read_vec2(src, m.required("center"), m.path_of("center"));
    const YAML::Node radius = m.optional("radius");
    if (radius.IsDefined()) {
      o.radius = read_finite(src, radius, m.path_of("radius"));
      if (o.radius < 0.0) src.fail(radius, m.path_of("radius"), "must be ≥ 0, got " + radius.Scalar());
    }
    m.finish();
    obstacles.push_back(o);
  }
  return obstacles;
}

// A registered controller: its factory runs once here, so a bad key fails at load time with its
// line, like any other world error.
CustomControllerSpec read_custom_controller(const YamlSource& src, const YAML::Node& node, const std::string& type,
                                            ControllerFactory factory, const std::string& path,
                                            std::size_t robot_count) {
  CustomControllerSpec spec{type, controller_params(src, node, path, type), std::move(factory), {}, "", {}, {}, {}};
  // `equation:` is the report's, whoever the law is: checked here, so a typo fails at its line
  spec.equation = spec.params.text("equation", "");
  if (!spec.equation.empty()) {
    try {
      tex_to_mathml(spec.equation);
    } catch (const EquationError& e) {
      src.fail(node["equation"], child_path(path, "equation"), std::string("the equation: ") + e.what() +
                                                                 " (at character " + std::to_string(e.offset() + 1) + ")");
    }
  }
  // `symbols:` and `units:` are the report's too: its parameter table names the law's keys by them
  for (const char* key : {"symbols", "units"}) {
    if (!spec.params.has(key)) continue;  // (asking makes the key the loader's, not the law's)
    const YAML::Node map = node[key];
    const std::string at = child_path(path, key);
    if (!map.IsMap()) src.fail(map, at, std::string("must map the law's keys to ") + (key[0] == 's' ? "TeX symbols" : "units") +
                                            ", e.g. {delta: " + (key[0] == 's' ? "\\delta" : "m") + "}, got " + describe(map));
    for (const auto& entry : map) {
      const std::string name = read_string(src, entry.first, at);
      const std::string text = read_string(src, entry.second, child_path(at, name));
      if (!node[name].IsDefined() || name == "symbols" || name == "units" || name == "type")
        src.fail(entry.first, child_path(at, name), "names no parameter of the '" + type + "' law's block");
      if (key[0] == 's') {
        try {
          tex_to_mathml(text, false);
        } catch (const EquationError& e) {
          src.fail(entry.second, child_path(at, name), std::string("the symbol: ") + e.what());
        }
        spec.symbols[name] = text;
      } else {
        spec.units[name] = text;
      }
    }
  }
  std::unique_ptr<Controller> probe;
  try {
    probe = spec.factory(spec.params);
  } catch (const WorldError&) {
    throw;
  } catch (const std::exception& e) {
    src.fail(node, path, "the '" + type + "' controller refused its keys: " + e.what());
  } catch (...) {
    src.fail(node, path, "the '" + type + "' controller's factory threw an exception that is not a std::exception");
  }
  if (!probe) src.fail(node, path, "the '" + type + "' controller's factory returned no controller");
  spec.metric_names = probe->metric_names();
  spec.params.finish();
  // a law that reads target distances drives a formation: its analysis is the formation's
  if (const YAML::Node distances = node["distances"]; distances.IsDefined() && spec.params.has("distances")) {
    try {
      spec.formation_distances = read_formation_distances(src, distances, path + ".distances", robot_count);
    } catch (const WorldError&) {
      spec.formation_distances.clear();  // the law's own key, in a shape of its own: not a formation's
    }
  }
  return spec;
}

ControllerSpec read_controller(const YamlSource& src, const YAML::Node& node, std::size_t robot_count,
                               std::uint64_t seed, const std::string& path = "controller") {
  if (!node.IsDefined() || node.IsNull()) return NoController{};
  MapReader m(src, node, path);
  if (path == "controller")
    m.optional("mapping");  // read_mapping's
  else
    m.forbid("mapping", "the mapping is the world's: give it under the top-level controller");
  const YAML::Node type_node = m.required("type");
  const std::string type = read_string(src, type_node, m.path_of("type"));
  const std::vector<std::string> builtin = {"potential_field", "consensus", "flocking", "go_to_goal",
                                            "go_to_pose",      "formation", "none"};
  if (std::find(builtin.begin(), builtin.end(), type) == builtin.end()) {
    if (ControllerFactory factory = find_controller(type))
      return read_custom_controller(src, node, type, std::move(factory), path, robot_count);
    const std::vector<std::string> registered = registered_controllers();
    std::vector<std::string> known = builtin;
    known.insert(known.end(), registered.begin(), registered.end());
    const std::string guess = nearest_word(type, known);
    src.fail(type_node, m.path_of("type"),
             "unknown controller type '" + type + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                 "; built in: " + join(builtin, " | ") +
                 "; registered: " + (registered.empty() ? "none" : join(registered, " | ")) +
                 ". A controller of your own must be registered before the world loads (register_controller, "
                 "or swarmbox --plugin LIBRARY or --plugin laws.py)");
  }
  ControllerSpec spec;
  if (type == "potential_field")
    spec = read_potential_field(m);
  else if (type == "consensus")
    spec = read_consensus(m);
  else if (type == "flocking")
    spec = read_flocking(m);
  else if (type == "go_to_goal")
    spec = read_go_to_goal(m, robot_count, seed);
  else if (type == "go_to_pose")
    spec = read_go_to_pose(m, robot_count);
  else if (type == "formation")
    spec = read_formation(m, robot_count);
  else
    spec = NoController{};
  m.finish();
  return spec;
}

std::optional<ViewSpec> read_view(const YamlSource& src, const YAML::Node& node) {
  if (!node.IsDefined()) return std::nullopt;
  MapReader m(src, node, "view");
  const YAML::Node min_node = m.required("min");
  ViewSpec view{read_vec2(src, min_node, "view.min"), read_vec2(src, m.required("max"), "view.max")};
  if (!(view.min.x < view.max.x && view.min.y < view.max.y))
    src.fail(min_node, "view.min", "must be below view.max in both coordinates");
  m.finish();
  return view;
}

// A value as one line of YAML: a scalar as written, a block in flow style ({type: graph, ...}).
std::string flow_yaml(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

SweepSpec read_axis(const YamlSource& src, MapReader& m, const std::string& path) {
  SweepSpec axis;
  axis.key = read_string(src, m.required("key"), path + ".key");
  const YAML::Node values = m.required("values");
  if (!values.IsSequence() || values.size() == 0)
    src.fail(values, path + ".values", "must be a non-empty list of values");
  for (std::size_t i = 0; i < values.size(); ++i) axis.values.push_back(flow_yaml(values[i]));
  const YAML::Node labels = m.optional("labels");
  if (labels.IsDefined()) {
    if (!labels.IsSequence() || labels.size() != values.size())
      src.fail(labels, path + ".labels",
               "must be a list of " + std::to_string(values.size()) + " names, one per value, got " + describe(labels));
    for (std::size_t i = 0; i < labels.size(); ++i)
      axis.labels.push_back(read_string(src, labels[i], index_path(path + ".labels", i)));
  }
  return axis;
}

// sweep: {key, values, labels} for one key, or {vary: [{key, values, labels}, ...]}; seeds with either
std::optional<StudySpec> read_sweep(const YamlSource& src, const YAML::Node& node) {
  if (!node.IsDefined()) return std::nullopt;
  MapReader m(src, node, "sweep");
  StudySpec study;
  const YAML::Node vary = m.optional("vary");
  if (vary.IsDefined()) {
    if (!vary.IsSequence() || vary.size() == 0)
      src.fail(vary, "sweep.vary", "must be a non-empty list of {key, values, labels}");
    for (std::size_t i = 0; i < vary.size(); ++i) {
      const std::string path = index_path("sweep.vary", i);
      MapReader axis(src, vary[i], path);
      study.axes.push_back(read_axis(src, axis, path));
      axis.finish();
    }
  } else {
    study.axes.push_back(read_axis(src, m, "sweep"));
  }
  const YAML::Node seeds = m.optional("seeds");
  if (seeds.IsDefined()) study.seeds = read_seeds(src, seeds, "sweep.seeds");
  m.finish();
  return study;
}

// ---- analyses and metrics -------------------------------------------------------------------

// analysis: [consensus, {navigation: {goal: [x, y]}}, ...], or none
std::optional<std::vector<AnalysisRequest>> read_analyses(const YamlSource& src, const YAML::Node& node,
                                                          const World& world) {
  if (!node.IsDefined()) return std::nullopt;
  std::vector<AnalysisRequest> analyses;
  if (node.IsScalar() && node.Scalar() == "none") return analyses;
  if (!node.IsSequence())
    src.fail(node, "analysis", "must be a list of analyses (consensus, flocking, {navigation: {goal: [x, y]}}) or none, got " + describe(node));
  const std::vector<std::string> kinds = {"consensus", "flocking", "navigation", "formation"};
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = index_path("analysis", i);
    const YAML::Node entry = node[i];
    if (entry.IsMap() && entry.size() != 1)
      src.fail(entry, path, "must name one analysis: {consensus: {...}}, not " + describe(entry));
    // (a YAML::Node assigned to is the node it refers to, rewritten: bind each once)
    const YAML::Node name_node = entry.IsMap() ? entry.begin()->first : entry;
    const YAML::Node options = entry.IsMap() ? entry.begin()->second : YAML::Node(YAML::NodeType::Undefined);
    AnalysisRequest a;
    std::vector<std::string> known = kinds;
    for (const std::string& name : registered_analyses()) known.push_back(name);
    const std::string kind = read_choice(src, name_node, path, known);
    a.kind = kind == "consensus"    ? AnalysisRequest::Kind::consensus
             : kind == "flocking"   ? AnalysisRequest::Kind::flocking
             : kind == "navigation" ? AnalysisRequest::Kind::navigation
             : kind == "formation"  ? AnalysisRequest::Kind::formation
                                    : AnalysisRequest::Kind::registered;
    a.name = kind;
    for (const AnalysisRequest& other : analyses)
      if (other.name == a.name) src.fail(name_node, path, "the " + kind + " analysis is listed twice");
    if (a.kind == AnalysisRequest::Kind::registered) {
      // a user's analysis reads no keys of the world's (its own come from its factory)
      if (options.IsDefined() && !options.IsNull())
        src.fail(options, child_path(path, kind), "the registered analysis '" + kind + "' takes no keys here");
      analyses.push_back(a);
      continue;
    }
    const std::string at = child_path(path, kind);
    if (options.IsDefined() && !options.IsNull()) {
      MapReader m(src, options, at);
      const auto positive = [&](const char* key) -> std::optional<double> {
        const YAML::Node v = m.optional(key);
        if (!v.IsDefined()) return std::nullopt;
        const double x = read_finite(src, v, m.path_of(key));
        if (x <= 0.0) src.fail(v, m.path_of(key), "must be > 0, got " + v.Scalar());
        return x;
      };
      a.tolerance = positive("tolerance");
      if (a.kind == AnalysisRequest::Kind::consensus) a.gain = positive("gain");
      if (a.kind == AnalysisRequest::Kind::navigation) {
        const YAML::Node goal = m.optional("goal");
        if (goal.IsDefined()) a.goal = read_vec2(src, goal, m.path_of("goal"));
      }
      if (a.kind == AnalysisRequest::Kind::formation) {
        const YAML::Node distances = m.optional("distances");
        if (distances.IsDefined())
          a.distances = read_formation_distances(src, distances, m.path_of("distances"), world.robots.size());
      }
      m.finish();
    }
    if (a.kind == AnalysisRequest::Kind::formation) {
      // its pairs are the network's (every pair without one); its targets the request's or the law's
      if (a.distances.empty() && !formation_targets(world))
        src.fail(entry, at, "the formation analysis needs each pair's distance: {formation: {distances: D or an N×N matrix}}"
                            " (or a formation law's own)");
      analyses.push_back(a);
      continue;
    }
    if (a.kind != AnalysisRequest::Kind::navigation && !world.network)
      src.fail(entry, at, "the " + kind + " analysis follows who listens to whom: the world needs a network");
    if (a.kind == AnalysisRequest::Kind::navigation && !a.goal && !goal_of(world))
      src.fail(entry, at, "the navigation analysis needs a goal: {navigation: {goal: [x, y]}}");
    analyses.push_back(a);
  }
  return analyses;
}

// metrics: [name, ...], each registered (register_metric) before the world loads
std::vector<WorldMetric> read_metrics(const YamlSource& src, const YAML::Node& node) {
  std::vector<WorldMetric> metrics;
  if (!node.IsDefined() || node.IsNull()) return metrics;
  if (!node.IsSequence()) src.fail(node, "metrics", "must be a list of registered metric names, got " + describe(node));
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = index_path("metrics", i);
    const std::string name = read_string(src, node[i], path);
    for (const WorldMetric& other : metrics)
      if (other.name == name) src.fail(node[i], path, "metric '" + name + "' is listed twice");
    MetricFunction f = find_metric(name);
    if (!f) {
      const std::vector<std::string> known = registered_metrics();
      const std::string guess = nearest_word(name, known);
      src.fail(node[i], path,
               "unknown metric '" + name + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                   "; registered: " + (known.empty() ? "none" : join(known, " | ")) +
                   ". A metric must be registered before the world loads (register_metric, or swarmbox --plugin)");
    }
    metrics.push_back({name, std::move(f)});
  }
  return metrics;
}

// ---- draw --------------------------------------------------------------------------------------

std::vector<Vec2> read_points(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence() || node.size() == 0) src.fail(node, path, "must be a list of [x, y] points, got " + describe(node));
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < node.size(); ++k) points.push_back(read_vec2(src, node[k], index_path(path, k)));
  return points;
}

// draw: [{points: [...], label}, {polyline: [...], closed: true, label}, {circle: {center, radius}, label},
//        {network: final}], or one such mapping
std::vector<DrawItem> read_draw(const YamlSource& src, const YAML::Node& node, const World& world) {
  std::vector<DrawItem> items;
  if (!node.IsDefined() || node.IsNull()) return items;
  if (!node.IsSequence() && !node.IsMap())
    src.fail(node, "draw", "must be a list of shapes ({points}, {polyline}, {circle}, {network: final}), got " +
                               describe(node));
  const std::size_t count = node.IsSequence() ? node.size() : 1;
  for (std::size_t i = 0; i < count; ++i) {
    const YAML::Node entry = node.IsSequence() ? node[i] : node;
    const std::string path = node.IsSequence() ? index_path("draw", i) : "draw";
    MapReader m(src, entry, path);
    DrawItem item;
    const char* kinds[] = {"points", "polyline", "circle", "network"};
    std::vector<std::string> given;
    for (const char* k : kinds)
      if (m.has(k)) given.push_back(k);
    if (given.size() != 1)
      src.fail(entry, path, given.empty() ? "must give one of points, polyline, circle, network"
                                          : "gives " + join(given, " and ") + ": one shape per entry");
    const YAML::Node label = m.optional("label");
    if (label.IsDefined()) item.label = read_string(src, label, m.path_of("label"));
    if (given[0] == "points" || given[0] == "polyline") {
      item.kind = given[0] == "points" ? DrawItem::Kind::points : DrawItem::Kind::polyline;
      item.points = read_points(src, m.required(given[0]), m.path_of(given[0]));
      if (item.kind == DrawItem::Kind::polyline) {
        const YAML::Node closed = m.optional("closed");
        if (closed.IsDefined()) item.closed = read_bool(src, closed, m.path_of("closed"));
        if (item.points.size() < 2)
          src.fail(m.node()["polyline"], m.path_of("polyline"), "a polyline needs at least two points");
      }
    } else if (given[0] == "circle") {
      item.kind = DrawItem::Kind::circle;
      MapReader c(src, m.required("circle"), m.path_of("circle"));
      item.center = read_vec2(src, c.required("center"), c.path_of("center"));
      const YAML::Node radius = c.required("radius");
      item.radius = read_finite(src, radius, c.path_of("radius"));
      if (item.radius <= 0.0) src.fail(radius, c.path_of("radius"), "must be > 0, got " + radius.Scalar());
      c.finish();
    } else {
      item.kind = DrawItem::Kind::network;
      const YAML::Node when = m.required("network");
      read_choice(src, when, m.path_of("network"), {"final"});
      if (!world.network) src.fail(when, m.path_of("network"), "the world has no network to draw");
    }
    m.finish();
    items.push_back(std::move(item));
  }
  return items;
}

// ---- whole-world checks ------------------------------------------------------------------------

bool is_builtin(const ControllerSpec& spec) {
  return std::holds_alternative<PotentialFieldSpec>(spec) || std::holds_alternative<ConsensusSpec>(spec) ||
         std::holds_alternative<FlockingSpec>(spec) || std::holds_alternative<GoToGoalSpec>(spec) ||
         std::holds_alternative<GoToPoseSpec>(spec) || std::holds_alternative<FormationSpec>(spec);
}

// The built-in laws each drive particular models; user controllers and none take any.
void check_models(const YamlSource& src, const YAML::Node& robots, const World& world) {
  if (!is_builtin(world.controller)) return;
  const bool consensus =
      std::holds_alternative<ConsensusSpec>(world.controller) || std::holds_alternative<FormationSpec>(world.controller);
  const bool flocking = std::holds_alternative<FlockingSpec>(world.controller);
  const bool go_to_goal = std::holds_alternative<GoToGoalSpec>(world.controller);
  const bool go_to_pose = std::holds_alternative<GoToPoseSpec>(world.controller);
  if (world.mapping && go_to_pose)
    src.fail(robots, "controller.mapping", "go_to_pose steers the unicycles' own headings: it takes no mapping");
  for (const Robot& r : world.robots) {
    if (go_to_pose && is_kinematic_unicycle(r.model)) continue;
    if (go_to_goal && (r.model == Model::single_integrator || is_kinematic_unicycle(r.model))) continue;
    if (world.mapping) continue;  // the law drives single integrators, the mapping the robots
    const bool fits = go_to_pose   ? false  // unicycles only: passed above
                      : consensus  ? r.model == Model::single_integrator
                      : flocking   ? r.model == Model::double_integrator
                                   : r.model == Model::single_integrator || r.model == Model::unicycle;
    if (fits) continue;
    const std::string path = index_path("robots", static_cast<std::size_t>(r.group));
    const std::string got = to_string(r.model);
    const YAML::Node model = robots[r.group]["model"];
    src.fail(model.IsDefined() ? model : robots[r.group], child_path(path, "model"),
             (go_to_pose ? "the go_to_pose controller drives unicycle_kinematic and differential_drive robots, not " + got
              : go_to_goal ? "the go_to_goal controller drives single_integrator, unicycle_kinematic and differential_drive robots, not " + got
              : consensus  ? "the " + controller_type(world.controller) + " controller drives single_integrator robots, not " + got
             : flocking ? "the flocking controller drives double_integrator robots, not " + got
                        : "the potential_field controller drives single_integrator and unicycle robots, not " + got) +
                 (is_kinematic_unicycle(r.model)
                      ? "; run it through controller.mapping: {si_to_unicycle: {projection_distance: 0.05}}"
                      : ""));
  }
}

void check_network(const YamlSource& src, const YAML::Node& root, const World& world) {
  if (!is_builtin(world.controller)) return;  // a user's law may listen to a network, or not
  const bool needs = std::holds_alternative<ConsensusSpec>(world.controller) ||
                     std::holds_alternative<FlockingSpec>(world.controller) ||
                     std::holds_alternative<FormationSpec>(world.controller);
  if (needs && !world.network)
    src.fail(root, "network", "this controller needs a network (type: complete, graph or radius)");
  if (!needs && world.network)
    src.fail(root["network"], "network", "the potential_field controller does not use a network: remove it");
}

// Olfati-Saber's α-agents interact within r: the network must find every robot that close
void check_olfati_saber_range(const YamlSource& src, const YAML::Node& root, const World& world) {
  const auto* flock = std::get_if<FlockingSpec>(&world.controller);
  if (!flock || flock->law != FlockingSpec::Law::olfati_saber || !world.network) return;
  const NetworkSpec& net = *world.network;
  if (net.type == NetworkSpec::Type::graph)
    src.fail(root["network"], "network",
             "law: olfati_saber builds its α-net from the positions: use a radius network (rho ≥ r) or complete");
  if (net.type == NetworkSpec::Type::radius && net.rho < flock->olfati.r) {
    std::ostringstream msg;
    msg << "must be ≥ controller.r = " << flock->olfati.r
        << " (Olfati-Saber's interaction range), or robots within r go unseen";
    src.fail(root["network"]["rho"], "network.rho", msg.str());
  }
}

void check_starts_outside_obstacles(const YamlSource& src, const YAML::Node& robots, const World& world) {
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const Robot& r = world.robots[i];
    for (std::size_t j = 0; j < world.obstacles.size(); ++j) {
      const Obstacle& o = world.obstacles[j];
      const double clearance = norm(r.init.position - o.center) - o.radius - r.radius;
      if (clearance >= 0.0) continue;
      const std::string path = child_path(index_path("robots", static_cast<std::size_t>(r.group)), "position");
      std::ostringstream msg;
      msg << "robot " << i << " at (" << r.init.position.x << ", " << r.init.position.y << ") starts inside obstacle "
          << j << " (center (" << o.center.x << ", " << o.center.y << "), radius " << o.radius << "): clearance "
          << clearance << " m";
      src.fail(robots[r.group]["position"], path, msg.str());
    }
  }
}

void check_starts_clear_of_walls(const YamlSource& src, const YAML::Node& robots, const World& world) {
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const Robot& r = world.robots[i];
    for (std::size_t w = 0; w < world.walls.size(); ++w) {
      const double clearance = world.walls[w].clearance_from(r.init.position) - r.radius;
      if (clearance >= 0.0) continue;
      const std::string path = child_path(index_path("robots", static_cast<std::size_t>(r.group)), "position");
      std::ostringstream msg;
      msg << "robot " << i << " at (" << r.init.position.x << ", " << r.init.position.y << ") starts across wall " << w
          << ": clearance " << clearance << " m";
      src.fail(robots[r.group]["position"], path, msg.str());
    }
  }
}

// `robots[g].controller`: a group's own law. It is read for the group's robots (goals and poses one
// per robot of the group) and kept with one entry per robot of the world, the others unused.
std::vector<GroupController> read_group_controllers(const YamlSource& src, const YAML::Node& robots,
                                                    const World& world) {
  std::vector<GroupController> out;
  for (std::size_t g = 0; g < robots.size(); ++g) {
    const YAML::Node node = robots[g]["controller"];
    if (!node.IsDefined() || node.IsNull()) continue;
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < world.robots.size(); ++i)
      if (world.robots[i].group == static_cast<int>(g)) members.push_back(i);
    const std::string path = child_path(index_path("robots", g), "controller");
    ControllerSpec spec = read_controller(src, node, members.size(), world.seed, path);
    const auto spread = [&](auto& values, auto fill) {
      auto all = std::vector<std::decay_t<decltype(values[0])>>(world.robots.size(), fill);
      for (std::size_t k = 0; k < members.size(); ++k) all[members[k]] = values[k];
      values = std::move(all);
    };
    if (auto* g2 = std::get_if<GoToGoalSpec>(&spec)) spread(g2->goals, Vec2{});
    if (auto* p = std::get_if<GoToPoseSpec>(&spec)) {
      spread(p->positions, Vec2{});
      spread(p->headings, 0.0);
    }
    if (auto* f = std::get_if<FormationSpec>(&spec); f && f->distances.size() != world.robots.size() * world.robots.size())
      src.fail(node["distances"], child_path(path, "distances"),
               "a group's formation takes one distance for every pair (its robots may hear any robot of the world)");
    if (std::holds_alternative<NoController>(spec)) continue;
    out.push_back({static_cast<int>(g), std::move(spec)});
  }
  return out;
}

World read_world(const YamlSource& src, const YAML::Node& root) {
  MapReader m(src, root, "");
  World world;
  world.source = src.file();
  const YAML::Node name = m.optional("name");
  world.name = name.IsDefined() ? read_string(src, name, "name") : std::filesystem::path(src.file()).stem().string();
  const YAML::Node seed = m.optional("seed");
  if (seed.IsDefined()) {
    const long long s = read_integer(src, seed, "seed");
    if (s < 0) src.fail(seed, "seed", "must be ≥ 0, got " + seed.Scalar());
    world.seed = static_cast<std::uint64_t>(s);
  }
  world.time = read_time(src, m.required("time"));
  const YAML::Node physics = m.optional("physics");
  if (physics.IsDefined())
    world.physics =
        read_choice(src, physics, "physics", {"box2d", "euler"}) == "box2d" ? Physics::box2d : Physics::euler;
  world.obstacles = read_obstacles(src, m.optional("obstacles"));
  world.walls = read_walls(src, m.optional("walls"));
  const YAML::Node robots = m.required("robots");
  world.robots = read_robot_groups(src, robots, world.seed, world.group_labels, world.drives);
  const YAML::Node controller = m.optional("controller");
  world.controller = read_controller(src, controller, world.robots.size(), world.seed);
  world.mapping = read_mapping(src, controller, world);
  world.group_controllers = read_group_controllers(src, robots, world);
  world.arena = read_arena(src, m.optional("arena"), world);
  world.safety = read_safety(src, m.optional("safety"), world);
  world.sensing = read_sensing(src, m.optional("sensing"));
  const YAML::Node network = m.optional("network");
  if (network.IsDefined()) world.network = read_network(src, network, world.robots.size());
  world.view = read_view(src, m.optional("view"));
  world.sweep = read_sweep(src, m.optional("sweep"));
  world.analyses = read_analyses(src, m.optional("analysis"), world);
  world.metrics = read_metrics(src, m.optional("metrics"));
  world.draw = read_draw(src, m.optional("draw"), world);
  world.expect = read_expect(src, m.optional("expect"), world);
  world.report = read_report(src, m.optional("report"), "report");
  m.finish();

  check_models(src, robots, world);
  check_network(src, root, world);
  check_olfati_saber_range(src, root, world);
  check_starts_outside_obstacles(src, robots, world);
  check_starts_clear_of_walls(src, robots, world);
  // the laws that keep clear of obstacles keep clear of the walls too
  if (auto* field = std::get_if<PotentialFieldSpec>(&world.controller)) field->walls = world.walls;
  if (auto* flock = std::get_if<FlockingSpec>(&world.controller)) flock->walls = world.walls;
  return world;
}

// The overridden document, headed by where it came from (comments do not survive re-emitting).
std::string effective_yaml(const YAML::Node& root, const std::string& source, const std::vector<std::string>& sets) {
  YAML::Emitter out;
  out << root;
  std::string text = "# " + source + ", with";
  for (const std::string& s : sets) text += " --set " + s;
  return text + "\n" + out.c_str() + "\n";
}

// A node as a value: what the reader would take it for, however it was spelled
nlohmann::json canonical(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();  // std::map: keys sorted
      for (const auto& entry : node) j[entry.first.Scalar()] = canonical(entry.second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& item : node) j.push_back(canonical(item));
      return j;
    }
    case YAML::NodeType::Scalar: {
      const std::string& text = node.Scalar();
      if (const NumberExpression n = evaluate_number_expression(text); n.ok && std::isfinite(n.value))
        return n.value + 0.0;  // -0 and 0 are one value
      return text;
    }
    default:
      return nullptr;
  }
}

// Every key and scalar UTF-8 once the YAML read its escapes ("\xA0" is the byte A0): each output
// quotes them (JSON, HTML, Python)
void refuse_text_not_utf8(const YAML::Node& node, const std::string& source) {
  const auto check = [&](const YAML::Node& n) {
    if (n.IsScalar() && find_invalid_utf8(n.Scalar()).offset)
      throw WorldError(source, n.Mark().line + 1, n.Mark().column + 1, "",
                       "this text is not UTF-8 once its escapes are read (a \\x escape is one byte): write the "
                       "character itself, or \\u and its code point");
  };
  check(node);
  if (node.IsMap())
    for (const auto& entry : node) {
      check(entry.first);
      refuse_text_not_utf8(entry.second, source);
    }
  else if (node.IsSequence())
    for (const auto& item : node) refuse_text_not_utf8(item, source);
}

std::string sample_identity(YAML::Node root) {
  nlohmann::json j = canonical(root);
  j.erase("seed");
  return j.dump();
}

World load(const std::string& text, const std::string& source, const std::vector<Override>& overrides) {
  // every output quotes the world (JSON, HTML, Python): a byte that is not UTF-8 is refused here
  if (const Utf8Error bad = find_invalid_utf8(text); bad.offset)
    throw WorldError(source, bad.line, bad.column, "",
                     "the file is not UTF-8 text (byte " + std::to_string(bad.offset) + "): save it as UTF-8");
  for (const Override& o : overrides)
    if (find_invalid_utf8(o.text()).offset) throw WorldError("--set " + o.key, o.key, "the value is not UTF-8 text");
  // a control character (NUL included) is no YAML text: the reader takes a NUL for another
  // encoding and decodes bytes that are not UTF-8
  if (const ControlCharacter bad = find_control_character(text); bad.offset)
    throw WorldError(source, bad.line, bad.column, "",
                     "the file holds a control character (byte " + std::to_string(bad.offset) + ", code " +
                         std::to_string(bad.code) + "): remove it");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw WorldError(source, e.mark.line + 1, e.mark.column + 1, "",
                     "the YAML nests " + std::to_string(e.depth()) + " levels deep, more than the reader takes");
  } catch (const YAML::Exception& e) {
    throw WorldError(source, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap())
    throw WorldError(source, 0, 0, "", "a world file must be a mapping of keys (name, time, robots, ...)");
  std::vector<std::pair<std::string, std::string>> replaced;
  for (const Override& o : overrides) replaced.emplace_back(apply_override(root, o), o.text());
  refuse_text_not_utf8(root, source);
  World world = read_world(YamlSource(source, replaced), root);
  for (const Override& o : overrides) world.sets.push_back(o.text());
  world.yaml = overrides.empty() ? text : effective_yaml(root, source, world.sets);
  world.sample_identity = sample_identity(root);
  return world;
}

}  // namespace

std::string read_world_text(const std::string& path) {
  if (std::error_code ec; std::filesystem::is_directory(path, ec))
    throw WorldError(path, 0, 0, "", "is a folder, not a world file");
  try {
    return read_text_file(path, kMaxWorldFileBytes, "the world file");
  } catch (const std::invalid_argument& e) {
    throw WorldError(path, 0, 0, "", e.what());
  }
}

World world_from_yaml(const std::string& yaml, const std::string& source, const std::vector<Override>& overrides) {
  return load(yaml, source, overrides);
}

World load_world(const std::string& path, const std::vector<Override>& overrides) {
  return load(read_world_text(path), path, overrides);
}

}  // namespace swarmbox
