#include "swarmbox/analysis/expectations.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "swarmbox/analysis/analysis.hpp"
#include "swarmbox/analysis/lattice_metrics.hpp"
#include "swarmbox/analysis/law_points.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/collision.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox {
namespace {

Vec2 mean_of(const State& s, bool velocities) {
  Vec2 m;
  for (std::size_t i = 0; i < s.size(); ++i) m += velocities ? s.velocity(i) : s.position(i);
  return (1.0 / static_cast<double>(std::max<std::size_t>(1, s.size()))) * m;
}

// max_i ‖x_i − x̄‖ of positions or velocities
double spread(const State& s, bool velocities) {
  const Vec2 m = mean_of(s, velocities);
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst = std::max(worst, squared_norm((velocities ? s.velocity(i) : s.position(i)) - m));
  return std::sqrt(worst);
}

// Watches every step for what the world's checks need.
class ExpectationsAnalysis final : public Analysis {
 public:
  explicit ExpectationsAnalysis(const World& world)
      : world_(world), evidence_(world.expect->checks.size()), points_(world) {
    for (std::size_t k = 0; k < evidence_.size(); ++k) {
      const Expectation& c = world.expect->checks[k];
      if (c.kind != Expectation::Kind::reach_goal) continue;
      const std::size_t n = checked_robots(world, c).size();
      evidence_[k].first_within.assign(n, std::nullopt);
      evidence_[k].final_distance.assign(n, 0.0);
    }
  }

  void observe(const Observation& now) override {
    const State& s = now.state;
    for (std::size_t k = 0; k < evidence_.size(); ++k) {
      const Expectation& c = world_.expect->checks[k];
      CheckEvidence& e = evidence_[k];
      switch (c.kind) {
        case Expectation::Kind::reach_goal: {
          // each robot's own goal unless the check names one
          const auto goal_for = [&](std::size_t i) { return c.goal ? *c.goal : *goal_of(world_, i); };
          const std::vector<std::size_t> robots = checked_robots(world_, c);
          for (std::size_t j = 0; j < robots.size(); ++j) {
            const double d = norm(s.position(robots[j]) - goal_for(robots[j]));
            if (!e.first_within[j] && d <= c.tolerance) e.first_within[j] = s.time;
            e.final_distance[j] = d;
          }
          break;
        }
        case Expectation::Kind::consensus:  // of the points the law drives, as the consensus analysis
          below(e, spread(points_.of(s), false), c.tolerance, s.time);
          break;
        case Expectation::Kind::flock:
          if (c.aligned) below(e, spread(s, true), c.tolerance, s.time);
          if (c.connected && now.network && !now.network->complete()) {
            const auto walked = now.network->walked_components();  // counted as the law walked the pairs
            const int pieces = walked ? *walked : connected_components(now.network->rows(), s.size(), parent_);
            if (pieces > 1 && !e.split_at) e.split_at = s.time;
            e.max_components = std::max(e.max_components, pieces);
          }
          break;
        case Expectation::Kind::metric:
          if (c.metric == "disagreement") statistics(e, spread(points_.of(s), false));
          if (c.metric == "velocity_disagreement") statistics(e, spread(s, true));
          break;
        case Expectation::Kind::no_collision:
        case Expectation::Kind::min_clearance:
          break;  // the collision monitor's report has them
      }
    }
  }

  void conclude(const State&, RunResult& r) const override { r.expectations = evidence_; }
  // positions, velocities, the network; the headings only to place the law's points
  bool reads_headings(std::int64_t) const override { return points_.ahead() > 0.0; }

 private:
  static void below(CheckEvidence& e, double value, double tolerance, double t) {
    // from when it stayed below: a value that rises above again starts over
    if (value >= tolerance)
      e.first_below.reset();
    else if (!e.first_below)
      e.first_below = t;
    e.final_value = value;
  }
  static void statistics(CheckEvidence& e, double v) {
    if (e.steps == 0 || v < e.min) e.min = v;
    if (e.steps == 0 || v > e.max) e.max = v;
    e.mean += (v - e.mean) / static_cast<double>(e.steps + 1);
    e.final = v;
    ++e.steps;
  }

