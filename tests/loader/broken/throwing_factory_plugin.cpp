// A plugin whose constructor throws: the loader must report it, naming the file.
#include <stdexcept>

#include "strata/planner.hpp"

namespace {
class ThrowingPlanner : public strata::Planner {
 public:
  ThrowingPlanner() { throw std::runtime_error("cannot allocate the imaginary GPU"); }
  static strata::ParameterSchema parameter_schema() { return {}; }
  void configure(const strata::PluginContext&, const strata::ParameterValues&) override {}
  strata::Plan plan(const strata::PlanningProblem&) override { return {}; }
};
}  // namespace

STRATA_PLUGIN(ThrowingPlanner, kPlanner, "throwing_factory", "0.0.1", "always throws when created")
