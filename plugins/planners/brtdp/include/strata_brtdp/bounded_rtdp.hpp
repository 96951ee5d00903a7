#pragma once
// Bounded RTDP (McMahan, Likhachev & Gordon 2005) over the generic Mdp, run as BURLAP's
// BoundedRTDP runs it: rollouts from the initial state while the bound gap there exceeds
// max_diff, each backing both bounds up on the way down and again in reverse.

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "strata/mdp.hpp"
#include "strata/planner.hpp"
#include "strata_brtdp/bound_table.hpp"

namespace strata::brtdp {

/// How a rollout picks the next state among the greedy action's outcomes.
enum class OutcomeSelection {
  kSample,          ///< draw from the transition model (BURLAP's default)
  kWeightedMargin,  ///< draw in proportion to P(s') * (U(s') - L(s')) (McMahan's original)
};

struct BrtdpSettings {
  double max_diff = 1e-4;
  int max_depth = 150;
  std::int64_t max_rollouts = 10'000'000;
  std::int64_t max_bellman_updates = 10'240'000;
  OutcomeSelection outcome_selection = OutcomeSelection::kSample;
  std::uint64_t seed = 1;
  double lower_init = 0.0;
  double upper_init = 1.0;
  /// Initialise unseen states' upper bound with Mdp::upper_bound instead of upper_init.
  bool use_mdp_upper_bound = false;
};

/// Why a solve stopped.
enum class StopReason { kConverged, kRolloutLimit, kBellmanLimit, kCancelled };

/// Memory of one solve. A finished policy hands it back to its solver, so the many small
/// solves of a hierarchical plan do not allocate their tables again.
struct SolveWorkspace {
  std::unique_ptr<BoundTable> table;
  std::vector<Edge> edges;
};
using WorkspacePool = std::vector<SolveWorkspace>;

/// The solved bounds, and the greedy (lower-bound) policy over them. Keeps a pointer to the
/// MDP it was solved on, which must outlive it. A solver and its policies are used from one
/// thread at a time.
class BrtdpPolicy final : public MdpPolicy {
 public:
  BrtdpPolicy(const Mdp& mdp, const BrtdpSettings& settings, SolveWorkspace workspace,
              std::weak_ptr<WorkspacePool> pool, std::int64_t bellman_updates,
              std::int64_t rollouts, StopReason stop_reason);
  ~BrtdpPolicy() override;

  int action(StateKey state) const override;
  double lower(StateKey state) const override;
  double upper(StateKey state) const override;
  std::int64_t bellman_updates() const override { return bellman_updates_; }
  std::int64_t rollouts() const override { return rollouts_; }
  StopReason stop_reason() const { return stop_reason_; }
  bool stopped_on_limit() const override {
    return stop_reason_ == StopReason::kRolloutLimit || stop_reason_ == StopReason::kBellmanLimit;
  }
  std::size_t states_seen() const { return table_->size(); }

 private:
  StateBounds bounds_of(StateKey state) const;

  const Mdp* mdp_;
  BrtdpSettings settings_;
  std::unique_ptr<BoundTable> table_;
  std::vector<Edge> edges_;
  std::weak_ptr<WorkspacePool> pool_;
  std::int64_t bellman_updates_;
  std::int64_t rollouts_;
  StopReason stop_reason_;
  // action() is const but needs scratch space; a policy is used from one thread at a time.
  mutable std::vector<int> actions_;
  mutable std::vector<Outcome> outcomes_;
};

class BoundedRtdp {
 public:
  explicit BoundedRtdp(BrtdpSettings settings);

  const BrtdpSettings& settings() const { return settings_; }

  /// Solves from mdp.initial_state(). `limits` fields that are 0 or unset take the settings'
  /// values.
  /// `cancelled` (optional) is polled between rollouts.
  std::unique_ptr<BrtdpPolicy> solve(const Mdp& mdp, const SolveLimits& limits,
                                     const std::function<bool()>& cancelled = {});

 private:
  StateId ensure_state(const Mdp& mdp, StateKey state);
  // Asks the MDP for a state's transitions once and stores them as edges.
  void expand(const Mdp& mdp, StateId state);
  // Backs both bounds up at `state`; returns the action greedy on the upper bound (or -1) and
  // leaves its edges in [greedy_begin_, greedy_end_).
  int back_up(const Mdp& mdp, StateId state);
  void run_rollout(const Mdp& mdp, StateId start, int max_depth);
  // Chooses the next state among the greedy action's edges; false ends the rollout (the
  // expected gap there is below max_diff).
  bool select_next_state(StateId* next);

  BrtdpSettings settings_;
  BrtdpSettings active_;  // settings_ with the running solve's SolveLimits overrides
  std::unique_ptr<BoundTable> table_;
  std::vector<Edge> edges_;
  std::shared_ptr<WorkspacePool> pool_ = std::make_shared<WorkspacePool>();
  std::mt19937_64 random_;
  // Seeding a mt19937_64 fills 312 words; deterministic MDPs never draw, so a solve seeds
  // only before its first draw.
  bool random_seeded_ = false;
  std::int64_t bellman_updates_ = 0;
  double discount_ = 0.99;
  std::int32_t greedy_begin_ = 0;
  std::int32_t greedy_end_ = 0;
  // Scratch buffers reused by every expansion and rollout: no allocation in the hot loop.
  std::vector<int> actions_;
  std::vector<Outcome> outcomes_;
  std::vector<double> weights_;
  std::vector<StateId> trajectory_;
};

}  // namespace strata::brtdp
