// Mention detection, resolution against the world, and lifting (see mentions.hpp).
#include "strata_lifted/mentions.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <unordered_map>
#include <unordered_set>

#include "strata_lifted/room_positions.hpp"

namespace strata::lifted {
namespace {

// A general English colour lexicon: lets the grounder notice a colour the world lacks.
// Hash sets: every token of every command is looked up in these.
using WordSet = std::unordered_set<std::string>;

const WordSet& colour_lexicon() {
  static const WordSet colours = {
      "red",    "green",  "blue",      "yellow", "purple",  "orange",   "pink",    "white",
      "black",  "brown",  "grey",      "gray",   "violet",  "cyan",     "magenta", "teal",
      "maroon", "beige",  "turquoise", "gold",   "golden",  "silver",   "peach",   "lime",
      "navy",   "indigo", "tan",       "olive",  "crimson", "lavender", "aqua",    "amber",
      "ivory",  "mauve",  "coral",     "lilac",  "scarlet", "khaki",    "azure",   "emerald"};
  return colours;
}

// Words for the agent: a colour before them describes the robot, not a room.
const WordSet& agent_nouns() {
  static const WordSet words = {"robot", "agent", "yourself", "bot"};
  return words;
}

// Nouns that name any object, so they never contradict a block's shape.
const WordSet& generic_object_nouns() {
  static const WordSet words = {"object", "thing", "item", "block", "toy", "stuff"};
  return words;
}

// Common names of the same household object; a shape matches itself and these.
const std::unordered_map<std::string, WordSet>& shape_synonyms() {
  static const std::unordered_map<std::string, WordSet> synonyms = {
      {"bin", {"trash", "garbage", "bucket", "wastebasket", "dustbin", "trashcan"}},
      {"basket", {"hamper"}},
      {"chair", {"seat", "stool"}},
      {"box", {"crate", "carton"}},
      {"bag", {"backpack", "sack"}},
      {"ball", {"sphere"}},
      {"plant", {"pot", "flower"}}};
  return synonyms;
}

// Every word of the synonym table (shapes and their synonyms): a word outside it matches a
// shape only by being it.
const WordSet& synonym_table_words() {
  static const WordSet words = [] {
    WordSet all;
    for (const auto& [shape, synonyms] : shape_synonyms()) {
      all.insert(shape);
      all.insert(synonyms.begin(), synonyms.end());
    }
    return all;
  }();
  return words;
}

bool shape_matches(const std::string& word, const std::string& shape) {
  if (word == shape) return true;
  const auto& synonyms = shape_synonyms();
  const auto of_shape = synonyms.find(shape);
  if (of_shape != synonyms.end() && of_shape->second.count(word) != 0) return true;
  const auto of_word = synonyms.find(word);
  return of_word != synonyms.end() && of_word->second.count(shape) != 0;
}

// Whether `text` equals the lower-case `word` ignoring case, without allocating (this runs for
// every token against every room and block).
bool same_word(const std::string& text, const std::string& word) {
  if (text.size() != word.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(text[i])) != static_cast<unsigned char>(word[i]))
      return false;
  }
  return true;
}

bool has_upper(const std::string& text) {
  return std::any_of(text.begin(), text.end(),
                     [](char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; });
}

std::string lower(std::string text) {
  if (!has_upper(text)) return text;
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A word before these modifies a place ("the same room", "the bottom door"), not an object.
bool is_place_word(const std::string& word) {
  static const WordSet words = {"room", "rooms", "door", "doors", "doorway",
                                "one",  "side",  "wall", "area",  "hallway"};
  return words.count(word) != 0;
}

}  // namespace

bool is_known_shape_word(const std::string& word) {
  const auto& synonyms = shape_synonyms();
  if (synonyms.count(word) != 0) return true;
  return std::any_of(synonyms.begin(), synonyms.end(),
                     [&](const auto& entry) { return entry.second.count(word) != 0; });
}

namespace {

// The thresholds of Lexicon::learn: a noun follows a determiner or colour in most of its uses,
// is clearly more frequent in commands about a block than the corpus's base rate, and rarely
// modifies a place word.
constexpr int kMinNounCount = 3;
constexpr double kMinDetermined = 0.6;
constexpr double kMinAboutBlock = 0.7;
constexpr double kMaxModifying = 0.3;

}  // namespace

