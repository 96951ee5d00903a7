// Rooms told by where they are on the map, in a 3x2 grid of rooms and a row of four, and lifted
// to their slots.
#include "strata_lifted/room_positions.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "strata/text.hpp"
#include "strata_lifted/mentions.hpp"
#include "text_helpers.hpp"

namespace strata::lifted {
namespace {

using testing::joined;
using testing::words;

// Rooms of 5x5 cells: `columns` x `rows`, named "c<column>r<row>" with row 0 at the bottom.
WorldMap grid_of_rooms(int columns, int rows) {
  WorldMap map;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      RoomSpec room;
      room.name = "c" + std::to_string(column) + "r" + std::to_string(row);
      room.colour = "colour" + std::to_string(map.rooms.size());
      room.bounds = Rect{5 * row + 5, 5 * column, 5 * row, 5 * column + 5};
      map.rooms.push_back(room);
    }
  }
  return map;
}

std::string room_called(const std::string& place, const WorldMap& map) {
  const std::vector<int> rooms = rooms_at_position(words(place), map);
  return rooms.size() != 1 ? "none" : map.rooms[static_cast<std::size_t>(rooms.front())].name;
}

TEST(RoomPositions, ThePlaceSaidPicksOneRoomOrNone) {
  const WorldMap two_rows = grid_of_rooms(3, 2);
  EXPECT_EQ(room_called("top right", two_rows), "c2r1");
  EXPECT_EQ(room_called("north east", two_rows), "c2r1");
  EXPECT_EQ(room_called("southwest", two_rows), "c0r0");
  EXPECT_EQ(room_called("bottom middle", two_rows), "c1r0");
  EXPECT_EQ(room_called("far left upper", two_rows), "c0r1");
  // Several rooms fit, or the words contradict each other or say no place.
  EXPECT_EQ(room_called("top", two_rows), "none");
  EXPECT_EQ(room_called("middle", two_rows), "none");
  EXPECT_EQ(room_called("top bottom", two_rows), "none");
  EXPECT_EQ(room_called("far", two_rows), "none");
  const WorldMap row_of_four = grid_of_rooms(4, 1);
  EXPECT_EQ(room_called("left", row_of_four), "c0r0");
  EXPECT_EQ(room_called("rightmost", row_of_four), "c3r0");
  EXPECT_EQ(room_called("middle", row_of_four), "none");  // two rooms are in the middle
  EXPECT_EQ(room_called("middle", grid_of_rooms(3, 1)), "c1r0");
}

TEST(RoomPositions, LiftedAsTheRoomsSlotOnlyWhenAsked) {
  const WorldMap map = grid_of_rooms(3, 2);
  const Lexicon lexicon;
  EXPECT_EQ(joined(lift(words("go to the top right room"), map, lexicon, {}, true).tokens),
            "go to the <r1> room");
  const LiftedText after = lift(words("take the chair to the room in the bottom left corner now"),
                                map, lexicon, {}, true);
  EXPECT_EQ(joined(after.tokens), "take the chair to the <r1> room now");
  ASSERT_EQ(after.slot_rooms.size(), 1u);
  EXPECT_EQ(map.rooms[static_cast<std::size_t>(after.slot_rooms[0])].name, "c0r0");
  // A place that fits several rooms stays words; so does every place when not asked.
  EXPECT_EQ(joined(lift(words("go to the top room"), map, lexicon, {}, true).tokens),
            "go to the top room");
  EXPECT_EQ(joined(lift(words("go to the top right room"), map, lexicon).tokens),
            "go to the top right room");
}

}  // namespace
}  // namespace strata::lifted
