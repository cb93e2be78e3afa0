#pragma once
// The swarmbox command line: `swarmbox run WORLD`, `swarmbox check WORLD`.
namespace swarmbox::cli {

/// Exit statuses, documented in the README.
enum ExitStatus : int {
  kOk = 0,
  kFailure = 1,        ///< an I/O or internal error
  kBadInput = 2,       ///< a malformed world, a bad --set, or bad command-line usage
  kCollided = 3,       ///< --fail-on-collision and something touched
  kBlowUp = 4,         ///< the state became NaN or infinite
  kNoTests = 5,        ///< `swarmbox test` found no world to test (pytest's "no tests ran")
  kInterrupted = 130,  ///< SIGINT or SIGTERM; no output written
};

/// Runs the command line; the executable's main() and the tests both call this.
int run_cli(int argc, const char* const* argv);

}  // namespace swarmbox::cli