void Lexicon::learn(const std::vector<std::vector<std::string>>& commands,
                    const std::vector<bool>& about_block) {
  std::map<std::string, int> total, after_determiner, in_block_commands, modifying;
  for (std::size_t c = 0; c < commands.size(); ++c) {
    const std::vector<std::string>& words = commands[c];
    std::set<std::string> seen;
    for (std::size_t i = 0; i < words.size(); ++i) {
      ++total[words[i]];
      if (i > 0 && (is_determiner(words[i - 1]) || colour_lexicon().count(words[i - 1]) != 0))
        ++after_determiner[words[i]];
      if (i + 1 < words.size() && is_place_word(words[i + 1])) ++modifying[words[i]];
      if (about_block[c] && seen.insert(words[i]).second) ++in_block_commands[words[i]];
    }
  }
  object_nouns_ = {generic_object_nouns().begin(), generic_object_nouns().end()};
  for (const auto& [word, count] : total) {
    if (count < kMinNounCount || colour_lexicon().count(word) != 0 ||
        agent_nouns().count(word) != 0 || is_place_word(word))
      continue;
    const double share = 1.0 / count;
    if (after_determiner[word] * share >= kMinDetermined &&
        in_block_commands[word] * share >= kMinAboutBlock &&
        modifying[word] * share < kMaxModifying)
      object_nouns_.insert(word);
  }
  for (const auto& [shape, synonyms] : shape_synonyms()) {
    object_nouns_.insert(shape);
    object_nouns_.insert(synonyms.begin(), synonyms.end());
  }
  index_word_classes();
}

namespace {

// The bits of Lexicon::word_classes_.
constexpr std::uint32_t kGeneralColour = 1;
constexpr std::uint32_t kObjectNoun = 2;
constexpr std::uint32_t kSynonymTableWord = 4;

}  // namespace

void Lexicon::index_word_classes() {
  word_classes_ = WordTable{};
  for (const std::string& word : colour_lexicon()) word_classes_.add_bits(word, kGeneralColour);
  for (const std::string& word : object_nouns_) word_classes_.add_bits(word, kObjectNoun);
  for (const std::string& word : synonym_table_words())
    word_classes_.add_bits(word, kSynonymTableWord);
}

bool Lexicon::is_colour(const std::string& word, const WorldMap& map) const {
  if ((word_classes_.get(word, 0) & kGeneralColour) != 0) return true;
  for (const RoomSpec& room : map.rooms) {
    if (same_word(room.colour, word)) return true;
    for (const std::string& other : room.also_called)
      if (same_word(other, word)) return true;
  }
  for (const BlockSpec& block : map.blocks)
    if (same_word(block.colour, word)) return true;
  return false;
}

bool Lexicon::is_object_noun(const std::string& word, const WorldMap& map) const {
  const std::uint32_t classes = word_classes_.get(word, 0);
  if ((classes & kObjectNoun) != 0) return true;
  // Most words are no shape word at all: one lookup instead of two per block.
  const bool in_synonym_table = (classes & kSynonymTableWord) != 0;
  for (const BlockSpec& block : map.blocks) {
    if (same_word(block.shape, word)) return true;
    if (in_synonym_table && (has_upper(block.shape) ? shape_matches(word, lower(block.shape))
                                                    : shape_matches(word, block.shape)))
      return true;
  }
  return false;
}

void Lexicon::write(BinaryWriter* writer) const {
  writer->u64(object_nouns_.size());
  for (const std::string& word : object_nouns_) writer->str(word);
}

void Lexicon::read(BinaryReader* reader) {
  const std::uint64_t count = reader->u64();
  if (count > (1u << 20))
    throw ModelFileError("implausible object noun count " + std::to_string(count));
  object_nouns_.clear();
  for (std::uint64_t i = 0; i < count; ++i) object_nouns_.insert(reader->str());
  index_word_classes();
}

bool one_edit_apart(const std::string& a, const std::string& b) {
  if (a == b) return false;
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  if (n == m) {
    std::size_t first = 0;
    while (a[first] == b[first]) ++first;
    if (a.compare(first + 1, std::string::npos, b, first + 1, std::string::npos) == 0) return true;
    return first + 1 < n && a[first] == b[first + 1] && a[first + 1] == b[first] &&
           a.compare(first + 2, std::string::npos, b, first + 2, std::string::npos) == 0;
  }
  if (n + 1 != m && m + 1 != n) return false;
  const std::string& shorter = n < m ? a : b;
  const std::string& longer = n < m ? b : a;
  std::size_t first = 0;
  while (first < shorter.size() && shorter[first] == longer[first]) ++first;
  return shorter.compare(first, std::string::npos, longer, first + 1, std::string::npos) == 0;
}

