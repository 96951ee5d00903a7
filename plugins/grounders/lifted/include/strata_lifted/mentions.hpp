#pragma once
// Referring expressions in a command, found and resolved against the world it is said in, and
// the lifted token sequence the network reads: room colours become mention slots (<r1>, <r2>,
// ... in order of first mention), object nouns <obj>, their colour adjectives <objc>.

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "strata/model_file.hpp"
#include "strata/world.hpp"
#include "strata_lifted/word_table.hpp"

namespace strata::lifted {

/// The most room mention slots the network distinguishes; later rooms share the last slot.
inline constexpr int kMaxSlots = 6;

/// A block referred to by shape and/or colour ("the yellow basket", "the trash can").
struct BlockMention {
  std::string colour;               ///< empty when not given
  std::vector<std::string> shapes;  ///< the object nouns, e.g. {"trash", "can"}
};

struct LiftedText {
  std::vector<std::string> tokens;   ///< what the network reads
  std::vector<int> slot_rooms;       ///< slot s -> index into WorldMap::rooms
  std::vector<std::string> absent;   ///< room colour words no room of the world has
  std::vector<BlockMention> blocks;  ///< block mentions in text order
  /// A room told by a place that fits several rooms ("the top room"): the place said and the
  /// rooms it fits (the first such phrase).
  std::string unclear_place;
  std::vector<int> unclear_place_rooms;
};

/// Which words are object nouns and colours. Object nouns are learned from a corpus (words
/// that follow a determiner or colour and occur almost only in commands about a block); the
/// colour words are a general lexicon plus the world's own colours.
class Lexicon {
 public:
  /// No object nouns yet; the general colour and shape words are known.
  Lexicon() { index_word_classes(); }
  /// Learns the object nouns from tokenised commands and whether each one's goal moves a block.
  void learn(const std::vector<std::vector<std::string>>& commands,
             const std::vector<bool>& about_block);

  bool is_colour(const std::string& word, const WorldMap& map) const;
  bool is_object_noun(const std::string& word, const WorldMap& map) const;
  const std::set<std::string>& object_nouns() const { return object_nouns_; }

  void write(BinaryWriter* writer) const;
  void read(BinaryReader* reader);

 private:
  /// After the object nouns are set: the word classes below for every lexicon word.
  void index_word_classes();

  std::set<std::string> object_nouns_;  // sorted, as the model file has them
  // Per word, which of the lexicons (general colours, object nouns, shape synonym table) it is
  // in: one lookup per token instead of one per lexicon.
  WordTable word_classes_;
};

/// `tokens` with each word the grounder does not know (`known` false, not a colour or object
/// noun) that is one edit (insertion, deletion, substitution or swap of neighbours) from exactly
/// one colour or object word replaced by it: "yelow" -> "yellow", "bleu" -> "blue"; "gray" is
/// the world's "grey". Words of three letters or fewer are kept. The world's own colours and
/// shapes are tried first, then the basic colour terms and the object nouns.
std::vector<std::string> corrected(const std::vector<std::string>& tokens, const WorldMap& map,
                                   const Lexicon& lexicon,
                                   const std::function<bool(const std::string&)>& known);

/// Finds the mentions of `tokens` in `map` and lifts them. `block_rooms` (per block of `map`,
/// the room it is in now, -1 for none; empty = unknown) resolves a room told by what it holds:
/// "the room with the basket", "the room where the red chair is" becomes that room's slot
/// ("the <r1> room") when every block the mention fits is in one room. With
/// `rooms_by_position`, a room told by where it is on the map ("the top right room", "the room
/// on the left", see room_positions.hpp) becomes its slot too when it names one room.
LiftedText lift(const std::vector<std::string>& tokens, const WorldMap& map, const Lexicon& lexicon,
                const std::vector<int>& block_rooms = {}, bool rooms_by_position = false);

/// The room the cell is inside (a door cell counts for the first room holding it), or -1.
int room_at(const WorldMap& map, int x, int y);

/// Per block of `map`, the room (index into map.rooms) its cell in `blocks` is in, or -1.
std::vector<int> rooms_of_blocks(const WorldMap& map, const std::vector<BlockState>& blocks);

/// `lifted`'s tokens with, after each room slot, the token of the room it names ("<r1>" ->
/// "<r1> <@room0>"): in the layout the corpus was told in, which place a slot is.
std::vector<std::string> with_place_tokens(const LiftedText& lifted, const WorldMap& map);

/// The place token of a room: "<@room0>".
std::string place_token(const RoomSpec& room);

/// The room `token` names when it is a room slot of `lifted` ("<r1>" -> slot_rooms[0]), else -1.
int slot_room_of(const std::string& token, const LiftedText& lifted);

/// The rooms a colour word names in `map` (its colour or one of its also_called words).
std::vector<int> rooms_named(const std::string& colour, const WorldMap& map);

/// The blocks of `map` a mention fits (shape by word or known synonym, and colour); `strict`
/// false accepts any block when the world has only one and the mention does not contradict it
/// in both shape and colour (people call the paper's one chair "the yellow object").
std::vector<int> blocks_fitting(const BlockMention& mention, const WorldMap& map);

/// Whether two words are one edit apart (insertion, deletion, substitution or swap of
/// neighbours); false for equal words.
bool one_edit_apart(const std::string& a, const std::string& b);

/// Whether a word is a noun of places: "room", "door", "side", "corner", "hall", "entrance", ...
bool names_a_place(const std::string& word);

/// "the", "a", "an", "that", "this".
bool is_determiner(const std::string& word);

/// Whether a word is a verb whose object is carried along: "bring", "push", "pick" (up), ...
bool is_carrying_verb(const std::string& word);

/// "a", "a or b", "a, b or c".
std::string joined_with_or(const std::vector<std::string>& words);

/// Whether a word may name a thing: alphabetic, three letters or more, and no place ("room",
/// "side"), direction, word of the sentence's frame ("and", "then"), word for the robot or
/// colour. "dog", "duck", "cone", "lamp".
bool names_a_thing(const std::string& word, const Lexicon& lexicon, const WorldMap& map);

/// Whether a word is in the shape lexicon (chair, bin, trash, basket, ...).
bool is_known_shape_word(const std::string& word);

/// "red chair, yellow basket".
std::string describe_blocks(const WorldMap& map);
/// "red, green, blue, yellow".
std::string describe_rooms(const WorldMap& map);

}  // namespace strata::lifted
