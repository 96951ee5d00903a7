// The level MDPs of the Cleanup World hierarchy (L0 grid, L1 rooms+doors, L2 rooms).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cleanup_goal.hpp"
#include "cleanup_state.hpp"
#include "strata/hierarchy.hpp"

namespace strata::cleanup {

inline constexpr double kDiscount = 0.99;

/// An abstract (L1/L2) action decoded from its fixed index layout:
/// L1: agentToDoor(d) [0,D), agentToRoom(r) [D,D+R), blockToDoor(b,d) D+R+b*D+d,
///     blockToRoom(b,r) D+R+B*D+b*R+r.   L2: agentToRoom(r) [0,R), blockToRoom(b,r) R+b*R+r.
struct AbstractAction {
  enum class Kind {
    kAgentToDoor,
    kAgentToRoom,
    kBlockToDoor,
    kBlockToRoom
  } kind = Kind::kAgentToRoom;
  int block = -1;   ///< block actions only
  int target = -1;  ///< door index or room index
};

/// Fills the per-map tables the level MDPs share (primitives, discount powers).
void init_level_tables(DomainData* data);

int num_abstract_actions(const DomainData& data, Level level);
/// Throws std::out_of_range for an index outside the layout.
AbstractAction decode_abstract_action(const DomainData& data, Level level, int action);
std::string abstract_action_name(const DomainData& data, const AbstractAction& action);

/// Base of the three level MDPs: the shared data, the goal and the start.
class CleanupLevelMdp : public LevelMdp {
 public:
  CleanupLevelMdp(std::shared_ptr<const DomainData> data, Level level, Goal goal,
                  ResolvedGoal resolved, StateKey start, Heuristic heuristic);
  Level level() const override { return level_; }
  StateKey initial_state() const override { return start_; }
  double discount() const override { return kDiscount; }
  double lower_bound(StateKey) const override { return 0.0; }
  const Goal& goal() const { return goal_; }
  const DomainData& data() const { return *data_; }

 protected:
  std::shared_ptr<const DomainData> data_;
  Level level_;
  Goal goal_;
  ResolvedGoal resolved_;
  StateKey start_ = 0;
  Heuristic heuristic_;
};

/// Where a level MDP ends besides its goal states.
enum class Termination {
  kGoalOnly,
  /// L0 only: also where the L1 abstraction differs from the start's (a subtask's failure).
  kGoalOrLeftStartRegion,
};

/// Creates the MDP at `level` for a goal at that level or above, from a world state.
std::unique_ptr<LevelMdp> make_level_mdp(std::shared_ptr<const DomainData> data, Level level,
                                         const Goal& goal, const WorldState& start,
                                         Heuristic heuristic,
                                         Termination termination = Termination::kGoalOnly);

}  // namespace strata::cleanup
