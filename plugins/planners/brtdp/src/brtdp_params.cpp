#include "strata_brtdp/brtdp_params.hpp"

#include <string>

namespace strata::brtdp {

ParameterSchema BrtdpParams::schema() {
  return {
      ParameterSpec::real(
          "max_diff",
          "stop when U(s0) - L(s0) <= max_diff. The paper uses 0.01, but with +1 goal rewards "
          "and gamma 0.99 two deterministic plans of lengths n and n+1 differ by 0.01 * "
          "0.99^(n-1) < 0.01, so 0.01 accepts one-step-longer plans; 1e-4 separates every plan "
          "length up to ~450",
          1e-4, 0.0, 1.0),
      ParameterSpec::integer("max_depth", "rollout depth limit (the paper's BASE: 150)", 150, 1.0,
                             1e6),
      ParameterSpec::integer("max_rollouts", "rollouts per solve", 10'000'000, 1.0, 1e12),
      ParameterSpec::integer(
          "max_bellman_updates",
          "Bellman backups per solve (one backup updates both bounds of one state; checked "
          "between rollouts); the paper's BASE: 10.24M",
          10'240'000, 1.0, 1e12),
      ParameterSpec::text("outcome_selection",
                          "next state of a rollout: sample (from the model, BURLAP's default) or "
                          "weighted_margin (P * bound gap, McMahan's)",
                          "sample", {"sample", "weighted_margin"}),
      ParameterSpec::integer("seed", "seed of the outcome sampler (reset at every solve)", 1, 0.0,
                             9.2e18),
      ParameterSpec::real("lower_init", "lower bound of unseen non-terminal states", 0.0, -1e6,
                          1e6),
      ParameterSpec::real("upper_init",
                          "upper bound of unseen non-terminal states when heuristic is none", 1.0,
                          -1e6, 1e6),
      ParameterSpec::text("heuristic",
                          "manhattan: initialise upper bounds with the domain's heuristic "
                          "(Mdp::upper_bound); none: upper_init everywhere (the paper's BASE)",
                          "none", {"none", "manhattan"}),
      ParameterSpec::integer("max_plan_steps", "primitive steps of the extracted plan at most", 255,
                             1.0, 1e6),
  };
}

BrtdpParams BrtdpParams::read(const ParameterValues& values) {
  BrtdpParams params;
  BrtdpSettings& solver = params.solver;
  solver.max_diff = values.get_double("max_diff");
  solver.max_depth = static_cast<int>(values.get_int("max_depth"));
  solver.max_rollouts = values.get_int("max_rollouts");
  solver.max_bellman_updates = values.get_int("max_bellman_updates");
  solver.outcome_selection = values.get_string("outcome_selection") == "weighted_margin"
                                 ? OutcomeSelection::kWeightedMargin
                                 : OutcomeSelection::kSample;
  solver.seed = static_cast<std::uint64_t>(values.get_int("seed"));
  solver.lower_init = values.get_double("lower_init");
  solver.upper_init = values.get_double("upper_init");
  if (solver.lower_init > solver.upper_init) {
    throw ParameterError("lower_init (" + std::to_string(solver.lower_init) +
                         ") must not exceed upper_init (" + std::to_string(solver.upper_init) +
                         ")");
  }
  solver.use_mdp_upper_bound = values.get_string("heuristic") == "manhattan";
  params.max_plan_steps = static_cast<int>(values.get_int("max_plan_steps"));
  return params;
}

}  // namespace strata::brtdp
