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
  struct RunOptions {
    bool last_among_equals = false;  ///< exact abstract solves break ties the other way
    int max_steps = 0;               ///< 0: the parameters' step limit
    std::int64_t max_updates = 0;    ///< backups and exact-search states at most; 0: no cap
    bool skip_joint_search = false;  ///< plan a conjunction one object at a time at once
  };
  struct RunFacts {
    bool met_a_tie = false;             ///< an abstract choice was among equally good actions
    bool joint_search_ran_out = false;  ///< the conjunction's joint search hit max_joint_states
  };
  // One top-down run; `facts` (optional) says what it met.
  Plan plan_once(const PlanningProblem& problem, const RunOptions& options, RunFacts* facts) const;

  PluginPtr<Planner> subtask_planner_;
  MdpSolver* solver_ = nullptr;  // owned by subtask_planner_
  AmdpParams params_;
};

}  // namespace strata::amdp