  const World& world_;
  std::vector<CheckEvidence> evidence_;
  std::vector<std::uint32_t> parent_;  // union–find scratch
  LawPoints points_;  // consensus and disagreement: of the points the law drives
};

std::string num(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string pair_text(const World& world, const BodyPair& p) {
  if (p.kind == PairKind::robot_robot) return "robots " + std::to_string(p.a) + " and " + std::to_string(p.b);
  if (p.kind == PairKind::robot_wall) return "robot " + std::to_string(p.a) + " and " + wall_name(world, p.b);
  return "robot " + std::to_string(p.a) + " and obstacle " + std::to_string(p.b);
}

std::string bound_text(const Bound& b) {
  if (b.at_most && b.at_least) return "between " + num(*b.at_least) + " and " + num(*b.at_most);
  return b.at_most ? "at most " + num(*b.at_most) : "at least " + num(*b.at_least);
}

CheckResult no_collision(const World& world, const Expectation& c, const RunResult& r) {
  const CollisionReport& k = r.collisions;
  const std::int64_t robot_robot = c.robots_with_robots ? k.robot_robot : 0;
  const std::int64_t robot_obstacle = c.robots_with_obstacles ? k.robot_obstacle : 0;
  const std::int64_t robot_wall = c.robots_with_walls ? k.robot_wall : 0;
  const std::int64_t total = robot_robot + robot_obstacle + robot_wall;
  CheckResult out{c.name, total == 0, ""};
  if (out.passed) {
    // the closest approach among the pairs the check is about, not another kind's overlap
    std::optional<double> clearance;
    const auto consider = [&](bool checked, const ClosestApproach& a) {
      if (checked && a.measured()) clearance = std::min(clearance.value_or(a.clearance), a.clearance);
    };
    consider(c.robots_with_robots, k.closest_robot_robot);
    consider(c.robots_with_obstacles, k.closest_robot_obstacle);
    consider(c.robots_with_walls, k.closest_robot_wall);
    out.message = "no contact" + (clearance ? " (closest clearance " + num(*clearance) + " m)" : std::string());
    return out;
  }
  const auto first = std::find_if(k.pairs.begin(), k.pairs.end(), [&](const PairContacts& p) {
    return p.pair.kind == PairKind::robot_robot    ? c.robots_with_robots
           : p.pair.kind == PairKind::robot_wall ? c.robots_with_walls
                                                 : c.robots_with_obstacles;
  });
  std::ostringstream m;
  m << total << " contact episode" << (total == 1 ? "" : "s") << " (" << robot_robot << " robot-robot, "
    << robot_obstacle << " robot-obstacle" << (has_walls(world) ? ", " + std::to_string(robot_wall) + " robot-wall" : "")
    << ")";
  if (first != k.pairs.end())
    m << ", the first at t = " << static_cast<double>(first->first_step) * world.time.dt << " s between "
      << pair_text(world, first->pair) << " (overlap " << -first->min_clearance << " m)";
  out.message = m.str();
  return out;
}

CheckResult min_clearance(const World& world, const Expectation& c, const RunResult& r) {
  const CollisionReport& k = r.collisions;
  const ClosestApproach* closest_of = &k.closest_robot_robot;
  if (k.closest_robot_obstacle.clearance <= closest_of->clearance) closest_of = &k.closest_robot_obstacle;
  if (k.closest_robot_wall.clearance < closest_of->clearance) closest_of = &k.closest_robot_wall;
  const ClosestApproach& closest = *closest_of;
  if (!closest.measured()) return {c.name, true, "nothing to measure: one robot and no obstacles"};
  std::ostringstream m;
  m << "closest clearance " << closest.clearance << " m at t = " << static_cast<double>(closest.step) * world.time.dt
    << " s between " << pair_text(world, closest.pair) << " (at least " << *c.bound.at_least << ")";
  return {c.name, closest.clearance >= *c.bound.at_least, m.str()};
}

CheckResult reach_goal(const World& world, const Expectation& c, const CheckEvidence& e) {
  const std::vector<std::size_t> robots = checked_robots(world, c);
  const double by = std::min(c.within, world.time.duration);
  std::size_t late = 0, worst = robots.size();
  double latest = 0.0;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    const bool ok = e.first_within[j] && *e.first_within[j] <= c.within;
    if (ok) {
      latest = std::max(latest, *e.first_within[j]);
      continue;
    }
    ++late;
    if (worst == robots.size() || e.final_distance[j] > e.final_distance[worst]) worst = j;
  }
  std::ostringstream m;
  if (late == 0) {
    m << (robots.size() == 1 ? "robot " + std::to_string(robots[0]) : "every robot") << " within " << c.tolerance
      << " m of its goal by t = " << latest << " s";
    return {c.name, true, m.str()};
  }
  if (robots.size() > 1) m << late << " of " << robots.size() << " robots did not reach the goal by t = " << by << " s; ";
  const std::size_t i = robots[worst];
  if (e.first_within[worst])
    m << "robot " << i << " came within " << c.tolerance << " m of its goal only at t = " << *e.first_within[worst]
      << " s, after " << c.within << " s";
  else
    m << "robot " << i << " at " << e.final_distance[worst] << " m from its goal at t = " << world.time.duration
      << " s (tolerance " << c.tolerance << ")";
  return {c.name, false, m.str()};
}

// consensus, or a flock's alignment: below tolerance by `within`
CheckResult settles(const Expectation& c, const CheckEvidence& e, const char* what, const char* unit) {
  std::ostringstream m;
  const bool ok = e.first_below && *e.first_below <= c.within;
  if (ok)
    m << what << " below " << c.tolerance << " " << unit << " from t = " << *e.first_below << " s";
  else if (e.first_below)
    m << what << " below " << c.tolerance << " " << unit << " only from t = " << *e.first_below << " s, after "
      << c.within << " s";
  else
    m << what << " " << e.final_value << " " << unit << " at the end, never below " << c.tolerance;
  return {c.name, ok, m.str()};
}

CheckResult flock(const Expectation& c, const CheckEvidence& e) {
  CheckResult aligned{c.name, true, ""};
  if (c.aligned) aligned = settles(c, e, "velocity disagreement", "m/s");
  if (!c.connected) return aligned;
  std::ostringstream m;
  if (e.split_at)
    m << "the network split into " << e.max_components << " pieces (first at t = " << *e.split_at << " s)";
  else
    m << "the network stayed connected";
  if (c.aligned) m << "; " << aligned.message;
  return {c.name, !e.split_at && aligned.passed, m.str()};
}

CheckResult metric(const Expectation& c, const CheckEvidence& e, const RunResult& r) {
  double final = e.final, lo = e.min, hi = e.max, mean = e.mean;
  if (c.metric != "disagreement" && c.metric != "velocity_disagreement") {
    const auto m = std::find_if(r.metrics.begin(), r.metrics.end(), [&](const MetricSeries& s) { return s.name == c.metric; });
    if (m == r.metrics.end() || m->steps == 0) return {c.name, false, "metric " + c.metric + " was not measured"};
    final = m->final, lo = m->min, hi = m->max, mean = m->mean;
  }
  const double v = c.statistic == "final" ? final : c.statistic == "min" ? lo : c.statistic == "max" ? hi : mean;
  const bool ok = (!c.bound.at_most || v <= *c.bound.at_most) && (!c.bound.at_least || v >= *c.bound.at_least);
  return {c.name, ok, c.metric + " " + c.statistic + " " + num(v) + " (" + bound_text(c.bound) + ")"};
}

}  // namespace

