#pragma once
// --plugin laws.py: a Python file of the user's, run in an interpreter embedded in the swarmbox
// program (Debian's python3, the same `swarmbox` module `import swarmbox` gives), whose
// sb.register_controller calls name laws the world may then use.
#include <string>

namespace swarmbox::cli {

/// Runs the file once (as a module named by its stem, its folder on sys.path); throws
/// std::invalid_argument naming the file with the Python traceback when it raises, or when this
/// swarmbox was built without Python.
void load_python_plugin(const std::string& path);

/// Drops the laws Python registered (before the process ends, while the interpreter is alive).
void release_python_plugins();

}  // namespace swarmbox::cli
