// Mentions: which room a colour names (its shades included), when a colour is an object's, and
// the place tokens a model reads in the layout the corpus was told in.
#include "strata_lifted/mentions.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/text.hpp"

namespace strata::lifted {
namespace {

std::vector<std::string> words(const std::string& text) {
  return tokenize(text, TokenizerMode::kNormalized, 1000);
}

std::string joined(const std::vector<std::string>& tokens) {
  std::string text;
  for (const std::string& token : tokens) text += (text.empty() ? "" : " ") + token;
  return text;
}

// The paper's map with its rooms recoloured (and no other names for them).
WorldMap recoloured(const std::vector<std::string>& colours) {
  WorldMap map = paper_grounding_world().map;
  for (std::size_t r = 0; r < map.rooms.size(); ++r) {
    map.rooms[r].colour = colours[r];
    map.rooms[r].also_called.clear();
  }
  return map;
}

TEST(Mentions, PlaceTokensSayWhichRoomEachSlotIs) {
  const WorldMap map = paper_grounding_world().map;
  const LiftedText lifted = lift(words("go to the red room then the purple room"), map, Lexicon{});
  EXPECT_EQ(joined(lifted.tokens), "go to the <r1> room then the <r2> room");
  EXPECT_EQ(joined(with_place_tokens(lifted, map)),
            "go to the <r1> <@room0> room then the <r2> <@room2> room");
  // Another name of the same room is the same slot and the same place.
  const LiftedText again = lift(words("leave the pink room for the red room"), map, Lexicon{});
  EXPECT_EQ(joined(with_place_tokens(again, map)),
            "leave the <r1> <@room0> room for the <r1> <@room0> room");
}

TEST(Mentions, AShadeNamesTheRoomOfItsBasicColour) {
  const WorldMap map = recoloured({"red", "green", "purple"});
  EXPECT_EQ(rooms_named("violet", map), std::vector<int>{2});
  EXPECT_EQ(rooms_named("crimson", map), std::vector<int>{0});
  EXPECT_TRUE(rooms_named("navy", map).empty());  // no blue room
  // A room of that very colour wins over the shade's basic colour.
  const WorldMap both = recoloured({"violet", "green", "purple"});
  EXPECT_EQ(rooms_named("violet", both), std::vector<int>{0});
  // Peach is between pink and orange: it names neither when both are rooms...
  EXPECT_TRUE(rooms_named("peach", recoloured({"pink", "green", "orange"})).empty());
  // ...and the room both are names of in the paper's world.
  EXPECT_EQ(rooms_named("peach", paper_grounding_world().map), std::vector<int>{0});
  const LiftedText lifted = lift(words("go to the violet room"), map, Lexicon{});
  EXPECT_TRUE(lifted.absent.empty());
  EXPECT_EQ(lifted.slot_rooms, std::vector<int>{2});
}

TEST(Mentions, AShadeOfABlocksColourFitsIt) {
  WorldMap map = recoloured({"red", "green", "blue"});
  map.blocks = {BlockSpec{"block0", "bin", "purple", 2, 2},
                BlockSpec{"block1", "chair", "red", 6, 2}};
  EXPECT_EQ(blocks_fitting(BlockMention{"violet", {"bin"}}, map), std::vector<int>{0});
  EXPECT_EQ(blocks_fitting(BlockMention{"scarlet", {}}, map), std::vector<int>{1});
  EXPECT_TRUE(blocks_fitting(BlockMention{"violet", {"chair"}}, map).empty());
}

TEST(Mentions, AColourNoRoomHasBeforeAThingIsAnObjects) {
  const WorldMap map = paper_grounding_world().map;
  const LiftedText dog =
      lift(words("go under the yellow dog and push it into the green room"), map, Lexicon{});
  EXPECT_TRUE(dog.absent.empty());
  ASSERT_EQ(dog.blocks.size(), 1u);
  EXPECT_EQ(dog.blocks[0].colour, "yellow");
  EXPECT_EQ(dog.blocks[0].shapes, std::vector<std::string>{"dog"});
  EXPECT_EQ(joined(dog.tokens), "go under the <objc> <obj> and push it into the <r1> room");
  // The paper's one object is its chair, whatever people call it.
  EXPECT_EQ(blocks_fitting(dog.blocks[0], map), std::vector<int>{0});
  // Before a place, a direction or the sentence's frame the colour is still a room's.
  for (const char* text : {"go to the yellow room", "go into the yellow and stop",
                           "walk to the yellow side", "enter the yellow"}) {
    const LiftedText lifted = lift(words(text), map, Lexicon{});
    EXPECT_EQ(lifted.absent, std::vector<std::string>{"yellow"}) << text;
    EXPECT_TRUE(lifted.blocks.empty()) << text;
  }
  // A colour some room has stays that room's.
  const LiftedText red = lift(words("push the red dog"), map, Lexicon{});
  EXPECT_EQ(red.slot_rooms, std::vector<int>{0});
}

}  // namespace
}  // namespace strata::lifted
