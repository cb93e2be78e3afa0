#include "swarmbox/analysis/consensus_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "swarmbox/analysis/contact_evidence.hpp"
#include "swarmbox/analysis/lattice_metrics.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/union_find.hpp"

namespace swarmbox {
namespace {

// The undirected links of rows by robot id, as i·N + j with i < j, sorted
std::vector<std::uint64_t> links_of(const Neighbors& rows, std::size_t n) {
  std::vector<std::uint64_t> links;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t e = rows.begin[i]; e < rows.begin[i + 1]; ++e)
      if (rows.index[e] > i) links.push_back(std::uint64_t{i} * n + rows.index[e]);
  std::sort(links.begin(), links.end());
  return links;
}

Vec2 centroid(const State& s, const std::vector<int>& members) {
  Vec2 c;
  for (int i : members) c += s.position(static_cast<std::size_t>(i));
  return (1.0 / static_cast<double>(members.size())) * c;
}

std::vector<int> everyone(std::size_t n) {
  std::vector<int> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<int>(i);
  return all;
}

// at most this many samples of the decay are kept
constexpr std::int64_t kMaxSamples = 200'000;

}  // namespace

double disagreement(const State& s, const std::vector<std::vector<int>>& groups) {
  double worst = 0.0;
  for (const auto& members : groups) {
    const Vec2 c = centroid(s, members);
    for (int i : members) worst = std::max(worst, norm(s.position(static_cast<std::size_t>(i)) - c));
  }
  return worst;
}

std::int64_t ConsensusTracker::stride_for(std::int64_t steps) {
  return std::max<std::int64_t>(1, steps / kMaxSamples);
}

ConsensusTracker::ConsensusTracker(const World& world, const ConsensusSpec& spec)
    : world_(world), spec_(spec), stride_(stride_for(world.time.steps)), points_(world) {
  const State initial = initial_state(world);
  const State& s0 = points_.of(initial);
  outcome_.measured_ahead = points_.ahead();
  outcome_.tolerance = spec.tolerance;
  outcome_.graph = analyze_network(*world.network, s0);
  std::vector<Vec2> p(s0.size());
  for (std::size_t i = 0; i < s0.size(); ++i) p[i] = s0.position(i);
  outcome_.predicted = predict_consensus(outcome_.graph, p, spec.gain, world.time.dt);
  outcome_.repulsion = spec.repulsion.beta > 0.0;
  if (outcome_.repulsion)
    outcome_.predicted.explanation +=
        "; with repulsion the robots gather around that point at a spacing set by beta, "
        "without meeting";
  outcome_.initial_centroid = centroid(s0, everyone(s0.size()));
  outcome_.initial_disagreement = disagreement(s0, outcome_.predicted.groups);
  for (const Robot& r : world.robots) max_radius_ = std::max(max_radius_, r.radius);
  const NetworkSpec& net = *world.network;
  tracks_components_ = net.type == NetworkSpec::Type::radius && net.dropout == 0.0 && !net.directed;
  initial_components_ = static_cast<int>(outcome_.graph.components.size());
}


void ConsensusTracker::observe(const State& robots, double robot_clearance, const Network* network) {
  const State& s = points_.of(robots);
  const double d = disagreement(s, outcome_.predicted.groups);
  const bool sampled = s.step % stride_ == 0 || s.step == world_.time.steps;
  if (tracks_components_ && network && sampled) {
    const int pieces = network->walked_components() ? *network->walked_components()
                                                    : connected_components(network->rows(), s.size(), parent_);
    if (pieces > initial_components_ && !split_) split_ = NetworkSplit{s.time, pieces, {}, {}, {}};
    if (split_) split_->most_components = std::max(split_->most_components, pieces);
    // the links themselves, at the start and the end only (laying out rows at every step would
    // cost a big swarm its walk over the grid)
    if (s.step == 0) links_at_start_ = links_of(network->neighbors(), s.size());
    if (s.step == world_.time.steps) {
      const std::vector<std::uint64_t> end = links_of(network->neighbors(), s.size());
      if (end != links_at_start_) {
        std::vector<std::uint64_t> diff;
        std::set_difference(end.begin(), end.end(), links_at_start_.begin(), links_at_start_.end(),
                            std::back_inserter(diff));
        const std::size_t gained = diff.size();
        diff.clear();
        std::set_difference(links_at_start_.begin(), links_at_start_.end(), end.begin(), end.end(),
                            std::back_inserter(diff));
        changed_ = NetworkChange{links_at_start_.size(), end.size(), gained, diff.size()};
      }
    }
    if (split_ && s.step == world_.time.steps) {
      split_->groups = component_groups(network->neighbors(), s.size(), parent_);
      for (const auto& members : split_->groups) {
        const Vec2 c = centroid(s, members);
        double spread = 0.0;
        for (int i : members) spread = std::max(spread, norm(s.position(static_cast<std::size_t>(i)) - c));
        split_->points.push_back(c);
        split_->spreads.push_back(spread);
      }
    }
  }
  if (!at_contact_distance(robot_clearance, max_radius_))
    touching_since_.reset();
  else if (!touching_since_)
    touching_since_ = s.time;
  last_clearance_ = robot_clearance;
  // from when it stayed below tolerance to the end, not the first crossing
  if (d >= spec_.tolerance)
    outcome_.time_to_consensus.reset();
  else if (!outcome_.time_to_consensus)
    outcome_.time_to_consensus = s.time;
  if (sampled) {
    outcome_.times.push_back(s.time);
    outcome_.disagreement.push_back(d);
  }
}

