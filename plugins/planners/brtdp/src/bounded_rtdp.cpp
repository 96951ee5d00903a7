#include "strata_brtdp/bounded_rtdp.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace strata::brtdp {

namespace {

constexpr double kNegativeInfinity = -std::numeric_limits<double>::infinity();

StateBounds initial_bounds(const Mdp& mdp, const BrtdpSettings& settings, StateKey state) {
  StateBounds bounds;
  if (mdp.is_terminal(state)) {
    bounds.lower = bounds.upper = 0.0;
    bounds.terminal = true;
    return bounds;
  }
  bounds.lower = settings.lower_init;
  bounds.upper = settings.use_mdp_upper_bound ? mdp.upper_bound(state) : settings.upper_init;
  return bounds;
}

}  // namespace

// ----------------------------------------------------------------------------- BrtdpPolicy

BrtdpPolicy::BrtdpPolicy(const Mdp& mdp, const BrtdpSettings& settings, SolveWorkspace workspace,
                         std::weak_ptr<WorkspacePool> pool, std::int64_t bellman_updates,
                         std::int64_t rollouts, StopReason stop_reason)
    : mdp_(&mdp),
      settings_(settings),
      table_(std::move(workspace.table)),
      edges_(std::move(workspace.edges)),
      pool_(std::move(pool)),
      bellman_updates_(bellman_updates),
      rollouts_(rollouts),
      stop_reason_(stop_reason) {}

BrtdpPolicy::~BrtdpPolicy() {
  // Recycle small tables only: clearing a huge one would cost more than a fresh small one.
  constexpr std::size_t kLargestRecycledCapacity = std::size_t{1} << 15;
  const std::shared_ptr<WorkspacePool> pool = pool_.lock();
  if (!pool || table_->capacity() > kLargestRecycledCapacity || pool->size() >= 8) return;
  table_->clear();
  edges_.clear();
  pool->push_back(SolveWorkspace{std::move(table_), std::move(edges_)});
}

StateBounds BrtdpPolicy::bounds_of(StateKey state) const {
  const StateId id = table_->find(state);
  if (id != kNoState) return table_->at(id);
  return initial_bounds(*mdp_, settings_, state);
}

