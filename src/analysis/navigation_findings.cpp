// The navigation analyses' own words: how each robot's trip to the goal ended (a minimum of
// U, stuck against a contact, still moving), and for robots with goals of their own, how many got there.
#include <algorithm>
#include <sstream>

#include "swarmbox/analysis/findings.hpp"

namespace swarmbox {
namespace {

// One sentence for a whole swarm: how many reached, rest elsewhere, are stuck, still move.
std::string swarm_verdict(const NavigationOutcome& nav) {
  std::size_t reached = 0, stalled = 0, blocked = 0, moving = 0;
  for (const RobotNavigation& r : nav.robots) {
    if (r.reached)
      ++reached;
    else if (r.rest_point)
      ++stalled;
    else if (r.blocked)
      ++blocked;
    else
      ++moving;
  }
  std::ostringstream out;
  out << reached << " of " << nav.robots.size() << " robots reached the goal; " << stalled
      << " came to rest at a stationary point of U away from it; " << blocked << " are stuck against a contact; "
      << moving << " are still moving (largest final distance " << nav.max_final_distance() << " m)";
  return out.str();
}

// Beyond this many robots the verdict is one sentence for all.
constexpr std::size_t kVerdictPerRobot = 10;

std::string arrival_verdict(const ArrivalOutcome& a) {
  std::ostringstream out;
  const bool poses = !a.spec.headings.empty();
  out << a.reached() << " of " << a.robots.size() << " robots at their " << (poses ? "poses" : "goals") << " (within "
      << a.spec.tolerance << " m";
  if (poses) out << " and " << a.spec.heading_tolerance << " rad";
  out << ")";
  if (const auto all = a.time_all_reached()) out << ", the last arriving at t = " << *all << " s";
  out << "; largest final error " << a.max_final_error() << " m";
  if (poses) {
    double worst = 0.0;
    for (const RobotArrival& r : a.robots) worst = std::max(worst, *r.final_heading_error);
    out << ", heading " << worst << " rad";
  }
  return out.str();
}

}  // namespace

std::vector<std::string> navigation_verdicts(const World& world, const NavigationOutcome& nav) {
  (void)world;  // the sentences need no more than the outcome today
  std::vector<std::string> lines;
  if (nav.robots.size() > kVerdictPerRobot) return {swarm_verdict(nav)};
  for (std::size_t i = 0; i < nav.robots.size(); ++i) {
    const RobotNavigation& r = nav.robots[i];
    std::ostringstream out;
    out << "robot " << i << ": ";
    if (r.reached) {
      out << "reached the goal (final distance " << r.final_distance << " m";
      if (r.time_reached) out << ", first within tolerance at t = " << *r.time_reached << " s";
      out << ")";
      if (r.rest_point && r.final_distance > 1e-3)
        out << "; it rests at a " << r.rest_point->kind << " of U " << r.final_distance
            << " m from the goal, where the obstacles' repulsion balances the attraction";
    } else if (r.rest_point) {
      const StationaryPoint& p = *r.rest_point;
      out << "did NOT reach the goal: it came to rest at a "
          << p.kind << " of U at (" << p.position.x << ", "
          << p.position.y << "), " << p.distance_to_goal
          << " m from the goal, where the repulsion cancels the attraction";
    } else if (r.blocked) {
      out << "did not reach the goal: it is stuck, at rest where the field still pushes it (|grad U| "
          << r.final_gradient_norm << "), held by a contact; final distance " << r.final_distance << " m";
    } else {
      out << "did not reach the goal and is still moving at the end (final distance " << r.final_distance
          << " m, speed " << r.final_speed << " m/s, |grad U| " << r.final_gradient_norm << "): run longer";
    }
    lines.push_back(out.str());
  }
  return lines;
}


Finding navigation_finding(const World& world, const NavigationOutcome& nav) {
  Finding f;
  f.analysis = "navigation";
  f.statements = navigation_verdicts(world, nav);
  f.achieved = nav.all_reached();
  f.outcome = f.achieved ? "reached" : "not_reached";
  if (!f.achieved) {
    std::ostringstream why;
    why << "not every robot reached its goal (farthest " << nav.max_final_distance() << " m at the end)";
    f.shortfall = why.str();
  }
  return f;
}

Finding arrival_finding(const ArrivalOutcome& a) {
  Finding f;
  f.analysis = "arrival";
  f.statements = {arrival_verdict(a)};
  f.achieved = a.reached() == a.robots.size();
  f.outcome = f.achieved ? "reached" : "not_reached";
  if (!f.achieved) {
    std::ostringstream why;
    why << a.reached() << " of " << a.robots.size() << " robots at their targets (largest final error "
        << a.max_final_error() << " m)";
    f.shortfall = why.str();
  }
  return f;
}

}  // namespace swarmbox
