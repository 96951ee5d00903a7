// String forms of the SDK's small value types.
#include <cctype>
#include <sstream>

#include "strata/action.hpp"
#include "strata/bridge.hpp"
#include "strata/level.hpp"
#include "strata/plugin.hpp"
#include "strata/world.hpp"

namespace strata {

std::string to_string(Level level) { return "L" + std::to_string(static_cast<int>(level)); }

std::optional<Level> parse_level(std::string_view text) {
  if (text.size() == 2 && (text[0] == 'L' || text[0] == 'l')) text.remove_prefix(1);
  if (text == "0") return Level::kL0;
  if (text == "1") return Level::kL1;
  if (text == "2") return Level::kL2;
  return std::nullopt;
}

std::string to_string(Facing facing) {
  switch (facing) {
    case Facing::kNorth: return "north";
    case Facing::kSouth: return "south";
    case Facing::kEast: return "east";
    case Facing::kWest: return "west";
  }
  return "?";
}

std::optional<Facing> parse_facing(const std::string& text) {
  std::string lower;
  for (const char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "north" || lower == "n") return Facing::kNorth;
  if (lower == "south" || lower == "s") return Facing::kSouth;
  if (lower == "east" || lower == "e") return Facing::kEast;
  if (lower == "west" || lower == "w") return Facing::kWest;
  return std::nullopt;
}

void facing_delta(Facing facing, int* dx, int* dy) {
  *dx = 0;
  *dy = 0;
  switch (facing) {
    case Facing::kNorth: *dy = 1; break;
    case Facing::kSouth: *dy = -1; break;
    case Facing::kEast: *dx = 1; break;
    case Facing::kWest: *dx = -1; break;
  }
}

WorldState initial_state(const WorldMap& map) {
  WorldState state;
  state.agent = AgentState{map.agent.x, map.agent.y, map.agent.facing};
  for (const BlockSpec& block : map.blocks) state.blocks.push_back(BlockState{block.x, block.y});
  return state;
}

std::string to_string(const WorldState& state) {
  std::ostringstream out;
  out << "agent (" << state.agent.x << "," << state.agent.y << ") " << to_string(state.agent.facing);
  for (std::size_t i = 0; i < state.blocks.size(); ++i) {
    out << "; block" << i << " (" << state.blocks[i].x << "," << state.blocks[i].y << ")";
  }
  return out.str();
}

namespace {
constexpr const char* kActionNames[] = {"north",   "south",    "east",      "west",      "pull",
                                        "forward", "backward", "turn_left", "turn_right"};
}  // namespace

std::string to_string(PrimitiveAction action) { return kActionNames[static_cast<int>(action)]; }

std::optional<PrimitiveAction> parse_primitive_action(const std::string& text) {
  for (int i = 0; i < 9; ++i) {
    if (text == kActionNames[i]) return static_cast<PrimitiveAction>(i);
  }
  return std::nullopt;
}

std::string to_string(ActionSet set) {
  return set == ActionSet::kCardinal ? "cardinal" : "differential_drive";
}

std::vector<PrimitiveAction> primitive_actions(ActionSet set) {
  if (set == ActionSet::kCardinal) {
    return {PrimitiveAction::kNorth, PrimitiveAction::kSouth, PrimitiveAction::kEast,
            PrimitiveAction::kWest, PrimitiveAction::kPull};
  }
  return {PrimitiveAction::kForward, PrimitiveAction::kBackward, PrimitiveAction::kTurnLeft,
          PrimitiveAction::kTurnRight};
}

std::string to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::kGrounder: return "grounder";
    case PluginKind::kPlanner: return "planner";
    case PluginKind::kBody: return "body";
    case PluginKind::kBridge: return "bridge";
  }
  return "unknown(" + std::to_string(static_cast<int>(kind)) + ")";
}

std::string to_string(CommandStatus status) {
  switch (status) {
    case CommandStatus::kReceived: return "received";
    case CommandStatus::kGrounded: return "grounded";
    case CommandStatus::kRejected: return "rejected";
    case CommandStatus::kPlanning: return "planning";
    case CommandStatus::kExecuting: return "executing";
    case CommandStatus::kSucceeded: return "succeeded";
    case CommandStatus::kFailed: return "failed";
    case CommandStatus::kPreempted: return "preempted";
  }
  return "unknown";
}

}  // namespace strata
