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
  // pybind11's defaults (the environment read, not isolated), with swarmbox's own signal handlers
  // kept (Ctrl-C stops a run between steps, a second one ends it) and the Python it was built
  // against as the program: without it, Python looks for "python3" on PATH and takes its prefix
  // (a pyenv 3.11 without numpy, first on PATH, gave "No module named 'numpy'")
  PyConfig config;
  PyConfig_InitIsolatedConfig(&config);
  config.isolated = 0;
  config.use_environment = 1;
  config.install_signal_handlers = 0;
  std::error_code ec;
  if (fs::exists(SWARMBOX_PYTHON_EXECUTABLE, ec)) {
    const PyStatus named = PyConfig_SetBytesString(&config, &config.program_name, SWARMBOX_PYTHON_EXECUTABLE);
    if (PyStatus_Exception(named)) {
      PyConfig_Clear(&config);
      throw std::runtime_error("cannot start Python: " + std::string(named.err_msg ? named.err_msg : "?"));
    }
  }
  py::initialize_interpreter(&config, 0, nullptr, false);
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
    const py::module_ util = py::module_::import("importlib.util");
    // a plugin named json.py or numpy.py must not replace the module of that name for everyone:
    // such a one gets a name of its own, and its folder goes last on sys.path (its siblings import,
    // and shadow nothing installed)
    std::string name = file.stem().string();
    bool taken = name.find('.') != std::string::npos || sys.attr("modules").contains(name);
    try {
      taken = taken || !util.attr("find_spec")(name).is_none();
    } catch (const py::error_already_set&) {
      taken = true;  // not a name find_spec takes: not one to give it either
    }
    if (taken) {
      for (char& c : name)
        if (c == '.') c = '_';
      name = "swarmbox_plugin_" + name;
    }
    sys.attr("path").attr("append")(file.parent_path().string());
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
