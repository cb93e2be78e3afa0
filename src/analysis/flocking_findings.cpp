// The flocking analysis's own words: whether the flock held together and aligned, what contact did
// to its packing, how it tracked its reference, then the prediction it is set beside.
#include <cmath>
#include <sstream>

#include "swarmbox/analysis/findings.hpp"

namespace swarmbox {
namespace {

// What contact did to the flock, said instead of what the law alone would have done.
std::string packing_text(const FlockingOutcome& o) {
  std::ostringstream out;
  out << "contact, not the law, set the final packing: the closest robots sit at " << o.min_separation_final
      << " m, the bodies' radii sum " << o.contact_distance << " m, from t = " << *o.packed_since << " s on";
  if (!o.law_separates)
    out << " (R2 cohesion without separation draws point robots to one point; use radius: 0 or physics: euler for "
           "the lab's point robots)";
  else
    out << " (the law's separation did not hold the bodies apart)";
  out << ", so the cohesion radius " << o.cohesion_radius << " m is the bodies' packing";
  if (!o.time_aligned) out << "; the velocities are not aligned within tolerance at the end, the bodies touching";
  return out.str();
}

// "the network broke apart at t = 2.1 s; at the end 2 groups: robots 0–4 at (1, 2) moving (0.5, 0)
// within 1e-3 m/s, robots 5–8 at ..."
std::string fragments_text(const FlockingOutcome& o) {
  std::ostringstream out;
  if (o.initial_components == 1)
    out << "the network broke apart at t = " << (o.fragmented_at ? *o.fragmented_at : NAN) << " s";
  else
  {
    out << "the network started in " << o.initial_components << " pieces";
    if (o.fragmented_at) out << ", and broke further apart at t = " << *o.fragmented_at << " s";
  }
  out << "; at the end " << o.final_components << " groups";
  constexpr std::size_t kShown = 5;
  for (std::size_t g = 0; g < o.fragments.size() && g < kShown; ++g) {
    const FlockFragment& f = o.fragments[g];
    const bool alone = f.robots.size() == 1;
    out << (g ? ", " : ": ") << (alone ? "robot " : "robots ") << robot_ranges(f.robots) << " at (" << f.centroid.x
        << ", " << f.centroid.y << ") moving (" << f.mean_velocity.x << ", " << f.mean_velocity.y << ")";
    if (!alone) out << " within " << f.velocity_spread << " m/s";
  }
  if (o.fragments.size() > kShown) out << ", and " << o.fragments.size() - kShown << " more groups";
  return out.str();
}
}  // namespace

std::string flocking_verdict(const FlockingOutcome& o) {
  std::ostringstream out;
  // what happened first: a flock in pieces is no flock, however its mean moves
  const bool fragmented = o.final_components > 1;
  out << "flocking: ";
  if (fragmented) out << "FRAGMENTED: " << fragments_text(o) << ". Over all the robots: ";
  out << "velocity disagreement " << o.initial_velocity_disagreement << " -> " << o.final_velocity_disagreement
      << " m/s";
  if (o.time_aligned) out << " (aligned from t = " << *o.time_aligned << " s)";
  out << "; mean velocity (" << o.final_mean_velocity.x << ", " << o.final_mean_velocity.y << ")";
  if (o.predicted_velocity) {
    out << ", predicted (" << o.predicted_velocity->x << ", " << o.predicted_velocity->y << "), off by "
        << o.velocity_error << (fragmented ? " (the mean of the groups' velocities, not one they share)" : "");
    if (!o.prediction_of.empty()) out << " (" << for_comparison(o.prediction_of) << ")";
  }
  if (o.packed_since)
    out << "; " << packing_text(o);
  else
    out << "; cohesion radius " << o.cohesion_radius << " m";
  if (std::isfinite(o.min_separation))
    out << "; closest robots " << o.min_separation << " m apart over the run, " << o.min_separation_final
        << " m at the end, " << o.min_separation_last_quarter << " m at the closest over the last quarter";
  if (!fragmented) {
    out << "; " << o.final_components << " component at the end";
    if (o.max_components > o.final_components) out << " (up to " << o.max_components << ", joined again)";
  } else if (o.max_components > o.final_components) {
    out << "; up to " << o.max_components << " components during the run";
  }
  if (o.tracking_error)
    out << "; tracking error " << *o.tracking_error << " m/s (" << *o.steady_state_error
        << " m/s beyond the first-order lag), centroid circle radius "
        << (o.centroid_path_radius ? *o.centroid_path_radius : NAN) << " m (predicted " << *o.predicted_path_radius
        << ")";
  if (o.lattice) {
    const LatticeOutcome& l = *o.lattice;
    out << "; α-lattice: deviation energy " << l.initial.deviation_energy << " -> " << l.final.deviation_energy
        << " m², neighbours " << l.final.mean_neighbor_distance << " m apart on average (d = " << l.d
        << "), relative connectivity " << l.final.relative_connectivity;
  }
  if (o.goal_distance) {
    out << "; centroid " << *o.goal_distance << " m from the goal";
    if (o.time_at_goal) out << " (within " << o.goal_tolerance << " m from t = " << *o.time_at_goal << " s)";
  }
  return out.str();
}


Finding flocking_finding(const FlockingOutcome& o) {
  Finding f;
  f.analysis = "flocking";
  f.statements = {flocking_verdict(o)};
  std::ostringstream why;
  if (o.final_components > 1) {
    f.outcome = "fragmented";
    why << "fragmented, " << o.final_components << " groups at the end";
  } else if (o.time_aligned) {
    f.outcome = "aligned";
  } else {
    f.outcome = "not_aligned";
    why << "the velocities are not aligned within " << o.tolerance << " m/s at the end (disagreement "
        << o.final_velocity_disagreement << " m/s)";
  }
  f.shortfall = why.str();
  f.achieved = f.shortfall.empty();
  return f;
}

}  // namespace swarmbox
