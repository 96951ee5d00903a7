#pragma once
// The "amdp" planner plugin: top-down AMDP planning (Gopalan et al., ICAPS 2017) through the
// domain's task hierarchy, each subtask solved afresh by a flat MdpSolver (BRTDP by default).

#include <array>
#include <cstdint>
#include <string>

#include "strata/planner.hpp"
#include "strata_amdp/amdp_params.hpp"

namespace strata::amdp {

class AmdpPlanner final : public Planner {
 public:
  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  Plan plan(const PlanningProblem& problem) override;

 private:
  class Run;
  // One top-down run; `met_a_tie` (optional): whether an abstract choice was a tie.
  Plan plan_once(const PlanningProblem& problem, bool last_among_equals, bool* met_a_tie) const;

  PluginPtr<Planner> subtask_planner_;
  MdpSolver* solver_ = nullptr;  // owned by subtask_planner_
  AmdpParams params_;
};

}  // namespace strata::amdp
