#pragma once
// Backends advance the state by one step under given controls. Two of them, behind one interface:
// the exact Euler discretization (double precision, no bodies) and Box2D (circle bodies, contacts).
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/sim/collision.hpp"
#include "swarmbox/sim/pending_headings.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class Backend {
 public:
  virtual ~Backend() = default;

  /// Advances the state from step k to k+1 under u(k), with the velocity fields already at step k.
  virtual void step(const Controls& u, State& state) = 0;

  /// Called once after the last step: flushes what the backend still holds about the final state.
  virtual void finish() {}

  /// Pairs whose contact Box2D began, one entry per begin event (empty for euler).
  virtual const std::vector<BodyPair>& contact_begins() const;

  /// Things the user should know about the run, found while stepping.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// From now on integrators' headings are noted in `pending` (which must outlive the backend),
  /// not taken at every step.
  void defer_headings(PendingHeadings* pending) { pending_ = pending; }

 protected:
  std::vector<std::string> warnings_;
  PendingHeadings* pending_ = nullptr;
};

/// The backend the world asks for, with bodies placed at the initial state.
std::unique_ptr<Backend> make_backend(const World& world, const State& initial);

}  // namespace swarmbox
