#include "swarmbox/analysis/flocking_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "swarmbox/analysis/contact_evidence.hpp"
#include "swarmbox/control/flocking.hpp"

namespace swarmbox {
namespace {

constexpr std::int64_t kMaxSamples = 20'000;

Vec2 mean_velocity(const State& s) {
  Vec2 v;
  for (std::size_t i = 0; i < s.size(); ++i) v += s.velocity(i);
  return (1.0 / static_cast<double>(s.size())) * v;
}

Vec2 mean_position(const State& s) {
  Vec2 p;
  for (std::size_t i = 0; i < s.size(); ++i) p += s.position(i);
  return (1.0 / static_cast<double>(s.size())) * p;
}

double velocity_disagreement(const State& s) {
  const Vec2 m = mean_velocity(s);
  // the largest squared distance, one square root: the same number (√ is monotone and rounded)
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) worst = std::max(worst, squared_norm(s.velocity(i) - m));
  return std::sqrt(worst);
}

// connected components of the network (complete: one)
int components(const Network& net, std::size_t n, std::vector<std::uint32_t>& parent) {
  if (net.complete() || n == 0) return n == 0 ? 0 : 1;
  if (const auto walked = net.walked_components()) return *walked;  // counted as the law walked the pairs
  return connected_components(net.rows(), n, parent);  // hearing is mutual here
}

// The mean velocity obeys v̄(k+1) = (1 − a) v̄ + a v_ref(k), a = k·dt (every other term cancels in
// the sum); against v_ref ∝ e^{iωk dt} its steady state is H v_ref with H = a / (e^{iω dt} − 1 + a),
// the discrete form of k / (k + iω).
std::complex<double> lag(const CircleReference& c, double dt) {
  const double a = c.gain * dt;
  return a / (std::exp(std::complex<double>(0, c.omega * dt)) - 1.0 + a);
}

}  // namespace

std::int64_t FlockingTracker::stride_for(std::int64_t steps) {
  return std::max<std::int64_t>(1, steps / kMaxSamples);
}

FlockingTracker::FlockingTracker(const World& world, const FlockingSpec& spec)
    : world_(world), spec_(spec), stride_(stride_for(world.time.steps)) {
  for (const Robot& r : world.robots) max_radius_ = std::max(max_radius_, r.radius);
  outcome_.contact_distance = 2.0 * max_radius_;
  outcome_.tolerance = spec.tolerance;
  outcome_.law_separates = spec.law == FlockingSpec::Law::olfati_saber || spec.gamma > 0.0;
  const State s0 = initial_state(world);
  outcome_.initial_mean_velocity = mean_velocity(s0);
  outcome_.initial_velocity_disagreement = velocity_disagreement(s0);
  // symmetric hearing and nothing from outside the flock (reference, goal, obstacles): Σ_i u_i = 0,
  // so v̄ never changes
  const bool symmetric = world.network && !world.network->directed;
  const bool obstacles_act = !world.obstacles.empty() && (spec.avoid || spec.law == FlockingSpec::Law::olfati_saber);
  const bool external = spec.reference || spec.goal || obstacles_act;
  if (symmetric && !external) outcome_.predicted_velocity = outcome_.initial_mean_velocity;
  if (spec.goal) outcome_.goal_tolerance = spec.goal->tolerance;
  if (spec.law == FlockingSpec::Law::olfati_saber) {
    outcome_.lattice.emplace();
    outcome_.lattice->d = spec.olfati.d;
    outcome_.lattice->r = spec.olfati.r;
  }
  if (spec.reference) {
    // the path of p̄ under p̄(k+1) = p̄ + dt v̄ with v̄ = H v_ref: radius dt |H| Rω / |e^{iωdt} − 1|
    const CircleReference& c = *spec.reference;
    const double dt = world.time.dt;
    outcome_.predicted_path_radius = dt * std::abs(lag(c, dt)) * c.radius * std::abs(c.omega) /
                                     std::abs(std::exp(std::complex<double>(0, c.omega * dt)) - 1.0);
  }
}

