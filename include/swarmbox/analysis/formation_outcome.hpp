#pragma once
// What the formation analysis measured: how far the network's listed pairs are from their target
// distances, max |‖p_j − p_i‖ − d_ij|, at the start, at the end, and when it first fell within tolerance.
#include <optional>

namespace swarmbox {

struct FormationOutcome {
  double tolerance = 0.0;              ///< "formed" within this [m]
  double initial_error = 0.0, final_error = 0.0;  ///< [m]
  std::optional<double> time_formed;   ///< first time the error was within tolerance [s]
  double measured_ahead = 0.0;         ///< of the points this far ahead of the axles (controller.mapping) [m]
  bool formed() const { return final_error <= tolerance; }
};

}  // namespace swarmbox
