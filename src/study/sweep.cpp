#include "swarmbox/study/sweep.hpp"

#include <charconv>
#include <cmath>

#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/study/study_outputs.hpp"

namespace swarmbox {
namespace fs = std::filesystem;

Sweep run_sweep(const std::string& world_file, const std::vector<Override>& overrides, const StudySpec& spec,
                const fs::path& folder, const SweepOptions& options) {
  const CancelFlag cancel(options.cancel);
  Sweep sweep;
  auto study = std::make_shared<const Study>(world_file, overrides, spec);
  sweep.numeric = study->numeric(0);
  for (std::size_t i = 0; i < study->size(); ++i) {
    cancel.check();
    if (options.on_variant) options.on_variant(i);
    const StudyRun plan = study->run(i);
    SweepRow row;
    row.value = spec.axes[0].values[plan.values[0]];
    row.label = plan.label;
    row.folder = plan.folder;
    row.x = study->x(0, plan.values[0]);
    RunStudyOptions run{folder, options.outputs, options.cancel, &row.result, &row.world};
    row.row = run_study_run(*study, i, run);
    if (!row.row.error.empty()) throw std::runtime_error(row.label + ": " + row.row.error);
    sweep.rows.push_back(std::move(row));
  }
  sweep.study = std::move(study);
  return sweep;
}

std::string sweep_csv(const Sweep& sweep) {
  std::vector<StudyRow> rows;
  for (const SweepRow& r : sweep.rows) rows.push_back(r.row);
  return study_csv(*sweep.study, rows);
}

}  // namespace swarmbox
