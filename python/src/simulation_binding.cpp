// sb.Simulation: the loop, stepped from Python. The state is shown as numpy views (no copy) that
// follow the run; controls go in as (N, 2) arrays; the GIL is released while C++ steps.
#include <pybind11/numpy.h>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "bindings.hpp"
#include "convert.hpp"
#include "interruptible.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/pairs.hpp"
#include "swarmbox/sim/resources.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox::python {
namespace py = pybind11;
namespace {

// Every state of the run in memory, for sim.history(): t, positions, velocities, headings, controls.
class History final : public StepObserver {
 public:
  History(const World& world, std::size_t robots) : n_(robots) {
    const double steps = static_cast<double>(world.time.steps) + 1.0;
    const double bytes = steps * static_cast<double>(robots) * kValues * sizeof(double) + steps * sizeof(double);
    const double other = estimate_run(world, nullptr).memory;
    if (bytes + other > memory_limit())
      throw std::invalid_argument("record=True keeps every state: " + std::to_string(world.time.steps + 1) +
                                  " states of " + std::to_string(robots) + " robots need about " + human_bytes(bytes) +
                                  " beside the run's " + human_bytes(other) + ", more than the " +
                                  human_bytes(memory_limit()) + " available: run shorter, or read trajectory.csv");
    const auto reserve = static_cast<std::size_t>(steps);
    t_.reserve(reserve);
    values_.reserve(reserve * n_ * kValues);
  }
  void observe(const State& s, const Controls& u) override {
    t_.push_back(s.time);
    for (std::size_t i = 0; i < n_; ++i)
      values_.insert(values_.end(), {s.x[i], s.y[i], s.vx[i], s.vy[i], s.heading[i], u.ux[i], u.uy[i]});
  }
  py::dict arrays() const {
    const auto steps = static_cast<py::ssize_t>(t_.size()), n = static_cast<py::ssize_t>(n_);
    py::array_t<double> t(steps), positions({steps, n, py::ssize_t{2}}), velocities({steps, n, py::ssize_t{2}}),
        headings({steps, n}), controls({steps, n, py::ssize_t{2}});
    std::copy(t_.begin(), t_.end(), t.mutable_data());
    auto p = positions.mutable_unchecked<3>();
    auto v = velocities.mutable_unchecked<3>();
    auto h = headings.mutable_unchecked<2>();
    auto c = controls.mutable_unchecked<3>();
    for (py::ssize_t k = 0; k < steps; ++k)
      for (py::ssize_t i = 0; i < n; ++i) {
        const double* row = values_.data() + (static_cast<std::size_t>(k) * n_ + static_cast<std::size_t>(i)) * kValues;
        p(k, i, 0) = row[0], p(k, i, 1) = row[1], v(k, i, 0) = row[2], v(k, i, 1) = row[3], h(k, i) = row[4];
        c(k, i, 0) = row[5], c(k, i, 1) = row[6];
      }
    py::dict d;
    d["t"] = t;
    d["positions"] = positions;
    d["velocities"] = velocities;
    d["headings"] = headings;
    d["controls"] = controls;
    return d;
  }

