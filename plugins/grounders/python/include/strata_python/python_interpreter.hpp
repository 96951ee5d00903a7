#pragma once
// The interpreter a python grounder runs in: the embedding program's own (the `strata` Python
// module) or one this plugin starts (the `strata` CLI), and Python errors as clear messages.

#include <pybind11/pybind11.h>

#include <string>

namespace strata::python_grounder {

/// Starts the interpreter unless one runs already, and keeps this plugin loaded for good (the
/// interpreter may hold pointers into it). Leaves the GIL released. Safe to call repeatedly.
void ensure_interpreter();

/// Holds the GIL for a scope, from any thread (PyGILState: works with either interpreter).
class GilLock {
 public:
  GilLock() : state_(PyGILState_Ensure()) {}
  ~GilLock() { PyGILState_Release(state_); }
  GilLock(const GilLock&) = delete;
  GilLock& operator=(const GilLock&) = delete;

 private:
  PyGILState_STATE state_;
};

/// "ValueError: bad thing (at /path/my_grounder.py:42)": the exception, and the innermost
/// frame of its traceback (or a SyntaxError's own file and line). Needs the GIL.
std::string describe_python_error(const pybind11::error_already_set& error);

}  // namespace strata::python_grounder
