// Doors and staying with a delivered block as destinations (see destinations.hpp).
#include "strata_lifted/destinations.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <unordered_set>

#include "strata/level.hpp"
#include "strata_lifted/discourse.hpp"

namespace strata::lifted {
namespace {

using WordSet = std::unordered_set<std::string>;

// A reading's level (LiftedReading::level is the level's number).
constexpr int kL1 = static_cast<int>(Level::kL1);
constexpr int kL2 = static_cast<int>(Level::kL2);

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

// "by" / "beside" / "near" say where to only after a verb of staying ("stand by the door");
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

// Whether a text ends by asking the robot to stay where it delivered something: "... and wait
// there", "... and stay with it".
bool ends_staying(const std::vector<std::string>& words) {
  const auto last_and = std::find(words.rbegin(), words.rend(), "and");
  if (last_and == words.rend() || last_and == words.rbegin()) return false;
  const auto first = last_and.base();  // the word after that "and"
  static const std::array<const char*, 3> staying = {"stay", "wait", "remain"};
  if (std::none_of(staying.begin(), staying.end(),
                   [&](const char* verb) { return *first == verb; }))
    return false;
  static const std::array<const char*, 7> rest = {"there", "with", "it", "them",
                                                  "<obj>", "the",  "too"};
  return std::all_of(first + 1, words.end(), [&](const std::string& word) {
    return std::any_of(rest.begin(), rest.end(), [&](const char* w) { return word == w; });
  });
}

// Outside the corpus's layout, a text that ends in a door as its destination ("go to the door
// between the red and the yellow room") is read as that door, at L1 (doors are L1 regions): the
// mass of readings that move a block goes to that block in the door, the rest to the robot in
// it. (The corpus has no door goals, so the network never reads one; in the corpus's layout
// a door destination means the rooms the network learned.)
void read_door_destination(const LiftedText& lifted, const std::vector<std::string>& words,
                           const int door, const WorldMap& map,
                           std::vector<LiftedReading>* scored) {
  if (door < 0 || scored->empty()) return;
  const int region = static_cast<int>(map.rooms.size()) + door;
  const bool object_named = !lifted.blocks.empty() || refers_by_pronoun(words);
  std::vector<double> block_mass(map.blocks.size(), 0.0);
  double total = 0.0;
  for (const LiftedReading& reading : *scored) {
    total += reading.probability;
    if (object_named && reading.block >= 0)
      block_mass[static_cast<std::size_t>(reading.block)] += reading.probability;
  }
  double agent_mass = total;
  scored->clear();
  for (std::size_t b = 0; b < block_mass.size(); ++b) {
    if (block_mass[b] <= 0.0) continue;
    agent_mass -= block_mass[b];
    scored->push_back({block_mass[b], kL1, -1, -1, static_cast<int>(b), region});
  }
  if (agent_mass > 0.0) scored->push_back({agent_mass, kL1, -1, region});
}

// Outside the corpus's layout, "take the box to the white room and wait there": the robot ends
// where the block does, so a reading that moves only the block also puts the robot there.
void read_staying_with_the_block(const LiftedText& lifted, std::vector<LiftedReading>* scored) {
  if (!ends_staying(lifted.tokens)) return;
  std::vector<LiftedReading> read;
  for (LiftedReading reading : *scored) {
    if (reading.block >= 0 && reading.agent_region < 0) reading.agent_region = reading.block_region;
    const auto same = std::find_if(read.begin(), read.end(), [&](const LiftedReading& other) {
      return other.level == reading.level && same_goal(other, reading);
    });
    if (same == read.end()) {
      read.push_back(reading);
    } else {
      same->probability += reading.probability;
    }
  }
  *scored = std::move(read);
}

// Words before a room phrase that make the room a place to pass.
bool is_passing_word(const std::string& word) {
  static const WordSet words = {"through", "via", "across", "past", "thru", "throught", "thorough"};
  return words.count(word) != 0;
}

bool is_room_destination_word(const std::string& word) {
  static const WordSet words = {"to",    "into",  "towards",  "toward", "inside",
                                "enter", "reach", "entering", "in"};
  return words.count(word) != 0;
}

// What a room slot at `at` is introduced by: the word before its determiners ("via the",
// "to the nearest"), "by way of" as one word.
enum class RoomRole { kOther, kPassed, kDestination };

RoomRole role_of_room_at(const std::vector<std::string>& tokens, std::size_t at) {
  while (at > 0 && is_determiner(tokens[at - 1])) --at;
  if (at == 0) return RoomRole::kOther;
  const std::string& before = tokens[at - 1];
  if (is_passing_word(before)) return RoomRole::kPassed;
  if (before == "of" && at >= 3 && tokens[at - 2] == "way" && tokens[at - 3] == "by")
    return RoomRole::kPassed;
  return is_room_destination_word(before) ? RoomRole::kDestination : RoomRole::kOther;
}

// Words that put the robot at an object: "to the basket", "near the chair", "approach it".
bool is_toward_word(const std::string& word) {
  static const WordSet words = {"to", "towards", "toward", "near", "beside", "approach", "reach"};
  return words.count(word) != 0;
}

bool is_room_or_door_token(const std::string& token) {
  return token.rfind("<r", 0) == 0 || is_door_word(token) || token == "room" || token == "rooms";
}

// The one block `mention` fits, or -1.
int the_block(const BlockMention& mention, const WorldMap& map) {
  const std::vector<int> fitting = blocks_fitting(mention, map);
  return fitting.size() == 1 ? fitting.front() : -1;
}

// Words a command may end with after its goal: "go to the basket please".
bool is_closing_word(const std::string& word) {
  static const WordSet words = {"please", "now", "thanks", "quickly", "slowly", "again"};
  return words.count(word) != 0;
}

// Whether the text carries something: a verb of carrying before what it carries ("bring the",
// "take it", "pick up"); "get to the chair" carries nothing.
bool carries(const std::vector<std::string>& words) {
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {
    const std::string& next = words[i + 1];
    if (is_carrying_verb(words[i]) &&
        (is_determiner(next) || next == "it" || next == "them" || next == "up"))
      return true;
  }
  return false;
}

// The tokens without the closing words at their end.
std::size_t end_before_closing_words(const std::vector<std::string>& tokens) {
  std::size_t end = tokens.size();
  while (end > 0 && is_closing_word(tokens[end - 1])) --end;
  return end;
}

// The word before the object phrase whose last token is tokens[at] (its colour and determiners
// stepped over: "past the yellow <obj>"), or nullptr when the phrase starts the text.
const std::string* word_before_object(const std::vector<std::string>& tokens, std::size_t at) {
  while (at > 0 && (tokens[at - 1] == "<objc>" || is_determiner(tokens[at - 1]))) --at;
  return at == 0 ? nullptr : &tokens[at - 1];
}

// The block of the last object phrase when it ends the text after a word of going toward it
// ("to the basket", "next to the red chair"); -1 otherwise.
int block_ending_toward(const LiftedText& lifted, const WorldMap& map) {
  const std::vector<std::string>& tokens = lifted.tokens;
  const std::size_t end = end_before_closing_words(tokens);
  if (lifted.blocks.empty() || end == 0 || tokens[end - 1] != "<obj>") return -1;
  const std::string* const before = word_before_object(tokens, end - 1);
  if (before == nullptr || !is_toward_word(*before)) return -1;
  return the_block(lifted.blocks.back(), map);
}

bool names_a_room_or_door(const LiftedText& lifted) {
  return std::any_of(lifted.tokens.begin(), lifted.tokens.end(), is_room_or_door_token);
}

}  // namespace

bool names_objects_only_as_landmarks(const LiftedText& lifted,
                                     const std::vector<std::string>& words) {
  static const WordSet landmark_words = {"past",   "around",   "avoid",   "avoiding",  "behind",
                                         "beside", "by",       "near",    "passing",   "skirting",
                                         "circle", "circling", "besides", "alongside", "over"};
  const std::vector<std::string>& tokens = lifted.tokens;
  if (lifted.blocks.empty() || carries(words)) return false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i] != "<obj>" && tokens[i] != "<objc>") continue;
    if (tokens[i] == "<objc>" && i + 1 < tokens.size() && tokens[i + 1] == "<obj>") continue;
    const std::string* const before = word_before_object(tokens, i);
    if (before == nullptr || landmark_words.count(*before) == 0) return false;
  }
  return true;
}

