#pragma once
// What a run writes — trajectory.csv, summary.json, the figures, frames and video — and the
// recorder that keeps, while the run goes, what those files need. `swarmbox run`, the Python
// module and user code all write through here, so their outputs are the same bytes.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct OutputsWritten {
  std::filesystem::path trajectory, summary;   ///< trajectory: trajectory.csv, or trajectory.h5 without it
  std::filesystem::path trajectory_h5;         ///< trajectory.h5 when asked for (OutputOptions::hdf5)
  std::filesystem::path world;                 ///< world.yaml: the document as run (World::yaml)
  std::filesystem::path report;                ///< report.html: the page showing all of the above (report_html.hpp)
  std::vector<std::filesystem::path> details;  ///< robots.csv, contacts.csv: for big swarms (summary_detail.hpp)
  std::int64_t every = 1;                      ///< the stride trajectory.csv was written with
  PicturesWritten pictures;
};

class SpoolFile;
class TrajectoryCsvWriter;
class TrajectoryHdf5Writer;

/// Keeps what the outputs need while the run goes: trajectory.csv's rows and trajectory.h5's chunks
/// (each in a temporary file, never all in memory), the figures' decimated series, and the video frames' states.
class OutputRecorder final : public StepObserver {
 public:
  OutputRecorder(const World& world, const OutputOptions& options);
  ~OutputRecorder() override;
  void observe(const State& state, const Controls& u) override;
  bool reads_headings(std::int64_t step) const override;

  const OutputOptions& options() const { return options_; }
  std::int64_t every() const { return every_; }

  /// Writes every output into `folder` (an OutputTransaction's, normally). `options` must ask
  /// for no more than was recorded: the same CSV stride, and frames or video only when they were
  /// recorded at the same fps and speed, and figures only when plots, frames or video were asked
  /// for when recording (std::invalid_argument says what differs).
  OutputsWritten write(const std::filesystem::path& folder, const OutputOptions& options, const World& world,
                       const RunResult& result, CancelFlag cancel = {});

 private:
  OutputOptions options_;
  std::int64_t every_;
  std::unique_ptr<SpoolFile> spool_;
  std::unique_ptr<TrajectoryCsvWriter> csv_;
  std::unique_ptr<TrajectoryHdf5Writer> hdf5_;
  std::optional<Record> record_;  // the figures' series: only when pictures were asked for
  std::optional<FrameRecord> frames_;
};

}  // namespace swarmbox
