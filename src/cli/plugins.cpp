#include "plugins.hpp"

#include <dlfcn.h>
#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "python_plugins.hpp"
#include "swarmbox/analysis/analysis.hpp"
#include "swarmbox/controller.hpp"

namespace swarmbox::cli {
namespace {

void say(const char* text) {
  const std::size_t n = std::strlen(text);
  if (::write(STDERR_FILENO, text, n) < 0) {
    // nothing more can be done from a crash handler
  }
}

// A crash inside a plugin's law: say whose law was running, then die of the same signal.
extern "C" void on_crash(int number) {
  const char* running = running_controller();
  say("\nswarmbox: ");
  say(number == SIGSEGV ? "segmentation fault" : number == SIGBUS ? "bus error" : number == SIGFPE ? "arithmetic fault" : "illegal instruction");
  if (*running) {
    say(" while ");
    say(running);
    say(" was computing its controls");
  }
  say("\n");
  ::signal(number, SIG_DFL);
  ::raise(number);
}

void install_crash_handler() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction action {};
  action.sa_handler = on_crash;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  for (int number : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) sigaction(number, &action, nullptr);
}

}  // namespace

#ifndef SWARMBOX_EMBED_PYTHON
void load_python_plugin(const std::string& path) {
  throw std::invalid_argument("--plugin " + path +
                              ": this swarmbox was built without Python (SWARMBOX_PYTHON=OFF): a Python law needs "
                              "the build with its Python module");
}

void release_python_plugins() {}
PythonReleased::PythonReleased() = default;
PythonReleased::~PythonReleased() = default;
#endif

namespace {

std::size_t registered_names() {
  return registered_controllers().size() + registered_metrics().size() + registered_analyses().size();
}

}  // namespace

void load_plugins(const std::vector<std::string>& paths) {
  if (!paths.empty()) install_crash_handler();
  for (const std::string& path : paths) {
    if (path.size() > 3 && path.compare(path.size() - 3, 3, ".py") == 0) {
      const std::size_t before = registered_names();
      load_python_plugin(path);
      if (registered_names() == before)
        std::cerr << "note: --plugin " << path
                  << " registered no new controller or metric (sb.register_controller, sb.register_metric)\n";
      continue;
    }
    const std::size_t before = registered_controllers().size();
    // a name without a slash would be searched on the library path: always mean the file given
    const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
    // registrations in the library's static initializers report their errors here, not by a throw
    // that would end the process
    PluginLoad loading(path);
    // never closed: the controllers it registered live as long as the process
    if (!::dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
      const char* reason = ::dlerror();
      throw std::invalid_argument("--plugin " + path + ": cannot load it: " + (reason ? reason : "unknown reason"));
    }
    if (!loading.errors().empty()) {
      std::string reasons;
      for (const std::string& e : loading.errors()) reasons += (reasons.empty() ? "" : "; ") + e;
      throw std::invalid_argument("--plugin " + path + ": its registration failed: " + reasons);
    }
    if (registered_names() == before)
      std::cerr << "note: --plugin " << path << " registered no new controller, metric or analysis\n";
  }
}

}  // namespace swarmbox::cli
