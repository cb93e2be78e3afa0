#pragma once
// `mpirun -n K swarmbox sweep ...`: the study's runs spread over the ranks of an MPI job. MPI is
// optional at configure time (SWARMBOX_HAVE_MPI); without it an MPI launch runs the study in each
// rank alone, and says so.
#include <string>
#include <vector>

#include "swarmbox/study/study_executor.hpp"

namespace swarmbox {

/// An MPI job, when this process is one of its ranks: MPI is initialised only when swarmbox was
/// built with MPI and the environment says mpirun (or srun) started it, so a plain `swarmbox`
/// never touches MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// MPI lets a second thread call it (rank 0's dispatcher; without it rank 0 only dispatches).
  bool threads() const { return threads_; }
  /// Rank 0's text, on every rank.
  void broadcast(std::string& text) const;
  /// Rank 0's flag: every rank gets it (collective).
  bool broadcast(bool flag) const;
  /// Ends the whole job (a rank that cannot go on: the others would wait for it forever).
  [[noreturn]] void abort(int status) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false, threads_ = false;
};

/// Built with MPI support (configure time)?
bool mpi_built();

/// Every rank calls it. Rank 0 hands out `todo` one run at a time to whichever rank asks next (runs
/// differ in cost), runs its share too, and gathers the rows: returned in run order, and handed to
/// on_row as they arrive. The other ranks run what they are given (writing run folders into
/// options.run.folder themselves) and return nothing. A failed run is a row with its error; an
/// interruption on any rank stops the handing out, and RunCancelled is thrown on rank 0 once every
/// rank has stopped.
std::vector<StudyRow> run_over_ranks(const MpiSession& mpi, const Study& study, const std::vector<std::size_t>& todo,
                                     const ExecutorOptions& options);

}  // namespace swarmbox
