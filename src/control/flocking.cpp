#include "swarmbox/control/flocking.hpp"

#include <cmath>

#include "swarmbox/control/flocking_pair_term.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {

Vec2 circle_reference_velocity(const CircleReference& c, double t) {
  const double speed = c.radius * c.omega;
  return {-speed * std::sin(c.omega * t), speed * std::cos(c.omega * t)};
}

namespace {

// s(p_i − p_j) = −∇U_rep(p_i − p_j): pushes i away from j
Vec2 separation(const FlockingSpec& spec, Vec2 d) {
  return -repulsive_gradient(spec.separation, 1.0, d);
}

void complete_network(const FlockingSpec& spec, const State& s, Controls& u) {
  const std::size_t n = s.size();
  const double N = static_cast<double>(n);
  double px = 0, py = 0, vx = 0, vy = 0;
  for (std::size_t j = 0; j < n; ++j) px += s.x[j], py += s.y[j], vx += s.vx[j], vy += s.vy[j];
  for (std::size_t i = 0; i < n; ++i) {
    // α Σ_j (v_j − v_i) = α (Σ_j v_j − N v_i), and the same for β with positions
    u.ux[i] = spec.alpha * (vx - N * s.vx[i]) + spec.beta * (px - N * s.x[i]);
    u.uy[i] = spec.alpha * (vy - N * s.vy[i]) + spec.beta * (py - N * s.y[i]);
  }
  if (spec.gamma == 0.0) return;
  // γ Σ_j s(p_i − p_j): every pair, each once
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2 f = spec.gamma * separation(spec, s.position(i) - s.position(j));
      u.ux[i] += f.x, u.uy[i] += f.y;
      u.ux[j] -= f.x, u.uy[j] -= f.y;
    }
}

// s(d) for the lab's whole exponents, r^(n+2) multiplied out as power_of does: the same numbers as
// separation(), without its choice of kind and exponent at every neighbour
template <int E>
Vec2 whole_power(Vec2 d) {
  Vec2 s;
  whole_power_separation<E>(d.x, d.y, s.x, s.y);
  return s;
}

// body(sep) with sep(d) = s(d) of the spec, chosen once per step
template <class Body>
void with_separation(const FlockingSpec& spec, Body&& body) {
  const RepulsiveSpec& rep = spec.separation;
  if (rep.kind == RepulsiveKind::power) {
    const double e = rep.n + 2.0;
    if (e == 1.0) return body([](Vec2 d) { return whole_power<1>(d); });
    if (e == 2.0) return body([](Vec2 d) { return whole_power<2>(d); });
    if (e == 3.0) return body([](Vec2 d) { return whole_power<3>(d); });
    if (e == 4.0) return body([](Vec2 d) { return whole_power<4>(d); });
  }
  body([&](Vec2 d) { return separation(spec, d); });
}

// α a_ij (v_j − v_i) + β a_ij (p_j − p_i) + γ a_ij s(p_i − p_j) over a row, in the row's order:
// the same sum whichever way the rows are stored
template <class Separation, class Neighbour>
Vec2 row_sum(const FlockingSpec& spec, Separation&& sep, std::uint32_t from, std::uint32_t to,
             const LocalityCopy::Robot& me, Neighbour&& neighbour) {
  double ax = 0, ay = 0;
  for (std::uint32_t e = from; e < to; ++e) {
    const auto [w, q] = neighbour(e);
    const double dx = q.x - me.x, dy = q.y - me.y;
    ax += w * flocking_attraction(spec.alpha, spec.beta, q.vx - me.vx, dx);
    ay += w * flocking_attraction(spec.alpha, spec.beta, q.vy - me.vy, dy);
    if (spec.gamma != 0.0) {
      const Vec2 f = sep(Vec2{-dx, -dy});
      ax += w * spec.gamma * f.x;
      ay += w * spec.gamma * f.y;
    }
  }
  return {ax, ay};
}

