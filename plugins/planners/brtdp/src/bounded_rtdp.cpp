#include "strata_brtdp/bounded_rtdp.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace strata::brtdp {

namespace {

constexpr double kNegativeInfinity = -std::numeric_limits<double>::infinity();

StateBounds initial_bounds(const Mdp& mdp, const BrtdpSettings& settings, StateKey state) {
  if (mdp.is_terminal(state)) return StateBounds{0.0, 0.0, true};
  const double upper = settings.use_mdp_upper_bound ? mdp.upper_bound(state) : settings.upper_init;
  return StateBounds{settings.lower_init, upper, false};
}

}  // namespace

// ----------------------------------------------------------------------------- BrtdpPolicy

BrtdpPolicy::BrtdpPolicy(const Mdp& mdp, const BrtdpSettings& settings,
                         std::unique_ptr<BoundTable> table, std::int64_t bellman_updates,
                         std::int64_t rollouts, StopReason stop_reason)
    : mdp_(&mdp),
      settings_(settings),
      table_(std::move(table)),
      bellman_updates_(bellman_updates),
      rollouts_(rollouts),
      stop_reason_(stop_reason) {}

StateBounds BrtdpPolicy::bounds_of(StateKey state) const {
  const std::size_t slot = table_->find(state);
  if (slot != BoundTable::kMissing) return table_->at(slot);
  return initial_bounds(*mdp_, settings_, state);
}

int BrtdpPolicy::action(StateKey state) const {
  mdp_->applicable_actions(state, &actions_);
  const double discount = mdp_->discount();
  int best_action = -1;
  double best_value = kNegativeInfinity;
  for (const int candidate : actions_) {
    mdp_->outcomes(state, candidate, &outcomes_);
    double value = 0.0;
    for (const Outcome& outcome : outcomes_) {
      value += outcome.probability * (outcome.reward + discount * bounds_of(outcome.next).lower);
    }
    if (value > best_value) {
      best_value = value;
      best_action = candidate;
    }
  }
  return best_action;
}

double BrtdpPolicy::lower(StateKey state) const {
  return bounds_of(state).lower;
}
double BrtdpPolicy::upper(StateKey state) const {
  return bounds_of(state).upper;
}

// ----------------------------------------------------------------------------- BoundedRtdp

BoundedRtdp::BoundedRtdp(BrtdpSettings settings)
    : settings_(std::move(settings)), random_(settings_.seed) {}

std::size_t BoundedRtdp::ensure_state(const Mdp& mdp, StateKey state) {
  const std::size_t slot = table_->find(state);
  if (slot != BoundTable::kMissing) return slot;
  bool inserted = false;
  return table_->insert(state, initial_bounds(mdp, settings_, state), &inserted);
}

int BoundedRtdp::back_up(const Mdp& mdp, StateKey state) {
  ++bellman_updates_;
  mdp.applicable_actions(state, &actions_);
  const double discount = mdp.discount();
  int greedy_action = -1;
  double best_upper = kNegativeInfinity;
  double best_lower = kNegativeInfinity;
  for (const int action : actions_) {
    mdp.outcomes(state, action, &outcomes_);
    double upper = 0.0;
    double lower = 0.0;
    for (const Outcome& outcome : outcomes_) {
      const StateBounds& next = table_->at(ensure_state(mdp, outcome.next));
      upper += outcome.probability * (outcome.reward + discount * next.upper);
      lower += outcome.probability * (outcome.reward + discount * next.lower);
    }
    if (upper > best_upper) {
      best_upper = upper;
      greedy_action = action;
      greedy_outcomes_.assign(outcomes_.begin(), outcomes_.end());
    }
    best_lower = std::max(best_lower, lower);
  }
  // Inserting successors may have moved the slots, so look the state up again.
  StateBounds& bounds = table_->at(ensure_state(mdp, state));
  if (greedy_action < 0) {
    // No applicable action: the state is absorbing with value 0.
    bounds.lower = 0.0;
    bounds.upper = 0.0;
    greedy_outcomes_.clear();
    return -1;
  }
  bounds.upper = best_upper;
  bounds.lower = best_lower;
  return greedy_action;
}

