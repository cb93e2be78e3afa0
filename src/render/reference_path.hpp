#pragma once
// The path a flock's moving reference stands for, as trajectories.png draws it.
#include <optional>

#include "swarmbox/sim/record.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct ReferenceCircle {
  Vec2 centre;    ///< [m]
  double radius;  ///< R [m]
};

/// The circle of a flocking world's `reference`, or none (no reference, ω = 0, or a gain of 0).
/// Olfati-Saber's γ-agent runs on q_r(t) = R (cos ωt, sin ωt) about the origin. Reynolds' reference
/// is a velocity only, so its circle has no place of its own: it is drawn about the centre of the
/// centroid's last full turn in the record (the centre the run settled on), or, for a run shorter
/// than a turn, the centre the first-order lag predicts from the initial centroid and mean velocity.
std::optional<ReferenceCircle> reference_circle(const World& world, const Record& record);

}  // namespace swarmbox