std::vector<std::string> corrected(const std::vector<std::string>& tokens, const WorldMap& map,
                                   const Lexicon& lexicon,
                                   const std::function<bool(const std::string&)>& known) {
  // A word the grounder reads as it is, is no typo; nor is a word of place ("lower", "upper":
  // not "flower").
  const auto may_be_typo = [&](const std::string& word) {
    return word.size() > 3 && !known(word) && !lexicon.is_colour(word, map) &&
           !lexicon.is_object_noun(word, map) && !is_position_word(word);
  };
  const auto needs_look = [&](const std::string& word) {
    return word == "gray" || word == "grey" || may_be_typo(word);
  };
  if (std::none_of(tokens.begin(), tokens.end(), needs_look)) return tokens;
  std::vector<std::string> world_words;
  for (const RoomSpec& room : map.rooms) {
    world_words.push_back(lower(room.colour));
    for (const std::string& other : room.also_called) world_words.push_back(lower(other));
  }
  for (const BlockSpec& block : map.blocks) {
    world_words.push_back(lower(block.colour));
    world_words.push_back(lower(block.shape));
  }
  // Beyond the world's words only the basic colour terms: a rare one ("lime", "teal") is too
  // near to common words ("like", "tell") to correct to.
  std::vector<std::string> general = {"black",  "white",  "green", "yellow", "brown",
                                      "purple", "orange", "pink",  "blue",   "grey"};
  general.insert(general.end(), lexicon.object_nouns().begin(), lexicon.object_nouns().end());
  // Spellings of one colour: the world's own spelling wins.
  static const std::map<std::string, std::string> variants = {{"gray", "grey"}, {"grey", "gray"}};
  std::vector<std::string> out = tokens;
  for (std::string& word : out) {
    const auto variant = variants.find(word);
    if (variant != variants.end() &&
        std::find(world_words.begin(), world_words.end(), word) == world_words.end() &&
        std::find(world_words.begin(), world_words.end(), variant->second) != world_words.end()) {
      word = variant->second;
      continue;
    }
    if (!may_be_typo(word)) continue;
    for (const std::vector<std::string>* words : {&world_words, &general}) {
      std::set<std::string> near;
      for (const std::string& candidate : *words)
        if (candidate.size() > 3 && one_edit_apart(word, candidate)) near.insert(candidate);
      if (near.size() == 1) {
        word = *near.begin();
        break;
      }
      if (!near.empty()) break;  // ambiguous: keep the word
    }
  }
  return out;
}

namespace {

std::vector<int> rooms_called(const std::string& colour, const WorldMap& map) {
  std::vector<int> rooms;
  for (int r = 0; r < static_cast<int>(map.rooms.size()); ++r) {
    const RoomSpec& room = map.rooms[r];
    bool named = same_word(room.colour, colour);
    for (const std::string& other : room.also_called) named = named || same_word(other, colour);
    if (named) rooms.push_back(r);
  }
  return rooms;
}

// Shades people name by a basic colour term: "the violet room" is the purple one when the
// world has no violet room. Shades between two terms (teal, turquoise) are left out.
const std::unordered_map<std::string, std::vector<std::string>>& shade_families() {
  static const std::unordered_map<std::string, std::vector<std::string>> families = {
      {"violet", {"purple"}},        {"lavender", {"purple"}},     {"lilac", {"purple"}},
      {"mauve", {"purple"}},         {"crimson", {"red"}},         {"scarlet", {"red"}},
      {"maroon", {"red"}},           {"navy", {"blue"}},           {"azure", {"blue"}},
      {"emerald", {"green"}},        {"lime", {"green"}},          {"olive", {"green"}},
      {"gold", {"yellow"}},          {"golden", {"yellow"}},       {"amber", {"yellow"}},
      {"peach", {"pink", "orange"}}, {"coral", {"pink", "orange"}}};
  return families;
}

// Whether the colour word `word` describes something of colour `colour`: the same colour, or
// a shade of it ("violet" of purple) when the two differ.
bool colour_fits(const std::string& word, const std::string& colour) {
  const std::string basic = lower(colour);
  if (basic == word) return true;
  const auto family = shade_families().find(word);
  return family != shade_families().end() &&
         std::find(family->second.begin(), family->second.end(), basic) != family->second.end();
}

}  // namespace

