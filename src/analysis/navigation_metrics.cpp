#include "swarmbox/analysis/navigation_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "swarmbox/control/potential.hpp"

namespace swarmbox {

StationaryPoint classify_stationary_point(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles,
                                          Vec2 p) {
  StationaryPoint point;
  point.position = p;
  point.distance_to_goal = norm(p - spec.goal);
  point.potential = potential(spec, obstacles, p);

  // H = ∂(∇U)/∂p by central differences, symmetrized
  const double h = 1e-5 * std::max(1.0, norm(p));
  const Vec2 dx =
      (potential_gradient(spec, obstacles, p + Vec2{h, 0}) - potential_gradient(spec, obstacles, p - Vec2{h, 0})) *
      (0.5 / h);
  const Vec2 dy =
      (potential_gradient(spec, obstacles, p + Vec2{0, h}) - potential_gradient(spec, obstacles, p - Vec2{0, h})) *
      (0.5 / h);
  const double a = dx.x, d = dy.y, b = 0.5 * (dx.y + dy.x);
  // eigenvalues of [[a, b], [b, d]]
  const double mean = 0.5 * (a + d), radius = std::hypot(0.5 * (a - d), b);
  point.hessian_eigenvalues[0] = mean - radius;
  point.hessian_eigenvalues[1] = mean + radius;

  const double scale = std::max({std::abs(a), std::abs(d), std::abs(b), 1e-12});
  const double lo = point.hessian_eigenvalues[0], hi = point.hessian_eigenvalues[1];
  const double tiny = 1e-6 * scale;
  if (lo > tiny)
    point.kind = "minimum";
  else if (hi < -tiny)
    point.kind = "maximum";
  else if (lo < -tiny && hi > tiny)
    point.kind = "saddle";
  return point;
}

bool NavigationOutcome::all_reached() const {
  return std::all_of(robots.begin(), robots.end(), [](const RobotNavigation& r) { return r.reached; });
}

bool NavigationOutcome::all_at_equilibrium() const {
  return std::all_of(robots.begin(), robots.end(), [](const RobotNavigation& r) { return r.at_equilibrium; });
}

std::optional<double> NavigationOutcome::time_all_reached() const {
  double latest = 0.0;
  for (const RobotNavigation& r : robots) {
    if (!r.time_reached) return std::nullopt;
    latest = std::max(latest, *r.time_reached);
  }
  return latest;
}

double NavigationOutcome::max_final_distance() const {
  double d = 0.0;
  for (const RobotNavigation& r : robots) d = std::max(d, r.final_distance);
  return d;
}

NavigationTracker::NavigationTracker(const World& world, const PotentialFieldSpec& spec)
    : world_(world), spec_(spec), time_reached_(world.robots.size()) {}

void NavigationTracker::observe(const State& state) {
  std::swap(previous_, current_);
  current_.resize(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) current_[i] = state.position(i);
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (time_reached_[i]) continue;
    if (norm(state.position(i) - spec_.goal) <= spec_.goal_tolerance) time_reached_[i] = state.time;
  }
}

NavigationOutcome NavigationTracker::finish(const State& s) const {
  NavigationOutcome outcome;
  for (std::size_t i = 0; i < s.size(); ++i) {
    RobotNavigation r;
    const Vec2 p = s.position(i);
    r.final_distance = norm(p - spec_.goal);
    r.reached = r.final_distance <= spec_.goal_tolerance;
    r.time_reached = time_reached_[i];
    r.final_gradient_norm = norm(potential_gradient(spec_, world_.obstacles, p));
    // the motion actually made, not the commanded one: a body held by a contact is at rest
    r.final_speed = previous_.size() == s.size() ? norm(p - previous_[i]) / world_.time.dt : std::abs(s.speed[i]);
    const bool at_rest = r.final_speed < kEquilibriumTolerance;
    r.at_equilibrium = at_rest && r.final_gradient_norm < kEquilibriumTolerance;
    r.blocked = at_rest && !r.at_equilibrium;
    if (r.at_equilibrium) r.rest_point = classify_stationary_point(spec_, world_.obstacles, p);
    outcome.robots.push_back(r);
  }
  return outcome;
}

}  // namespace swarmbox
