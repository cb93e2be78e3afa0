// sb.World and the loaders: a world as the loader validated it, read-only.
#include <pybind11/numpy.h>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "swarmbox/outputs/world_json.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/sim/adjacency.hpp"
#include "swarmbox/sim/network.hpp"

namespace swarmbox::python {
namespace py = pybind11;

void bind_world(py::module_& m) {
  py::class_<World>(m, "World", "A validated world file: robots, obstacles, controller, network, time.")
      .def_readonly("name", &World::name, "the world's name")
      .def_readonly("source", &World::source, "the file it was loaded from")
      .def_readonly("seed", &World::seed, "the random seed")
      .def_property_readonly(
          "dt", [](const World& w) { return w.time.dt; }, "time step [s]")
      .def_property_readonly(
          "duration", [](const World& w) { return w.time.duration; }, "simulated time [s]")
      .def_property_readonly(
          "steps", [](const World& w) { return w.time.steps; }, "K, the number of steps (states 0..K)")
      .def_property_readonly(
          "physics", [](const World& w) { return std::string(to_string(w.physics)); }, "the physics backend")
      .def_property_readonly(
          "n", [](const World& w) { return w.robots.size(); }, "number of robots")
      .def_property_readonly("models",
                             [](const World& w) {
                               std::vector<std::string> models;
                               for (const Robot& r : w.robots) models.emplace_back(to_string(r.model));
                               return models;
                             },
                             "each robot's model")
      .def_property_readonly("radii",
                             [](const World& w) {
                               py::array_t<double> radii(static_cast<py::ssize_t>(w.robots.size()));
                               auto r = radii.mutable_unchecked<1>();
                               for (std::size_t i = 0; i < w.robots.size(); ++i)
                                 r(static_cast<py::ssize_t>(i)) = w.robots[i].radius;
                               return radii;
                             },
                             "(N,) radii [m]")
      .def_property_readonly(
          "obstacles",
          [](const World& w) {
            py::list list;
            for (const Obstacle& o : w.obstacles) {
              py::dict d;
              d["center"] = py::make_tuple(o.center.x, o.center.y);
              d["radius"] = o.radius;
              list.append(d);
            }
            return list;
          },
          "[{'center': (x, y), 'radius': R}, ...]")
      .def_property_readonly(
          "controller", [](const World& w) { return to_python(controller_json(w.controller)); },
          "the controller's type and every parameter, defaults filled in")
      .def_property_readonly(
          "network", [](const World& w) { return to_python(network_json(w.network)); }, "the network block as a dict")
      .def(
          "adjacency",
          [](const World& w) -> py::object {
            if (!w.network) return py::none();
            const Eigen::MatrixXd a = adjacency_matrix(*w.network, initial_state(w));
            py::array_t<double> out({a.rows(), a.cols()});
            auto o = out.mutable_unchecked<2>();
            for (Eigen::Index i = 0; i < a.rows(); ++i)
              for (Eigen::Index j = 0; j < a.cols(); ++j) o(i, j) = a(i, j);
            return out;
          },
          "A (a_ij > 0: robot i hears robot j), at t = 0 for radius networks; None without a network")
      .def_property_readonly(
          "expect",
          [](const World& w) -> py::object {
            if (!w.expect) return py::none();
            py::list checks;
            for (const Expectation& e : w.expect->checks) checks.append(e.name);
            py::dict d;
            d["checks"] = checks;
            d["seeds"] = w.expect->seeds;
            return d;
          },
          "the world's expect: block, {'checks': [names], 'seeds': [...]} (seeds empty: its own), or None; "
          "summary()['expectations'] judges a run against it")
      .def("__repr__", [](const World& w) {
        return "<swarmbox.World '" + w.name + "': " + std::to_string(w.robots.size()) + " robots, " +
               controller_type(w.controller) + ", " + to_string(w.physics) + ">";
      });

  m.def(
      "load_world",
      [](const std::filesystem::path& path, const py::object& set) {  // str or os.PathLike
        return load_world(path.string(), overrides_from(set));
      },
      py::arg("path"), py::arg("set") = py::none(),
      "Loads and validates a world file; set={'physics': 'euler'} overrides keys as --set does. Raises "
      "WorldError naming the file, line, column and key.");
  m.def(
      "world_from_yaml",
      [](const std::string& text, const py::object& set, const std::string& source) {
        return world_from_yaml(text, source, overrides_from(set));
      },
      py::arg("text"), py::arg("set") = py::none(), py::arg("source") = "<yaml>",
      "The same, from YAML text; `source` names it in errors.");
}

}  // namespace swarmbox::python