std::optional<ContactBlock> ConsensusTracker::contact_block(const ConsensusOutcome& o) const {
  // evidence, not settings: the closest robots touch through the whole last quarter ...
  const double quarter_start = world_.time.dt * static_cast<double>(last_quarter_start(world_.time.steps));
  if (!touching_since_ || *touching_since_ > quarter_start || o.final_disagreement <= spec_.tolerance) return {};
  // ... while the disagreement stalls: over that quarter it fell by less than half the predicted factor
  const double rate = o.predicted.rate_discrete;
  if (!(rate > 0.0) || o.times.empty()) return {};
  std::size_t k = 0;
  while (k + 1 < o.times.size() && o.times[k] < quarter_start) ++k;
  const double measured_log_drop = std::log(o.disagreement[k] / o.final_disagreement);
  if (measured_log_drop >= 0.5 * rate * (o.times.back() - o.times[k])) return {};
  return ContactBlock{last_clearance_ + 2.0 * max_radius_, 2.0 * max_radius_, *touching_since_};
}

ConsensusOutcome ConsensusTracker::finish(const State& robots) const {
  const State& s = points_.of(robots);
  ConsensusOutcome o = outcome_;
  o.final_centroid = centroid(s, everyone(s.size()));
  o.final_disagreement = disagreement(s, o.predicted.groups);
  for (std::size_t g = 0; g < o.predicted.groups.size(); ++g) {
    o.final_points.push_back(centroid(s, o.predicted.groups[g]));
    if (g < o.predicted.points.size())
      for (int i : o.predicted.groups[g])  // the robots' distance, not their centroid's
        o.point_error = std::max(o.point_error, norm(s.position(static_cast<std::size_t>(i)) - o.predicted.points[g]));
  }
  if (split_ && !split_->groups.empty()) o.split = split_;
  o.network_changed = changed_;
  // no decay to fit without consensus, nor with repulsion (the robots settle apart by design)
  if (o.predicted.kind == ConsensusPrediction::Kind::none || spec_.repulsion.beta > 0.0) return o;
  o.blocked = contact_block(o);

  // the asymptotic rate: ln(disagreement) against t, fitted where the slowest mode dominates
  // (below 1% of the start) and above the floor of the arithmetic (double: 1e-10, Box2D's float: 1e-5)
  const double d0 = std::max(o.initial_disagreement, 1e-300);
  const double floor = (world_.physics == Physics::box2d ? 1e-5 : 1e-10) * d0;
  std::vector<std::size_t> window;
  for (double top : {1e-2 * d0, 0.5 * d0}) {
    window.clear();
    for (std::size_t k = 0; k < o.times.size(); ++k)
      if (o.disagreement[k] <= top && o.disagreement[k] >= floor) window.push_back(k);
    if (window.size() >= 10) break;
  }
  if (window.size() < 3) return o;
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t k : window) {
    const double t = o.times[k], l = std::log(o.disagreement[k]);
    st += t, sl += l, stt += t * t, stl += t * l;
  }
  const double m = static_cast<double>(window.size());
  const double slope = (m * stl - st * sl) / (m * stt - st * st);
  o.measured_rate = -slope;
  o.fit_from = o.times[window.front()];
  o.fit_to = o.times[window.back()];
  return o;
}

}  // namespace swarmbox
