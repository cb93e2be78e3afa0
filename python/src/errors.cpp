// swarmbox's errors as Python exceptions with the CLI's text: WorldError (a ValueError with file,
// line, column, key and problem) and NumericalBlowUp (an ArithmeticError with step and robot).
#include "bindings.hpp"
#include "swarmbox/world_files/world_error.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox::python {
namespace py = pybind11;

namespace {

// the exception types live as long as the interpreter: leaked on purpose
PyObject* g_world_error = nullptr;
PyObject* g_blow_up = nullptr;

void raise(PyObject* type, const char* message, const py::dict& attributes) {
  py::object error = py::reinterpret_borrow<py::object>(type)(message);
  for (const auto& [name, value] : attributes) py::setattr(error, name, value);
  PyErr_SetObject(type, error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_world_error = PyErr_NewExceptionWithDoc(
      "swarmbox.WorldError",
      "A malformed world: .file, .line, .column (from 1; 0 when unknown), .key and .problem; str() is the "
      "message swarmbox prints.",
      PyExc_ValueError, nullptr);
  g_blow_up = PyErr_NewExceptionWithDoc("swarmbox.NumericalBlowUp",
                                        "A NaN or infinity stopped the run: .step and .robot name where.",
                                        PyExc_ArithmeticError, nullptr);
  m.add_object("WorldError", py::handle(g_world_error));
  m.add_object("NumericalBlowUp", py::handle(g_blow_up));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const WorldError& e) {
      py::dict a;
      a["file"] = e.file().empty() ? e.where() : e.file();
      a["line"] = e.line();
      a["column"] = e.column();
      a["key"] = e.key_path();
      a["problem"] = e.problem();
      raise(g_world_error, e.what(), a);
    } catch (const NumericalBlowUp& e) {
      py::dict a;
      a["step"] = e.step;
      a["robot"] = e.robot;
      raise(g_blow_up, e.what(), a);
    }
  });
}

}  // namespace swarmbox::python
