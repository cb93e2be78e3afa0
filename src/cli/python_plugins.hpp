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

/// While it lives, this thread does not hold Python's GIL (when the program started an
/// interpreter): other threads running Python laws take it in turn. For a thread that waits on
/// workers (swarmbox test), which would otherwise hold it through their whole run.
class PythonReleased {
 public:
  PythonReleased();
  ~PythonReleased();
  PythonReleased(const PythonReleased&) = delete;
  PythonReleased& operator=(const PythonReleased&) = delete;

 private:
  void* state_ = nullptr;  // the thread's saved Python state
};

/// Drops the laws Python registered (before the process ends, while the interpreter is alive).
void release_python_plugins();

}  // namespace swarmbox::cli