bool names_a_place(const std::string& word) {
  // Beyond the place words the lexicon learns with.
  static const WordSet more_places = {"hall",   "zone",    "square", "region",  "space",
                                      "spaces", "part",    "corner", "section", "entrance",
                                      "exit",   "opening", "floor"};
  return is_place_word(word) || more_places.count(word) != 0;
}

bool names_a_thing(const std::string& word, const Lexicon& lexicon, const WorldMap& map) {
  // Directions and words of the sentence's frame.
  static const WordSet frame_words = {"and",   "then",  "the",   "into",  "through", "from",
                                      "with",  "until", "till",  "via",   "once",    "twice",
                                      "again", "north", "south", "east",  "west",    "left",
                                      "right", "up",    "down",  "there", "here",    "too",
                                      "also",  "first", "next",  "other", "colored", "coloured"};
  if (word.size() < 3 || !std::all_of(word.begin(), word.end(), [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) != 0;
      }))
    return false;
  return !names_a_place(word) && frame_words.count(word) == 0 && agent_nouns().count(word) == 0 &&
         !lexicon.is_colour(word, map) && !is_position_word(word);
}

bool is_determiner(const std::string& word) {
  return word == "the" || word == "a" || word == "an" || word == "that" || word == "this";
}

bool is_carrying_verb(const std::string& word) {
  static const WordSet verbs = {"take",     "bring",   "push",  "move",      "carry", "put",
                                "drag",     "deliver", "pull",  "fetch",     "place", "grab",
                                "get",      "shove",   "haul",  "transport", "slide", "roll",
                                "return",   "set",     "drop",  "kick",      "lift",  "collect",
                                "retrieve", "pick",    "nudge", "send",      "leave"};
  return verbs.count(word) != 0;
}

std::string joined_with_or(const std::vector<std::string>& words) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i)
    text += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return text;
}

