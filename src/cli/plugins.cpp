#include "plugins.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "swarmbox/controller.hpp"

namespace swarmbox::cli {

void load_plugins(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    const std::size_t before = registered_controllers().size();
    // a name without a slash would be searched on the library path: always mean the file given
    const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
    // never closed: the controllers it registered live as long as the process
    if (!::dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
      const char* reason = ::dlerror();
      throw std::invalid_argument("--plugin " + path + ": cannot load it: " + (reason ? reason : "unknown reason"));
    }
    if (registered_controllers().size() == before)
      std::cerr << "note: --plugin " << path << " registered no new controller\n";
  }
}

}  // namespace swarmbox::cli
