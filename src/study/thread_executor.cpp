// A study's runs on `jobs` threads of this process (swarmbox sweep -j N): each thread takes the
// next run not yet taken; rows reach on_row one at a time, in the order runs finish, and come back
// in run order — the study's files are the serial study's bytes.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "swarmbox/study/study_executor.hpp"

namespace swarmbox {

std::vector<StudyRow> run_in_threads(const Study& study, const std::vector<std::size_t>& todo,
                                     const ExecutorOptions& options, std::size_t jobs) {
  jobs = std::min(jobs, todo.size());
  if (jobs <= 1) return run_serially(study, todo, options);
  std::vector<StudyRow> rows;
  std::mutex mutex;  // guards rows, on_row and stopped
  std::exception_ptr stopped;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < jobs; ++t)
    threads.emplace_back([&] {
      for (std::size_t k; (k = next++) < todo.size();) {
        try {
          CancelFlag(options.run.cancel).check();
          StudyRow row = run_study_run(study, todo[k], options.run);
          const std::lock_guard<std::mutex> lock(mutex);
          if (stopped) return;  // the study stopped: this row is not journaled, --resume runs it again
          rows.push_back(std::move(row));
          if (options.on_row) options.on_row(rows.back());
        } catch (...) {
          // an interruption or a failure outside the world (a full disk): every thread stops
          const std::lock_guard<std::mutex> lock(mutex);
          if (!stopped) stopped = std::current_exception();
          next = todo.size();
          return;
        }
      }
    });
  for (std::thread& t : threads) t.join();
  if (stopped) std::rethrow_exception(stopped);
  std::sort(rows.begin(), rows.end(), [](const StudyRow& a, const StudyRow& b) { return a.index < b.index; });
  return rows;
}

}  // namespace swarmbox
