// C++ failures as Python exceptions: one class per typed failure, all under strata.Error, with
// the C++ message unchanged (e.g. a ConfigError's "file:line: key: ...").
#include <pybind11/pybind11.h>

#include <exception>

#include "bindings.hpp"
#include "strata/domain/binder.hpp"
#include "strata/evaluation/corpus.hpp"
#include "strata/goal.hpp"
#include "strata/model_file.hpp"
#include "strata/parameters.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata::python {

namespace py = pybind11;

namespace {

// Leaked on purpose: the classes live as long as the interpreter, past static destruction.
struct ExceptionClasses {
  py::object error, config, plugin_load, parameter, goal_syntax, bind, corpus, model_file;
};
ExceptionClasses* classes = nullptr;

py::object make_class(py::module_& module, const char* name, const py::object& base,
                      const char* doc) {
  py::object type = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc((std::string("strata.") + name).c_str(), doc, base.ptr(), nullptr));
  if (!type) throw py::error_already_set();
  module.add_object(name, type);
  return type;
}

void translate(std::exception_ptr pending) {
  try {
    if (pending) std::rethrow_exception(pending);
  } catch (const py::builtin_exception& error) {
    error.set_error();  // ValueError and the like, raised by the bindings themselves
  } catch (const ConfigError& error) {
    PyErr_SetString(classes->config.ptr(), error.what());
  } catch (const PluginLoadError& error) {
    PyErr_SetString(classes->plugin_load.ptr(), error.what());
  } catch (const ParameterError& error) {
    PyErr_SetString(classes->parameter.ptr(), error.what());
  } catch (const GoalSyntaxError& error) {
    PyErr_SetString(classes->goal_syntax.ptr(), error.what());
  } catch (const BindError& error) {
    PyErr_SetString(classes->bind.ptr(), error.what());
  } catch (const CorpusError& error) {
    PyErr_SetString(classes->corpus.ptr(), error.what());
  } catch (const ModelFileError& error) {
    PyErr_SetString(classes->model_file.ptr(), error.what());
  } catch (const std::runtime_error& error) {
    PyErr_SetString(classes->error.ptr(), error.what());
  }
}

}  // namespace

void bind_exceptions(py::module_& module) {
  classes = new ExceptionClasses();
  const py::object runtime_error = py::reinterpret_borrow<py::object>(PyExc_RuntimeError);
  classes->error = make_class(module, "Error", runtime_error,
                              "A Strata failure (a plugin's error, a run that cannot start).");
  const py::object& base = classes->error;
  classes->config = make_class(module, "ConfigError", base,
                               "A world file problem: 'file:line: key: what was wrong'.");
  classes->plugin_load = make_class(module, "PluginLoadError", base,
                                    "A plugin that cannot be found, loaded or configured.");
  classes->parameter =
      make_class(module, "ParameterError", base, "A plugin parameter missing or out of range.");
  classes->goal_syntax =
      make_class(module, "GoalSyntaxError", base, "A formal goal that does not parse.");
  classes->bind =
      make_class(module, "BindError", base, "A goal naming something this world lacks.");
  classes->corpus = make_class(module, "CorpusError", base, "A corpus folder that cannot be read.");
  classes->model_file =
      make_class(module, "ModelFileError", base, "A grounder model file that cannot be read.");
  py::register_exception_translator(&translate);
}

}  // namespace strata::python
