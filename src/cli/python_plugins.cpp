#include "python_plugins.hpp"

#include <pybind11/embed.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <stdexcept>

#include "swarmbox/controller.hpp"

namespace swarmbox::cli {
namespace py = pybind11;
namespace fs = std::filesystem;
namespace {

bool g_started = false;

// the swarmbox module that belongs to this program: beside it in the build tree, where
// `cmake --install` put it, or the wheel's package the program sits in (swarmbox/bin/swarmbox);
// else whatever sys.path finds
fs::path module_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const fs::path& candidate : {exe.parent_path() / "python", exe.parent_path().parent_path() / SWARMBOX_PYTHON_INSTALL_DIR,
                                    exe.parent_path().parent_path().parent_path()})
    if (fs::exists(candidate / "swarmbox" / "__init__.py", ec)) return candidate;
  return {};
}

void start_interpreter() {
  if (g_started || Py_IsInitialized()) {
    g_started = true;
    return;
  }
  // swarmbox's own handlers stay: Ctrl-C stops a run between steps, a second one ends it
  py::initialize_interpreter(false);
  g_started = true;
  const fs::path folder = module_folder();
  if (!folder.empty()) py::module_::import("sys").attr("path").attr("insert")(0, folder.string());
  py::module_::import("swarmbox._swarmbox").attr("_in_program")();
}

}  // namespace

void load_python_plugin(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::invalid_argument("--plugin " + path + ": no such file");
  static std::set<fs::path> loaded;  // a file runs once, as a library loads once
  if (!loaded.insert(fs::canonical(path, ec)).second) return;
  const PluginLoad loading(path);  // the laws it registers are attributed to it
  try {
    start_interpreter();
    const fs::path file = fs::absolute(path);
    py::module_ sys = py::module_::import("sys");
    sys.attr("path").attr("insert")(1, file.parent_path().string());  // its siblings import
    const py::module_ util = py::module_::import("importlib.util");
    const std::string name = file.stem().string();
    const py::object spec = util.attr("spec_from_file_location")(name, file.string());
    const py::object module = util.attr("module_from_spec")(spec);
    sys.attr("modules")[py::str(name)] = module;
    spec.attr("loader").attr("exec_module")(module);
  } catch (const py::error_already_set& e) {
    throw std::invalid_argument("--plugin " + path + ": it raised " + std::string(e.what()));
  }
  if (!loading.errors().empty()) throw std::invalid_argument("--plugin " + path + ": " + loading.errors().front());
}

PythonReleased::PythonReleased() {
  if (g_started && PyGILState_Check()) state_ = PyEval_SaveThread();
}

PythonReleased::~PythonReleased() {
  if (state_) PyEval_RestoreThread(static_cast<PyThreadState*>(state_));
}

void release_python_plugins() {
  if (!g_started) return;
  const py::gil_scoped_acquire gil;
  // the module never imported (a --plugin whose import failed, already said): nothing to release
  if (!py::module_::import("sys").attr("modules").contains("swarmbox._swarmbox")) return;
  py::module_::import("swarmbox._swarmbox").attr("_release_python_laws")();
}

}  // namespace swarmbox::cli
