// The MPI executor: dynamic scheduling with rank 0 as the dispatcher. Rank 0's dispatcher thread
// answers each "next, please" with a run index or −1 for "no more" and gathers the rows the ranks
// send as they finish; rank 0's main thread takes runs from the same queue directly. The dispatcher polls (MPI_Iprobe
// and a sleep of 0.1 ms) rather than blocking in MPI_Recv, which would spin a core the runs need.
#include "mpi_study.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#ifdef SWARMBOX_HAVE_MPI
#include <mpi.h>
#endif

namespace swarmbox {
namespace {

// a row as it travels: its sweep.csv line, then the rank and wall time
std::string pack(const Study& study, const StudyRow& row) {
  char timing[64];
  std::snprintf(timing, sizeof timing, "\n%d %.17g", row.rank, row.wall_seconds);
  return study.csv_line(row) + timing;
}

StudyRow unpack(const Study& study, const std::string& text) {
  const auto newline = text.rfind('\n');
  if (newline == std::string::npos) throw std::runtime_error("a malformed row from a rank");
  StudyRow row = study.parse_csv_line(text.substr(0, newline));
  std::istringstream timing(text.substr(newline + 1));
  timing >> row.rank >> row.wall_seconds;
  return row;
}

#ifdef SWARMBOX_HAVE_MPI
// K ranks on one machine each start as many threads as it has cores (swarmbox's workers, llvmpipe's
// rasterizer): K² threads on K cores, which costs more than it gives. Each rank takes its share
// instead, unless told otherwise (SWARMBOX_THREADS, LP_NUM_THREADS). Outputs do not depend on it.
void share_cores_with_local_ranks() {
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  if (!local) local = std::getenv("MPI_LOCALNRANKS");
  const long ranks = local ? std::strtol(local, nullptr, 10) : 0;
  if (ranks <= 1) return;
  const long cores = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()));
  const std::string share = std::to_string(std::max(1L, cores / ranks));
  setenv("SWARMBOX_THREADS", share.c_str(), 0);  // 0: what the user set stays
  setenv("LP_NUM_THREADS", share.c_str(), 0);
}
#endif

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

#ifdef SWARMBOX_HAVE_MPI

namespace {
// a worker's messages to rank 0: "one more run, please", a finished row, "I was interrupted",
// "I am done"; rank 0's answer to an ask: a run index, or −1 for "no more"
constexpr int kAsk = 1, kRow = 2, kInterrupted = 3, kDone = 4, kAnswer = 5, kFailed = 6;
// asks a worker keeps outstanding: the next run is on its way while this one runs, so a rank never
// waits for rank 0's dispatcher (which naps up to 1 ms when idle) between runs
constexpr int kAhead = 2;
}  // namespace

bool mpi_built() {
  return true;
}

MpiSession::MpiSession() {
  if (!launched_by_mpi()) return;
  share_cores_with_local_ranks();
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  threads_ = provided >= MPI_THREAD_SERIALIZED;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (initialised_) MPI_Finalize();
}

void MpiSession::broadcast(std::string& text) const {
  if (!active()) return;
  long long size = static_cast<long long>(text.size());
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(size));
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD);
}

bool MpiSession::broadcast(bool flag) const {
  if (!active()) return flag;
  int value = flag ? 1 : 0;
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value != 0;
}