std::string speaker_destination_refusal(const std::vector<std::string>& words,
                                        const WorldMap& map) {
  static const WordSet before_speaker = {"to",     "towards", "toward", "near", "beside",
                                         "follow", "with",    "find",   "by"};
  const auto unknown_place = [&](const std::string& said) {
    return "where '" + said + "' is the robot does not know: name a room (" + describe_rooms(map) +
           ") or an object (" + describe_blocks(map) + ")";
  };
  // "come here", "come over here": where the speaker is.
  const std::size_t end = end_before_closing_words(words);
  if (!words.empty() && words.front() == "come" && end > 1 && words[end - 1] == "here" &&
      std::all_of(words.begin() + 1, words.begin() + static_cast<std::ptrdiff_t>(end - 1),
                  [](const std::string& w) { return w == "over" || w == "back" || w == "right"; }))
    return unknown_place("here");
  for (std::size_t i = 1; i < words.size(); ++i) {
    if ((words[i] == "me" || words[i] == "us") && before_speaker.count(words[i - 1]) != 0)
      return unknown_place(words[i - 1] + " " + words[i]);
  }
  return "";
}

void read_object_and_here_destinations(const LiftedText& lifted,
                                       const std::vector<std::string>& words,
                                       const std::vector<int>& block_rooms, const int agent_room,
                                       const WorldMap& map, std::vector<LiftedReading>* scored) {
  if (scored->empty() || lifted.blocks.empty() || lifted.blocks.size() > 2 ||
      names_a_room_or_door(lifted))
    return;
  double total = 0.0;
  for (const LiftedReading& reading : *scored) total += reading.probability;
  const auto room_of = [&](int block) {
    return block >= 0 && static_cast<std::size_t>(block) < block_rooms.size()
               ? block_rooms[static_cast<std::size_t>(block)]
               : -1;
  };
  const bool carrying = carries(words);
  const int toward = block_ending_toward(lifted, map);
  if (!carrying && lifted.blocks.size() == 1 && room_of(toward) >= 0) {
    // "go to the basket": the robot in the basket's room.
    *scored = {LiftedReading{total, kL2, -1, room_of(toward)}};
    return;
  }
  const int carried = the_block(lifted.blocks.front(), map);
  if (!carrying || carried < 0) return;
  if (lifted.blocks.size() == 2 && toward >= 0 && toward != carried && room_of(toward) >= 0) {
    // "bring the chair next to the basket": the chair in the basket's room.
    *scored = {LiftedReading{total, kL2, -1, -1, carried, room_of(toward)}};
    return;
  }
  const std::size_t end = end_before_closing_words(lifted.tokens);
  if (lifted.blocks.size() == 1 && agent_room >= 0 && end > 0 && lifted.tokens[end - 1] == "here")
    *scored = {LiftedReading{total, kL2, -1, -1, carried, agent_room}};  // "bring the basket here"
}

