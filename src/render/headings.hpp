#pragma once
// Headings as figures show them: wrapped to (−π, π] (the lab's θ(0) = π question lives in the first
// seconds, which an unwrapped angle drifting to ±200 rad squashes), and held while a robot rests,
// where a turning law spins θ about a goal it already sits on.
#include <cstddef>
#include <vector>

#include "swarmbox/sim/record.hpp"
#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Below this speed [m/s] a robot counts as at rest.
inline constexpr double kRestSpeed = Record::kRestSpeed;

/// An angle in (−π, π].
double wrap_angle(double angle);

/// Robot `robot`'s heading at every sample of the record, held at its last value while |v| <
/// kRestSpeed (from the sample it comes to rest until it moves again), then wrapped to (−π, π]
/// unless `unwrap`. Throws std::logic_error for a record without a heading series.
/// With `hold` false, every sample's own heading: a law with heading goals (go_to_pose) turns at
/// rest on purpose, and holding would show headings the robots do not end with.
std::vector<double> shown_headings(const Record& record, std::size_t robot, bool unwrap = false, bool hold = true);

/// Whether figures hold the heading at rest for this world: not when its law steers to headings.
bool holds_heading_at_rest(const World& world);

/// The heading robot i's end glyph shows: where it came to rest when held, else its last one.
double shown_end_heading(const Record& record, std::size_t robot, bool hold);

/// A wrapped angle series (t, θ) cut where it wraps, each piece reaching the ±π edge it leaves by,
/// so no line joins π to −π.
std::vector<std::vector<Vec2>> angle_pieces(const std::vector<double>& time, const std::vector<double>& angle);

}  // namespace swarmbox
