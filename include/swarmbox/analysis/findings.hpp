#pragma once
// What each analysis concluded, in its own words, stated once: the outcome (a word for machines),
// whether what it looks for happened, the sentences, and what it assumed. `swarmbox run`, report.html,
// summary.json's findings, `swarmbox test`'s unchecked lines, figures and compare all print these;
// none composes a verdict of its own from the outcome's fields.
#include <string>
#include <vector>

#include "swarmbox/analysis/arrival.hpp"
#include "swarmbox/analysis/consensus_metrics.hpp"
#include "swarmbox/analysis/flocking_metrics.hpp"
#include "swarmbox/analysis/navigation_metrics.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct RunResult;

struct Finding {
  std::string analysis;  ///< "navigation", "arrival", "formation", "consensus", "flocking"
  /// one word: "reached", "not_reached", "split", "blocked", "aligned", "fragmented", "formed", ...
  std::string outcome;
  bool achieved = true;                 ///< what the analysis looks for happened
  std::vector<std::string> statements;  ///< the verdict lines, the measured outcome first
  std::string shortfall;                ///< when not achieved: what fell short, in a phrase
  /// why the analysis attached and what it assumes, when the world's own law did not drive the run
  std::vector<std::string> assumptions;
};

/// Every analysis's finding on the run, in the order `swarmbox run` prints them.
std::vector<Finding> findings_of(const World& world, const RunResult& result);

/// "0–4, 7, 9–11": robots as ranges, at most six of them before "… (N robots)"
std::string robot_ranges(const std::vector<int>& members);

/// "predicted by LAW, for comparison: another law drove the run"
std::string for_comparison(const std::string& prediction_of);

// consensus_findings.cpp
/// The consensus verdict: what the robots did first, then the prediction for the network at t = 0.
std::string consensus_verdict(const ConsensusOutcome& outcome);
/// Why the measured rate cannot be set beside the predicted one (summary.json's
/// rate_not_comparable_because), computed from the run; "" when it can.
std::string rate_not_comparable_because(const ConsensusOutcome& outcome);
/// The same in a few words, for a legend: "network split at t = 0.48 s", "ended at 62% of d₀"
std::string rate_not_comparable_label(const ConsensusOutcome& outcome);
Finding consensus_finding(const ConsensusOutcome& outcome);

// flocking_findings.cpp
std::string flocking_verdict(const FlockingOutcome& outcome);
Finding flocking_finding(const FlockingOutcome& outcome);

// navigation_findings.cpp
/// One sentence per robot on how its navigation ended (one for the swarm beyond ten robots).
std::vector<std::string> navigation_verdicts(const World& world, const NavigationOutcome& outcome);
Finding navigation_finding(const World& world, const NavigationOutcome& outcome);
Finding arrival_finding(const ArrivalOutcome& outcome);

}  // namespace swarmbox
