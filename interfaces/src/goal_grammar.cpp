// The goal grammar of a world (see strata/goal_grammar.hpp).
#include "strata/goal_grammar.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "strata/goal.hpp"

namespace strata {
namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "none" : text;
}

bool agent_predicate(Predicate predicate) {
  return predicate == Predicate::kAgentInRoom || predicate == Predicate::kAgentInRegion;
}

}  // namespace

std::string lifted_room_name(const WorldMap& map, std::size_t room_index) {
  const RoomSpec& room = map.rooms.at(room_index);
  const std::string colour = lower(room.colour);
  const auto same = std::count_if(map.rooms.begin(), map.rooms.end(), [&](const RoomSpec& other) {
    return lower(other.colour) == colour;
  });
  if (colour.empty() || same != 1) return room.name;
  std::string attribute = colour;
  attribute[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(attribute[0])));
  return "roomIs" + attribute;
}

GoalGrammar goal_grammar(const WorldMap& map, Level level) {
  GoalGrammar grammar;
  grammar.level = level;
  grammar.agent = map.agent.name;
  for (const BlockSpec& block : map.blocks) grammar.blocks.push_back(block.name);
  for (std::size_t i = 0; i < map.rooms.size(); ++i)
    grammar.regions.push_back(lifted_room_name(map, i));
  grammar.room_count = grammar.regions.size();
  if (level == Level::kL1) {
    for (const DoorSpec& door : map.doors) grammar.regions.push_back(door.name);
  }
  return grammar;
}

std::string conjunction_label(const GoalGrammar& grammar, const std::string& agent_region,
                              const std::vector<std::string>& block_regions) {
  const bool l0 = grammar.level == Level::kL0;
  // Appended in place: grounders label every hypothesis they return with this.
  std::string label;
  label.reserve(64);
  const auto atom = [&label](const char* predicate, const std::string& subject,
                             const std::string& region) {
    if (!label.empty()) label += ' ';
    label += predicate;
    label += subject;
    label += ' ';
    label += region;
  };
  if (!agent_region.empty())
    atom(l0 ? "agentInRoom " : "agentInRegion ", grammar.agent, agent_region);
  for (std::size_t i = 0; i < block_regions.size() && i < grammar.blocks.size(); ++i) {
    if (block_regions[i].empty()) continue;
    atom(l0 ? "blockInRoom " : "blockInRegion ", grammar.blocks[i], block_regions[i]);
  }
  return label;
}

std::uint64_t count_expressible_goals(const WorldMap& map, Level level) {
  const GoalGrammar grammar = goal_grammar(map, level);
  const std::uint64_t choices = grammar.regions.size() + 1;  // a region, or no atom
  std::uint64_t total = 1;
  for (std::size_t i = 0; i <= grammar.blocks.size(); ++i) {
    if (total > (UINT64_MAX / 2) / choices) return UINT64_MAX;
    total *= choices;
  }
  return total - 1 + (level == Level::kL0 ? 4 : 0);
}

std::vector<std::string> expressible_goals(const WorldMap& map, Level level, std::uint64_t limit) {
  const std::uint64_t count = count_expressible_goals(map, level);
  if (count > limit) {
    throw std::length_error("world '" + map.name + "' has " + std::to_string(count) + " goals at " +
                            to_string(level) + ", more than the limit " + std::to_string(limit));
  }
  const GoalGrammar grammar = goal_grammar(map, level);
  std::vector<std::string> goals;
  goals.reserve(static_cast<std::size_t>(count));
  if (level == Level::kL0) goals = {"goNorth", "goSouth", "goEast", "goWest"};
  const std::size_t slots = grammar.blocks.size() + 1;
  const std::size_t choices = grammar.regions.size() + 1;
  std::vector<std::size_t> digit(slots, 0);  // 0 = no atom, i = regions[i - 1]
  while (true) {
    std::size_t position = 0;
    while (position < slots && ++digit[position] == choices) digit[position++] = 0;
    if (position == slots) break;
    const auto region = [&](std::size_t slot) {
      return digit[slot] == 0 ? std::string() : grammar.regions[digit[slot] - 1];
    };
    std::vector<std::string> block_regions;
    for (std::size_t slot = 1; slot < slots; ++slot) block_regions.push_back(region(slot));
    goals.push_back(conjunction_label(grammar, region(0), block_regions));
  }
  return goals;
}

std::string why_not_expressible(const WorldMap& map, Level level, const std::string& label) {
  Goal goal;
  try {
    goal = parse_goal_label(level, label);
  } catch (const GoalSyntaxError& error) {
    return error.what();
  }
  const GoalGrammar grammar = goal_grammar(map, level);
  bool agent_seen = false;
  std::vector<bool> block_seen(grammar.blocks.size(), false);
  for (const GoalAtom& atom : goal.atoms) {
    if (atom.predicate == Predicate::kGoDirection) {
      if (goal.atoms.size() != 1) return "a move (" + label + ") cannot be part of a conjunction";
      continue;
    }
    if (agent_predicate(atom.predicate)) {
      if (atom.object != grammar.agent) {
        return "unknown agent '" + atom.object + "' (the world's agent is '" + grammar.agent + "')";
      }
      if (agent_seen) return "the agent has two goals in '" + label + "'";
      agent_seen = true;
    } else {
      const auto found = std::find(grammar.blocks.begin(), grammar.blocks.end(), atom.object);
      if (found == grammar.blocks.end()) {
        return "unknown block '" + atom.object + "' (blocks: " + joined(grammar.blocks) + ")";
      }
      const std::size_t index = static_cast<std::size_t>(found - grammar.blocks.begin());
      if (block_seen[index]) return "'" + atom.object + "' has two goals in '" + label + "'";
      block_seen[index] = true;
    }
    if (std::find(grammar.regions.begin(), grammar.regions.end(), atom.region) ==
        grammar.regions.end()) {
      return "no region '" + atom.region + "' at " + to_string(level) + " in world '" + map.name +
             "' (regions: " + joined(grammar.regions) + ")";
    }
  }
  return {};
}

}  // namespace strata
