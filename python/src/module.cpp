// The `strata` Python module: worlds, grounding, runs and evaluations over the runtime library.
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(strata, module) {
  module.doc() =
      "Strata from Python: load a world (strata.World), ground commands, run commands and goals "
      "(the same report as `strata run --json`), drive the body step by step, and evaluate "
      "grounders (strata.eval, the same numbers as `strata eval --json`).";
  strata::python::bind_exceptions(module);
  strata::python::bind_world(module);
  strata::python::bind_eval(module);
}