bool BoundedRtdp::select_next_state(StateKey* next) {
  weights_.resize(greedy_outcomes_.size());
  double expected_gap = 0.0;
  for (std::size_t i = 0; i < greedy_outcomes_.size(); ++i) {
    const StateBounds& bounds = table_->at(table_->find(greedy_outcomes_[i].next));
    weights_[i] = greedy_outcomes_[i].probability * (bounds.upper - bounds.lower);
    expected_gap += weights_[i];
  }
  if (expected_gap < settings_.max_diff) return false;
  if (greedy_outcomes_.size() == 1) {
    *next = greedy_outcomes_.front().next;
    return true;
  }
  const bool by_margin = settings_.outcome_selection == OutcomeSelection::kWeightedMargin;
  double total = expected_gap;
  if (!by_margin) {
    total = 0.0;
    for (std::size_t i = 0; i < greedy_outcomes_.size(); ++i) {
      weights_[i] = greedy_outcomes_[i].probability;
      total += weights_[i];
    }
  }
  const double draw = std::uniform_real_distribution<double>(0.0, total)(random_);
  double cumulative = 0.0;
  for (std::size_t i = 0; i < greedy_outcomes_.size(); ++i) {
    cumulative += weights_[i];
    if (draw < cumulative) {
      *next = greedy_outcomes_[i].next;
      return true;
    }
  }
  *next = greedy_outcomes_.back().next;
  return true;
}

void BoundedRtdp::run_rollout(const Mdp& mdp, StateKey start, int max_depth) {
  trajectory_.clear();
  StateKey state = start;
  for (int depth = 0; depth < max_depth; ++depth) {
    if (table_->at(ensure_state(mdp, state)).terminal) break;
    trajectory_.push_back(state);
    if (back_up(mdp, state) < 0) break;
    StateKey next = 0;
    if (!select_next_state(&next)) break;
    state = next;
  }
  // Reverse pass: push the values found at the end of the rollout back to its start.
  for (auto it = trajectory_.rbegin(); it != trajectory_.rend(); ++it) back_up(mdp, *it);
}

std::unique_ptr<BrtdpPolicy> BoundedRtdp::solve(const Mdp& mdp, const SolveLimits& limits,
                                                const std::function<bool()>& cancelled) {
  const int max_depth = limits.max_depth > 0 ? limits.max_depth : settings_.max_depth;
  const std::int64_t max_rollouts =
      limits.max_rollouts > 0 ? limits.max_rollouts : settings_.max_rollouts;
  const std::int64_t max_updates =
      limits.max_bellman_updates > 0 ? limits.max_bellman_updates : settings_.max_bellman_updates;

  // Each solve starts from the seed, so a solve's result never depends on earlier solves.
  random_.seed(settings_.seed);
  table_ = std::make_unique<BoundTable>(1024);
  bellman_updates_ = 0;
  std::int64_t rollouts = 0;
  const StateKey start = mdp.initial_state();
  ensure_state(mdp, start);
  StopReason reason = StopReason::kConverged;
  while (true) {
    const StateBounds& bounds = table_->at(table_->find(start));
    if (bounds.upper - bounds.lower <= settings_.max_diff) {
      reason = StopReason::kConverged;
      break;
    }
    if (rollouts >= max_rollouts) {
      reason = StopReason::kRolloutLimit;
      break;
    }
    if (bellman_updates_ >= max_updates) {
      reason = StopReason::kBellmanLimit;
      break;
    }
    if (cancelled && (rollouts & 63) == 0 && cancelled()) {
      reason = StopReason::kCancelled;
      break;
    }
    run_rollout(mdp, start, max_depth);
    ++rollouts;
  }
  return std::make_unique<BrtdpPolicy>(mdp, settings_, std::move(table_), bellman_updates_,
                                       rollouts, reason);
}

}  // namespace strata::brtdp
