#pragma once
// Between Python values and swarmbox's: JSON to dicts, `set={...}` to --set overrides, keyword
// arguments to OutputOptions.
#include <pybind11/pybind11.h>

#include <memory>
#include <vector>

#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/sim/pairs.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox::python {

namespace py = pybind11;

/// A JSON value as the Python object json.loads would give.
py::object to_python(const Json& j);

/// A Python value as YAML text: numbers and strings as written, lists and dicts in flow style.
std::string yaml_text(const py::handle& value);

/// {"physics": "euler", "obstacles[0].center": [3, 4]} → overrides; values become YAML text.
std::vector<Override> overrides_from(const py::object& set);

/// An (N, 2) array-like of controls into `u` (resized to N); ValueError naming the shape.
void read_controls(const py::handle& value, std::size_t n, Controls& u);

/// (i, j) or (i, j, d) as numpy arrays viewing `found`'s buffers, which the arrays then own.
py::tuple pairs_to_numpy(std::unique_ptr<NeighborPairs> found, bool distances);

/// every, plots, frames, video, fps, speed, size=(w, h) or "WxH", over `base`; unknown names are
/// a TypeError.
OutputOptions output_options(const py::dict& kwargs, OutputOptions base = {});

}  // namespace swarmbox::python