int BrtdpPolicy::action(StateKey state) const {
  const double discount = mdp_->discount();
  int best_action = -1;
  double best_value = kNegativeInfinity;
  const StateId id = table_->find(state);
  if (id != kNoState && table_->at(id).first_edge >= 0) {
    // Expanded during the solve: its transitions are stored.
    const StateBounds& bounds = table_->at(id);
    for (std::int32_t e = bounds.first_edge; e < bounds.end_edge;) {
      const int action = edges_[e].action;
      double value = 0.0;
      for (; e < bounds.end_edge && edges_[e].action == action; ++e) {
        value += edges_[e].probability *
                 (edges_[e].reward + discount * table_->at(edges_[e].next).lower);
      }
      if (value > best_value) {
        best_value = value;
        best_action = action;
      }
    }
    return best_action;
  }
  mdp_->applicable_actions(state, &actions_);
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

BoundedRtdp::BoundedRtdp(BrtdpSettings settings) : settings_(std::move(settings)) {}

StateId BoundedRtdp::ensure_state(const Mdp& mdp, StateKey state) {
  const StateId id = table_->find(state);
  if (id != kNoState) return id;
  bool inserted = false;
  return table_->insert(state, initial_bounds(mdp, active_, state), &inserted);
}

void BoundedRtdp::expand(const Mdp& mdp, StateId state) {
  const StateKey key = table_->key_of(state);
  const auto first = static_cast<std::int32_t>(edges_.size());
  mdp.applicable_actions(key, &actions_);
  for (const int action : actions_) {
    mdp.outcomes(key, action, &outcomes_);
    for (const Outcome& outcome : outcomes_) {
      edges_.push_back(
          Edge{ensure_state(mdp, outcome.next), action, outcome.probability, outcome.reward});
    }
  }
  StateBounds& bounds = table_->at(state);
  bounds.first_edge = first;
  bounds.end_edge = static_cast<std::int32_t>(edges_.size());
}

int BoundedRtdp::back_up(const Mdp& mdp, StateId state) {
  ++bellman_updates_;
  if (table_->at(state).first_edge < 0) expand(mdp, state);
  const std::int32_t end = table_->at(state).end_edge;
  int greedy_action = -1;
  double best_upper = kNegativeInfinity;
  double best_lower = kNegativeInfinity;
  for (std::int32_t e = table_->at(state).first_edge; e < end;) {
    const std::int32_t begin = e;
    const int action = edges_[e].action;
    double upper = 0.0;
    double lower = 0.0;
    for (; e < end && edges_[e].action == action; ++e) {
      const Edge& edge = edges_[e];
      const StateBounds& next = table_->at(edge.next);
      upper += edge.probability * (edge.reward + discount_ * next.upper);
      lower += edge.probability * (edge.reward + discount_ * next.lower);
    }
    if (upper > best_upper) {
      best_upper = upper;
      greedy_action = action;
      greedy_begin_ = begin;
      greedy_end_ = e;
    }
    best_lower = std::max(best_lower, lower);
  }
  StateBounds& bounds = table_->at(state);
  if (greedy_action < 0) {
    // No applicable action: the state is absorbing with value 0.
    bounds.lower = bounds.upper = 0.0;
    greedy_begin_ = greedy_end_ = 0;
    return -1;
  }
  bounds.upper = best_upper;
  bounds.lower = best_lower;
  return greedy_action;
}

bool BoundedRtdp::select_next_state(StateId* next) {
  const std::int32_t count = greedy_end_ - greedy_begin_;
  weights_.resize(static_cast<std::size_t>(count));
  double expected_gap = 0.0;
  for (std::int32_t i = 0; i < count; ++i) {
    const Edge& edge = edges_[greedy_begin_ + i];
    const StateBounds& bounds = table_->at(edge.next);
    weights_[i] = edge.probability * (bounds.upper - bounds.lower);
    expected_gap += weights_[i];
  }
  if (expected_gap < active_.max_diff) return false;
  if (count == 1) {
    *next = edges_[greedy_begin_].next;
    return true;
  }
  double total = expected_gap;
  if (active_.outcome_selection == OutcomeSelection::kSample) {
    total = 0.0;
    for (std::int32_t i = 0; i < count; ++i) {
      weights_[i] = edges_[greedy_begin_ + i].probability;
      total += weights_[i];
    }
  }
  if (!random_seeded_) {
    random_.seed(active_.seed);
    random_seeded_ = true;
  }
  const double draw = std::uniform_real_distribution<double>(0.0, total)(random_);
  double cumulative = 0.0;
  for (std::int32_t i = 0; i < count; ++i) {
    cumulative += weights_[i];
    if (draw < cumulative) {
      *next = edges_[greedy_begin_ + i].next;
      return true;
    }
  }
  *next = edges_[greedy_end_ - 1].next;
  return true;
}

void BoundedRtdp::run_rollout(const Mdp& mdp, StateId start, int max_depth) {
  trajectory_.clear();
  StateId state = start;
  for (int depth = 0; depth < max_depth; ++depth) {
    if (table_->at(state).terminal) break;
    trajectory_.push_back(state);
    if (back_up(mdp, state) < 0) break;
    StateId next = kNoState;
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

  active_ = settings_;
  if (limits.heuristic) active_.use_mdp_upper_bound = *limits.heuristic == Heuristic::kManhattan;
  if (limits.max_diff) active_.max_diff = *limits.max_diff;
  if (limits.seed) active_.seed = *limits.seed;
  // Each solve starts from the seed, so a solve's result never depends on earlier solves.
  random_seeded_ = false;
  if (pool_->empty()) {
    table_ = std::make_unique<BoundTable>(64);
    edges_.clear();
    edges_.reserve(512);
  } else {
    table_ = std::move(pool_->back().table);
    edges_ = std::move(pool_->back().edges);
    pool_->pop_back();
  }
  bellman_updates_ = 0;
  discount_ = mdp.discount();
  std::int64_t rollouts = 0;
  const StateId start = ensure_state(mdp, mdp.initial_state());
  StopReason reason = StopReason::kConverged;
  while (true) {
    const StateBounds& bounds = table_->at(start);
    if (bounds.upper - bounds.lower <= active_.max_diff) {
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
  // The policy takes the tables; the next solve starts new ones.
  return std::make_unique<BrtdpPolicy>(mdp, active_,
                                       SolveWorkspace{std::move(table_), std::move(edges_)}, pool_,
                                       bellman_updates_, rollouts, reason);
}

}  // namespace strata::brtdp
