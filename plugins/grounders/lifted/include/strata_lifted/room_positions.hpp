#pragma once
// Rooms told by where they are on the map: "the top right room", "the room on the left", "the
// middle room". The grammar's rooms are named by colour; a user who does not know the colours
// says where the room is. Read in every layout at grounding (the corpus has two commands that
// tell a room so); training lifts without it.

#include <string>
#include <vector>

#include "strata/world.hpp"

namespace strata::lifted {

/// Whether `word` says a place on the map: top, upper, north, left, west, middle, ...
bool is_position_word(const std::string& word);

/// The rooms at the place `words` say (position words; "far", "very" are skipped): one, or
/// several when the place fits several ("the top room" of a row of three), or none when the
/// words contradict each other ("top bottom") or say no place. Top is north, the larger y;
/// left is west, the smaller x.
std::vector<int> rooms_at_position(const std::vector<std::string>& words, const WorldMap& map);

}  // namespace strata::lifted
