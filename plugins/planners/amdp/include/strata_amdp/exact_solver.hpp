#pragma once
// An exact solver for the deterministic abstract levels: breadth-first search from the initial
// state to the nearest goal, then values by backward induction over the states it saw. With
// rewards only on entering a goal, the shortest path is the optimal policy, so this gives the
// plan a converged BRTDP gives, at the cost of one expansion per state instead of a budget.

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "strata/planner.hpp"

namespace strata::amdp {

/// The values found; states the search did not reach have lower bound 0.
class ExactPolicy final : public MdpPolicy {
 public:
  /// `last_among_equals`: of equally good actions, the highest index is taken (else the lowest).
  ExactPolicy(const Mdp& mdp, std::unordered_map<StateKey, double> values, std::int64_t expanded,
              bool stopped_on_limit, bool last_among_equals = false);
  int action(StateKey state) const override;
  double lower(StateKey state) const override;
  double upper(StateKey state) const override;
  std::int64_t bellman_updates() const override { return expanded_; }
  std::int64_t rollouts() const override { return 0; }
  bool stopped_on_limit() const override { return stopped_on_limit_; }
  /// Whether the last action() call chose among several equally good actions.
  bool last_choice_was_a_tie() const { return last_choice_was_a_tie_; }

 private:
  const Mdp* mdp_;
  std::unordered_map<StateKey, double> values_;
  std::int64_t expanded_;
  bool stopped_on_limit_;
  bool last_among_equals_;
  mutable bool last_choice_was_a_tie_ = false;
  mutable std::vector<int> actions_;
  mutable std::vector<Outcome> outcomes_;
};

/// Solves `mdp` exactly when it is deterministic and rewards only transitions into terminal
/// states, all with one positive reward; nullptr when it is not (the caller then uses a general
/// solver). Expands at most `max_states` states; beyond that the policy says it stopped on a
/// limit. `last_among_equals` breaks ties between equally short paths the other way round (see
/// ExactPolicy).
std::unique_ptr<MdpPolicy> solve_deterministic_exactly(const Mdp& mdp, std::int64_t max_states,
                                                       bool last_among_equals = false);

}  // namespace strata::amdp