namespace {

// Words that tie a room to what is in it: "the room with / containing / where ...".
bool is_room_relation(const std::string& word) {
  static const WordSet words = {"with", "containing", "holding", "where", "that", "which"};
  return words.count(word) != 0;
}

// After "that" / "which": the verb of having ("the room that has the chair").
bool is_having_verb(const std::string& word) {
  static const WordSet words = {"has", "holds", "contains", "have"};
  return words.count(word) != 0;
}

// After "where the chair": the verb of being there ("is", "sits").
bool is_being_verb(const std::string& word) {
  static const WordSet words = {"is", "sits", "was", "stands", "lies", "are"};
  return words.count(word) != 0;
}

// A room told by a block in it, starting at the room word tokens[at]: the room, and the first
// token after the phrase; -1 when tokens[at] does not start one, or the blocks the mention fits
// are not all in one room.
std::pair<int, std::size_t> room_holding(const std::vector<std::string>& tokens, std::size_t at,
                                         const std::vector<char>& noun, const WorldMap& map,
                                         const Lexicon& lexicon,
                                         const std::vector<int>& block_rooms) {
  const std::pair<int, std::size_t> none = {-1, at};
  // "the room with ...": not "the next room with the chair", which says what to bring along.
  if (block_rooms.size() != map.blocks.size() || tokens[at] != "room" || at == 0 ||
      !is_determiner(tokens[at - 1]) || at + 1 >= tokens.size())
    return none;
  std::size_t i = at + 1;
  const std::string& relation = tokens[i];
  if (!is_room_relation(relation)) return none;
  ++i;
  if (relation == "that" || relation == "which") {
    if (i >= tokens.size() || !is_having_verb(tokens[i])) return none;
    ++i;
  }
  if (i < tokens.size() && is_determiner(tokens[i])) ++i;
  BlockMention mention;
  if (i + 1 < tokens.size() && noun[i + 1] != 0 && lexicon.is_colour(tokens[i], map))
    mention.colour = tokens[i++];
  while (i < tokens.size() && noun[i] != 0) mention.shapes.push_back(tokens[i++]);
  if (mention.shapes.empty()) return none;
  if (relation == "where" && i < tokens.size() && is_being_verb(tokens[i])) ++i;
  const std::vector<int> fitting = blocks_fitting(mention, map);
  if (fitting.empty()) return none;
  const int room = block_rooms[static_cast<std::size_t>(fitting.front())];
  for (const int b : fitting)
    if (block_rooms[static_cast<std::size_t>(b)] != room) return none;
  if (room < 0) return none;
  return {room, i};
}

std::string joined_words(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

// A room told by where it is, at the room word tokens[at]: "the top right room" (position words
// just before, already in `lifted_so_far` after a determiner) or "the room in the top right
// (corner)" / "the room on the left" (after). The room, how many lifted tokens before it are
// the phrase's, and the first token after it.
struct RoomByPosition {
  std::vector<int> rooms;  // the rooms the place fits
  std::string place;       // the place said ("top left")
  std::size_t words_before = 0;
  std::size_t after = 0;
};

// A word of a place phrase on the map ("the far top left").
bool is_map_place_word(const std::string& word) {
  return is_position_word(word) || word == "far" || word == "very";
}

// A place phrase from tokens[i]: "(in|on|at|of) (the) <place words> (corner|row|...)". Appends
// its place words to `words` and returns the first token after it; `i` when there is none.
std::size_t place_phrase_at(const std::vector<std::string>& tokens, std::size_t i,
                            std::vector<std::string>* words) {
  static const WordSet relations = {"in", "on", "at", "of"};
  static const WordSet place_nouns = {"corner", "side", "end", "part", "area", "row", "column"};
  if (i >= tokens.size() || relations.count(tokens[i]) == 0) return i;
  std::size_t at = i + 1;
  if (at < tokens.size() && is_determiner(tokens[at])) ++at;
  const std::size_t first = at;
  while (at < tokens.size() && is_map_place_word(tokens[at])) ++at;
  if (at == first) return i;
  words->insert(words->end(), tokens.begin() + static_cast<std::ptrdiff_t>(first),
                tokens.begin() + static_cast<std::ptrdiff_t>(at));
  if (at < tokens.size() && place_nouns.count(tokens[at]) != 0) ++at;
  return at;
}

RoomByPosition room_by_position(const std::vector<std::string>& tokens, std::size_t at,
                                const std::vector<std::string>& lifted_so_far,
                                const WorldMap& map) {
  RoomByPosition found;
  std::vector<std::string> words;
  std::size_t before = lifted_so_far.size();
  while (before > 0 && is_map_place_word(lifted_so_far[before - 1])) --before;
  std::size_t after = at + 1;
  if (before < lifted_so_far.size() && before > 0 && is_determiner(lifted_so_far[before - 1])) {
    // "the top right room", "the middle room on the bottom row".
    words.assign(lifted_so_far.begin() + static_cast<std::ptrdiff_t>(before), lifted_so_far.end());
    found.words_before = words.size();
    after = place_phrase_at(tokens, after, &words);
  } else if (at > 0 && is_determiner(tokens[at - 1])) {
    // "the room in the top right corner", "the room in the middle of the top row".
    after = place_phrase_at(tokens, after, &words);
    after = place_phrase_at(tokens, after, &words);
  }
  if (words.empty()) return found;
  found.rooms = rooms_at_position(words, map);
  found.place = joined_words(words);
  found.after = after;
  return found;
}

}  // namespace

int room_at(const WorldMap& map, int x, int y) {
  for (int r = 0; r < static_cast<int>(map.rooms.size()); ++r)
    if (map.rooms[r].bounds.strictly_contains(x, y)) return r;
  for (int r = 0; r < static_cast<int>(map.rooms.size()); ++r)
    if (map.rooms[r].bounds.contains(x, y)) return r;
  return -1;
}

std::vector<int> rooms_of_blocks(const WorldMap& map, const std::vector<BlockState>& blocks) {
  std::vector<int> rooms(map.blocks.size(), -1);
  for (std::size_t b = 0; b < map.blocks.size() && b < blocks.size(); ++b)
    rooms[b] = room_at(map, blocks[b].x, blocks[b].y);
  return rooms;
}

std::vector<int> rooms_named(const std::string& colour, const WorldMap& map) {
  std::vector<int> rooms = rooms_called(colour, map);
  if (!rooms.empty()) return rooms;
  const auto family = shade_families().find(colour);
  if (family == shade_families().end()) return rooms;
  for (const std::string& basic : family->second)
    for (const int r : rooms_called(basic, map))
      if (std::find(rooms.begin(), rooms.end(), r) == rooms.end()) rooms.push_back(r);
  // A shade between two rooms' colours names neither.
  if (rooms.size() > 1) rooms.clear();
  return rooms;
}

LiftedText lift(const std::vector<std::string>& tokens, const WorldMap& map, const Lexicon& lexicon,
                const std::vector<int>& block_rooms, const bool rooms_by_position) {
  static const std::array<std::string, kMaxSlots> kSlotTokens = [] {
    std::array<std::string, kMaxSlots> names;
    for (int slot = 0; slot < kMaxSlots; ++slot)
      names[slot] = "<r" + std::to_string(slot + 1) + ">";
    return names;
  }();
  LiftedText lifted;
  lifted.tokens.reserve(tokens.size());
  // Each token's word class, looked up once.
  std::vector<char> noun(tokens.size());
  // A word of place is no object where rooms may be told by place ("the bottom left room"; the
  // corpus's "the bottom of the room" made "bottom" an object noun).
  for (std::size_t i = 0; i < tokens.size(); ++i)
    noun[i] = lexicon.is_object_noun(tokens[i], map) &&
                      !(rooms_by_position && is_position_word(tokens[i]))
                  ? 1
                  : 0;
  const auto noun_at = [&](std::size_t i) { return i < tokens.size() && noun[i] != 0; };
  // The slot token of a room: its slot when named before, else the next one.
  const auto slot_token = [&](const int room) -> const std::string& {
    const auto known = std::find(lifted.slot_rooms.begin(), lifted.slot_rooms.end(), room);
    int slot = static_cast<int>(known - lifted.slot_rooms.begin());
    if (known == lifted.slot_rooms.end()) {
      lifted.slot_rooms.push_back(room);
      slot = static_cast<int>(lifted.slot_rooms.size()) - 1;
    }
    return kSlotTokens[std::min(slot, kMaxSlots - 1)];
  };
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& word = tokens[i];
    const auto room_named = [&] {
      return !lifted.tokens.empty() && lifted.tokens.back().rfind("<r", 0) == 0;
    };
    if (!block_rooms.empty() && word == "room" && !room_named()) {
      // "the room with the basket": the basket's room, as if its colour were said.
      const auto [room, after] = room_holding(tokens, i, noun, map, lexicon, block_rooms);
      if (room >= 0) {
        lifted.tokens.push_back(slot_token(room));
        lifted.tokens.push_back(word);
        i = after - 1;
        continue;
      }
    }
    if (rooms_by_position && word == "room" && !room_named()) {
      const RoomByPosition found = room_by_position(tokens, i, lifted.tokens, map);
      if (found.rooms.size() > 1 && lifted.unclear_place.empty()) {
        lifted.unclear_place = found.place;
        lifted.unclear_place_rooms = found.rooms;
      }
      if (found.rooms.size() == 1) {
        lifted.tokens.resize(lifted.tokens.size() - found.words_before);
        lifted.tokens.push_back(slot_token(found.rooms.front()));
        lifted.tokens.push_back(word);
        i = found.after - 1;
        continue;
      }
    }
    if (lexicon.is_colour(word, map)) {
      if (noun_at(i + 1)) {  // "the yellow basket": a block's colour
        lifted.blocks.push_back(BlockMention{word, {}});
        lifted.tokens.push_back("<objc>");
        continue;
      }
      if (i + 1 < tokens.size() && agent_nouns().count(tokens[i + 1]) != 0) continue;
      const bool door = i + 1 < tokens.size() && tokens[i + 1].rfind("door", 0) == 0;
      const std::vector<int> rooms = rooms_named(word, map);
      // "the yellow dog": a colour no room has, before a word for a thing, is an object's.
      if (rooms.empty() && !door && i + 1 < tokens.size() &&
          names_a_thing(tokens[i + 1], lexicon, map)) {
        lifted.blocks.push_back(BlockMention{word, {tokens[i + 1]}});
        lifted.tokens.push_back("<objc>");
        lifted.tokens.push_back("<obj>");
        ++i;
        continue;
      }
      if (rooms.empty()) {
        if (!door &&
            std::find(lifted.absent.begin(), lifted.absent.end(), word) == lifted.absent.end())
          lifted.absent.push_back(word);
        lifted.tokens.push_back("<r?>");
        continue;
      }
      lifted.tokens.push_back(slot_token(rooms[0]));
      continue;
    }
    if (noun[i] != 0) {
      const bool continues = !lifted.tokens.empty() && lifted.tokens.back() == "<obj>";
      const bool has_colour = !lifted.tokens.empty() && lifted.tokens.back() == "<objc>";
      if (continues || has_colour) {
        lifted.blocks.back().shapes.push_back(word);
      } else {
        lifted.blocks.push_back(BlockMention{{}, {word}});
      }
      if (!continues) lifted.tokens.push_back("<obj>");
      continue;
    }
    lifted.tokens.push_back(word);
  }
  return lifted;
}

