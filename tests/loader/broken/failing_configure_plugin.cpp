// A plugin that rejects its configuration, and declares a parameter schema to validate against.
#include <stdexcept>

#include "strata/planner.hpp"

namespace {
class FailingConfigurePlanner : public strata::Planner {
 public:
  static strata::ParameterSchema parameter_schema() {
    strata::ParameterSpec depth;
    depth.name = "depth";
    depth.type = strata::ParameterType::kInt;
    depth.description = "search depth";
    depth.default_value = std::int64_t{3};
    depth.minimum = 1;
    depth.maximum = 10;
    return {depth};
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
