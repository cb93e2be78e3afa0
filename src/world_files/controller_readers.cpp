#include "controller_readers.hpp"

#include <cmath>

#include "initial_conditions.hpp"

namespace swarmbox {

double read_gain(MapReader& m, const std::string& key, double fallback, bool allow_zero) {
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
  spec.tolerance = read_gain(m, "tolerance", spec.tolerance, false);
  return spec;
}

GoToGoalSpec read_go_to_goal(MapReader& m, std::size_t robot_count, std::uint64_t seed) {
  const YamlSource& src = m.source();
  GoToGoalSpec spec;
  const YAML::Node goal = m.optional("goal"), goals = m.optional("goals"), waypoints = m.optional("waypoints");
  if (goal.IsDefined() + goals.IsDefined() + waypoints.IsDefined() != 1)
    src.fail(m.node(), m.path(), "give one of `goal: [x, y]` (one for every robot), `goals:` (one per robot) or `waypoints:` (gone round in turn)");
  if (waypoints.IsDefined()) {
    if (!waypoints.IsSequence() || waypoints.size() == 0)
      src.fail(waypoints, m.path_of("waypoints"), "must be a list of points [[x, y], ...]");
    for (std::size_t k = 0; k < waypoints.size(); ++k)
      spec.waypoints.push_back(read_vec2(src, waypoints[k], index_path(m.path_of("waypoints"), k)));
    spec.goals.assign(robot_count, spec.waypoints.front());
  }
  if (goal.IsDefined()) spec.goals.assign(robot_count, read_vec2(src, goal, m.path_of("goal")));
  // goals drawn at random have a stream of their own, apart from every group's
  if (goals.IsDefined()) spec.goals = read_target_points(src, goals, m.path_of("goals"), robot_count, seed, 1u << 20);
  spec.gain = read_gain(m, "gain", spec.gain, false);
  spec.turn_gain = read_gain(m, "turn_gain", spec.turn_gain, false);
  if (const YAML::Node limit = m.optional("speed_limit"); limit.IsDefined()) {
    spec.speed_limit = read_finite(src, limit, m.path_of("speed_limit"), true);
    if (!(spec.speed_limit > 0.0)) src.fail(limit, m.path_of("speed_limit"), "must be > 0, got " + limit.Scalar());
  }
  spec.tolerance = read_gain(m, "tolerance", spec.tolerance, false);
  return spec;
}

GoToPoseSpec read_go_to_pose(MapReader& m, std::size_t robot_count) {
  const YamlSource& src = m.source();
  GoToPoseSpec spec;
  const YAML::Node poses = m.required("poses");
  if (!poses.IsSequence() || poses.size() != robot_count)
    src.fail(poses, m.path_of("poses"),
             "must list one pose [x, y, θ] per robot (" + std::to_string(robot_count) + "), got " +
                 (poses.IsSequence() ? std::to_string(poses.size()) + " entries" : describe(poses)));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string path = index_path(m.path_of("poses"), i);
    if (!poses[i].IsSequence() || poses[i].size() != 3) src.fail(poses[i], path, "must be a pose [x, y, θ]");
    spec.positions.push_back({read_finite(src, poses[i][0], index_path(path, 0)), read_finite(src, poses[i][1], index_path(path, 1))});
    spec.headings.push_back(read_finite(src, poses[i][2], index_path(path, 2)));
  }
  if (const YAML::Node law = m.optional("law"); law.IsDefined())
    spec.law = read_choice(src, law, m.path_of("law"), {"clf", "hybrid"}) == "clf" ? GoToPoseSpec::Law::clf
                                                                                   : GoToPoseSpec::Law::hybrid;
  const bool clf = spec.law == GoToPoseSpec::Law::clf;
  const auto only = [&](const char* key, bool allowed, double& value, bool allow_zero) {
    if (!allowed) {
      m.forbid(key, std::string("'") + key + "' belongs to the " + (clf ? "hybrid" : "clf") + " law (law: " +
                        (clf ? "clf" : "hybrid") + ")");
      return;
    }
    value = read_gain(m, key, value, allow_zero);
  };
  only("approach_angle_gain", clf, spec.approach_angle_gain, false);
  only("desired_angle_gain", clf, spec.desired_angle_gain, false);
  only("rotation_error_gain", clf, spec.rotation_error_gain, true);
  if (const YAML::Node w = m.optional("wheel_speed_limit"); w.IsDefined()) {
    if (!clf) m.forbid("wheel_speed_limit", "'wheel_speed_limit' belongs to the clf law (law: hybrid)");
    spec.wheel_speed_limit = read_finite(src, w, m.path_of("wheel_speed_limit"), true);
    if (!(spec.wheel_speed_limit > 0.0)) src.fail(w, m.path_of("wheel_speed_limit"), "must be > 0, got " + w.Scalar());
  }
  only("linear_velocity_gain", !clf, spec.linear_velocity_gain, false);
  only("angular_velocity_limit", !clf, spec.angular_velocity_limit, false);
  only("velocity_magnitude_limit", !clf, spec.velocity_magnitude_limit, false);
  only("position_error", !clf, spec.position_error, false);
  only("position_epsilon", !clf, spec.position_epsilon, true);
  only("rotation_error", !clf, spec.rotation_error, false);
  spec.tolerance = read_gain(m, "tolerance", spec.tolerance, false);
  spec.heading_tolerance = read_gain(m, "heading_tolerance", spec.heading_tolerance, false);
  return spec;
}

std::vector<double> read_formation_distances(const YamlSource& src, const YAML::Node& distances,
                                             const std::string& path, std::size_t n) {
  std::vector<double> out;
  if (distances.IsScalar()) {
    const double d = read_finite(src, distances, path);
    if (d < 0.0) src.fail(distances, path, "must be ≥ 0 [m], got " + distances.Scalar());
    out.assign(n * n, d);
  } else {
    if (!distances.IsSequence() || distances.size() != n)
      src.fail(distances, path, "must be one distance for every pair, or an N×N matrix (N = " + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i) {
      const std::string row = index_path(path, i);
      if (!distances[i].IsSequence() || distances[i].size() != n)
        src.fail(distances[i], row, "must be a row of " + std::to_string(n) + " distances");
      for (std::size_t j = 0; j < n; ++j) {
        const double d = read_finite(src, distances[i][j], index_path(row, j));
        if (d < 0.0) src.fail(distances[i][j], index_path(row, j), "must be ≥ 0 [m]");
        out.push_back(d);
      }
    }
  }
  return out;
}

FormationSpec read_formation(MapReader& m, std::size_t n) {
  FormationSpec spec;
  spec.distances = read_formation_distances(m.source(), m.required("distances"), m.path_of("distances"), n);
  const YamlSource& src = m.source();
  spec.gain = read_gain(m, "gain", spec.gain, false);
  if (const YAML::Node limit = m.optional("speed_limit"); limit.IsDefined()) {
    spec.speed_limit = read_finite(src, limit, m.path_of("speed_limit"), true);
    if (!(spec.speed_limit > 0.0)) src.fail(limit, m.path_of("speed_limit"), "must be > 0, got " + limit.Scalar());
  }
  spec.tolerance = read_gain(m, "tolerance", spec.tolerance, false);
  return spec;
}

}  // namespace swarmbox
