// libFuzzer target: the lifted grounder (the real plugin class, compiled in) reading arbitrary
// text in three worlds: the paper's (its training layout: place tokens, literal rooms), the
// paper's map with a second block and a yellow room added (slots alone, several blocks, unknown
// nouns, door destinations) and that map recoloured. Checks the contracts of ground(): no
// crash or UB, at most k readings, each with a goal and a probability in [0, 1], and a refusal
// carries no readings.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "strata_lifted/lifted_grounder.hpp"

namespace {

void check(bool condition) {
  if (!condition) std::abort();
}

const strata::lifted::LiftedGrounder& grounder() {
  static const std::unique_ptr<strata::lifted::LiftedGrounder> trained = [] {
    auto made = std::make_unique<strata::lifted::LiftedGrounder>();
    made->configure(strata::PluginContext{}, strata::ParameterValues::validate(
                                                 strata::lifted::LiftedGrounder::parameter_schema(),
                                                 {{"epochs", std::int64_t{2}},
                                                  {"min_steps", std::int64_t{0}},
                                                  {"gru_size", std::int64_t{8}},
                                                  {"embedding_size", std::int64_t{6}},
                                                  {"hidden_size", std::int64_t{10}},
                                                  {"batch_size", std::int64_t{4}}}));
    strata::TrainingData data;
    using strata::Level;
    data.examples = {
        {"go up one", Level::kL0, "goNorth"},
        {"go down twice", Level::kL0, "goSouth"},
        {"walk to the door of the red room", Level::kL1, "agentInRegion agent0 door0"},
        {"take the chair to the blue room", Level::kL2, "blockInRegion block0 roomIsBlue"},
        {"push the chair into the green room", Level::kL2, "blockInRegion block0 roomIsGreen"},
        {"travel to the green room", Level::kL2, "agentInRegion agent0 roomIsGreen"},
        {"go to the red room then bring the chair to the blue room", Level::kL2,
         "agentInRegion agent0 roomIsRed blockInRegion block0 roomIsBlue"}};
    for (const strata::TrainingExample& example : data.examples)
      data.inventory.classes.push_back({example.level, example.label});
    made->train(data, strata::TrainOptions{});
    return made;
  }();
  return *trained;
}

// The paper's map with a yellow room (over the blue one's cells: the grounder reads the map's
// names, not its geometry) and a yellow basket; `colours` recolours its rooms.
strata::GroundingWorld larger_world(const std::vector<std::string>& colours) {
  strata::GroundingWorld world = strata::paper_grounding_world();
  strata::RoomSpec yellow = world.map.rooms.back();
  yellow.name = "room3";
  yellow.colour = "yellow";
  yellow.also_called.clear();
  world.map.rooms.push_back(yellow);
  for (std::size_t r = 0; r < colours.size() && r < world.map.rooms.size(); ++r) {
    world.map.rooms[r].colour = colours[r];
    world.map.rooms[r].also_called.clear();
  }
  const strata::BlockSpec chair = world.map.blocks.front();
  world.map.blocks.push_back({"block1", "basket", "yellow", chair.x + 1, chair.y});
  world.state.blocks.push_back({chair.x + 1, chair.y});
  return world;
}

const std::vector<strata::GroundingWorld>& worlds() {
  static const std::vector<strata::GroundingWorld> all = {
      strata::paper_grounding_world(), larger_world({}),
      larger_world({"magenta", "teal", "orange", "grey"})};
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const strata::GroundingWorld& world = worlds()[data[0] % worlds().size()];
  const int k = 1 + (data[0] / 3) % 6;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const strata::GroundingResult result = grounder().ground(text, world, k);
  check(static_cast<int>(result.hypotheses.size()) <= k);
  if (result.refused()) check(result.hypotheses.empty());
  for (const strata::GroundingHypothesis& hypothesis : result.hypotheses) {
    check(!hypothesis.label.empty());
    check(hypothesis.probability >= 0.0 && hypothesis.probability <= 1.0);
    for (const strata::GroundedGoal& goal : hypothesis.then) check(!goal.label.empty());
  }
  return 0;
}
