#pragma once
/// @file
/// The held-out grounding set (tests/data/heldout): commands with the world each belongs to and
/// its gold goals (or REFUSE), run end to end and checked on the state the run leaves.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/goal.hpp"
#include "strata/world.hpp"

namespace strata {

class TaskHierarchy;

struct HeldoutCommand {
  std::string world;  ///< world file name without .yaml, in the set's folder
  std::string text;
  bool refuse = false;     ///< gold: the command names something the world lacks
  std::vector<Goal> gold;  ///< lifted, in order (empty when refuse)
  int line = 0;            ///< in commands.tsv
};

/// The set in the source tree (tests/data/heldout).
STRATA_EXPORT std::filesystem::path default_heldout_dir();

/// Reads DIR/commands.tsv (format: DIR/README.md). Throws std::runtime_error "file:line: ...".
STRATA_EXPORT std::vector<HeldoutCommand> read_heldout_set(const std::filesystem::path& dir);

/// Whether the states a run went through (start first) pass through the gold goals in order:
/// each goal, bound to the map from the state where the previous one was met, holds at that or a
/// later state, and the last one still holds at the end.
STRATA_EXPORT bool satisfies_in_order(const TaskHierarchy& hierarchy, const WorldMap& map,
                                      const std::vector<WorldState>& states,
                                      const std::vector<Goal>& gold);

struct HeldoutOutcome {
  const HeldoutCommand* command = nullptr;
  bool refused = false;  ///< the run was not executed (refused or rejected)
  bool right = false;    ///< refused when gold says REFUSE, else satisfied in order
  std::string detail;    ///< the reading or the reason, for listing mistakes
};

struct HeldoutScore {
  std::string grounder;
  int executable = 0;       ///< commands with gold goals
  int satisfied = 0;        ///< of those, runs that satisfied them
  int wrongly_refused = 0;  ///< of those, refused
  int absent = 0;           ///< commands naming something absent (gold REFUSE)
  int refused = 0;          ///< of those, refused
  std::vector<HeldoutOutcome> outcomes;
  double satisfied_percent() const { return executable ? 100.0 * satisfied / executable : 0.0; }
  double refused_percent() const { return absent ? 100.0 * refused / absent : 0.0; }
};

struct HeldoutOptions {
  std::filesystem::path dir;     ///< the set's folder
  std::string grounder_id;       ///< a grounder ID every world of the set declares
  std::filesystem::path corpus;  ///< to train a missing model; empty = the default
  std::optional<double> min_confidence;
};

/// Runs every command of the set on the grid body of its world, each from the world's start.
STRATA_EXPORT HeldoutScore run_heldout_set(const std::vector<HeldoutCommand>& commands,
                                           const HeldoutOptions& options);

}  // namespace strata
