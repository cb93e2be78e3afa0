#pragma once
// Long work (writing outputs, a whole study) on a worker thread with the GIL released, while the
// calling thread looks at Python's signals every 50 ms: Ctrl-C cancels the work through its
// CancelFlag and raises KeyboardInterrupt within a second. A Python law inside the work takes the
// GIL itself.
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "swarmbox/cancel.hpp"

namespace swarmbox::python {

template <class Work>
auto interruptibly(Work&& work) -> decltype(work(CancelFlag{})) {
  namespace py = pybind11;
  using Result = decltype(work(CancelFlag{}));
  std::atomic<bool> cancel{false};
  std::optional<Result> result;
  std::exception_ptr failure;
  std::unique_ptr<py::error_already_set> interrupt;
  {
    py::gil_scoped_release unlocked;
    std::mutex mutex;
    std::condition_variable finished_cv;
    bool finished = false;
    std::thread worker([&] {
      try {
        result.emplace(work(CancelFlag(&cancel)));
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      finished = true;
      finished_cv.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished_cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return finished; })) {
      if (interrupt) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire held;
        if (PyErr_CheckSignals() != 0) {
          interrupt = std::make_unique<py::error_already_set>();
          cancel.store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace swarmbox::python
