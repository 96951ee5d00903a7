// Mentions: which room a colour names (its shades included), when a colour is an object's, and
// the place tokens a model reads in the layout the corpus was told in.
#include "strata_lifted/mentions.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/text.hpp"
#include "text_helpers.hpp"

namespace strata::lifted {
namespace {

using testing::joined;
using testing::words;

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

// The paper's map with a yellow basket in the blue room (room2) beside its red chair (room0).
WorldMap with_basket() {
  WorldMap map = paper_grounding_world().map;
  const Rect& blue = map.rooms[2].bounds;
  map.blocks.push_back(
      {"block1", "basket", "yellow", (blue.left + blue.right) / 2, (blue.bottom + blue.top) / 2});
  return map;
}

TEST(Mentions, ARoomToldByWhatItHoldsIsThatRoomNow) {
  const WorldMap map = with_basket();
  std::vector<BlockState> blocks;
  for (const BlockSpec& block : map.blocks) blocks.push_back({block.x, block.y});
  const std::vector<int> rooms = rooms_of_blocks(map, blocks);
  ASSERT_EQ(rooms, (std::vector<int>{0, 2}));
  const LiftedText basket =
      lift(words("take the chair to the room with the basket"), map, Lexicon{}, rooms);
  EXPECT_EQ(joined(basket.tokens), "take the <obj> to the <r1> room");
  EXPECT_EQ(basket.slot_rooms, std::vector<int>{2});
  // The basket told the room: the chair is the only block the command moves.
  ASSERT_EQ(basket.blocks.size(), 1u);
  EXPECT_EQ(basket.blocks[0].shapes, std::vector<std::string>{"chair"});
  for (const char* text :
       {"go to the room where the red chair is", "enter the room that has the chair",
        "go into the room containing the chair"}) {
    const LiftedText lifted = lift(words(text), map, Lexicon{}, rooms);
    EXPECT_EQ(lifted.slot_rooms, std::vector<int>{0}) << text;
    EXPECT_TRUE(lifted.blocks.empty()) << text;
  }
  // Where the chair is now, not where the map started it.
  blocks[0] = blocks[1];
  const LiftedText moved =
      lift(words("go to the room with the chair"), map, Lexicon{}, rooms_of_blocks(map, blocks));
  EXPECT_EQ(moved.slot_rooms, std::vector<int>{2});
}

TEST(Mentions, ARoomIsNotToldByAnObjectItMayNotHold) {
  const WorldMap map = with_basket();
  const std::vector<int> rooms = {0, 2};
  // "with" after a room that is already named, or not "the room", says what to bring along.
  for (const char* text :
       {"enter the next room with the chair", "go to the red room with the chair"}) {
    const LiftedText lifted = lift(words(text), map, Lexicon{}, rooms);
    EXPECT_EQ(lifted.blocks.size(), 1u) << text;
  }
  // Objects in two rooms tell no room; nor does an unknown state.
  EXPECT_TRUE(
      lift(words("go to the room with the object"), map, Lexicon{}, rooms).slot_rooms.empty());
  EXPECT_TRUE(lift(words("go to the room with the basket"), map, Lexicon{}).slot_rooms.empty());
}

}  // namespace
}  // namespace strata::lifted
