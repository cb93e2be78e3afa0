#include "swarmbox/io/world_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "controller_params_impl.hpp"
#include "initial_conditions.hpp"
#include "network_reader.hpp"
#include "override.hpp"
#include "suggest.hpp"
#include "swarmbox/controller.hpp"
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

// ---- controllers -------------------------------------------------------------------------------

double read_gain(MapReader& m, const std::string& key, double fallback, bool allow_zero = true) {
  const YAML::Node node = m.optional(key);
  if (!node.IsDefined()) return fallback;
  const double value = read_finite(m.source(), node, m.path_of(key));
  if (value < 0.0 || (!allow_zero && value == 0.0))
    m.source().fail(node, m.path_of(key),
                    std::string("must be ") + (allow_zero ? "≥ 0" : "> 0") + ", got " + node.Scalar());
  return value;
}

// kind, n and influence, read from a mapping that may hold other keys too
RepulsiveSpec read_repulsive_fields(MapReader& m) {
  const YamlSource& src = m.source();
  RepulsiveSpec spec;
  const YAML::Node kind = m.optional("kind");
  if (kind.IsDefined())
    spec.kind = read_choice(src, kind, m.path_of("kind"), {"power", "khatib"}) == "power" ? RepulsiveKind::power
                                                                                          : RepulsiveKind::khatib;
  if (spec.kind == RepulsiveKind::power) {
    spec.n = read_gain(m, "n", 1.0, false);
    m.forbid("influence", "only the khatib repulsion has an influence distance (kind is power)");
  } else {
    const YAML::Node influence = m.required("influence");
    spec.influence = read_finite(src, influence, m.path_of("influence"), true);
    if (spec.influence <= 0.0) src.fail(influence, m.path_of("influence"), "must be > 0, got " + influence.Scalar());
    m.forbid("n", "only the power repulsion has an exponent n (kind is khatib)");
  }
  return spec;
}

RepulsiveSpec read_repulsive(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  if (!node.IsDefined()) return {};
  MapReader m(src, node, path);
  const RepulsiveSpec spec = read_repulsive_fields(m);
  m.finish();
  return spec;
}

PotentialFieldSpec read_potential_field(MapReader& m) {
  const YamlSource& src = m.source();
  PotentialFieldSpec spec;
  spec.goal = read_vec2(src, m.required("goal"), m.path_of("goal"));
  spec.alpha = read_gain(m, "alpha", 1.0);
  spec.beta = read_gain(m, "beta", 1.0);
  const YAML::Node attractive = m.optional("attractive");
  if (attractive.IsDefined())
    spec.attractive = read_choice(src, attractive, m.path_of("attractive"), {"quadratic", "conic"}) == "quadratic"
                          ? AttractiveKind::quadratic
                          : AttractiveKind::conic;
  spec.repulsive = read_repulsive(src, m.optional("repulsive"), m.path_of("repulsive"));
  spec.k1 = read_gain(m, "k1", 1.0);
  spec.k2 = read_gain(m, "k2", 10.0);
  const YAML::Node vmax = m.optional("vmax");
  if (vmax.IsDefined()) {
    spec.vmax = read_finite(src, vmax, m.path_of("vmax"), true);
    if (spec.vmax <= 0.0) src.fail(vmax, m.path_of("vmax"), "must be > 0, got " + vmax.Scalar());
  }
  spec.goal_tolerance = read_gain(m, "goal_tolerance", 0.2);
  return spec;
}

ConsensusSpec read_consensus(MapReader& m) {
  const YamlSource& src = m.source();
  ConsensusSpec spec;
  const YAML::Node form = m.optional("form");
  if (form.IsDefined())
    spec.form = read_choice(src, form, m.path_of("form"), {"sum", "laplacian"}) == "sum"
                    ? ConsensusSpec::Form::sum
                    : ConsensusSpec::Form::laplacian;
  spec.gain = read_gain(m, "gain", 1.0);
  const YAML::Node repulsion = m.optional("repulsion");
  if (repulsion.IsDefined()) {
    // {beta, kind, n, influence}: the navigation's repulsive family, between robots
    MapReader r(src, repulsion, m.path_of("repulsion"));
    spec.repulsion.beta = read_gain(r, "beta", 1.0);
    spec.repulsion.potential = read_repulsive_fields(r);
    r.finish();
  }
  const YAML::Node tolerance = m.optional("tolerance");
  if (tolerance.IsDefined()) {
    spec.tolerance = read_finite(src, tolerance, m.path_of("tolerance"));
    if (spec.tolerance <= 0.0) src.fail(tolerance, m.path_of("tolerance"), "must be > 0, got " + tolerance.Scalar());
  }
  return spec;
}

