// libFuzzer target: goal text -> parse_goal -> bind to the paper's map -> holds/make_mdp.
// Bad text must end in GoalSyntaxError or BindError; a bound goal must be usable by the domain.
#include <cstddef>
#include <cstdint>
#include <string>

#include "strata/domain/binder.hpp"
#include "strata/domain/cleanup_domain.hpp"

namespace {

strata::WorldMap paper_map() {
  strata::WorldMap map;
  map.name = "cleanup";
  map.width = 9;
  map.height = 9;
  map.rooms = {{"room0", "red", {4, 0, 0, 8}},
               {"room1", "green", {8, 0, 4, 4}},
               {"room2", "blue", {8, 4, 4, 8}}};
  map.doors = {{"door0", {4, 6, 4, 6}, false}, {"door1", {4, 2, 4, 2}, false}};
  map.blocks = {{"block0", "chair", "red", 2, 2}};
  map.agent = {"agent0", 6, 6, strata::Facing::kSouth};
  return map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const strata::CleanupHierarchy hierarchy(paper_map(), strata::ActionSet::kCardinal);
  const std::string text(reinterpret_cast<const char*>(data), size);
  strata::Goal goal;
  try {
    goal = strata::parse_goal(text);
  } catch (const strata::GoalSyntaxError&) {
    return 0;
  }
  const strata::WorldState start = strata::initial_state(hierarchy.map());
  strata::Goal bound;
  try {
    bound = strata::bind_goal(goal, hierarchy.map(), start);
  } catch (const strata::BindError&) {
    return 0;
  }
  // A bound goal is fully usable: evaluation, every level at or below it, lifting back.
  hierarchy.holds(bound, start);
  for (int level = 0; level <= static_cast<int>(bound.level); ++level) {
    const auto mdp = hierarchy.make_mdp(static_cast<strata::Level>(level), bound, start,
                                        strata::Heuristic::kManhattan);
    mdp->is_terminal(mdp->initial_state());
    mdp->upper_bound(mdp->initial_state());
  }
  const strata::Goal lifted = strata::lift_goal(bound, hierarchy.map());
  if (strata::bind_goal(lifted, hierarchy.map(), start) != bound) __builtin_trap();
  strata::to_string(lifted);
  return 0;
}