void FlockingTracker::observe(const State& s, const Network& net, double robot_clearance,
                              std::int64_t obstacle_contacts) {
  const double d = velocity_disagreement(s);
  // aligned from when it stayed aligned: the first crossing of a flock that spreads again is not it
  if (d >= spec_.tolerance)
    outcome_.time_aligned.reset();
  else if (!outcome_.time_aligned)
    outcome_.time_aligned = s.time;
  const int pieces = components(net, s.size(), parent_);
  outcome_.max_components = std::max(outcome_.max_components, pieces);
  outcome_.final_components = pieces;
  if (s.step == 0) outcome_.initial_components = pieces;
  if (pieces > outcome_.initial_components && !outcome_.fragmented_at) outcome_.fragmented_at = s.time;
  if (s.step == world_.time.steps && pieces > 1) {
    outcome_.fragments.clear();
    for (std::vector<int>& members : component_groups(net.neighbors(), s.size(), parent_)) {
      FlockFragment piece;
      for (int i : members) {
        piece.centroid += s.position(static_cast<std::size_t>(i));
        piece.mean_velocity += s.velocity(static_cast<std::size_t>(i));
      }
      const double k = 1.0 / static_cast<double>(members.size());
      piece.centroid = k * piece.centroid;
      piece.mean_velocity = k * piece.mean_velocity;
      for (int i : members)
        piece.velocity_spread =
            std::max(piece.velocity_spread, norm(s.velocity(static_cast<std::size_t>(i)) - piece.mean_velocity));
      piece.robots = std::move(members);
      outcome_.fragments.push_back(std::move(piece));
    }
  }
  if (std::isfinite(robot_clearance)) {
    outcome_.min_clearance = std::min(outcome_.min_clearance, robot_clearance);
    // equal radii in the lab's worlds; with mixed radii this is a lower bound on the centre distance
    outcome_.min_separation = std::min(outcome_.min_separation, robot_clearance + 2.0 * max_radius_);
  }
  const double separation = std::isfinite(robot_clearance) ? robot_clearance + 2.0 * max_radius_ : INFINITY;
  outcome_.min_separation_final = separation;
  if (s.step >= last_quarter_start(world_.time.steps))
    outcome_.min_separation_last_quarter = std::min(outcome_.min_separation_last_quarter, separation);
  if (!at_contact_distance(robot_clearance, max_radius_))
    touching_since_.reset();
  else if (!touching_since_)
    touching_since_ = s.time;
  if (spec_.goal && !outcome_.time_at_goal && norm(mean_position(s) - spec_.goal->position) <= spec_.goal->tolerance)
    outcome_.time_at_goal = s.time;
  if (spec_.reference && spec_.reference->omega != 0.0) {
    // keep the centroid over the last full turn of the reference
    const double period = 2.0 * std::numbers::pi / std::abs(spec_.reference->omega);
    if (world_.time.duration - s.time <= period) centroid_path_.push_back(mean_position(s));
  }
  const bool sample = s.step % stride_ == 0 || s.step == world_.time.steps;
  if (LatticeOutcome* l = outcome_.lattice ? &*outcome_.lattice : nullptr) {
    // the α-net: the world's radius network when its ρ is r, otherwise a search of its own
    const bool same = net.spec().type == NetworkSpec::Type::radius && net.spec().rho == spec_.olfati.r;
    if (!same) alpha_search_.find(s.x, s.y, spec_.olfati.r, alpha_net_, false);
    const LatticeMeasures m = measure_lattice(s, same ? net.neighbors() : alpha_net_, spec_.olfati.d, parent_);
    if (s.step == 0) l->initial = m;
    l->final = m;
    l->min_connectivity = std::min(l->min_connectivity, m.relative_connectivity);
    if (sample) {
      l->times.push_back(s.time);
      l->deviation_energy.push_back(m.deviation_energy);
      l->connectivity.push_back(m.relative_connectivity);
      l->velocity_mismatch.push_back(m.velocity_mismatch);
      l->obstacle_contacts.push_back(static_cast<double>(obstacle_contacts));
    }
  }
  if (sample) {
    outcome_.times.push_back(s.time);
    outcome_.velocity_disagreement.push_back(d);
    outcome_.components.push_back(pieces);
    outcome_.separation.push_back(std::isfinite(robot_clearance) ? robot_clearance + 2.0 * max_radius_ : NAN);
  }
}

FlockingOutcome FlockingTracker::finish(const State& s) const {
  FlockingOutcome o = outcome_;
  // packed by contact: touching through the whole last quarter (its first step included)
  const double quarter_start = world_.time.dt * static_cast<double>(last_quarter_start(world_.time.steps));
  if (touching_since_ && *touching_since_ <= quarter_start) o.packed_since = touching_since_;
  o.final_mean_velocity = mean_velocity(s);
  o.final_velocity_disagreement = velocity_disagreement(s);
  if (o.predicted_velocity) o.velocity_error = norm(o.final_mean_velocity - *o.predicted_velocity);
  const Vec2 c = mean_position(s);
  for (std::size_t i = 0; i < s.size(); ++i) o.cohesion_radius = std::max(o.cohesion_radius, norm(s.position(i) - c));
  if (spec_.goal) o.goal_distance = norm(c - spec_.goal->position);
  if (spec_.reference) {
    const Vec2 ref = circle_reference_velocity(*spec_.reference, s.time);
    o.tracking_error = norm(o.final_mean_velocity - ref);
    // H v_ref with v_ref as the complex number ref.x + i ref.y
    const std::complex<double> lagged = lag(*spec_.reference, world_.time.dt) * std::complex<double>(ref.x, ref.y);
    o.steady_state_error = norm(o.final_mean_velocity - Vec2{lagged.real(), lagged.imag()});
    if (centroid_path_.size() > 2) {
      Vec2 centre;
      for (Vec2 p : centroid_path_) centre += p;
      centre = (1.0 / static_cast<double>(centroid_path_.size())) * centre;
      double radius = 0.0;
      for (Vec2 p : centroid_path_) radius += norm(p - centre);
      o.centroid_path_radius = radius / static_cast<double>(centroid_path_.size());
    }
  }
  return o;
}

}  // namespace swarmbox
