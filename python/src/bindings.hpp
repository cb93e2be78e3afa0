#pragma once
// The module's parts, each bound in its own file.
#include <pybind11/pybind11.h>

namespace swarmbox::python {

void bind_errors(pybind11::module_& m);
void bind_world(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);
void bind_laws(pybind11::module_& m);
void bind_studies(pybind11::module_& m);
void bind_robot_models(pybind11::module_& m);
void bind_allocator(pybind11::module_& m);  // numpy's temporaries kept on the heap (allocator.cpp)

}  // namespace swarmbox::python