void MpiSession::abort(int status) const {
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

std::vector<StudyRow> run_over_ranks(const MpiSession& mpi, const Study& study, const std::vector<std::size_t>& todo,
                                     const ExecutorOptions& options) {
  if (!mpi.active()) return run_serially(study, todo, options);
  const CancelFlag cancel(options.run.cancel);

  if (mpi.rank() != 0) {
    // a worker: keep kAhead asks outstanding, run what comes back, send each row, until told "no more"
    const auto send = [](int tag, const std::string& text) {
      MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
    };
    int pending = 0;
    bool no_more = false;
    std::deque<std::size_t> mine;
    for (int i = 0; i < kAhead; ++i, ++pending) send(kAsk, "");
    bool interrupted = false;
    std::string failed;  // a failure outside the world: this rank stops, rank 0 stops the study
    for (;;) {
      // the answers: wait while there is nothing to run, take the ones already there otherwise
      for (;;) {
        if (pending == 0) break;
        int ready = 1;
        if (!mine.empty()) MPI_Iprobe(0, kAnswer, MPI_COMM_WORLD, &ready, MPI_STATUS_IGNORE);
        if (!ready) break;
        long long answer = -1;
        MPI_Recv(&answer, 1, MPI_LONG_LONG, 0, kAnswer, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        --pending;
        if (answer < 0)
          no_more = true;
        else
          mine.push_back(static_cast<std::size_t>(answer));
      }
      if (mine.empty() || interrupted) break;
      const std::size_t index = mine.front();
      mine.pop_front();
      try {
        StudyRow row = run_study_run(study, index, options.run);
        row.rank = mpi.rank();
        send(kRow, pack(study, row));
        if (!no_more) {
          send(kAsk, "");
          ++pending;
        }
      } catch (const RunCancelled&) {
        interrupted = true;  // stop the study: rank 0 answers "no more" from now on
        send(kInterrupted, "");
      } catch (const StudyFailure& e) {
        interrupted = true;
        failed = "rank " + std::to_string(mpi.rank()) + ": " + e.what();
        send(kFailed, failed);
      }
    }
    for (; pending > 0; --pending) {  // every ask is answered before this rank leaves
      long long answer = -1;
      MPI_Recv(&answer, 1, MPI_LONG_LONG, 0, kAnswer, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
    send(kDone, "");
    if (!failed.empty()) throw StudyFailure(failed);
    if (interrupted) throw RunCancelled();
    return {};
  }

  // rank 0: the queue, the rows, and a dispatcher serving the other ranks
  std::mutex mutex;
  std::deque<std::size_t> queue(todo.begin(), todo.end());
  std::vector<StudyRow> rows;
  bool stopping = false;
  std::string failure;
  const auto next = [&]() -> long long {
    const std::lock_guard<std::mutex> lock(mutex);
    if (stopping || cancel.raised() || queue.empty()) return -1;
    const std::size_t i = queue.front();
    queue.pop_front();
    return static_cast<long long>(i);
  };
  // a row journaled; false when the journal cannot be written (the study then stops)
  const auto finished = [&](StudyRow row) {
    const std::lock_guard<std::mutex> lock(mutex);
    try {
      if (options.on_row) options.on_row(row);
    } catch (const StudyFailure& e) {
      if (failure.empty()) failure = e.what();
      stopping = true;
      return;
    }
    rows.push_back(std::move(row));
  };
  const auto dispatch = [&] {
    int done = 0, nap = 50;  // µs
    while (done < mpi.size() - 1) {
      int waiting = 0;
      MPI_Status status;
      // any tag: a worker's messages are taken in the order it sent them
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
      if (!waiting) {
        // a nap that grows while nobody asks (to 1 ms) and shrinks when they do: the ranks' next
        // runs are already on their way (kAhead), so only an idle dispatcher's cost matters
        std::this_thread::sleep_for(std::chrono::microseconds(nap));
        nap = std::min(5000, nap * 2);
        continue;
      }
      nap = 50;
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      std::string message(static_cast<std::size_t>(count), '\0');
      MPI_Recv(message.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kAsk) {
        long long answer = next();
        MPI_Send(&answer, 1, MPI_LONG_LONG, status.MPI_SOURCE, kAnswer, MPI_COMM_WORLD);
      } else if (status.MPI_TAG == kRow) {
        try {
          finished(unpack(study, message));
        } catch (const std::exception& e) {
          const std::lock_guard<std::mutex> lock(mutex);
          failure = "rank " + std::to_string(status.MPI_SOURCE) + " sent a row rank 0 cannot read: " + e.what();
          stopping = true;
        }
      } else if (status.MPI_TAG == kInterrupted) {
        const std::lock_guard<std::mutex> lock(mutex);
        stopping = true;
      } else if (status.MPI_TAG == kFailed) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (failure.empty()) failure = message;
        stopping = true;
      } else if (status.MPI_TAG == kDone) {
        ++done;
      }
    }
  };

  bool cancelled = false;
  if (mpi.threads()) {
    std::thread dispatcher(dispatch);
    try {
      for (long long i = next(); i >= 0; i = next())
        finished(run_study_run(study, static_cast<std::size_t>(i), options.run));
    } catch (const RunCancelled&) {
      cancelled = true;
      const std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
    } catch (const StudyFailure& e) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (failure.empty()) failure = e.what();
      stopping = true;
    }
    dispatcher.join();
  } else {
    dispatch();  // without thread support in MPI, rank 0 only dispatches
  }
  if (!failure.empty()) throw StudyFailure(failure);
  if (cancelled || stopping || cancel.raised()) throw RunCancelled();
  std::sort(rows.begin(), rows.end(), [](const StudyRow& a, const StudyRow& b) { return a.index < b.index; });
  return rows;
}

#else

bool mpi_built() {
  return false;
}

MpiSession::MpiSession() {
  if (launched_by_mpi())
    std::fprintf(stderr,
                 "note: started by an MPI launcher, but this swarmbox was built without MPI: each rank runs the "
                 "whole study alone\n");
}

MpiSession::~MpiSession() = default;

void MpiSession::broadcast(std::string&) const {}

bool MpiSession::broadcast(bool flag) const {
  return flag;
}

void MpiSession::abort(int status) const {
  std::exit(status);
}

std::vector<StudyRow> run_over_ranks(const MpiSession&, const Study& study, const std::vector<std::size_t>& todo,
                                     const ExecutorOptions& options) {
  (void)pack;
  (void)unpack;
  return run_serially(study, todo, options);
}

#endif

}  // namespace swarmbox
