#include "swarmbox/outputs/world_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "../world_files/controller_params_impl.hpp"
#include "swarmbox/control/flocking.hpp"

namespace swarmbox {
namespace {

Json point(Vec2 p) {
  return Json::array({p.x, p.y});
}

// ∞ is not JSON: an unbounded value is null
Json bounded(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json repulsive_json(const RepulsiveSpec& r) {
  if (r.kind == RepulsiveKind::power) return Json{{"kind", "power"}, {"n", r.n}};
  return Json{{"kind", "khatib"}, {"influence", bounded(r.influence)}};
}

struct ControllerJson {
  Json operator()(const PotentialFieldSpec& s) const {
    return Json{{"type", "potential_field"},
                {"goal", point(s.goal)},
                {"alpha", s.alpha},
                {"beta", s.beta},
                {"attractive", s.attractive == AttractiveKind::quadratic ? "quadratic" : "conic"},
                {"repulsive", repulsive_json(s.repulsive)},
                {"k1", s.k1},
                {"k2", s.k2},
                {"vmax", bounded(s.vmax)},
                {"goal_tolerance", s.goal_tolerance}};
  }
  Json operator()(const ConsensusSpec& s) const {
    Json j{{"type", "consensus"},
           {"form", s.form == ConsensusSpec::Form::sum ? "sum" : "laplacian"},
           {"gain", s.gain},
           {"tolerance", s.tolerance}};
    if (s.repulsion.beta > 0.0) {
      Json r = repulsive_json(s.repulsion.potential);
      r["beta"] = s.repulsion.beta;
      j["repulsion"] = r;
    }
    return j;
  }
  Json operator()(const FlockingSpec& s) const {
    if (s.law == FlockingSpec::Law::olfati_saber) return olfati_saber(s);
    Json j{{"type", "flocking"},
           {"alpha", s.alpha},
           {"beta", s.beta},
           {"gamma", s.gamma},
           {"separation", repulsive_json(s.separation)},
           {"tolerance", s.tolerance}};
    if (s.avoid) {
      Json a = repulsive_json(s.avoid->potential);
      a["beta"] = s.avoid->beta;
      j["avoid"] = a;
    }
    if (s.goal)
      j["goal"] = Json{{"position", point(s.goal->position)},
                       {"gain", s.goal->gain},
                       {"damping", goal_damping(*s.goal)},
                       {"tolerance", s.goal->tolerance}};
    if (s.reference)
      j["reference"] = Json{{"type", "circle"},
                            {"radius", s.reference->radius},
                            {"omega", s.reference->omega},
                            {"gain", s.reference->gain}};
    return j;
  }
  Json olfati_saber(const FlockingSpec& s) const {
    const OlfatiSaberSpec& o = s.olfati;
    Json j{{"type", "flocking"},
           {"law", "olfati_saber"},
           {"d", o.d},
           {"r", o.r},
           {"epsilon", o.epsilon},
           {"a", o.a},
           {"b", o.b},
           {"h_alpha", o.h_alpha},
           {"h_beta", o.h_beta},
           {"d_obstacle", o.d_obstacle},
           {"r_obstacle", o.r_obstacle},
           {"c1_alpha", o.c1_alpha},
           {"c2_alpha", o.c2_alpha},
           {"c1_beta", o.c1_beta},
           {"c2_beta", o.c2_beta},
           {"c1_gamma", o.c1_gamma},
           {"c2_gamma", o.c2_gamma},
           {"tolerance", s.tolerance}};
    if (s.goal) j["goal"] = Json{{"position", point(s.goal->position)}, {"tolerance", s.goal->tolerance}};
    if (s.reference)
      j["reference"] = Json{{"type", "circle"}, {"radius", s.reference->radius}, {"omega", s.reference->omega}};
    return j;
  }
  Json operator()(const CustomControllerSpec& s) const { return params_json(s.params); }
  Json operator()(const NoController&) const { return Json{{"type", "none"}}; }
  Json operator()(const FormationSpec& s) const {
    // the distances as the world gives them: one number when every pair shares it, else the matrix
    const std::size_t n = static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(s.distances.size()))));
    Json distances = s.distances.empty() ? Json(nullptr) : Json(s.distances.front());
    if (std::any_of(s.distances.begin(), s.distances.end(), [&](double v) { return v != s.distances.front(); })) {
      distances = Json::array();
      for (std::size_t i = 0; i < n; ++i)
        distances.push_back(std::vector<double>(s.distances.begin() + static_cast<std::ptrdiff_t>(i * n),
                                                s.distances.begin() + static_cast<std::ptrdiff_t>((i + 1) * n)));
    }
    return Json{{"type", "formation"},
                {"distances", distances},
                {"gain", s.gain},
                {"speed_limit", std::isfinite(s.speed_limit) ? Json(s.speed_limit) : Json("none")},
                {"tolerance", s.tolerance}};
  }
  Json operator()(const GoToPoseSpec& s) const {
    Json poses = Json::array();
    for (std::size_t i = 0; i < s.positions.size(); ++i)
      poses.push_back(Json::array({s.positions[i].x, s.positions[i].y, s.headings[i]}));
    Json j{{"type", "go_to_pose"}, {"law", s.law == GoToPoseSpec::Law::clf ? "clf" : "hybrid"}, {"poses", poses}};
    if (s.law == GoToPoseSpec::Law::clf) {
      j["approach_angle_gain"] = s.approach_angle_gain;
      j["desired_angle_gain"] = s.desired_angle_gain;
      j["rotation_error_gain"] = s.rotation_error_gain;
      j["wheel_speed_limit"] = std::isfinite(s.wheel_speed_limit) ? Json(s.wheel_speed_limit) : Json("none");
    } else {
      j["linear_velocity_gain"] = s.linear_velocity_gain;
      j["angular_velocity_limit"] = s.angular_velocity_limit;
      j["velocity_magnitude_limit"] = s.velocity_magnitude_limit;
      j["position_error"] = s.position_error;
      j["position_epsilon"] = s.position_epsilon;
      j["rotation_error"] = s.rotation_error;
    }
    j["tolerance"] = s.tolerance;
    j["heading_tolerance"] = s.heading_tolerance;
    return j;
  }
  Json operator()(const GoToGoalSpec& s) const {
    Json goals = Json::array();
    for (Vec2 g : s.goals) goals.push_back(point(g));
    return Json{{"type", "go_to_goal"},
                {"goals", goals},
                {"gain", s.gain},
                {"turn_gain", s.turn_gain},
                {"speed_limit", std::isfinite(s.speed_limit) ? Json(s.speed_limit) : Json("none")},
                {"tolerance", s.tolerance}};
  }
};

}  // namespace

Json controller_json(const ControllerSpec& spec) {
  return std::visit(ControllerJson{}, spec);
}

namespace {

Json ideal_network_json(const NetworkSpec& network) {
  switch (network.type) {
    case NetworkSpec::Type::complete:
      return Json{{"type", "complete"}};
    case NetworkSpec::Type::graph:
      return Json{{"type", "graph"}, {"directed", network.directed}};
    case NetworkSpec::Type::radius:
      return Json{{"type", "radius"}, {"rho", network.rho}};
  }
  return nullptr;
}

}  // namespace

Json network_json(const std::optional<NetworkSpec>& network) {
  if (!network) return nullptr;
  Json j = ideal_network_json(*network);
  if (network->dropout > 0.0) j["dropout"] = network->dropout;  // only then: ideal networks' bytes are unchanged
  if (network->delay > 0) j["delay"] = network->delay;
  return j;
}

}  // namespace swarmbox