std::vector<std::size_t> checked_robots(const World& world, const Expectation& check) {
  if (!check.robots.empty()) return check.robots;
  std::vector<std::size_t> all(world.robots.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

std::unique_ptr<Analysis> make_expectations_analysis(const World& world) {
  return std::make_unique<ExpectationsAnalysis>(world);
}

std::vector<CheckResult> check_expectations(const World& world, const RunResult& r) {
  std::vector<CheckResult> results;
  if (!world.expect) return results;
  if (r.expectations.size() != world.expect->checks.size())
    throw std::logic_error("check_expectations: the result was not observed with this world's expectations");
  for (std::size_t k = 0; k < world.expect->checks.size(); ++k) {
    const Expectation& c = world.expect->checks[k];
    const CheckEvidence& e = r.expectations[k];
    switch (c.kind) {
      case Expectation::Kind::no_collision:
        results.push_back(no_collision(world, c, r));
        break;
      case Expectation::Kind::min_clearance:
        results.push_back(min_clearance(world, c, r));
        break;
      case Expectation::Kind::reach_goal:
        results.push_back(reach_goal(world, c, e));
        break;
      case Expectation::Kind::consensus: {
        CheckResult settled = settles(c, e, "disagreement", "m");
        if (r.consensus && r.consensus->split) {  // groups meeting apart are no consensus: said first
          const NetworkSplit& split = *r.consensus->split;
          std::ostringstream m;
          m << "the network split at t = " << split.at << " s: " << split.groups.size() << " groups at the end; "
            << settled.message;
          settled = {c.name, false, m.str()};
        }
        results.push_back(settled);
        break;
      }
      case Expectation::Kind::flock:
        results.push_back(flock(c, e));
        break;
      case Expectation::Kind::metric:
        results.push_back(metric(c, e, r));
        break;
    }
  }
  return results;
}

}  // namespace swarmbox
