// The consensus analysis's own words: what the robots did (met, split, blocked, not within the run),
// then what the graph at t = 0 predicted, and why a measured rate cannot stand beside it.
#include <cmath>
#include <sstream>

#include "swarmbox/analysis/findings.hpp"

namespace swarmbox {
namespace {

// "robots 0–4 meet at (0.269, 0.05) within 2e-07 m, robots 5–8 at (1.9, 0.05) within 1e-07 m"
std::string split_groups_text(const NetworkSplit& split) {
  std::ostringstream out;
  constexpr std::size_t kShown = 5;
  for (std::size_t g = 0; g < split.groups.size() && g < kShown; ++g) {
    const bool alone = split.groups[g].size() == 1;
    out << (g ? ", " : "") << (alone ? "robot " : "robots ") << robot_ranges(split.groups[g])
        << (alone ? " ends at (" : " meet at (") << split.points[g].x << ", " << split.points[g].y << ")";
    if (!alone) out << " within " << split.spreads[g] << " m";
  }
  if (split.groups.size() > kShown) out << ", and " << split.groups.size() - kShown << " more groups";
  return out.str();
}

// "predicted 4.08/s (k·λ = 4/s continuous)"; an infinite discrete rate is a factor of 0: with
// dt·k·λ = 1 for every non-zero λ (all-to-all, dt·k·N = 1) the protocol lands on the point in one step
std::string predicted_rate(const ConsensusPrediction& p) {
  std::ostringstream out;
  if (std::isinf(p.rate_discrete))
    out << "predicted exact after one step, as dt·k·λ = 1";
  else
    out << "predicted " << p.rate_discrete << "/s";
  out << " (k·λ = " << p.rate_continuous << "/s continuous)";
  return out.str();
}

// "blocked by contact at 0.1 m: ...": what stopped the robots and what to change.
std::string blocked_text(const ContactBlock& b) {
  std::ostringstream out;
  out << "BLOCKED by contact at " << b.distance << " m (the bodies' radii sum " << b.radii
      << " m): the bodies' radii stop consensus (the closest robots touch from t = " << b.since
      << " s on while the disagreement stalls); use radius: 0 or physics: euler for the lab's point robots";
  return out.str();
}

bool ended_early(const ConsensusOutcome& o) {
  return o.initial_disagreement > 0.0 && o.final_disagreement > 1e-2 * o.initial_disagreement;
}

// "Predicted (connected: all meet at the mean …): point (0.99, 0.05)", with whose prediction it is
// when another law drove the run
std::string prediction_text(const ConsensusOutcome& o, const char* network) {
  const ConsensusPrediction& p = o.predicted;
  std::ostringstream out;
  out << "Predicted" << (*network ? " " : "") << network << " (" << p.explanation;
  if (!o.prediction_of.empty()) out << "; " << for_comparison(o.prediction_of);
  out << ")";
  if (p.kind != ConsensusPrediction::Kind::none) {
    out << ": point" << (p.points.size() > 1 ? "s" : "");
    for (Vec2 q : p.points) out << " (" << q.x << ", " << q.y << ")";
  }
  return out.str();
}

std::string rate_text(const ConsensusOutcome& o) {
  std::ostringstream out;
  out << "Rate: " << predicted_rate(o.predicted) << ", measured ";
  if (o.measured_rate)
    out << *o.measured_rate << "/s";
  else
    out << "n/a";
  if (!o.rate_comparable()) out << ", not comparable: " << rate_not_comparable_because(o);
  if (!o.predicted.stable) out << ". WARNING: dt exceeds the stability bound " << o.predicted.dt_bound << " s";
  return out.str();
}

// where the positions of a consensus verdict are: the law's points, when they are not the axles
std::string measured_where(const ConsensusOutcome& o) {
  if (o.measured_ahead == 0.0) return "";
  std::ostringstream out;
  out << ". Measured at the points " << o.measured_ahead
      << " m ahead of the axles, the ones the law drives through controller.mapping";
  return out.str();
}

std::string verdict_text(const ConsensusOutcome& o) {
  std::ostringstream out;
  const ConsensusPrediction& p = o.predicted;
  const bool predicts_points = p.kind != ConsensusPrediction::Kind::none;
  if (o.blocked) {
    // every claim below is what happened, not what the graph promised
    out << "consensus: " << blocked_text(*o.blocked) << ". The robots did not meet: disagreement "
        << o.final_disagreement << " m at the end. " << prediction_text(o, "for the network at t = 0");
    if (predicts_points)
      out << "; the centroid" << (p.points.size() > 1 ? "s are" : " is") << " within " << o.point_error
          << " m of it, the robots are not";
  } else if (o.split) {
    out << "consensus: SPLIT: the network broke apart at t = " << o.split->at << " s; at the end "
        << o.split->groups.size() << " groups: " << split_groups_text(*o.split) << ". "
        << prediction_text(o, "for the network at t = 0");
    if (predicts_points) out << ", not reached: a robot ends " << o.point_error << " m from it";
  } else if (o.nothing_to_agree_on()) {
    out << "consensus: every robot starts where its group meets: nothing to agree on (" << p.explanation << ")";
    return out.str() + measured_where(o);
  } else if (p.kind == ConsensusPrediction::Kind::per_component) {
    // a graph in pieces: no common point, whatever each piece does
    out << "consensus: NO common point: the graph at t = 0 has " << p.groups.size() << " components; ";
    if (o.time_to_consensus)
      out << "each met at its own point, the disagreement within each falling from " << o.initial_disagreement
          << " m below the tolerance " << o.tolerance << " m from t = " << *o.time_to_consensus << " s";
    else
      out << "within each, the disagreement went from " << o.initial_disagreement << " to " << o.final_disagreement
          << " m, above the tolerance " << o.tolerance << " m at the end";
    out << ". " << prediction_text(o, "") << ", within " << o.point_error << " m (the farthest robot from its own)";
  } else if (o.time_to_consensus) {
    out << "consensus: reached: the disagreement fell from " << o.initial_disagreement << " m below the tolerance "
        << o.tolerance << " m at t = " << *o.time_to_consensus << " s (" << o.final_disagreement
        << " m at the end). " << prediction_text(o, "");
    if (predicts_points) out << ", reached within " << o.point_error << " m (the farthest robot)";
  } else {
    out << "consensus: NOT reached within the run: the disagreement went from " << o.initial_disagreement << " to "
        << o.final_disagreement << " m";
    if (o.initial_disagreement > 0.0) out << " (" << 100.0 * o.final_disagreement / o.initial_disagreement << "%)";
    out << ", above the tolerance " << o.tolerance << " m at the end. " << prediction_text(o, "");
    if (predicts_points) out << ", not reached: a robot ends " << o.point_error << " m from it";
  }
  out << ". " << rate_text(o);
  return out.str() + measured_where(o);
}

}  // namespace

std::string rate_not_comparable_because(const ConsensusOutcome& o) {
  if (o.rate_comparable()) return "";
  if (o.split) {
    std::ostringstream out;
    out << "the network split at t = " << o.split->at << " s (into " << o.split->most_components
        << " components at most): the rate of the graph at t = 0 no longer applies";
    return out.str();
  }
  if (o.blocked) return "contact, not the graph, set the decay: the bodies stopped the robots before they met";
  if (o.network_changed) {
    const NetworkChange& c = *o.network_changed;
    std::ostringstream out;
    out << "the network changed as the robots moved (" << c.links_at_start << " links at t = 0, " << c.links_at_end
        << " at the end: " << c.gained << " gained, " << c.lost << " lost): the rate of the graph at t = 0 no longer applies";
    return out.str();
  }
  if (o.predicted.kind == ConsensusPrediction::Kind::none) return "no consensus is predicted, so no rate";
  if (o.repulsion) return "with repulsion the robots settle apart: there is no decay to fit";
  std::ostringstream out;
  if (ended_early(o)) {
    // measured: how far the run got, not a statement about samples it never reached
    out << "the run ended before the decay could be fitted: the disagreement fell only to "
        << 100.0 * o.final_disagreement / o.initial_disagreement << "% of its start (" << o.final_disagreement
        << " of " << o.initial_disagreement << " m); run longer";
    return out.str();
  }
  out << "too few samples between 1% of the initial disagreement and the arithmetic's floor to fit a rate ("
      << o.times.size() << " samples in all)";
  return out.str();
}

std::string rate_not_comparable_label(const ConsensusOutcome& o) {
  if (o.rate_comparable()) return "";
  std::ostringstream out;
  out.precision(3);
  if (o.split)
    out << "network split at t = " << o.split->at << " s";
  else if (o.blocked)
    out << "blocked by contact";
  else if (o.network_changed)
    out << "network changed";
  else if (o.predicted.kind == ConsensusPrediction::Kind::none)
    out << "no rate predicted";
  else if (o.repulsion)
    out << "settles apart";
  else if (ended_early(o))
    out << "ended at " << 100.0 * o.final_disagreement / o.initial_disagreement << "% of d₀";
  else
    out << "too few samples to fit";
  return out.str();
}

std::string consensus_verdict(const ConsensusOutcome& o) {
  return verdict_text(o);
}

Finding consensus_finding(const ConsensusOutcome& o) {
  Finding f;
  f.analysis = "consensus";
  f.statements = {verdict_text(o)};
  std::ostringstream why;
  if (o.blocked) {
    f.outcome = "blocked";
    why << "contact blocked it at " << o.blocked->distance << " m from t = " << o.blocked->since << " s";
  } else if (o.split) {
    f.outcome = "split";
    why << "the network split at t = " << o.split->at << " s, " << o.split->groups.size() << " groups at the end";
  } else if (o.nothing_to_agree_on()) {
    f.outcome = "nothing_to_agree_on";
  } else if (o.predicted.kind == ConsensusPrediction::Kind::per_component) {
    f.outcome = o.time_to_consensus ? "components_met" : "not_reached";
    why << "no common point: the graph at t = 0 has " << o.predicted.groups.size() << " components"
        << (o.time_to_consensus ? ", each met at its own" : ", and they did not meet within the run");
  } else if (o.time_to_consensus) {
    f.outcome = "reached";
  } else {
    f.outcome = "not_reached";
    why << "no consensus within the run (disagreement " << o.final_disagreement << " m at the end, tolerance "
        << o.tolerance << " m)";
  }
  f.shortfall = why.str();
  f.achieved = f.shortfall.empty();
  return f;
}

}  // namespace swarmbox
