// The Simulation's members that write what `swarmbox run` writes: the output layer, a client of
// the loop (which records nothing of its own formats).
#include "../sim/simulation_impl.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/outputs/summary_json.hpp"

namespace swarmbox {

void Simulation::record_outputs(const OutputOptions& outputs) {
  if (impl_->observed_any)
    throw std::logic_error("record_outputs(): the run has begun; outputs are recorded from its first step");
  if (impl_->recorder) std::erase(impl_->observers, impl_->recorder.get());
  impl_->recorder = std::make_unique<OutputRecorder>(impl_->world, outputs);
  impl_->observers.push_back(impl_->recorder.get());
}

std::optional<OutputOptions> Simulation::recorded_outputs() const {
  if (!impl_->recorder) return std::nullopt;
  return static_cast<const OutputRecorder&>(*impl_->recorder).options();
}

Json Simulation::summary() const {
  return summary_json(impl_->world, result());
}

namespace {

OutputRecorder& recorder_of(const std::unique_ptr<StepObserver>& recorder) {
  if (!recorder)
    throw std::logic_error(
        "write_outputs(): nothing was recorded; construct the Simulation with OutputOptions (or call "
        "record_outputs() before the first step)");
  return static_cast<OutputRecorder&>(*recorder);  // record_outputs() made it
}

}  // namespace

OutputsWritten Simulation::write_outputs(const std::filesystem::path& folder) const {
  return write_outputs(folder, recorder_of(impl_->recorder).options());
}

OutputsWritten Simulation::write_outputs(const std::filesystem::path& folder, const OutputOptions& options) const {
  recorder_of(impl_->recorder);  // nothing recorded: say so before touching the folder
  OutputTransaction into(folder, run_claim(impl_->world.source));
  return write_outputs(into, options);
}

OutputsWritten Simulation::write_outputs(OutputTransaction& into, const OutputOptions& options,
                                         CancelFlag cancel) const {
  OutputRecorder& recorder = recorder_of(impl_->recorder);
  if (!impl_->observed_any) throw std::logic_error("write_outputs(): the run has not taken a step yet");
  if (impl_->failure) throw std::logic_error("write_outputs(): the run failed: " + *impl_->failure);
  OutputsWritten written;
  try {
    written = recorder.write(into.folder(), options, impl_->world, result(), cancel);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const RunCancelled*>(&e)) throw;
    // name the files where they were going, not where they were being written
    std::string what = e.what();
    const std::string temporary = into.folder().string(), target = into.target().string();
    for (std::size_t at = what.find(temporary); at != std::string::npos; at = what.find(temporary, at))
      what.replace(at, temporary.size(), target);
    throw std::runtime_error("cannot write the outputs into " + target + ": " + what + "; " + target + " is as it was");
  }
  cancel.check();
  into.commit();
  // report where the files are now
  auto moved = [&](const std::filesystem::path& p) {
    return p.empty() ? p : into.target() / p.lexically_relative(into.folder());
  };
  written.trajectory = moved(written.trajectory);
  written.trajectory_h5 = moved(written.trajectory_h5);
  written.summary = moved(written.summary);
  written.world = moved(written.world);
  for (auto& f : written.details) f = moved(f);
  for (auto& f : written.pictures.figures) f = moved(f);
  written.pictures.video = moved(written.pictures.video);
  written.report = moved(written.report);
  return written;
}

}  // namespace swarmbox