std::vector<int> rooms_passed_through(const LiftedText& lifted) {
  const std::vector<std::string>& tokens = lifted.tokens;
  // Per room, whether some mention passes it and whether some mention does not.
  std::vector<int> passed, not_passed;
  bool destination = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const int room = slot_room_of(tokens[i], lifted);
    if (room < 0) continue;
    // "the red room door" is a door: the phrase is not about the room.
    if (i + 2 < tokens.size() && tokens[i + 1] == "room" && is_door_word(tokens[i + 2])) continue;
    if (i + 1 < tokens.size() && is_door_word(tokens[i + 1])) continue;
    const RoomRole role = role_of_room_at(tokens, i);
    if (role == RoomRole::kPassed) {
      passed.push_back(room);
    } else {
      not_passed.push_back(room);
      destination = destination || role == RoomRole::kDestination;
    }
  }
  std::vector<int> only_passed;
  if (!destination) return only_passed;
  for (const int room : passed) {
    if (std::find(not_passed.begin(), not_passed.end(), room) == not_passed.end() &&
        std::find(only_passed.begin(), only_passed.end(), room) == only_passed.end())
      only_passed.push_back(room);
  }
  return only_passed;
}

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

void read_destinations(const LiftedText& lifted, const std::vector<std::string>& words,
                       const int door, const WorldMap& map, std::vector<LiftedReading>* scored) {
  read_door_destination(lifted, words, door, map, scored);
  read_staying_with_the_block(lifted, scored);
}

}  // namespace strata::lifted
