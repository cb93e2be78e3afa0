#pragma once
// JUnit XML, the report CI systems read (GitLab, Jenkins, GitHub's test reporters): one testsuite
// per world file, one testcase per scenario (world and seed), a failure naming every check that
// failed with what was measured, system-out with the run's verdicts.
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/expectation.hpp"

namespace swarmbox {

/// One scenario of `swarmbox test`: a world file run with one seed.
struct ScenarioReport {
  std::string file;                 ///< the world file, as given
  std::string name;                 ///< its id: "worlds/x.yaml", or "worlds/x.yaml[seed 3]"
  std::string seed;                 ///< the seed it ran with
  bool skipped = false;             ///< the world has no expect:
  std::string error;                ///< the run failed (a blow-up, a law's exception): not a check's failure
  std::vector<CheckResult> checks;  ///< each check, judged
  std::vector<std::string> verdicts;
  /// what its analyses judged not achieved that no check holds it to (unchecked_outcomes)
  std::vector<std::string> unchecked;
  double seconds = 0.0;
  /// its outputs could not be kept under test --out (a full disk): the verdict stands, the folder
  /// is not committed
  std::string outputs_error;
  bool passed() const;
};

/// The report's text (UTF-8, escaped); `seconds`: the whole session's wall time.
std::string junit_xml(const std::vector<ScenarioReport>& scenarios, double seconds);

/// Whether a file is a JUnit report `swarmbox test` wrote (what --junit may replace).
bool is_junit_report(const std::filesystem::path& file);

}  // namespace swarmbox