std::string place_token(const RoomSpec& room) {
  return "<@" + room.name + ">";
}

int slot_room_of(const std::string& token, const LiftedText& lifted) {
  // "<r1>".."<r6>": the slot's room is slot_rooms[slot] (the last slot is shared).
  if (token.size() != 4 || token[0] != '<' || token[1] != 'r' || token[3] != '>' ||
      token[2] < '1' || token[2] > '9')
    return -1;
  const std::size_t slot = static_cast<std::size_t>(token[2] - '1');
  return slot < lifted.slot_rooms.size() ? lifted.slot_rooms[slot] : -1;
}

std::vector<std::string> with_place_tokens(const LiftedText& lifted, const WorldMap& map) {
  std::vector<std::string> tokens;
  tokens.reserve(lifted.tokens.size() + lifted.slot_rooms.size());
  for (const std::string& token : lifted.tokens) {
    tokens.push_back(token);
    const int room = slot_room_of(token, lifted);
    if (room >= 0) tokens.push_back(place_token(map.rooms[static_cast<std::size_t>(room)]));
  }
  return tokens;
}

std::vector<int> blocks_fitting(const BlockMention& mention, const WorldMap& map) {
  std::vector<int> fitting;
  std::vector<std::string> specific;
  // Only shape words the world or the shape lexicon knows can contradict a block; other
  // learned nouns ("the dog", "the toy") are how people loosely name any object.
  for (const std::string& word : mention.shapes) {
    const bool world_shape =
        std::any_of(map.blocks.begin(), map.blocks.end(),
                    [&](const BlockSpec& b) { return shape_matches(word, lower(b.shape)); });
    if (generic_object_nouns().count(word) == 0 && (world_shape || is_known_shape_word(word)))
      specific.push_back(word);
  }
  for (int b = 0; b < static_cast<int>(map.blocks.size()); ++b) {
    const BlockSpec& block = map.blocks[b];
    const std::string shape = lower(block.shape);
    const bool shape_ok = specific.empty() ||
                          std::any_of(specific.begin(), specific.end(), [&](const std::string& w) {
                            return shape_matches(w, shape);
                          });
    const bool colour_ok = mention.colour.empty() || colour_fits(mention.colour, block.colour);
    if (shape_ok && colour_ok) fitting.push_back(b);
  }
  // One block: people describe it loosely; only a mention wrong in both shape and colour misses.
  if (fitting.empty() && map.blocks.size() == 1) {
    const BlockSpec& block = map.blocks[0];
    const bool shape_wrong =
        !specific.empty() &&
        std::none_of(specific.begin(), specific.end(),
                     [&](const std::string& w) { return shape_matches(w, lower(block.shape)); });
    const bool colour_wrong = !mention.colour.empty() && !colour_fits(mention.colour, block.colour);
    if (!(shape_wrong && colour_wrong)) fitting.push_back(0);
  }
  return fitting;
}

std::string describe_blocks(const WorldMap& map) {
  std::string text;
  for (const BlockSpec& block : map.blocks)
    text += (text.empty() ? "" : ", ") + block.colour + " " + block.shape;
  return text.empty() ? "none" : text;
}

std::string describe_rooms(const WorldMap& map) {
  std::string text;
  for (const RoomSpec& room : map.rooms) text += (text.empty() ? "" : ", ") + room.colour;
  return text.empty() ? "none" : text;
}

}  // namespace strata::lifted
