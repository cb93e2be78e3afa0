#include "swarmbox/outputs/outputs.hpp"

#include <sstream>
#include <stdexcept>

#include "spool_file.hpp"
#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/outputs/metrics_csv.hpp"
#include "swarmbox/outputs/report_html.hpp"
#include "swarmbox/outputs/summary_detail.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/outputs/trajectory_hdf5.hpp"
#include "swarmbox/render/pictures.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

void check_size(const OutputOptions& o) {
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192 || o.width % 2 || o.height % 2)
    throw std::invalid_argument("picture size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                ": width and height must be even numbers from 16 to 8192");
}

}  // namespace

OutputRecorder::OutputRecorder(const World& world, const OutputOptions& options)
    : options_(options), every_(csv_stride(world, options.every)) {
  check_size(options);
  if (options.plots || options.frames || options.video) record_.emplace(world);
  if (options.frames || options.video) {
    if (!(options.fps > 0.0) || !(options.speed > 0.0)) throw std::invalid_argument("fps and speed must be > 0");
    // refused before the run, not by the encoder after it: its time base is 1/fps as a fraction
    // of whole numbers up to 100,000
    if (!(options.fps >= kMinFps && options.fps <= kMaxFps))
    {
      std::ostringstream given;
      given << "fps " << options.fps << ": frames per second must be from " << kMinFps << " to " << kMaxFps
            << " (at most " << 1.0 / kMinFps << " s between frames)";
      throw std::invalid_argument(given.str());
    }
    frames_.emplace(world, options.fps, options.speed);
  }
  if (!options.csv && !options.hdf5) throw std::invalid_argument("a run writes its trajectory as csv, hdf5 or both");
  if (options.csv) {
    spool_ = std::make_unique<SpoolFile>();
    csv_ = std::make_unique<TrajectoryCsvWriter>(spool_->stream(), every_, world.time.steps);
  }
  if (options.hdf5) hdf5_ = std::make_unique<TrajectoryHdf5Writer>(world, every_);
}

OutputRecorder::~OutputRecorder() = default;

bool OutputRecorder::reads_headings(std::int64_t step) const {
  return (csv_ && csv_->reads_headings(step)) || (hdf5_ && hdf5_->reads_headings(step)) ||
         (record_ && record_->reads_headings(step)) || (frames_ && frames_->reads_headings(step));
}

void OutputRecorder::observe(const State& state, const Controls& u) {
  if (csv_) csv_->observe(state, u);
  if (hdf5_) hdf5_->observe(state, u);
  if (record_) record_->observe(state, u);
  if (frames_) frames_->observe(state, u);
}

OutputsWritten OutputRecorder::write(const fs::path& folder, const OutputOptions& o, const World& world,
                                     const RunResult& result, CancelFlag cancel) {
  check_size(o);
  const std::int64_t every = csv_stride(world, o.every);
  if (every != every_)
    throw std::invalid_argument("trajectory.csv was recorded every " + std::to_string(every_) + " steps, not every " +
                                std::to_string(every) + ": ask for it when recording");
  if ((o.csv && !csv_) || (o.hdf5 && !hdf5_))
    throw std::invalid_argument(std::string("trajectory.") + (o.csv && !csv_ ? "csv" : "h5") +
                                " was not recorded: ask for its format when recording");
  if (o.frames || o.video) {
    if (!frames_)
      throw std::invalid_argument(
          "frames and video need the frames recorded during the run: ask for them (frames or video) when recording");
    if (o.fps != options_.fps || o.speed != options_.speed)
      throw std::invalid_argument("frames were recorded at another fps or speed than asked for now");
  }
  if ((o.plots || o.frames || o.video) && !record_)
    throw std::invalid_argument(
        "figures need the series recorded during the run: ask for plots, frames or video when recording");
  fs::create_directories(folder);
  OutputsWritten written;
  written.every = every;
  if (record_)
    written.pictures = write_pictures(world, *record_, frames_ ? &*frames_ : nullptr, result, o, folder, cancel);
  if (o.csv) {
    written.trajectory = folder / "trajectory.csv";
    csv_->flush();
    spool_->copy_to(written.trajectory, cancel);
  }
  if (o.hdf5) {
    written.trajectory_h5 = folder / "trajectory.h5";
    hdf5_->copy_to(written.trajectory_h5, cancel);
    if (!o.csv) written.trajectory = written.trajectory_h5;
  }
  if (!world.yaml.empty()) {  // empty for a World built in code rather than read from YAML
    written.world = folder / "world.yaml";
    write_file_atomically(written.world, world.yaml);
  }
  if (const std::string metrics = metrics_csv(result); !metrics.empty()) {
    written.details.push_back(folder / "metrics.csv");
    write_file_atomically(written.details.back(), metrics);
  }
  written.summary = folder / "summary.json";
  for (const auto& [name, content] : summary_detail_files(world, result)) {
    cancel.check();
    write_file_atomically(folder / name, content);
    written.details.push_back(folder / name);
  }
  const Json summary = summary_json(world, result);
  write_file_atomically(written.summary, summary.dump(2) + "\n");
  cancel.check();
  written.report = folder / "report.html";  // last: it shows every file above
  write_file_atomically(written.report, run_report_html(world, result, summary, written));
  return written;
}

}  // namespace swarmbox
