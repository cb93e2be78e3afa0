#pragma once
// A family of runs: one world, one key, a list of values (`swarmbox sweep`). Each variant is the
// world with `--set KEY=VALUE`, validated like any world.
#include <functional>
#include <string>
#include <vector>

#include "swarmbox/io/world_loader.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox {

struct SweepRow {
  std::string value;  ///< as given
  double x = 0.0;     ///< the value as a number, or its position in the list when it is not one
  World world;
  RunResult result;
};

struct Sweep {
  SweepSpec spec;
  std::vector<SweepRow> rows;
  bool numeric = true;  ///< every value is a number
};

/// Runs every variant; `on_variant(i)` is called before variant i.
Sweep run_sweep(const std::string& world_file, const std::vector<Override>& overrides, const SweepSpec& spec,
                const std::function<void(std::size_t)>& on_variant = {});

/// One row per variant: the value, the robot count, collisions, and the controller's outcome.
std::string sweep_csv(const Sweep& sweep);

}  // namespace swarmbox
