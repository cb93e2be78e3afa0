// swarmbox's Python module: worlds, the Simulation loop with numpy views of its state, neighbour
// queries, summaries and every output `swarmbox run` writes (docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(_swarmbox, m) {
  m.doc() = "swarmbox: a 2-D multi-robot simulator (potential fields, consensus, flocking) on Box2D";
  m.attr("__version__") = SWARMBOX_VERSION;
  swarmbox::python::bind_allocator(m);
  swarmbox::python::bind_errors(m);
  swarmbox::python::bind_world(m);
  swarmbox::python::bind_simulation(m);
  swarmbox::python::bind_laws(m);
  swarmbox::python::bind_studies(m);
  swarmbox::python::bind_robot_models(m);
}