// The same sum over a robot's grid candidates as the lanes take it (flocking_lanes.hpp): lane l
// of eight sums the candidates l, l + 8, ... of each range that are neighbours, in order, and
// lane_total adds the lanes up — any separation, one candidate at a time
template <class Separation>
Vec2 candidate_sum(const FlockingSpec& spec, Separation&& sep, const SlotState& p, const StencilRow& row,
                   std::uint32_t* forward, std::uint32_t& found) {
  const std::uint32_t a = row.slot;
  double ax[kLaneGroup] = {}, ay[kLaneGroup] = {};
  for (int r = 0; r < row.count; ++r) {
    const auto [first, last] = row.ranges[r];
    for (std::uint32_t c = first; c < last; ++c) {
      const double dx = p.x[c] - p.x[a], dy = p.y[c] - p.y[a];
      if (c == a || !(dx * dx + dy * dy < p.rho2)) continue;
      const std::uint32_t l = (c - first) % kLaneGroup;
      ax[l] += flocking_attraction(spec.alpha, spec.beta, p.vx[c] - p.vx[a], dx);
      ay[l] += flocking_attraction(spec.alpha, spec.beta, p.vy[c] - p.vy[a], dy);
      if (spec.gamma != 0.0) {
        const Vec2 f = sep(Vec2{-dx, -dy});
        ax[l] += spec.gamma * f.x;
        ay[l] += spec.gamma * f.y;
      }
      if (c > a) forward[found++] = c;
    }
  }
  return {lane_total(ax), lane_total(ay)};
}

void listed_network(const FlockingSpec& spec, const State& s, const Network& net, const FlockingLanes& lanes,
                    FlockingScratch& scratch, Controls& u) {
  with_separation(spec, [&](auto&& sep) {
    // a radius network on a compact box: each robot's sum straight off the grid's candidates, no
    // neighbour lists (weights are 1) — the sums in eight lanes, one order on every path
    if (net.walkable()) {
      const std::span<const std::uint32_t> order = net.walk_order();
      // the lanes' d² are the walk's own when s is what the network binned: then the positions are
      // the grid's sorted copy, and they tell the walk which robots have no edge to check for contacts
      const bool binned_here = net.binned_from(s);
      scratch.slots.gather(s, order, !binned_here);
      const SlotState p = binned_here ? scratch.slots.state(net.spec().rho, net.walk_x().data(), net.walk_y().data())
                                      : scratch.slots.state(net.spec().rho);
      // the sums by slot, each part's in its own stretch of memory: written by robot id, the
      // workers' random writes shared cache lines (at 1,000 robots that cost more than the
      // second worker saved)
      scratch.sum_x.resize(order.size()), scratch.sum_y.resize(order.size());
      net.walk_rows([&](const StencilRow& row, std::uint32_t* forward) {
        Vec2 a;
        std::uint32_t found = 0;
        if (lanes.sum) {
          found = lanes.sum(lanes.law, p, row, a.x, a.y, forward);
          if (!binned_here) row.nearest_d2 = -1.0;
        } else
          a = candidate_sum(spec, sep, p, row, forward, found);
        scratch.sum_x[row.slot] = a.x;
        scratch.sum_y[row.slot] = a.y;
        return found;
      });
      for (std::size_t k = 0; k < order.size(); ++k) {
        u.ux[order[k]] = scratch.sum_x[k];
        u.uy[order[k]] = scratch.sum_y[k];
      }
      return;
    }
    LocalityCopy& local = scratch.local;
    const Neighbors& nb = net.rows();
    if (nb.locality_order.size() == s.size()) {
      // rows by slot of the cell order, neighbours from the cell-ordered copy (weights are 1)
      local.gather(s, nb);
      parallel_for(s.size(), [&](std::size_t first, std::size_t last) {
        for (std::size_t k = first; k < last; ++k) {
          const Vec2 a = row_sum(spec, sep, nb.locality_begin[k], nb.locality_begin[k + 1],
                                 local.at(static_cast<std::uint32_t>(k)), [&](std::uint32_t e) {
                                   return std::pair{1.0, local.at(nb.locality_index[e])};
                                 });
          const std::uint32_t i = nb.locality_order[k];
          u.ux[i] = a.x;
          u.uy[i] = a.y;
        }
      });
      return;
    }
    auto robot = [&](std::size_t j) { return LocalityCopy::Robot{s.x[j], s.y[j], s.vx[j], s.vy[j]}; };
    parallel_for(s.size(), [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i) {
        const Vec2 a = row_sum(spec, sep, nb.begin[i], nb.begin[i + 1], robot(i), [&](std::uint32_t e) {
          return std::pair{nb.weight[e], robot(nb.index[e])};
        });
        u.ux[i] = a.x;
        u.uy[i] = a.y;
      }
    });
  });
}

}  // namespace

