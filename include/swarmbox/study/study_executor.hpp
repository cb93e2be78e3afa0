#pragma once
// Who runs a study's runs: this process one after another or on N threads (here), or every rank of an MPI job
// (the command line's src/cli/mpi_study.hpp). Either way each finished row is handed to on_row as it arrives (rank 0's
// journal) and the rows come back in run order, so what is written never depends on the executor.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/study/study.hpp"

namespace swarmbox {

struct ExecutorOptions {
  RunStudyOptions run;                          ///< where run outputs go, what they hold, the cancel flag
  std::function<void(const StudyRow&)> on_row;  ///< each finished row, in the order they finish
};

/// Runs `todo` (run indices) in this process; the rows in run order.
std::vector<StudyRow> run_serially(const Study& study, const std::vector<std::size_t>& todo,
                                   const ExecutorOptions& options);

/// The same on `jobs` threads at once (swarmbox sweep -j N); the same rows. on_row is called from
/// those threads, one call at a time. An exception (RunCancelled, StudyFailure) stops every thread
/// after its current run and is rethrown; rows finished meanwhile are dropped, not journaled.
std::vector<StudyRow> run_in_threads(const Study& study, const std::vector<std::size_t>& todo,
                                     const ExecutorOptions& options, std::size_t jobs);

}  // namespace swarmbox
