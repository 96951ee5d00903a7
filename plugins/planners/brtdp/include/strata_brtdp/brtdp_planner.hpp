#pragma once
// The "brtdp" planner plugin: flat Bounded RTDP over the L0 MDP of a task (the paper's BASE),
// and the flat MdpSolver that hierarchical planners use for their subtasks.

#include <memory>

#include "strata/planner.hpp"
#include "strata_brtdp/bounded_rtdp.hpp"
#include "strata_brtdp/brtdp_params.hpp"

namespace strata::brtdp {

class BrtdpPlanner final : public Planner, public MdpSolver {
 public:
  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  Plan plan(const PlanningProblem& problem) override;
  MdpSolver* mdp_solver() override { return this; }
  std::unique_ptr<MdpPolicy> solve(const Mdp& mdp, const SolveLimits& limits) override;

 private:
  std::unique_ptr<BoundedRtdp> solver_;
  Heuristic heuristic_ = Heuristic::kNone;
  int max_plan_steps_ = 255;
};

}  // namespace strata::brtdp
