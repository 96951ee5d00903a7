#pragma once
/// @file
/// Goals (reward functions) in the corpus vocabulary, lifted or grounded.
///
/// A goal is a level plus a conjunction of atoms, e.g.
/// `L2 blockInRegion block0 roomIsBlue` (lifted) or `L2 blockInRegion block0 room2` (grounded).

#include <optional>
#include <stdexcept>
#include <utility>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/level.hpp"
#include "strata/world.hpp"

namespace strata {

enum class Predicate : int {
  kAgentInRoom = 0,    ///< L0: strictly inside a room
  kBlockInRoom = 1,    ///< L0
  kAgentInRegion = 2,  ///< L1 (room or door), L2 (room)
  kBlockInRegion = 3,  ///< L1, L2
  kGoDirection = 4,    ///< L0 only: one cell from the start cell, facing that way
};

STRATA_EXPORT std::string to_string(Predicate predicate);

/// One propositional function applied to its arguments.
struct GoalAtom {
  Predicate predicate = Predicate::kAgentInRegion;
  std::string object;  ///< "agent0", "block0"; empty for kGoDirection
  std::string region;  ///< "roomIsBlue" (lifted) or "room2"/"door0" (grounded); empty for kGoDirection
  Facing direction = Facing::kNorth;  ///< kGoDirection only
  /// kGoDirection only, filled when bound to a start state: the target cell.
  std::optional<std::pair<int, int>> target_cell;
  bool operator==(const GoalAtom&) const = default;
};

/// A conjunction of atoms at a level.
struct Goal {
  Level level = Level::kL0;
  std::vector<GoalAtom> atoms;
  bool operator==(const Goal&) const = default;
};

/// The label text without the level, e.g. "blockInRegion block0 roomIsBlue" or "goNorth".
STRATA_EXPORT std::string label_of(const Goal& goal);
/// "L2 blockInRegion block0 roomIsBlue".
STRATA_EXPORT std::string to_string(const Goal& goal);

/// Thrown by parse_goal with what was wrong and where (token index).
class STRATA_EXPORT GoalSyntaxError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // Out of line: the vtable and destructor live in the SDK, so an error a plugin threw
  // can be destroyed after the plugin is unloaded.
  ~GoalSyntaxError() override;
};

/// Parses a label (no level tag) at a level: "agentInRegion agent0 roomIsGreen",
/// "agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue", "goNorth".
/// Checks the predicate is valid at the level. Throws GoalSyntaxError.
STRATA_EXPORT Goal parse_goal_label(Level level, const std::string& label);
/// Parses "L2 blockInRegion block0 roomIsBlue" (level first). Throws GoalSyntaxError.
STRATA_EXPORT Goal parse_goal(const std::string& text);

}  // namespace strata
