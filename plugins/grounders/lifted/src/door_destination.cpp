// Doors as destinations (see door_destination.hpp).
#include "strata_lifted/door_destination.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <unordered_set>

namespace strata::lifted {
namespace {

using WordSet = std::unordered_set<std::string>;

bool is_door_word(const std::string& word) {
  return word == "door" || word == "doors" || word == "doorway" || word == "doorways";
}

bool is_slot(const std::string& token) {
  return token.rfind("<r", 0) == 0 && token != "<r?>";
}

// Words that say where to, just before the door phrase.
bool is_destination_word(const std::string& word) {
  static const WordSet words = {"to", "at", "in", "into", "towards", "toward"};
  return words.count(word) != 0;
}

// "by" / "beside" / "next to" say where to only after a verb of staying ("stand by the door");
// elsewhere they place something else ("the green room by the door").
bool is_staying_near(const std::vector<std::string>& tokens, std::size_t at) {
  static const WordSet near = {"by", "beside", "near"};
  static const WordSet staying = {"stand", "stay", "wait", "stop", "park", "sit", "be", "remain"};
  return at > 0 && near.count(tokens[at]) != 0 && staying.count(tokens[at - 1]) != 0;
}

// Words between the destination word and "door": "the", "the nearest", "the red and green".
bool is_door_modifier(const std::string& word) {
  static const WordSet words = {"the",     "a",       "an",   "that", "this", "and",
                                "nearest", "closest", "near", "open", "same", "one"};
  return is_slot(word) || words.count(word) != 0;
}

// Words after "door" that only say which door it is, or that the robot stays there.
bool is_door_qualifier(const std::string& word) {
  static const WordSet words = {
      "of",    "between", "joining", "connecting", "linking", "that", "which", "joins", "connects",
      "links", "leads",   "leading", "goes",       "opens",   "to",   "into",  "in",    "on",
      "from",  "the",     "a",       "and",        "or",      "room", "rooms", "side",  "there",
      "stop",  "wait",    "stay",    "please",     "now",     "area", "both"};
  return is_slot(word) || words.count(word) != 0;
}

}  // namespace

int door_destination(const LiftedText& lifted, const WorldContext& context,
                     const GroundingWorld& world) {
  const std::vector<std::string>& tokens = lifted.tokens;
  const auto door_at = std::find_if(tokens.rbegin(), tokens.rend(), is_door_word);
  if (door_at == tokens.rend() || context.door_rooms.empty()) return -1;
  const std::size_t door = static_cast<std::size_t>(tokens.rend() - door_at) - 1;
  std::vector<int> named;  // the rooms the phrase names
  const auto name_slot = [&](const std::string& token) {
    const int room = slot_room_of(token, lifted);
    if (room >= 0 && std::find(named.begin(), named.end(), room) == named.end())
      named.push_back(room);
  };
  for (std::size_t i = door + 1; i < tokens.size(); ++i) {
    if (!is_door_qualifier(tokens[i])) return -1;  // more is said after the door
    name_slot(tokens[i]);
  }
  std::size_t before = door;
  while (before > 0 && is_door_modifier(tokens[before - 1])) name_slot(tokens[--before]);
  if (before == 0 ||
      !(is_destination_word(tokens[before - 1]) || is_staying_near(tokens, before - 1)))
    return -1;

  // "go into the green room and stop at the door": a door of the room the text went to last.
  std::vector<int> preferred = named;
  for (std::size_t i = before; preferred.empty() && i > 0; --i) {
    const int room = slot_room_of(tokens[i - 1], lifted);
    if (room >= 0) preferred.push_back(room);
  }
  const std::vector<std::vector<int>>& joined = context.door_rooms;
  const auto touching = [&](std::size_t d) {
    return static_cast<int>(std::count_if(preferred.begin(), preferred.end(), [&](int room) {
      return std::find(joined[d].begin(), joined[d].end(), room) != joined[d].end();
    }));
  };
  const auto of_agent_room = [&](std::size_t d) {
    return std::find(joined[d].begin(), joined[d].end(), context.agent_room) != joined[d].end();
  };
  const auto distance = [&](std::size_t d) {
    const Rect& bounds = world.map.doors[d].bounds;
    return std::abs(bounds.left - world.state.agent.x) +
           std::abs(bounds.bottom - world.state.agent.y);
  };
  int best = -1;
  for (std::size_t d = 0; d < joined.size(); ++d) {
    if (best < 0) {
      best = static_cast<int>(d);
      continue;
    }
    const std::size_t b = static_cast<std::size_t>(best);
    const bool better = touching(d) != touching(b)             ? touching(d) > touching(b)
                        : of_agent_room(d) != of_agent_room(b) ? of_agent_room(d)
                                                               : distance(d) < distance(b);
    if (better) best = static_cast<int>(d);
  }
  // Rooms no one door joins ("the door between the red and the blue room" where none does):
  // not a door this world has.
  if (best >= 0 && touching(static_cast<std::size_t>(best)) < static_cast<int>(named.size()) &&
      named.size() > 1)
    return kNoSuchDoor;
  return best;
}

std::string describe_missing_door(const LiftedText& lifted, const WorldContext& context,
                                  const WorldMap& map) {
  std::vector<std::string> rooms;
  for (const int room : lifted.slot_rooms) rooms.push_back(map.rooms[room].colour);
  std::string named;
  for (std::size_t i = 0; i < rooms.size(); ++i)
    named += (i == 0 ? "" : i + 1 == rooms.size() ? " and " : ", ") + rooms[i];
  std::string doors;
  for (std::size_t d = 0; d < context.door_rooms.size(); ++d) {
    std::string joined;
    for (const int room : context.door_rooms[d])
      joined += (joined.empty() ? "" : "-") + map.rooms[room].colour;
    doors += (doors.empty() ? "" : ", ") + map.doors[d].name + " (" + joined + ")";
  }
  return "no door between the " + named + " rooms here; doors: " + doors;
}

}  // namespace strata::lifted
