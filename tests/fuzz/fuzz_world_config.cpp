// libFuzzer target: any text fed to the world config reader either parses into a map the
// hierarchy accepts, or fails with a ConfigError; nothing else (crash, other exception, UB).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/world_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  strata::WorldConfig config;
  try {
    config = strata::parse_world_config(text, "fuzz.yaml", nullptr);
  } catch (const strata::ConfigError&) {
    return 0;
  }
  // A config that parsed is a valid map: the hierarchy must accept it and step from its start.
  const strata::CleanupHierarchy hierarchy(config.map, strata::ActionSet::kCardinal);
  strata::WorldState state = strata::initial_state(config.map);
  for (const strata::PrimitiveAction action :
       strata::primitive_actions(strata::ActionSet::kCardinal)) {
    state = hierarchy.step(state, action);
  }
  strata::Goal goal;
  goal.level = strata::Level::kL2;
  strata::GoalAtom atom;
  atom.predicate = strata::Predicate::kAgentInRegion;
  atom.object = config.map.agent.name;
  atom.region = config.map.rooms.back().name;
  goal.atoms.push_back(atom);
  std::vector<int> actions;
  std::vector<strata::Outcome> outcomes;
  for (const strata::Level level : {strata::Level::kL0, strata::Level::kL1, strata::Level::kL2}) {
    const auto mdp = hierarchy.make_mdp(level, goal, state, strata::Heuristic::kManhattan);
    const strata::StateKey start = mdp->initial_state();
    mdp->applicable_actions(start, &actions);
    for (const int action : actions) {
      mdp->outcomes(start, action, &outcomes);
      if (level != strata::Level::kL0) hierarchy.subtask_goal(*mdp, start, action);
    }
    mdp->upper_bound(start);
    mdp->state_name(start);
  }
  return 0;
}
