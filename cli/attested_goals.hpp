#pragma once
// The 22 (level, goal) pairs attested in the paper's corpus (grounders-and-data.md §1.2), in the
// domain's vocabulary; agent-only goals are navigation, the rest move the block. Shared by the
// benchmarks that drive a body through them.
#include <string>
#include <vector>

namespace strata::cli {

inline const std::vector<std::string>& attested_goals() {
  static const std::vector<std::string> goals = {
      "L0 goNorth",
      "L0 goSouth",
      "L0 goEast",
      "L0 goWest",
      "L0 agentInRoom agent0 roomIsRed",
      "L0 agentInRoom agent0 roomIsGreen",
      "L0 blockInRoom block0 roomIsBlue",
      "L0 blockInRoom block0 roomIsGreen",
      "L0 agentInRoom agent0 roomIsGreen blockInRoom block0 roomIsBlue",
      "L0 agentInRoom agent0 roomIsBlue blockInRoom block0 roomIsGreen",
      "L1 agentInRegion agent0 roomIsRed",
      "L1 agentInRegion agent0 roomIsGreen",
      "L1 blockInRegion block0 roomIsBlue",
      "L1 blockInRegion block0 roomIsGreen",
      "L1 agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsBlue",
      "L1 agentInRegion agent0 roomIsBlue blockInRegion block0 roomIsGreen",
      "L2 agentInRegion agent0 roomIsRed",
      "L2 agentInRegion agent0 roomIsGreen",
      "L2 blockInRegion block0 roomIsBlue",
      "L2 blockInRegion block0 roomIsGreen",
      "L2 agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsBlue",
      "L2 agentInRegion agent0 roomIsBlue blockInRegion block0 roomIsGreen"};
  return goals;
}

}  // namespace strata::cli