 private:
  static constexpr std::size_t kValues = 7;
  std::size_t n_;
  std::vector<double> t_, values_;
};

py::array_t<double> numbers(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// metrics.csv's columns as arrays, as sb.load_run gives them: t, the analyses' series, the metrics
py::dict metric_columns(const RunResult& r) {
  py::dict d;
  const auto add = [&](const char* name, const std::vector<double>& times, const std::vector<double>& values) {
    if (!d.contains("t")) d["t"] = numbers(times);
    d[name] = numbers(values);
  };
  if (const auto& c = r.consensus) add("disagreement", c->times, c->disagreement);
  if (const auto& f = r.flocking) {
    add("velocity_disagreement", f->times, f->velocity_disagreement);
    add("components", f->times, f->components);
    add("min_separation", f->times, f->separation);
  }
  for (const MetricSeries& m : r.metrics) add(m.name.c_str(), m.times, m.values);
  return d;
}

struct PySimulation {
  Simulation sim;
  Controls u;  // the caller's controls, copied in each step (the buffer is reused)
  std::unique_ptr<History> history;  // record=True
  // the thread using it now: the GIL is released while C++ steps, so two threads could otherwise
  // step one run at once and corrupt it
  std::atomic<std::thread::id> owner{};
  const State* as_it_stands = nullptr;  // the run's state, for reading it without settling anything

  // The state to show: with its integrators' headings settled (Simulation::state() writes them),
  // unless another thread is stepping the run this moment — then as it stands, written to by no one
  // but that step (settling now would race with it)
  const State& shown() {
    std::thread::id none;
    const std::thread::id me = std::this_thread::get_id();
    if (owner.compare_exchange_strong(none, me)) {
      const State& s = sim.state();
      owner.store(std::thread::id());
      return s;
    }
    return none == me ? sim.state() : *as_it_stands;  // me: a law of this thread reading it mid-run
  }
};

// Holds a Simulation for one call. The same thread may enter again (a Python law calling
// sim.neighbors() inside run()); another thread is refused with RuntimeError.
class InUse {
 public:
  explicit InUse(PySimulation& s) : s_(s) {
    std::thread::id none;
    const std::thread::id me = std::this_thread::get_id();
    if (s.owner.compare_exchange_strong(none, me)) {
      owns_ = true;
    } else if (none != me) {
      throw std::runtime_error("Simulation is in use by another thread: use one Simulation per thread");
    }
  }
  ~InUse() {
    if (owns_) s_.owner.store(std::thread::id());
  }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  PySimulation& s_;
  bool owns_ = false;
};

// Writes the outputs interruptibly: Ctrl-C stops the writing and leaves the folder as it was.
OutputsWritten write_interruptibly(const Simulation& sim, const std::filesystem::path& out,
                                   const OutputOptions& options) {
  OutputTransaction into(out, run_claim(sim.world().source));
  return interruptibly([&](CancelFlag cancel) { return sim.write_outputs(into, options, cancel); });
}

std::optional<OutputOptions> outputs_argument(const py::object& outputs) {
  if (outputs.is_none() || (py::isinstance<py::bool_>(outputs) && !outputs.cast<bool>())) return std::nullopt;
  if (py::isinstance<py::bool_>(outputs)) return OutputOptions{};
  if (py::isinstance<py::dict>(outputs)) return output_options(outputs.cast<py::dict>());
  throw py::type_error("outputs= must be None, True or a dict of output options (every, plots, video, ...)");
}

// a read-only view of n doubles (or n rows of 2 columns, column-major) owned by `owner`
py::array view(const py::handle& owner, const double* data, std::size_t n, bool two_columns) {
  const auto rows = static_cast<py::ssize_t>(n);
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array a = two_columns ? py::array_t<double>({rows, py::ssize_t{2}}, {d, d * rows}, data, owner)
                            : py::array_t<double>({rows}, {d}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// a property showing a column of the state (two_columns: it and the next one, as (N, 2))
auto state_view(Column State::*column, bool two_columns) {
  return [column, two_columns](const py::object& self) {
    const State& s = self.cast<PySimulation&>().shown();
    return view(self, (s.*column).data(), s.size(), two_columns);
  };
}

py::array_t<double> as_array(const Controls& u) {
  py::array_t<double> a({static_cast<py::ssize_t>(u.size()), py::ssize_t{2}});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < u.size(); ++i) {
    r(static_cast<py::ssize_t>(i), 0) = u.ux[i];
    r(static_cast<py::ssize_t>(i), 1) = u.uy[i];
  }
  return a;
}

py::dict written_dict(const OutputsWritten& w) {
  py::dict d;
  d["trajectory"] = w.trajectory;
  d["trajectory_h5"] = w.trajectory_h5.empty() ? py::object(py::none()) : py::cast(w.trajectory_h5);
  d["summary"] = w.summary;
  d["figures"] = w.pictures.figures;
  d["frames"] = w.pictures.frames;
  d["video"] = w.pictures.video.empty() ? py::object(py::none()) : py::cast(w.pictures.video);
  d["world"] = w.world.empty() ? py::object(py::none()) : py::cast(w.world);
  d["report"] = w.report.empty() ? py::object(py::none()) : py::cast(w.report);
  d["details"] = w.details;
  return d;
}

void start_history(PySimulation& s) {
  s.history = std::make_unique<History>(s.sim.world(), s.sim.size());
  s.sim.add_observer(*s.history);
}

// how outputs name a Python controller: its qualified name ("my_law", "Law.compute", "<lambda>")
std::string law_name(const py::object& f) {
  for (const char* attribute : {"__qualname__", "__name__"})
    if (py::hasattr(f, attribute)) return py::str(f.attr(attribute)).cast<std::string>();
  return py::str(py::type::of(f).attr("__name__")).cast<std::string>();
}

void step_once(PySimulation& s, const py::object& self, const py::object& controller) {
  const InUse held(s);
  if (controller.is_none()) {
    py::gil_scoped_release unlocked;
    s.sim.step();
    return;
  }
  read_controls(controller(self), s.sim.size(), s.u);
  py::gil_scoped_release unlocked;
  s.sim.step(s.u);
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation",
                           "One run of a world. outputs=True (or a dict of options) records what write_outputs() "
                           "and run(out=...) write; by default nothing is recorded.")
      .def(py::init([](const World& world, const py::object& outputs, bool record) {
             const std::optional<OutputOptions> o = outputs_argument(outputs);
             auto* s = o ? new PySimulation{Simulation(world, *o), {}, {}} : new PySimulation{Simulation(world), {}, {}};
             s->as_it_stands = &s->sim.state();
             if (record) start_history(*s);
             return s;
           }),
           py::arg("world"), py::arg("outputs") = py::none(), py::arg("record") = false)
      .def(
          "history",
          [](PySimulation& s) {
            const InUse held(s);
            if (!s.history)
              throw std::logic_error("nothing recorded: Simulation(world, record=True), or run(record=True) from step 0");
            py::dict d = s.history->arrays();
            if (py::dict metrics = metric_columns(s.sim.result()); !metrics.empty()) d["metrics"] = metrics;
            return d;
          },
          "Every state so far as numpy arrays: t (T,), positions (T, N, 2), velocities (T, N, 2), headings (T, N), "
          "controls (T, N, 2), and metrics (metrics.csv's columns: t, the analyses' series, your metrics). Needs "
          "record=True.")
      .def_property_readonly("positions", state_view(&State::x, true),
                             "(N, 2) read-only view of the positions [m]; it follows the run (copy it to keep one)")
      .def_property_readonly(
          "velocities", state_view(&State::vx, true),
          "(N, 2) view of the velocities [m/s] (a single integrator's: the control applied at this step)")
      .def_property_readonly("headings", state_view(&State::heading, false),
                             "(N,) view: a unicycle's θ; an integrator's direction of motion [rad]")
      .def_property_readonly("speeds", state_view(&State::speed, false),
                             "(N,) view: a unicycle's v; an integrator's ‖v‖ [m/s]")
      .def_property_readonly(
          "t", [](PySimulation& s) { return s.shown().time; }, "time [s]")
      .def_property_readonly(
          "step_index", [](PySimulation& s) { return s.shown().step; }, "the step k of the state shown")
      .def_property_readonly(
          "dt", [](const PySimulation& s) { return s.sim.world().time.dt; }, "time step [s]")
      .def_property_readonly(
          "n", [](const PySimulation& s) { return s.sim.size(); }, "number of robots")
      .def_property_readonly(
          "steps", [](const PySimulation& s) { return s.sim.steps(); },
          "K, the number of steps (step() runs K + 1 times)")
      .def_property_readonly(
          "done", [](const PySimulation& s) { return s.sim.done(); }, "whether the run has ended")
      .def_property_readonly(
          "world", [](const PySimulation& s) -> const World& { return s.sim.world(); },
          py::return_value_policy::reference_internal, "the World being run")
      .def(
          "controls",
          [](PySimulation& s) {
            const InUse held(s);
            return as_array(s.sim.controls());
          },
          "the world's built-in controller at the current state, (N, 2)")
      .def(
          "step",
          [](const py::object& self, const py::object& u) {
            PySimulation& s = self.cast<PySimulation&>();
            const InUse held(s);
            if (u.is_none()) {
              py::gil_scoped_release unlocked;
              s.sim.step();
              return;
            }
            read_controls(u, s.sim.size(), s.u);
            py::gil_scoped_release unlocked;
            s.sim.step(s.u);
          },
          py::arg("u") = py::none(),
          "One step: u(k) from the world's controller, or the (N, 2) inputs given (velocities, accelerations, or "
          "(u1, u2) for unicycles); the last of the K + 1 steps observes the final state and ends the run.")
      .def(
          "neighbors",
          [](PySimulation& s, double rho) {
            const InUse held(s);
            const Neighbors& nb = s.sim.neighbors(rho);
            py::array_t<std::int64_t> indptr(static_cast<py::ssize_t>(nb.begin.size()));
            py::array_t<std::int64_t> indices(static_cast<py::ssize_t>(nb.index.size()));
            std::int64_t* p = indptr.mutable_data();
            std::int64_t* q = indices.mutable_data();
            for (std::size_t i = 0; i < nb.begin.size(); ++i) p[i] = nb.begin[i];
            for (std::size_t e = 0; e < nb.index.size(); ++e) q[e] = nb.index[e];
            return py::make_tuple(indptr, indices);
          },
          py::arg("rho"),
          "(indptr, indices): robot i's neighbours strictly within rho are indices[indptr[i]:indptr[i+1]], sorted")
      .def(
          "pairs",
          [](PySimulation& s, double rho, bool distances) {
            const InUse held(s);
            // a fresh set of buffers per call, owned by the arrays: numpy views what the search
            // wrote, and a later call cannot change arrays the caller still holds
            auto found = std::make_unique<NeighborPairs>();
            {
              py::gil_scoped_release unlocked;
              s.sim.pairs(rho, *found, distances);
            }
            return pairs_to_numpy(std::move(found), distances);
          },
          py::arg("rho"), py::kw_only(), py::arg("distances") = false,
          "(i, j): every pair of robots closer than rho, each once with i < j, as int64 arrays in the grid's order "
          "(deterministic, not sorted); with distances=True, (i, j, d), d = |p_j - p_i|. The arrays are the "
          "search's own buffers (no copy), fresh at each call. A law over pairs adds its term to i and subtracts "
          "it from j: np.bincount(i, t, n) - np.bincount(j, t, n) for an antisymmetric term t")
      .def(
          "run",
          [](const py::object& self, const py::object& controller, const py::object& out, bool record,
             const py::kwargs& kwargs) {
            PySimulation& s = self.cast<PySimulation&>();
            const InUse held(s);
            if (record && !s.history) {
              if (s.sim.state().step > 0 || s.sim.done())
                throw std::logic_error("run(record=True): the history is recorded from the first step; this run has "
                                       "begun. Construct Simulation(world, record=True)");
              start_history(s);
            }
            std::optional<OutputOptions> options;
            if (!out.is_none()) {
              options = output_options(kwargs, s.sim.recorded_outputs().value_or(OutputOptions{}));
              if (!s.sim.recorded_outputs()) {
                if (s.sim.state().step > 0 || s.sim.done())
                  throw std::logic_error(
                      "run(out=...): outputs are recorded from the first step; this run has begun. Construct "
                      "Simulation(world, outputs=True) to record from the start");
                s.sim.record_outputs(*options);
              }
            } else if (kwargs.size() > 0) {
              throw py::type_error("output options (every, video, ...) need out= to say where to write");
            }
            if (!controller.is_none()) s.sim.drive_with("python: " + law_name(controller));
            while (!s.sim.done()) {
              step_once(s, self, controller);
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
            if (options) write_interruptibly(s.sim, out.cast<std::filesystem::path>(), *options);
            return to_python(s.sim.summary());
          },
          py::arg("controller") = py::none(), py::arg("out") = py::none(), py::arg("record") = false,
          "Steps to the end with controller(sim) -> (N, 2) (default: the world's own), writes what swarmbox run "
          "writes into out= (options: every, plots, frames, video, fps, speed, size), and returns summary.json as "
          "a dict.")
      .def(
          "summary",
          [](PySimulation& s) {
            const InUse held(s);
            return to_python(s.sim.summary());
          },
          "summary.json of the run so far, as a dict")
      .def(
          "write_outputs",
          [](PySimulation& s, const std::filesystem::path& out, const py::kwargs& kwargs) {
            const InUse held(s);
            const std::optional<OutputOptions> recorded = s.sim.recorded_outputs();
            if (!recorded)  // said in Python's terms, not the C++ API's
              throw std::logic_error(
                  "write_outputs(): nothing was recorded: create the Simulation with outputs=True (or "
                  "outputs={...}, e.g. {\"plots\": False}) before its first step, or give run() an out=");
            return written_dict(
                write_interruptibly(s.sim, out, kwargs.size() > 0 ? output_options(kwargs, *recorded) : *recorded));
          },
          py::arg("out"), "Writes trajectory.csv, summary.json, figures (frames, video) as recorded, into out.")
      .def("__repr__", [](PySimulation& s) {
        return "<swarmbox.Simulation '" + s.sim.world().name + "': step " + std::to_string(s.shown().step) +
               " of " + std::to_string(s.sim.steps()) + (s.sim.done() ? ", done>" : ">");
      });
}

}  // namespace swarmbox::python
