// sb.register_controller: laws written in Python, named in world files like the built-in ones.
//
//   def pursuit(p):                       # the factory: the world's keys, as C++ plugins read them
//       k = p.number("k", 1.0)
//       return lambda sim: k * (np.roll(sim.positions, -1, axis=0) - sim.positions)
//   sb.register_controller("pursuit", pursuit)
//   sb.Simulation(sb.world_from_yaml("... controller: {type: pursuit, k: 2} ...")).run()
//
// The law sees a LawView of the run: the Simulation's read-only properties at step k.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <functional>
#include <set>

#include "bindings.hpp"
#include "convert.hpp"
#include "swarmbox/controller.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/pairs.hpp"

namespace swarmbox::python {
namespace py = pybind11;
namespace {

// inside the swarmbox program (--plugin laws.py) a law's exception becomes the run's error, named
bool g_in_program = false;

// What a law sees of the run while its compute() runs; outside a call every property refuses.
struct LawView {
  const World* world = nullptr;
  const State* state = nullptr;
  NeighborSearch search;
  Neighbors found;
  PairSearch pair_search;
  py::object world_copy;  // sb.World, made on first use

  const State& now() const {
    if (!state) throw std::logic_error("this view of the run is only valid while the law computes its controls");
    return *state;
  }
};

py::array_t<double> pairs(const Column& a, const Column& b) {
  py::array_t<double> out({static_cast<py::ssize_t>(a.size()), py::ssize_t{2}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < a.size(); ++i) {
    o(static_cast<py::ssize_t>(i), 0) = a[i];
    o(static_cast<py::ssize_t>(i), 1) = b[i];
  }
  return out;
}

py::array_t<double> column(const Column& a) {
  py::array_t<double> out(static_cast<py::ssize_t>(a.size()));
  std::copy(a.begin(), a.end(), out.mutable_data());
  return out;
}

// The world's keys for a Python factory: ControllerParams' getters, their errors WorldErrors.
void bind_params(py::module_& m) {
  py::class_<ControllerParams>(m, "ControllerParams",
                               "The keys of a registered controller's block. Each getter's error is a WorldError "
                               "naming the file, line, column and key; keys nobody asks for are refused.")
      .def_property_readonly("type", &ControllerParams::type, "the block's type: the registered name")
      .def("has", &ControllerParams::has, py::arg("key"), "whether the block sets the key")
      .def(
          "number",
          [](const ControllerParams& p, const std::string& key, std::optional<double> fallback) {
            return fallback ? p.number(key, *fallback) : p.number(key);
          },
          py::arg("key"), py::arg("default") = py::none(), "a finite number; without a default the key is required")
      .def(
          "integer",
          [](const ControllerParams& p, const std::string& key, std::optional<std::int64_t> fallback) {
            return fallback ? p.integer(key, *fallback) : p.integer(key);
          },
          py::arg("key"), py::arg("default") = py::none(), "a whole number; without a default the key is required")
      .def(
          "point",
          [](const ControllerParams& p, const std::string& key, std::optional<std::pair<double, double>> fallback) {
            const Vec2 v = fallback ? p.point(key, {fallback->first, fallback->second}) : p.point(key);
            return py::make_tuple(v.x, v.y);
          },
          py::arg("key"), py::arg("default") = py::none(), "[x, y] as a tuple")
      .def("numbers", &ControllerParams::numbers, py::arg("key"), "a list of finite numbers")
      .def(
          "text",
          [](const ControllerParams& p, const std::string& key, std::optional<std::string> fallback) {
            return fallback ? p.text(key, *fallback) : p.text(key);
          },
          py::arg("key"), py::arg("default") = py::none(), "a string; without a default the key is required")
      .def(
          "choice",
          [](const ControllerParams& p, const std::string& key, const std::vector<std::string>& choices,
             std::optional<std::string> fallback) {
            return fallback ? p.choice(key, choices, *fallback) : p.choice(key, choices);
          },
          py::arg("key"), py::arg("choices"), py::arg("default") = py::none(), "one of the words; near misses suggested")
      .def("flag", &ControllerParams::flag, py::arg("key"), py::arg("default"), "true or false")
      .def("fail", &ControllerParams::fail, py::arg("key"), py::arg("problem"),
           "raises a WorldError located at the key: for checks of the law's own");
}

void bind_view(py::module_& m) {
  py::class_<LawView>(m, "LawView",
                      "What a registered law sees of the run at step k: the Simulation's read-only properties "
                      "(copies), valid while the law computes.")
      .def_property_readonly("positions", [](const LawView& v) { return pairs(v.now().x, v.now().y); },
                             "(N, 2) positions [m]")
      .def_property_readonly("velocities", [](const LawView& v) { return pairs(v.now().vx, v.now().vy); },
                             "(N, 2) velocities [m/s]")
      .def_property_readonly("headings", [](const LawView& v) { return column(v.now().heading); },
                             "(N,) headings [rad]")
      .def_property_readonly("speeds", [](const LawView& v) { return column(v.now().speed); }, "(N,) speeds [m/s]")
      .def_property_readonly("t", [](const LawView& v) { return v.now().time; }, "time [s]")
      .def_property_readonly("step_index", [](const LawView& v) { return v.now().step; }, "the step k")
      .def_property_readonly("n", [](const LawView& v) { return v.now().size(); }, "number of robots")
      .def_property_readonly("dt", [](const LawView& v) { return (v.now(), v.world->time.dt); }, "time step [s]")
      .def_property_readonly("steps", [](const LawView& v) { return (v.now(), v.world->time.steps); },
                             "K, the number of steps")
      .def_property_readonly("world",
                             [](LawView& v) {
                               v.now();
                               if (!v.world_copy) v.world_copy = py::cast(*v.world);
                               return v.world_copy;
                             },
                             "the World being run")
      .def(
          "neighbors",
          [](LawView& v, double rho) {
            const State& s = v.now();
            v.search.find(s.x, s.y, rho, v.found, true);
            py::array_t<std::int64_t> indptr(static_cast<py::ssize_t>(v.found.begin.size()));
            py::array_t<std::int64_t> indices(static_cast<py::ssize_t>(v.found.index.size()));
            std::copy(v.found.begin.begin(), v.found.begin.end(), indptr.mutable_data());
            std::copy(v.found.index.begin(), v.found.index.end(), indices.mutable_data());
            return py::make_tuple(indptr, indices);
          },
          py::arg("rho"), "(indptr, indices), as Simulation.neighbors")
      .def(
          "pairs",
          [](LawView& v, double rho, bool distances) {
            const State& s = v.now();
            auto found = std::make_unique<NeighborPairs>();
            v.pair_search.find(s.x, s.y, rho, *found, distances);
            return pairs_to_numpy(std::move(found), distances);
          },
          py::arg("rho"), py::kw_only(), py::arg("distances") = false, "(i, j) or (i, j, d), as Simulation.pairs");
}

// A Python exception that is a WorldError becomes the C++ WorldError it was (file, line, key kept)
[[noreturn]] void rethrow(py::error_already_set& e) {
  const py::object world_error = py::module_::import("swarmbox").attr("WorldError");
  if (e.matches(world_error)) {
    const py::object v = e.value();
    const int line = v.attr("line").cast<int>();
    const std::string file = v.attr("file").cast<std::string>(), key = v.attr("key").cast<std::string>(),
                      problem = v.attr("problem").cast<std::string>();
    if (line > 0) throw WorldError(file, line, v.attr("column").cast<int>(), key, problem);
    throw WorldError(file, key, problem);
  }
  throw;
}

// A law written in Python, driven by the loop like any registered controller.
class PythonController final : public Controller {
 public:
  PythonController(std::string type, py::object law) : type_(std::move(type)), law_(std::move(law)) {
    compute_ = py::hasattr(law_, "compute") ? law_.attr("compute") : law_;
    if (py::hasattr(law_, "metrics")) metrics_ = law_.attr("metrics");
    // metric_names = ["radius", ...]: what metrics() reports, known before the first step
    if (py::hasattr(law_, "metric_names")) {
      const py::object names = law_.attr("metric_names");
      if (py::isinstance<py::str>(names) || !py::isinstance<py::sequence>(names))
        throw std::invalid_argument("the '" + type_ + "' law's metric_names is " +
                                    py::str(py::type::of(names).attr("__name__")).cast<std::string>() +
                                    ": give a list of the names its metrics(sim) reports");
      for (const py::handle name : names) {
        if (!py::isinstance<py::str>(name))
          throw std::invalid_argument("the '" + type_ + "' law's metric_names holds " +
                                      py::str(py::repr(name)).cast<std::string>() + ", not a name");
        metric_names_.push_back(name.cast<std::string>());
      }
      if (!metrics_) throw std::invalid_argument("the '" + type_ + "' law declares metric_names but has no metrics(sim)");
    }
    if (!PyCallable_Check(compute_.ptr()))
      throw std::invalid_argument("the '" + type_ + "' factory returned " +
                                  py::str(py::type::of(law_).attr("__name__")).cast<std::string>() +
                                  ": a law is a callable f(sim) -> (N, 2) or an object with compute(sim)");
    view_ptr_ = new LawView();
    view_ = py::cast(view_ptr_, py::return_value_policy::take_ownership);
  }
  ~PythonController() override {
    if (!Py_IsInitialized()) {  // the interpreter is gone, and its objects with it
      view_.release(), compute_.release(), law_.release();
      return;
    }
    py::gil_scoped_acquire gil;  // the Python objects go with the GIL held
    view_ = py::object();
    compute_ = py::object();
    metrics_ = py::object();
    law_ = py::object();
  }

  std::vector<std::string> metric_names() const override { return metric_names_; }

  // law.metrics(sim) -> {name: value}, when the law has it
  MetricValues metrics(const World& world, const State& state) override {
    if (!metrics_) return {};
    py::gil_scoped_acquire gil;
    const py::object reported = call_with_view(metrics_, world, state, "metrics()");
    if (!py::isinstance<py::dict>(reported))
      throw std::runtime_error("the '" + type_ + "' controller's metrics(sim) returned " +
                               py::str(py::type::of(reported).attr("__name__")).cast<std::string>() +
                               ": return a dict {name: number}");
    MetricValues values;
    for (const auto& [key, value] : reported.cast<py::dict>()) {
      const std::string name = py::str(key).cast<std::string>();
      try {
        values.emplace_back(name, value.cast<double>());
      } catch (const py::cast_error&) {
        throw std::runtime_error("the '" + type_ + "' controller's metric '" + name + "' is " +
                                 py::str(py::repr(value)).cast<std::string>() + ", not a number");
      }
    }
    return values;
  }

  void compute(const World& world, const State& state, Controls& u) override {
    py::gil_scoped_acquire gil;
    const py::object controls = call_with_view(compute_, world, state, "");
    try {
      read_controls(controls, state.size(), u);
    } catch (const py::error_already_set&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error("the '" + type_ + "' controller returned " + e.what());
    }
  }

 private:
  // f(view) with the view open on this state; the law's exception named in the program
  py::object call_with_view(const py::object& f, const World& world, const State& state, const char* what) {
    LawView& view = *view_ptr_;
    view.world = &world;
    view.state = &state;
    struct Close {
      LawView& v;
      ~Close() { v.state = nullptr; }
    } close{view};
    try {
      return f(view_);
    } catch (py::error_already_set& e) {
      if (!g_in_program) throw;  // from Python: the law's own exception, as it was raised
      throw std::runtime_error("the '" + type_ + "' controller (Python)" + (*what ? std::string(" ") + what : "") +
                               " raised " + std::string(e.what()));
    }
  }

  std::string type_;
  std::vector<std::string> metric_names_;
  py::object law_, compute_, metrics_, view_;
  LawView* view_ptr_ = nullptr;  // view_'s object, owned by it
};

// A Python object the registry holds as long as it holds the name: its reference dropped with the
// GIL, or not at all once the interpreter is gone (it took the object with it).
std::shared_ptr<py::object> held_by_registry(const py::object& object) {
  return std::shared_ptr<py::object>(new py::object(object), [](py::object* p) {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      delete p;
    }
  });
}

// Registers a name from Python: replacing a Python registration when asked, under the origin of
// the file the program is loading (`swarmbox --plugin laws.py`), else "python"; refusals thrown.
void register_from_python(const char* what, const std::string& name, bool replace, std::set<std::string>& names,
                          const std::function<bool(const std::string&)>& unregister,
                          const std::function<void()>& add) {
  if (names.count(name)) {
    if (!replace)
      throw std::invalid_argument(std::string(what) + " '" + name +
                                  "' is registered already, by Python: pass replace=True to replace it");
    unregister(name);
  }
  const std::string origin = loading_plugin() ? loading_plugin()->library() : std::string("python");
  {
    const PluginLoad as_python(origin);  // registered under its origin, errors collected
    add();
    if (!as_python.errors().empty()) throw std::invalid_argument(as_python.errors().front());
  }
  names.insert(name);
}

// names registered from Python: unregistered when the interpreter exits, before its objects go
std::set<std::string>& python_names() {
  static auto* names = new std::set<std::string>();  // leaked: outlives every static destructor
  return *names;
}

void register_python_controller(const std::string& name, const py::object& factory, bool replace) {
  if (!PyCallable_Check(factory.ptr()))
    throw py::type_error("register_controller('" + name + "', factory): the factory must be callable, f(params)");
  const std::shared_ptr<py::object> held = held_by_registry(factory);
  ControllerFactory make = [held, name](const ControllerParams& params) -> std::unique_ptr<Controller> {
    py::gil_scoped_acquire gil;
    try {
      py::object law = (*held)(py::cast(params));  // a copy: it shares which keys were asked for
      return std::make_unique<PythonController>(name, std::move(law));
    } catch (py::error_already_set& e) {
      rethrow(e);
    }
  };
  register_from_python("controller", name, replace, python_names(), unregister_controller,
                       [&] { register_controller(name, std::move(make)); });
}

std::set<std::string>& python_metric_names() {
  static auto* names = new std::set<std::string>();  // leaked, as python_names()
  return *names;
}

// f(sim) -> number, measured at every step of every world that lists it under metrics:
void register_python_metric(const std::string& name, const py::object& f, bool replace) {
  if (!PyCallable_Check(f.ptr()))
    throw py::type_error("register_metric('" + name + "', f): f must be callable, f(sim) -> number");
  const std::shared_ptr<py::object> held = held_by_registry(f);
  MetricFunction metric = [held, name](const World& world, const State& state) -> double {
    py::gil_scoped_acquire gil;
    auto* view = new LawView();
    view->world = &world;
    view->state = &state;
    const py::object owner = py::cast(view, py::return_value_policy::take_ownership);
    struct Close {
      LawView* v;
      ~Close() { v->state = nullptr; }  // a view kept by the metric refuses after the call
    } close{view};
    py::object value;
    try {
      value = (*held)(owner);
    } catch (py::error_already_set& e) {
      if (!g_in_program) throw;
      throw std::runtime_error("(Python) raised " + std::string(e.what()));
    }
    try {
      return value.cast<double>();
    } catch (const py::cast_error&) {
      throw std::runtime_error("returned " + py::str(py::repr(value)).cast<std::string>() + ", not a number");
    }
  };
  register_from_python("metric", name, replace, python_metric_names(), unregister_metric,
                       [&] { register_metric(name, std::move(metric)); });
}

}  // namespace

void bind_laws(py::module_& m) {
  bind_params(m);
  bind_view(m);
  m.def("register_controller", &register_python_controller, py::arg("name"), py::arg("factory"),
        py::arg("replace") = false,
        "Names a law for world files (controller: {type: NAME, ...}). factory(params) reads the block's keys "
        "(params.number('k', 1.0), .point, .numbers, .text, .choice, .flag, .fail) and returns the law: f(sim) "
        "-> (N, 2), or an object with compute(sim). A name registered already is refused unless replace=True "
        "(for a Python law: re-running a notebook cell).");
  m.def(
      "unregister_controller",
      [](const std::string& name) {
        python_names().erase(name);
        return unregister_controller(name);
      },
      py::arg("name"), "Removes a registered law; False when it was not registered.");
  m.def("registered_controllers", &registered_controllers, "The registered law names, sorted.");
  m.def("register_metric", &register_python_metric, py::arg("name"), py::arg("f"), py::arg("replace") = false,
        "Names a quantity for world files (metrics: [NAME, ...]): f(sim) -> number, measured at every step. It "
        "becomes a column of metrics.csv, a block of summary.json, outcome columns of a sweep and a panel of "
        "metrics.png and compare.");
  m.def(
      "unregister_metric",
      [](const std::string& name) {
        python_metric_names().erase(name);
        return unregister_metric(name);
      },
      py::arg("name"), "Removes a registered metric; False when it was not registered.");
  m.def("registered_metrics", &registered_metrics, "The registered metric names, sorted.");
  // before the interpreter finalizes (or, embedded in the swarmbox program, before it exits): the
  // registry, a C++ static, must not outlive the Python objects it holds
  const auto release = [] {
    for (const std::string& name : python_names()) unregister_controller(name);
    python_names().clear();
    for (const std::string& name : python_metric_names()) unregister_metric(name);
    python_metric_names().clear();
  };
  m.def("_release_python_laws", release);
  m.def("_in_program", [] { g_in_program = true; }, "called by the swarmbox program that embeds Python");
  py::module_::import("atexit").attr("register")(py::cpp_function(release));
}

}  // namespace swarmbox::python