FlockingSpec read_flocking(MapReader& m) {
  const YamlSource& src = m.source();
  FlockingSpec spec;
  spec.alpha = read_gain(m, "alpha", 1.0);
  spec.beta = read_gain(m, "beta", 0.0);
  spec.gamma = read_gain(m, "gamma", 0.0);
  spec.separation = read_repulsive(src, m.optional("separation"), m.path_of("separation"));
  const YAML::Node reference = m.optional("reference");
  if (reference.IsDefined()) {
    MapReader r(src, reference, m.path_of("reference"));
    read_choice(src, r.required("type"), r.path_of("type"), {"circle"});
    CircleReference c;
    const YAML::Node radius = r.required("radius");
    c.radius = read_finite(src, radius, r.path_of("radius"));
    if (c.radius <= 0.0) src.fail(radius, r.path_of("radius"), "must be > 0, got " + radius.Scalar());
    c.omega = read_finite(src, r.required("omega"), r.path_of("omega"));
    c.gain = read_gain(r, "gain", 1.0);
    r.finish();
    spec.reference = c;
  }
  const YAML::Node tolerance = m.optional("tolerance");
  if (tolerance.IsDefined()) {
    spec.tolerance = read_finite(src, tolerance, m.path_of("tolerance"));
    if (spec.tolerance <= 0.0) src.fail(tolerance, m.path_of("tolerance"), "must be > 0, got " + tolerance.Scalar());
  }
  const YAML::Node avoid = m.optional("avoid");
  if (avoid.IsDefined() && !avoid.IsNull()) {  // null: no avoidance, for --set controller.avoid=null
    // {beta, kind, n, influence}: the navigation's repulsive family, from the obstacles' perimeters
    MapReader a(src, avoid, m.path_of("avoid"));
    ObstacleAvoidanceSpec spec_avoid;
    spec_avoid.beta = read_gain(a, "beta", 1.0, false);
    spec_avoid.potential = read_repulsive_fields(a);
    a.finish();
    spec.avoid = spec_avoid;
  }
  const YAML::Node goal = m.optional("goal");
  if (goal.IsDefined()) {
    MapReader g(src, goal, m.path_of("goal"));
    GoalFeedback feedback;
    feedback.position = read_vec2(src, g.required("position"), g.path_of("position"));
    feedback.gain = read_gain(g, "gain", 1.0, false);
    feedback.damping = read_gain(g, "damping", 2.0 * std::sqrt(feedback.gain));
    feedback.tolerance = read_gain(g, "tolerance", 2.0, false);
    g.finish();
    spec.goal = feedback;
  }
  return spec;
}

// A registered controller: its factory runs once here, so a bad key fails at load time with its
// line, like any other world error.
CustomControllerSpec read_custom_controller(const YamlSource& src, const YAML::Node& node, const std::string& type,
                                            ControllerFactory factory) {
  CustomControllerSpec spec{type, controller_params(src, node, "controller", type), std::move(factory)};
  std::unique_ptr<Controller> probe;
  try {
    probe = spec.factory(spec.params);
  } catch (const WorldError&) {
    throw;
  } catch (const std::exception& e) {
    src.fail(node, "controller", "the '" + type + "' controller refused its keys: " + e.what());
  }
  if (!probe) src.fail(node, "controller", "the '" + type + "' controller's factory returned no controller");
  spec.params.finish();
  return spec;
}

