#pragma once
/// @file
/// A task hierarchy (the domain's levels) that hierarchical planners (AMDP) plan through.

#include <memory>
#include <string>

#include "strata/action.hpp"
#include "strata/export.hpp"
#include "strata/goal.hpp"
#include "strata/mdp.hpp"
#include "strata/world.hpp"

namespace strata {

/// How a level MDP initialises its bounds.
enum class Heuristic : int {
  kNone = 0,       ///< upper bound 1 everywhere (NH, BASE)
  kManhattan = 1,  ///< L0 Manhattan-distance upper bound (the paper's AMDP)
};

/// An MDP at one level of the hierarchy, for one goal, with a way to map world states in.
class STRATA_EXPORT LevelMdp : public Mdp {
 public:
  ~LevelMdp() override;
  virtual Level level() const = 0;
  /// The key of the abstraction of a world (L0) state at this level.
  virtual StateKey key_of(const WorldState& state) const = 0;
  /// L0 only: the world state a key stands for. Throws std::logic_error at L1/L2.
  virtual WorldState world_state_of(StateKey key) const = 0;
  /// L0 only: the primitive an action index stands for.
  virtual PrimitiveAction primitive_of(int action) const = 0;
};

/// The domain's levels. Built by the runtime from the world map and the body's action set.
class STRATA_EXPORT TaskHierarchy {
 public:
  virtual ~TaskHierarchy();
  virtual const WorldMap& map() const = 0;
  virtual ActionSet action_set() const = 0;
  /// The MDP at `level` whose goal states are those where `goal` holds, started at the
  /// abstraction of `start`. `goal.level` may be above `level` (a flat planner solving an L2
  /// goal over L0). A goal at a lower level than `level` is an error (std::invalid_argument).
  virtual std::unique_ptr<LevelMdp> make_mdp(Level level, const Goal& goal, const WorldState& start,
                                             Heuristic heuristic) const = 0;
  /// The MDP of the subtask an abstract action one level up was taken for, in `start`: like
  /// make_mdp, and besides a state whose abstraction one level up differs from start's while
  /// `goal` does not hold is a terminal failure worth 0 — the subtask left the abstract state it
  /// was called in (Gopalan et al.'s AMDP subtask termination), so solvers need not explore the
  /// rest of the world. The default is make_mdp (termination at the goal only).
  virtual std::unique_ptr<LevelMdp> make_subtask_mdp(Level level, const Goal& goal,
                                                     const WorldState& start,
                                                     Heuristic heuristic) const;
  /// For an abstract action (level k >= L1) taken in abstract state `state` of `mdp`: the
  /// condition its subtask must reach, as a goal at level k (evaluated with holds() at level k),
  /// which the hierarchical planner solves with make_mdp(k - 1, goal, ...).
  virtual Goal subtask_goal(const LevelMdp& mdp, StateKey state, int action) const = 0;
  /// Whether a grounded goal holds in a world state (evaluated at the goal's level).
  virtual bool holds(const Goal& goal, const WorldState& state) const = 0;
  /// The L0 successor of a primitive (deterministic dynamics, no slip).
  virtual WorldState step(const WorldState& state, PrimitiveAction action) const = 0;
};

}  // namespace strata
