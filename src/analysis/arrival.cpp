#include "swarmbox/analysis/arrival.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbox {
namespace {

double heading_error(double theta, double goal) {
  return std::abs(std::atan2(std::sin(theta - goal), std::cos(theta - goal)));
}

}  // namespace

std::optional<ArrivalSpec> arrival_spec_of(const World& world) {
  if (const auto* g = std::get_if<GoToGoalSpec>(&world.controller); g && g->waypoints.empty())
    return ArrivalSpec{g->goals, {}, g->tolerance, 0.0};
  if (const auto* p = std::get_if<GoToPoseSpec>(&world.controller))
    return ArrivalSpec{p->positions, p->headings, p->tolerance, p->heading_tolerance};
  return std::nullopt;
}

std::size_t ArrivalOutcome::reached() const {
  return static_cast<std::size_t>(std::count_if(robots.begin(), robots.end(), [](const RobotArrival& r) { return r.reached; }));
}

std::optional<double> ArrivalOutcome::time_all_reached() const {
  double last = 0.0;
  for (const RobotArrival& r : robots) {
    if (!r.time_reached) return std::nullopt;
    last = std::max(last, *r.time_reached);
  }
  return last;
}

double ArrivalOutcome::max_final_error() const {
  double worst = 0.0;
  for (const RobotArrival& r : robots) worst = std::max(worst, r.final_error);
  return worst;
}

ArrivalTracker::ArrivalTracker(ArrivalSpec spec) : spec_(std::move(spec)), first_(spec_.goals.size()) {}

bool ArrivalTracker::there(const State& s, std::size_t i) const {
  if (norm(s.position(i) - spec_.goals[i]) > spec_.tolerance) return false;
  return spec_.headings.empty() || heading_error(s.heading[i], spec_.headings[i]) <= spec_.heading_tolerance;
}

void ArrivalTracker::observe(const State& s) {
  for (std::size_t i = 0; i < first_.size(); ++i)
    if (!first_[i] && there(s, i)) first_[i] = s.time;
}

ArrivalOutcome ArrivalTracker::finish(const State& final_state) const {
  ArrivalOutcome out{spec_, {}};
  for (std::size_t i = 0; i < first_.size(); ++i) {
    RobotArrival r;
    r.final_error = norm(final_state.position(i) - spec_.goals[i]);
    if (!spec_.headings.empty()) r.final_heading_error = heading_error(final_state.heading[i], spec_.headings[i]);
    r.reached = there(final_state, i);
    r.time_reached = first_[i];
    out.robots.push_back(r);
  }
  return out;
}

}  // namespace swarmbox