double goal_damping(const GoalFeedback& goal) {
  return goal.damping >= 0.0 ? goal.damping : 2.0 * std::sqrt(goal.gain);
}

Vec2 obstacle_repulsion(const ObstacleAvoidanceSpec& avoid, const std::vector<Obstacle>& obstacles,
                        const ObstacleGrid* near, Vec2 p) {
  // −β ∇U_rep(d_obs), d_obs from the perimeter
  Vec2 f;
  auto add = [&](std::uint32_t j) {
    f += -repulsive_gradient(avoid.potential, avoid.beta, obstacle_offset(p, obstacles[j]));
  };
  if (near)
    near->for_each_near(p, add);
  else
    for (std::uint32_t j = 0; j < obstacles.size(); ++j) add(j);
  return f;
}

FlockingLanes FlockingLanes::for_law(const FlockingSpec& spec) {
  // the lanes cover the lab's whole power separations (and none at all)
  FlockingLanes lanes;
  lanes.law = {spec.alpha, spec.beta, spec.gamma, 3};
  if (spec.gamma != 0.0) {
    const RepulsiveSpec& rep = spec.separation;
    const double e = rep.n + 2.0;
    if (rep.kind != RepulsiveKind::power || !(e == 1.0 || e == 2.0 || e == 3.0 || e == 4.0)) return lanes;
    lanes.law.exponent = static_cast<int>(e);
  }
  lanes.sum = flocking_row_sum(lanes.law);
  return lanes;
}

FlockingLaw::FlockingLaw(const FlockingSpec& spec, const std::vector<Obstacle>& obstacles)
    : spec_(spec), obstacles_(obstacles), lanes_(FlockingLanes::for_law(spec)) {
  if (spec.law == FlockingSpec::Law::olfati_saber) {
    olfati_.emplace(spec.olfati);
    if (!obstacles.empty()) near_.emplace(obstacles, spec.olfati.r_obstacle);  // the β-agents act within r′
    return;
  }
  // a finite range (khatib's influence) lets a grid skip the obstacles out of reach; the power law
  // reaches everywhere, so every obstacle acts on every robot
  if (spec.avoid && spec.avoid->potential.kind == RepulsiveKind::khatib && !obstacles.empty())
    near_.emplace(obstacles, spec.avoid->potential.influence);
}

void FlockingLaw::add_avoidance_and_goal(const State& s, Controls& u) const {
  if (!spec_.avoid && !spec_.goal) return;
  parallel_for(s.size(), [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      Vec2 f;
      if (spec_.avoid) {
        f += obstacle_repulsion(*spec_.avoid, obstacles_, near_ ? &*near_ : nullptr, s.position(i));
        // a wall repels like a point obstacle at its point closest to the robot
        for (const WallSegment& w : spec_.walls)
          f += -repulsive_gradient(spec_.avoid->potential, spec_.avoid->beta, s.position(i) - w.closest_point(s.position(i)));
      }
      if (spec_.goal) {
        // −c₁ (p_i − g) − c₂ v_i
        const GoalFeedback& g = *spec_.goal;
        f += -g.gain * (s.position(i) - g.position) - goal_damping(g) * s.velocity(i);
      }
      u.ux[i] += f.x;
      u.uy[i] += f.y;
    }
  });
}

void FlockingLaw::compute(const State& s, const Network& net, Controls& u) const {
  if (olfati_) {
    olfati_saber_controls(spec_, *olfati_, obstacles_, near_ ? &*near_ : nullptr, s, net, u);
    return;
  }
  if (net.complete())
    complete_network(spec_, s, u);
  else
    listed_network(spec_, s, net, lanes_, scratch_, u);
  if (spec_.reference) {
    // k (v_ref(t) − v_i)
    const Vec2 ref = circle_reference_velocity(*spec_.reference, s.time);
    const double k = spec_.reference->gain;
    for (std::size_t i = 0; i < s.size(); ++i) {
      u.ux[i] += k * (ref.x - s.vx[i]);
      u.uy[i] += k * (ref.y - s.vy[i]);
    }
  }
  add_avoidance_and_goal(s, u);
}

void flocking_controls(const FlockingSpec& spec, const std::vector<Obstacle>& obstacles, const State& s,
                       const Network& net, Controls& u) {
  FlockingLaw(spec, obstacles).compute(s, net, u);
}

}  // namespace swarmbox
