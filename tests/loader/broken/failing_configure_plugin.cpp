// A plugin that rejects its configuration, and declares a parameter schema to validate against.
#include <stdexcept>

#include "strata/planner.hpp"

namespace {
class FailingConfigurePlanner : public strata::Planner {
 public:
  static strata::ParameterSchema parameter_schema() {
    return {strata::ParameterSpec::integer("depth", "search depth", 3, 1, 10)};
  }
  void configure(const strata::PluginContext&, const strata::ParameterValues& parameters) override {
    if (parameters.get_int("depth") == 7) throw std::runtime_error("depth 7 is unlucky");
  }
  strata::Plan plan(const strata::PlanningProblem&) override {
    strata::Plan plan;
    plan.failure = {strata::FailureKind::kGoalUnreachable, "this planner plans nothing"};
    return plan;
  }
};
}  // namespace

STRATA_PLUGIN(FailingConfigurePlanner, kPlanner, "test_configurable", "1.2.3",
              "test planner with a schema; configure rejects depth 7")
