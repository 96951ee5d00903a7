// Starting (or joining) the interpreter, and turning Python exceptions into messages.
#include "strata_python/python_interpreter.hpp"

#include <dlfcn.h>

#include <mutex>

namespace strata::python_grounder {

namespace py = pybind11;

void ensure_interpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    // The interpreter keeps objects whose code may live here (pybind11's internals), so this
    // library must outlive it: pin it in memory.
    Dl_info self{};
    if (::dladdr(reinterpret_cast<void*>(&ensure_interpreter), &self) != 0 &&
        self.dli_fname != nullptr) {
      ::dlopen(self.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
    }
    if (Py_IsInitialized()) return;  // inside a Python program (the strata module): join it
    // Extension modules (numpy's) find the C API in the global scope, but the plugin loader
    // opened this library, and so libpython, locally: make libpython global first.
    ::dlopen(STRATA_LIBPYTHON_SONAME, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
    Py_InitializeEx(0);   // 0: no signal handlers, Ctrl-C stays the program's
    PyEval_SaveThread();  // release the GIL: every call takes it with GilLock
  });
}

std::string describe_python_error(const py::error_already_set& error) {
  std::string text = py::str(error.type().attr("__name__")).cast<std::string>() + ": " +
                     py::str(error.value()).cast<std::string>();
  std::string where;
  try {
    if (PyErr_GivenExceptionMatches(error.type().ptr(), PyExc_SyntaxError) &&
        py::hasattr(error.value(), "filename") && !error.value().attr("filename").is_none()) {
      where = py::str(error.value().attr("filename")).cast<std::string>() + ":" +
              py::str(error.value().attr("lineno")).cast<std::string>();
    } else if (error.trace()) {
      const py::list frames = py::module_::import("traceback").attr("extract_tb")(error.trace());
      if (!frames.empty()) {
        const py::handle innermost = frames[frames.size() - 1];
        where = py::str(innermost.attr("filename")).cast<std::string>() + ":" +
                py::str(innermost.attr("lineno")).cast<std::string>();
      }
    }
  } catch (const py::error_already_set&) {
    // A traceback that cannot be read leaves the message without its place.
  }
  return where.empty() ? text : text + " (at " + where + ")";
}

}  // namespace strata::python_grounder
