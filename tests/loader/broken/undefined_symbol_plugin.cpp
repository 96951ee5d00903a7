// A plugin that needs a symbol nobody defines: dlopen (RTLD_NOW) must fail with a message.
#include "strata/planner.hpp"

double helper_that_is_not_linked(double);

namespace {
class UnresolvedPlanner : public strata::Planner {
 public:
  static strata::ParameterSchema parameter_schema() { return {}; }
  void configure(const strata::PluginContext&, const strata::ParameterValues&) override {
    (void)helper_that_is_not_linked(1.0);
  }
  strata::Plan plan(const strata::PlanningProblem&) override { return {}; }
};
}  // namespace

STRATA_PLUGIN(UnresolvedPlanner, kPlanner, "unresolved", "0.0.1", "has an undefined symbol")
