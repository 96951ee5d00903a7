// Noun phrases headed by a word the grounder never read (see unknown_nouns.hpp).
#include "strata_lifted/unknown_nouns.hpp"

#include <unordered_set>

namespace strata::lifted {

namespace {

using WordSet = std::unordered_set<std::string>;

// Only these open a phrase: "that" and "this" also open clauses ("the door that leads ...").
bool opens_phrase(const std::string& word) {
  static const WordSet words = {"the", "a", "an", "your", "my"};
  return words.count(word) != 0;
}

// Words a noun phrase ends before, beyond those names_a_thing already excludes (places,
// directions, "and", "then", ...): prepositions, conjunctions, pronouns and adverbs.
bool ends_phrase(const std::string& word) {
  static const WordSet words = {
      "to",     "in",     "inside", "onto",   "on",     "toward", "towards", "thru", "out",
      "back",   "over",   "by",     "at",     "near",   "of",     "for",     "so",   "but",
      "or",     "past",   "behind", "beside", "under",  "please", "now",     "is",   "are",
      "was",    "that",   "which",  "where",  "who",    "it",     "its",     "when", "while",
      "if",     "before", "after",  "around", "across", "along",  "all",     "away", "quickly",
      "slowly", "again",  "then",   "a",      "an",     "your",   "my",      "this", "these",
      "those",  "some",   "as",     "just",   "only",   "without"};
  return words.count(word) != 0;
}

// Verbs whose object is carried along: "bring the lamp", "push the table", "pick up the vase".
bool carries(const std::vector<std::string>& tokens, std::size_t determiner) {
  if (determiner == 0) return false;
  const std::string& before = tokens[determiner - 1];
  if (is_carrying_verb(before)) return true;
  return before == "up" && determiner >= 2 && is_carrying_verb(tokens[determiner - 2]);
}

// Parts of a route or a room, not things in it, that the corpus may not use: "go through the
// corridor", "stop at the threshold".
bool names_a_route(const std::string& word) {
  static const WordSet words = {"corridor",  "corridors", "passage", "passageway", "archway",
                                "threshold", "aisle",     "gap",     "perimeter",  "vicinity",
                                "route",     "pathway",   "border",  "boundary",   "centre"};
  return words.count(word) != 0;
}

// Nouns of places: a phrase ending before one is headed by it ("the kitchen door", "the organe
// room"), so its words describe the place, not a thing.
bool heads_a_place(const std::string& word) {
  return names_a_place(word) || names_a_route(word) || word == "walls" || word == "doorways";
}

// Words after which "the ..." is a place or thing the robot goes to or by: "go to the kitchen",
// "wait near the lamp", "the room with the plant", "enter the kitchen". Elsewhere a determiner
// opens idioms the corpus never uses ("in a hurry", "on the double"), which name nothing.
bool locates(const std::string& word) {
  static const WordSet words = {"to",     "into",       "towards", "toward",   "near",   "by",
                                "at",     "beside",     "behind",  "past",     "in",     "inside",
                                "with",   "through",    "thru",    "from",     "around", "across",
                                "enter",  "reach",      "find",    "approach", "visit",  "face",
                                "locate", "containing", "holding"};
  return words.count(word) != 0;
}

constexpr std::size_t kMaxPhraseWords = 3;

// Whether a word is two known words run together ("roomdoor", "chairinto").
bool joins_known_words(const std::string& word,
                       const std::function<bool(const std::string&)>& known) {
  for (std::size_t cut = 2; cut + 2 <= word.size(); ++cut)
    if (known(word.substr(0, cut)) && known(word.substr(cut))) return true;
  return false;
}

}  // namespace

std::vector<UnknownNoun> unknown_nouns(const std::vector<std::string>& tokens, const WorldMap& map,
                                       const Lexicon& lexicon,
                                       const std::function<bool(const std::string&)>& known,
                                       const std::function<bool(const std::string&)>& near_known) {
  std::vector<UnknownNoun> found;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (!opens_phrase(tokens[i])) continue;
    const bool carried = carries(tokens, i);
    if (!carried && !(tokens[i] == "the" && i > 0 && locates(tokens[i - 1]))) continue;
    std::size_t end = i + 1;
    const auto inside = [&](const std::string& word) {
      return !ends_phrase(word) &&
             (names_a_thing(word, lexicon, map) || lexicon.is_colour(word, map));
    };
    while (end < tokens.size() && end - i <= kMaxPhraseWords && inside(tokens[end])) ++end;
    // No phrase, or one running on past three words (not a noun phrase).
    if (end == i + 1 || (end - i > kMaxPhraseWords && end < tokens.size() && inside(tokens[end])))
      continue;
    if (end < tokens.size() && heads_a_place(tokens[end])) continue;
    const std::string& head = tokens[end - 1];
    if (!names_a_thing(head, lexicon, map) || names_a_route(head) ||
        lexicon.is_object_noun(head, map) || known(head) || near_known(head) ||
        joins_known_words(head, known))
      continue;
    UnknownNoun noun;
    for (std::size_t w = i + 1; w < end; ++w) noun.phrase += (w == i + 1 ? "" : " ") + tokens[w];
    noun.carried = carried;
    found.push_back(std::move(noun));
    i = end - 1;
  }
  return found;
}

std::string refuse_unknown_nouns(const std::vector<UnknownNoun>& found, const WorldMap& map) {
  // With one object, a thing to carry is that object loosely named.
  std::vector<UnknownNoun> nouns;
  for (const UnknownNoun& noun : found)
    if (!noun.carried || map.blocks.size() != 1) nouns.push_back(noun);
  if (nouns.empty()) return {};
  bool all_carried = true;
  for (const UnknownNoun& noun : nouns) all_carried = all_carried && noun.carried;
  std::vector<std::string> phrases;
  for (const UnknownNoun& noun : nouns) phrases.push_back(noun.phrase);
  const std::string named = joined_with_or(phrases);
  const std::string objects = "objects: " + describe_blocks(map);
  return "no " + named + " here; " +
         (all_carried ? objects : "rooms: " + describe_rooms(map) + "; " + objects);
}

}  // namespace strata::lifted
