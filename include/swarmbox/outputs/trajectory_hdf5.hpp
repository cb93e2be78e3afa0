#pragma once
// trajectory.h5: the trajectory as HDF5 arrays (docs/outputs.md has the schema). Datasets
//   step (T) int64, t (T), position (T, N, 2), velocity (T, N, 2), heading (T, N), control (T, N, 2),
//   and speed (T, N) where a robot's speed is a state (a unicycle's; an integrator's is ‖velocity‖)
//   — float64, the same numbers as trajectory.csv's columns, bit for bit —
// chunked and compressed (shuffle + deflate, filters every HDF5 reader has: h5py, Matlab, pandas
// through h5py), written chunk by chunk while the run goes: memory does not grow with T. The
// file's attributes: name, dt, robots, every, model (one per robot), swarmbox_version, schema.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// The `schema` attribute of the files this version writes. /2 stores `speed` only where some
/// robot's speed is a state (a unicycle's); otherwise it is ‖velocity‖, which readers recompute.
inline constexpr const char* kTrajectoryHdf5Schema = "swarmbox-trajectory/2";
/// The schema of the files earlier versions wrote (speed always stored); still read.
inline constexpr const char* kTrajectoryHdf5SchemaV1 = "swarmbox-trajectory/1";

/// Whether every robot's speed is the norm of its velocity (integrators only: set_velocity):
/// trajectory.h5 then has no speed dataset, which readers recompute bit for bit.
inline bool speed_is_velocity_norm(const World& world) {
  for (const Robot& r : world.robots)
    if (r.model != Model::single_integrator && r.model != Model::double_integrator) return false;
  return true;
}

class TrajectoryHdf5Writer final : public StepObserver {
 public:
  /// Records every `every`-th step and always the last one (world.time.steps), into a temporary
  /// file without a name (nothing is left behind by a killed run) until copy_to().
  TrajectoryHdf5Writer(const World& world, std::int64_t every);
  ~TrajectoryHdf5Writer() override;
  TrajectoryHdf5Writer(const TrajectoryHdf5Writer&) = delete;
  TrajectoryHdf5Writer& operator=(const TrajectoryHdf5Writer&) = delete;
  void observe(const State& state, const Controls& u) override;
  bool reads_headings(std::int64_t step) const override;  ///< at the recorded steps
  /// Completes the file (the steps still buffered, the library's last writes) and copies it to
  /// `target` atomically. Once only: the file is closed after.
  void copy_to(const std::filesystem::path& target, CancelFlag cancel = {});

  /// Robots per chunk and steps per chunk, as the writer chooses them for N robots.
  static std::pair<std::size_t, std::size_t> chunk_shape(std::size_t robots);

 private:
  struct File;
  std::unique_ptr<File> file_;
};

/// Reads trajectory.h5 into a Record, at most `max_samples` evenly spaced recorded steps (the
/// first and last kept). Throws std::invalid_argument naming the file and what is wrong with it:
/// datasets of other shapes than the world's robots, steps that do not increase or pass the
/// world's last, times that are not finite and increasing.
Record read_trajectory_hdf5(const std::filesystem::path& file, const World& world, std::size_t max_samples);

/// What a trajectory file must hold, where its world is not loaded (sb.load_run): robots per
/// step, the run's last step, and whether a missing speed dataset may stand for ‖velocity‖.
struct TrajectoryShape {
  std::size_t robots = 0;
  std::int64_t last_step = 0;
  bool speed_may_be_velocity_norm = true;
};
Record read_trajectory_hdf5(const std::filesystem::path& file, const TrajectoryShape& shape, std::size_t max_samples);

}  // namespace swarmbox
