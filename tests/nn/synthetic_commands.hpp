#pragma once
// A small made-up three-level corpus with learnable structure, for training tests that must
// not depend on the paper's corpus.

#include <string>
#include <vector>

#include "strata/grounder.hpp"

namespace strata::nn::testing {

inline TrainingData synthetic_commands() {
  struct Class {
    Level level;
    std::string label;
    std::vector<std::string> phrases;
  };
  const std::vector<Class> classes = {
      {Level::kL0, "goNorth", {"step north", "move up one cell", "go one square north"}},
      {Level::kL0, "goSouth", {"step south", "move down one cell", "go one square south"}},
      {Level::kL0,
       "agentInRoom agent0 roomIsRed",
       {"walk cell by cell into the red room", "take small steps to the red room"}},
      {Level::kL1,
       "agentInRegion agent0 roomIsRed",
       {"pass through the door then enter the red room", "use the doorway to reach red"}},
      {Level::kL1,
       "blockInRegion block0 roomIsBlue",
       {"push the chair through the door into blue", "move the block via the doorway to blue"}},
      {Level::kL2, "agentInRegion agent0 roomIsRed", {"red room", "go to red"}},
      {Level::kL2, "blockInRegion block0 roomIsBlue", {"chair to blue", "block into blue room"}},
  };
  const std::vector<std::string> prefixes = {"", "please ", "robot ", "now ", "quickly "};
  TrainingData data;
  for (int level = 0; level < kNumLevels; ++level) {
    for (const Class& cls : classes) {
      if (static_cast<int>(cls.level) != level) continue;
      for (const std::string& prefix : prefixes) {
        for (const std::string& phrase : cls.phrases) {
          data.examples.push_back({prefix + phrase, cls.level, cls.label});
        }
      }
    }
  }
  for (const Class& cls : classes) data.inventory.classes.emplace_back(cls.level, cls.label);
  return data;
}

}  // namespace strata::nn::testing