ControllerSpec read_controller(const YamlSource& src, const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return NoController{};
  MapReader m(src, node, "controller");
  const YAML::Node type_node = m.required("type");
  const std::string type = read_string(src, type_node, "controller.type");
  const std::vector<std::string> builtin = {"potential_field", "consensus", "flocking", "none"};
  if (std::find(builtin.begin(), builtin.end(), type) == builtin.end()) {
    if (ControllerFactory factory = find_controller(type))
      return read_custom_controller(src, node, type, std::move(factory));
    const std::vector<std::string> registered = registered_controllers();
    std::vector<std::string> known = builtin;
    known.insert(known.end(), registered.begin(), registered.end());
    const std::string guess = nearest_word(type, known);
    src.fail(type_node, "controller.type",
             "unknown controller type '" + type + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                 "; built in: " + join(builtin, " | ") +
                 "; registered: " + (registered.empty() ? "none" : join(registered, " | ")) +
                 ". A controller of your own must be registered before the world loads (register_controller, "
                 "or swarmbox --plugin LIBRARY)");
  }
  ControllerSpec spec;
  if (type == "potential_field")
    spec = read_potential_field(m);
  else if (type == "consensus")
    spec = read_consensus(m);
  else if (type == "flocking")
    spec = read_flocking(m);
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

std::optional<SweepSpec> read_sweep(const YamlSource& src, const YAML::Node& node) {
  if (!node.IsDefined()) return std::nullopt;
  MapReader m(src, node, "sweep");
  SweepSpec sweep;
  sweep.key = read_string(src, m.required("key"), "sweep.key");
  const YAML::Node values = m.required("values");
  if (!values.IsSequence() || values.size() == 0)
    src.fail(values, "sweep.values", "must be a non-empty list of values");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!values[i].IsScalar())
      src.fail(values[i], index_path("sweep.values", i), "must be a single value, got " + describe(values[i]));
    sweep.values.push_back(values[i].Scalar());
  }
  m.finish();
  return sweep;
}

// ---- whole-world checks ------------------------------------------------------------------------

bool is_builtin(const ControllerSpec& spec) {
  return std::holds_alternative<PotentialFieldSpec>(spec) || std::holds_alternative<ConsensusSpec>(spec) ||
         std::holds_alternative<FlockingSpec>(spec);
}

// The built-in laws each drive particular models; user controllers and none take any.
void check_models(const YamlSource& src, const YAML::Node& robots, const World& world) {
  if (!is_builtin(world.controller)) return;
  const bool consensus = std::holds_alternative<ConsensusSpec>(world.controller);
  const bool flocking = std::holds_alternative<FlockingSpec>(world.controller);
  for (const Robot& r : world.robots) {
    const bool fits = consensus  ? r.model == Model::single_integrator
                      : flocking ? r.model == Model::double_integrator
                                 : r.model != Model::double_integrator;
    if (fits) continue;
    const std::string path = index_path("robots", static_cast<std::size_t>(r.group));
    const std::string got = to_string(r.model);
    src.fail(robots[r.group]["model"], child_path(path, "model"),
             consensus  ? "the consensus controller drives single_integrator robots, not " + got
             : flocking ? "the flocking controller drives double_integrator robots, not " + got
                        : "the potential_field controller drives single_integrator and unicycle robots, not " + got);
  }
}

void check_network(const YamlSource& src, const YAML::Node& root, const World& world) {
  if (!is_builtin(world.controller)) return;  // a user's law may listen to a network, or not
  const bool needs = !std::holds_alternative<PotentialFieldSpec>(world.controller);
  if (needs && !world.network)
    src.fail(root, "network", "this controller needs a network (type: complete, graph or radius)");
  if (!needs && world.network)
    src.fail(root["network"], "network", "the potential_field controller does not use a network: remove it");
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
  const YAML::Node robots = m.required("robots");
  world.robots = read_robot_groups(src, robots, world.seed);
  world.controller = read_controller(src, m.optional("controller"));
  const YAML::Node network = m.optional("network");
  if (network.IsDefined()) world.network = read_network(src, network, world.robots.size());
  world.view = read_view(src, m.optional("view"));
  world.sweep = read_sweep(src, m.optional("sweep"));
  m.finish();

  check_models(src, robots, world);
  check_network(src, root, world);
  check_starts_outside_obstacles(src, robots, world);
  return world;
}

World load(const std::string& text, const std::string& source, const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw WorldError(source, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap())
    throw WorldError(source, 0, 0, "", "a world file must be a mapping of keys (name, time, robots, ...)");
  std::vector<std::pair<std::string, std::string>> replaced;
  for (const Override& o : overrides) replaced.emplace_back(apply_override(root, o), o.text());
  return read_world(YamlSource(source, std::move(replaced)), root);
}

}  // namespace

World world_from_yaml(const std::string& yaml, const std::string& source, const std::vector<Override>& overrides) {
  return load(yaml, source, overrides);
}

World load_world(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WorldError(path, 0, 0, "", "cannot open the world file");
  std::ostringstream text;
  text << in.rdbuf();
  return load(text.str(), path, overrides);
}

}  // namespace swarmbox
