// Unknown nouns: which phrases name a thing the grounder never read of, and the refusal's words.
#include "strata_lifted/unknown_nouns.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/text.hpp"
#include "text_helpers.hpp"

namespace strata::lifted {
namespace {

using testing::words;

// The words a model of the paper's corpus reads (a few of them), and one edit from them.
const std::set<std::string>& read_words() {
  static const std::set<std::string> known = {
      "go",   "to",   "the",  "room", "bring", "take", "push", "walk", "through", "door",
      "into", "in",   "a",    "and",  "then",  "step", "way",  "end",  "middle",  "of",
      "wait", "near", "move", "put",  "it",    "pick", "up",   "top",  "hurry"};
  return known;
}
bool known(const std::string& word) {
  return read_words().count(word) != 0;
}
bool near_known(const std::string& word) {
  for (const std::string& read : read_words())
    if (read.size() > 3 && one_edit_apart(word, read)) return true;
  return false;
}

// A lexicon learned from no commands: the general object words and the shape lexicon.
const Lexicon& lexicon() {
  static const Lexicon learned = [] {
    Lexicon made;
    made.learn({}, {});
    return made;
  }();
  return learned;
}

std::vector<std::string> phrases(const std::string& text, const WorldMap& map) {
  std::vector<std::string> found;
  for (const UnknownNoun& noun : unknown_nouns(words(text), map, lexicon(), known, near_known))
    found.push_back(noun.phrase + (noun.carried ? " (carried)" : ""));
  return found;
}

// The paper's map with a yellow basket beside its red chair.
WorldMap two_blocks() {
  WorldMap map = paper_grounding_world().map;
  map.blocks.push_back({"block1", "basket", "yellow", 5, 5});
  return map;
}

TEST(UnknownNouns, AThingToCarryOrToGoToThatNoWordNamesIsFound) {
  const WorldMap map = two_blocks();
  EXPECT_EQ(phrases("bring the lamp to the red room", map),
            std::vector<std::string>{"lamp (carried)"});
  EXPECT_EQ(phrases("Pick up a vase and put it in the blue room.", map),
            std::vector<std::string>{"vase (carried)"});
  EXPECT_EQ(phrases("go to the kitchen", map), std::vector<std::string>{"kitchen"});
  EXPECT_EQ(phrases("wait near the old sofa", map), std::vector<std::string>{"old sofa"});
  // A colour is part of the phrase.
  EXPECT_EQ(phrases("push the red lamp into the green room", map),
            std::vector<std::string>{"red lamp (carried)"});
}

TEST(UnknownNouns, KnownWordsPlacesIdiomsAndTyposAreNoThings) {
  const WorldMap map = two_blocks();
  for (const char* text : {
           "take the basket to the blue room",              // the world's own shape
           "bring the chair to the red room",               // a shape of the shape lexicon
           "push the thing into the green room",            // a word for any object
           "walk through the door into the red room",       // a word the model read
           "go to the kitchen door",                        // a phrase headed by a place
           "walk through the corridor into the blue room",  // a part of the route
           "go to the red room in a hurry",                 // no place follows "in a"
           "go to the green room on the double",            // nor "on the"
           "bring the robot to the red room",               // the robot
           "go to the midle of the blue room",              // one edit from a read word
           "go to the blue roomdoor",                       // two read words run together
           "take the long way to the red room",             // a phrase headed by a read word
           "go to the big bright shiny lamp",               // more than three words: no phrase
       })
    EXPECT_TRUE(phrases(text, map).empty()) << text;
}

TEST(UnknownNouns, TheRefusalSaysWhatExists) {
  const WorldMap map = two_blocks();
  const auto refusal = [&](const std::string& text, const WorldMap& in) {
    return refuse_unknown_nouns(unknown_nouns(words(text), in, lexicon(), known, near_known), in);
  };
  EXPECT_EQ(refusal("bring the lamp to the red room", map),
            "no lamp here; objects: red chair, yellow basket");
  EXPECT_EQ(refusal("go to the kitchen", map),
            "no kitchen here; rooms: red, green, blue; objects: red chair, yellow basket");
  // With one object, a thing to carry is that object loosely named: no refusal.
  const WorldMap paper = paper_grounding_world().map;
  EXPECT_EQ(refusal("bring the lamp to the red room", paper), "");
  EXPECT_EQ(refusal("go to the kitchen", paper),
            "no kitchen here; rooms: red, green, blue; objects: red chair");
  EXPECT_EQ(refusal("bring the lamp to the kitchen", paper),
            "no kitchen here; rooms: red, green, blue; objects: red chair");
  EXPECT_EQ(refusal("bring the lamp to the kitchen", map),
            "no lamp or kitchen here; rooms: red, green, blue; objects: red chair, yellow basket");
}

}  // namespace
}  // namespace strata::lifted
