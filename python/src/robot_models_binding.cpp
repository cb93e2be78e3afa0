// The single-integrator ↔ unicycle maps as numpy functions (unicycle_mapping.hpp), for laws
// written in Python: sb.si_to_unicycle(headings, u, l), sb.unicycle_to_si(headings, vw, l),
// sb.projected_points(poses, l).
#include <pybind11/numpy.h>

#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "swarmbox/control/unicycle_mapping.hpp"

namespace py = pybind11;

namespace swarmbox::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// an N×2 array; `what` names it in the error
void check_pairs(const Array& a, py::ssize_t n, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 2 || a.shape(0) != n)
    throw std::invalid_argument(std::string(what) + " must be an N×2 array with one row per heading (N = " +
                                std::to_string(n) + ")");
}

void check_distance(double l) {
  if (!(l > 0.0)) throw std::invalid_argument("the projection distance must be > 0, got " + std::to_string(l));
}

Array map_rows(const Array& headings, const Array& rows, double l, bool to_unicycle) {
  if (headings.ndim() != 1) throw std::invalid_argument("headings must be a 1-D array of N angles [rad]");
  check_pairs(rows, headings.shape(0), to_unicycle ? "u" : "vw");
  check_distance(l);
  const py::ssize_t n = headings.shape(0);
  Array out({n, py::ssize_t{2}});
  auto h = headings.unchecked<1>();
  auto in = rows.unchecked<2>();
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    if (to_unicycle) {
      const UnicycleVelocity vw = si_to_unicycle(h(i), {in(i, 0), in(i, 1)}, l);
      o(i, 0) = vw.v, o(i, 1) = vw.omega;
    } else {
      const Vec2 u = unicycle_to_si(h(i), {in(i, 0), in(i, 1)}, l);
      o(i, 0) = u.x, o(i, 1) = u.y;
    }
  }
  return out;
}

}  // namespace

void bind_robot_models(py::module_& m) {
  m.def(
      "si_to_unicycle", [](const Array& headings, const Array& u, double l) { return map_rows(headings, u, l, true); },
      py::arg("headings"), py::arg("u"), py::arg("projection_distance") = 0.05,
      "The (v, ω) rows that move each unicycle's point l ahead of its axle with velocity u (N×2):\n"
      "v = cos θ uₓ + sin θ u_y, ω = (−sin θ uₓ + cos θ u_y)/l (Robotarium's si_to_uni mapping).");
  m.def(
      "unicycle_to_si", [](const Array& headings, const Array& vw, double l) { return map_rows(headings, vw, l, false); },
      py::arg("headings"), py::arg("vw"), py::arg("projection_distance") = 0.05,
      "The velocity of each unicycle's projected point under (v, ω) rows: (v cos θ − lω sin θ, v sin θ + lω cos θ).");
  m.def(
      "projected_points",
      [](const Array& positions, const Array& headings, double l) {
        if (headings.ndim() != 1) throw std::invalid_argument("headings must be a 1-D array of N angles [rad]");
        check_pairs(positions, headings.shape(0), "positions");
        check_distance(l);
        const py::ssize_t n = headings.shape(0);
        Array out({n, py::ssize_t{2}});
        auto p = positions.unchecked<2>();
        auto h = headings.unchecked<1>();
        auto o = out.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < n; ++i) {
          const Vec2 q = projected_point({p(i, 0), p(i, 1)}, h(i), l);
          o(i, 0) = q.x, o(i, 1) = q.y;
        }
        return out;
      },
      py::arg("positions"), py::arg("headings"), py::arg("projection_distance") = 0.05,
      "Each unicycle's point l ahead of its axle, p + l (cos θ, sin θ): what a single-integrator law steers.");
}

}  // namespace swarmbox::python
