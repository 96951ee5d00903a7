#include "strata_amdp/exact_solver.hpp"

#include <limits>

namespace strata::amdp {

ExactPolicy::ExactPolicy(const Mdp& mdp, std::unordered_map<StateKey, double> values,
                         std::int64_t expanded, bool stopped_on_limit, bool last_among_equals)
    : mdp_(&mdp),
      values_(std::move(values)),
      expanded_(expanded),
      stopped_on_limit_(stopped_on_limit),
      last_among_equals_(last_among_equals) {}

int ExactPolicy::action(StateKey state) const {
  // Greedy on the values, the lowest index among equals (what a converged BRTDP picks) unless
  // asked for the highest.
  int best_action = -1;
  double best_value = -std::numeric_limits<double>::infinity();
  last_choice_was_a_tie_ = false;
  mdp_->applicable_actions(state, &actions_);
  for (const int candidate : actions_) {
    mdp_->outcomes(state, candidate, &outcomes_);
    double value = 0.0;
    for (const Outcome& outcome : outcomes_) {
      value += outcome.probability * (outcome.reward + mdp_->discount() * lower(outcome.next));
    }
    if (value == best_value) last_choice_was_a_tie_ = true;
    if (value > best_value) last_choice_was_a_tie_ = false;
    if (value > best_value || (last_among_equals_ && value == best_value)) {
      best_value = value;
      best_action = candidate;
    }
  }
  return best_action;
}

double ExactPolicy::lower(StateKey state) const {
  const auto found = values_.find(state);
  return found == values_.end() ? 0.0 : found->second;
}

double ExactPolicy::upper(StateKey state) const {
  const auto found = values_.find(state);
  if (found != values_.end() || mdp_->is_terminal(state)) return lower(state);
  return 1.0;
}

namespace {

struct Edge {
  std::int64_t next;  // index into the search order, or -1 for a terminal state
  double reward;
};

}  // namespace

std::unique_ptr<MdpPolicy> solve_deterministic_exactly(const Mdp& mdp, std::int64_t max_states,
                                                       bool last_among_equals) {
  const StateKey start = mdp.initial_state();
  std::unordered_map<StateKey, double> values;
  if (mdp.is_terminal(start)) {
    values.emplace(start, 0.0);
    return std::make_unique<ExactPolicy>(mdp, std::move(values), 0, false, last_among_equals);
  }
  std::unordered_map<StateKey, std::int64_t> index{{start, 0}};
  std::vector<StateKey> order{start};
  std::vector<std::int64_t> first_edge;
  std::vector<Edge> edges;
  std::vector<int> actions;
  std::vector<Outcome> outcomes;
  double goal_reward = 0.0;
  bool goal_found = false;
  bool limit = false;
  // Layer by layer: the layer holding a goal transition is expanded to its end, no further.
  std::size_t layer_end = 1;
  std::size_t expanded = 0;
  while (expanded < order.size() && !limit) {
    for (; expanded < layer_end; ++expanded) {
      first_edge.push_back(static_cast<std::int64_t>(edges.size()));
      const StateKey state = order[expanded];
      mdp.applicable_actions(state, &actions);
      for (const int action : actions) {
        mdp.outcomes(state, action, &outcomes);
        if (outcomes.size() != 1 || outcomes.front().probability != 1.0) return nullptr;
        const Outcome& outcome = outcomes.front();
        const bool terminal = mdp.is_terminal(outcome.next);
        if (outcome.reward != 0.0) {
          if (!terminal || outcome.reward < 0.0) return nullptr;
          if (goal_found && outcome.reward != goal_reward) return nullptr;
          goal_reward = outcome.reward;
          goal_found = true;
        }
        if (terminal) {
          edges.push_back(Edge{-1, outcome.reward});
          continue;
        }
        const auto [it, inserted] =
            index.emplace(outcome.next, static_cast<std::int64_t>(order.size()));
        if (inserted) order.push_back(outcome.next);
        edges.push_back(Edge{it->second, 0.0});
      }
    }
    if (goal_found) break;
    layer_end = order.size();
    limit = static_cast<std::int64_t>(layer_end) > max_states;
  }
  first_edge.push_back(static_cast<std::int64_t>(edges.size()));
  // Backward induction in reverse search order; a successor not yet valued counts 0, so
  // every value is one a path achieves, and states on a shortest path get theirs exactly.
  std::vector<double> value(order.size(), 0.0);
  const double discount = mdp.discount();
  for (std::size_t s = expanded; s-- > 0;) {
    double best = 0.0;
    for (std::int64_t e = first_edge[s]; e < first_edge[s + 1]; ++e) {
      const double next = edges[e].next < 0 ? 0.0 : value[edges[e].next];
      best = std::max(best, edges[e].reward + discount * next);
    }
    value[s] = best;
  }
  values.reserve(expanded);
  for (std::size_t s = 0; s < expanded; ++s) values.emplace(order[s], value[s]);
  return std::make_unique<ExactPolicy>(mdp, std::move(values), static_cast<std::int64_t>(expanded),
                                       limit && !goal_found, last_among_equals);
}

}  // namespace strata::amdp
