#pragma once
// trajectory.csv, long format: one row per robot per recorded step, header
// step,t,robot,x,y,theta,v,vx,vy,ux,uy. Numbers are written in their shortest exact form
// (t to 12 significant digits), so the same run gives the same bytes.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox {

inline constexpr const char* kTrajectoryHeader = "step,t,robot,x,y,theta,v,vx,vy,ux,uy";

class TrajectoryCsvWriter final : public StepObserver {
 public:
  /// Records every `every`-th step, and always the last one (step `last_step`).
  TrajectoryCsvWriter(std::ostream& out, std::int64_t every, std::int64_t last_step);
  void observe(const State& state, const Controls& u) override;
  bool reads_headings(std::int64_t step) const override { return step % every_ == 0 || step == last_step_; }
  /// Writes what is buffered to the stream.
  void flush();

 private:
  std::ostream& out_;
  std::int64_t every_, last_step_;
  std::string buffer_;
  std::vector<PerWorker<std::string>> parts_;  // each worker's rows of a step
};

/// Appends the shortest decimal text that reads back as exactly `value`.
void append_number(std::string& out, double value);

}  // namespace swarmbox
