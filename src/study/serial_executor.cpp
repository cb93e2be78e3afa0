#include <algorithm>

#include "swarmbox/study/study_executor.hpp"

namespace swarmbox {

std::vector<StudyRow> run_serially(const Study& study, const std::vector<std::size_t>& todo,
                                   const ExecutorOptions& options) {
  std::vector<StudyRow> rows;
  for (std::size_t index : todo) {
    CancelFlag(options.run.cancel).check();
    rows.push_back(run_study_run(study, index, options.run));
    if (options.on_row) options.on_row(rows.back());
  }
  std::sort(rows.begin(), rows.end(), [](const StudyRow& a, const StudyRow& b) { return a.index < b.index; });
  return rows;
}

}  // namespace swarmbox
