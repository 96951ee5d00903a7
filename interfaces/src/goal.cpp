// Parsing and printing goals in the corpus vocabulary.
#include "strata/goal.hpp"

#include <sstream>

namespace strata {

std::string to_string(Predicate predicate) {
  switch (predicate) {
    case Predicate::kAgentInRoom: return "agentInRoom";
    case Predicate::kBlockInRoom: return "blockInRoom";
    case Predicate::kAgentInRegion: return "agentInRegion";
    case Predicate::kBlockInRegion: return "blockInRegion";
    case Predicate::kGoDirection: return "go";
  }
  return "?";
}

namespace {

std::string direction_word(Facing facing) {
  switch (facing) {
    case Facing::kNorth: return "North";
    case Facing::kSouth: return "South";
    case Facing::kEast: return "East";
    case Facing::kWest: return "West";
  }
  return "?";
}

std::vector<std::string> split(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> tokens;
  std::string token;
  while (in >> token) tokens.push_back(token);
  return tokens;
}

bool is_identifier(const std::string& token) {
  if (token.empty() || token.size() > 64) return false;
  for (const char c : token) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::string label_of(const Goal& goal) {
  std::string out;
  for (const GoalAtom& atom : goal.atoms) {
    if (!out.empty()) out += ' ';
    if (atom.predicate == Predicate::kGoDirection) {
      out += "go" + direction_word(atom.direction);
    } else {
      out += to_string(atom.predicate) + " " + atom.object + " " + atom.region;
    }
  }
  return out;
}

std::string to_string(const Goal& goal) { return to_string(goal.level) + " " + label_of(goal); }

Goal parse_goal_label(Level level, const std::string& label) {
  const std::vector<std::string> tokens = split(label);
  if (tokens.empty()) throw GoalSyntaxError("empty goal: expected e.g. 'agentInRegion agent0 roomIsGreen'");
  Goal goal;
  goal.level = level;
  std::size_t i = 0;
  while (i < tokens.size()) {
    const std::string& head = tokens[i];
    GoalAtom atom;
    if (head == "goNorth" || head == "goSouth" || head == "goEast" || head == "goWest") {
      if (level != Level::kL0) {
        throw GoalSyntaxError("'" + head + "' is an L0 goal, not " + to_string(level));
      }
      atom.predicate = Predicate::kGoDirection;
      atom.direction = *parse_facing(head.substr(2));
      goal.atoms.push_back(atom);
      ++i;
      continue;
    }
    if (head == "agentInRoom" || head == "blockInRoom") {
      if (level != Level::kL0) {
        throw GoalSyntaxError("'" + head + "' is an L0 predicate; at " + to_string(level) +
                              " use '" + (head[0] == 'a' ? "agentInRegion" : "blockInRegion") + "'");
      }
      atom.predicate = head[0] == 'a' ? Predicate::kAgentInRoom : Predicate::kBlockInRoom;
    } else if (head == "agentInRegion" || head == "blockInRegion") {
      if (level == Level::kL0) {
        throw GoalSyntaxError("'" + head + "' is an L1/L2 predicate; at L0 use '" +
                              (head[0] == 'a' ? "agentInRoom" : "blockInRoom") + "'");
      }
      atom.predicate = head[0] == 'a' ? Predicate::kAgentInRegion : Predicate::kBlockInRegion;
    } else {
      throw GoalSyntaxError("token " + std::to_string(i + 1) + " '" + head.substr(0, 64) +
                            "': expected a predicate (agentInRoom, blockInRoom, agentInRegion, "
                            "blockInRegion, goNorth, goSouth, goEast, goWest)");
    }
    if (i + 2 >= tokens.size()) {
      throw GoalSyntaxError("'" + head + "' needs two arguments (object and region), e.g. '" + head +
                            (head[0] == 'a' ? " agent0" : " block0") + " roomIsBlue'");
    }
    atom.object = tokens[i + 1];
    atom.region = tokens[i + 2];
    if (!is_identifier(atom.object) || !is_identifier(atom.region)) {
      throw GoalSyntaxError("'" + head + "': arguments must be identifiers, got '" +
                            atom.object.substr(0, 64) + "' '" + atom.region.substr(0, 64) + "'");
    }
    const bool agent_predicate =
        atom.predicate == Predicate::kAgentInRoom || atom.predicate == Predicate::kAgentInRegion;
    if (agent_predicate != (atom.object.rfind("agent", 0) == 0)) {
      throw GoalSyntaxError("'" + head + "' takes " + (agent_predicate ? "an agent" : "a block") +
                            ", got '" + atom.object + "'");
    }
    goal.atoms.push_back(atom);
    i += 3;
  }
  if (goal.atoms.size() > 1) {
    for (const GoalAtom& atom : goal.atoms) {
      if (atom.predicate == Predicate::kGoDirection) {
        throw GoalSyntaxError("go* goals cannot be combined with other atoms");
      }
    }
  }
  return goal;
}

Goal parse_goal(const std::string& text) {
  std::istringstream in(text);
  std::string level_token;
  in >> level_token;
  const std::optional<Level> level = parse_level(level_token);
  if (!level) {
    throw GoalSyntaxError("goal must start with its level (L0, L1 or L2), got '" +
                          level_token.substr(0, 64) + "'; e.g. 'L2 blockInRegion block0 roomIsBlue'");
  }
  std::string rest;
  std::getline(in, rest);
  return parse_goal_label(*level, rest);
}

GoalSyntaxError::~GoalSyntaxError() = default;

}  // namespace strata
