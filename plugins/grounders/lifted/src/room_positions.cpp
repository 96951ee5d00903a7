// Rooms told by where they are on the map (see room_positions.hpp).
#include "strata_lifted/room_positions.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace strata::lifted {
namespace {

// What one word says: up (+1) or down (-1), right (+1) or left (-1), or the middle.
struct Place {
  int vertical = 0;
  int horizontal = 0;
  bool middle = false;
};

const std::unordered_map<std::string, Place>& place_words() {
  static const std::unordered_map<std::string, Place> words = {
      {"top", {1, 0}},          {"upper", {1, 0}},        {"uppermost", {1, 0}},
      {"topmost", {1, 0}},      {"north", {1, 0}},        {"northern", {1, 0}},
      {"bottom", {-1, 0}},      {"lower", {-1, 0}},       {"lowest", {-1, 0}},
      {"bottommost", {-1, 0}},  {"south", {-1, 0}},       {"southern", {-1, 0}},
      {"left", {0, -1}},        {"leftmost", {0, -1}},    {"west", {0, -1}},
      {"western", {0, -1}},     {"right", {0, 1}},        {"rightmost", {0, 1}},
      {"east", {0, 1}},         {"eastern", {0, 1}},      {"northeast", {1, 1}},
      {"northwest", {1, -1}},   {"southeast", {-1, 1}},   {"southwest", {-1, -1}},
      {"middle", {0, 0, true}}, {"centre", {0, 0, true}}, {"center", {0, 0, true}},
      {"central", {0, 0, true}}};
  return words;
}

double centre_x(const RoomSpec& room) {
  return 0.5 * (room.bounds.left + room.bounds.right);
}
double centre_y(const RoomSpec& room) {
  return 0.5 * (room.bounds.top + room.bounds.bottom);
}

// Keeps the rooms whose centre on one axis is the largest (sign +1) or smallest (-1).
void keep_extreme(std::vector<int>* rooms, const WorldMap& map, bool vertical, int sign) {
  const auto coordinate = [&](int r) {
    return sign * (vertical ? centre_y(map.rooms[r]) : centre_x(map.rooms[r]));
  };
  double best = coordinate(rooms->front());
  for (const int r : *rooms) best = std::max(best, coordinate(r));
  rooms->erase(std::remove_if(rooms->begin(), rooms->end(),
                              [&](int r) { return coordinate(r) < best - 0.5; }),
               rooms->end());
}

// Keeps the rooms strictly between the others on one axis, nearest their midpoint.
void keep_middle(std::vector<int>* rooms, const WorldMap& map, bool vertical) {
  const auto coordinate = [&](int r) {
    return vertical ? centre_y(map.rooms[r]) : centre_x(map.rooms[r]);
  };
  double low = coordinate(rooms->front()), high = low;
  for (const int r : *rooms) {
    low = std::min(low, coordinate(r));
    high = std::max(high, coordinate(r));
  }
  const double mid = 0.5 * (low + high);
  double nearest = high - low;
  for (const int r : *rooms) nearest = std::min(nearest, std::abs(coordinate(r) - mid));
  rooms->erase(std::remove_if(rooms->begin(), rooms->end(),
                              [&](int r) {
                                const double c = coordinate(r);
                                return std::abs(c - mid) > nearest + 0.5 || c <= low + 0.5 ||
                                       c >= high - 0.5;
                              }),
               rooms->end());
}

}  // namespace

bool is_position_word(const std::string& word) {
  return place_words().count(word) != 0;
}

std::vector<int> rooms_at_position(const std::vector<std::string>& words, const WorldMap& map) {
  Place said;
  for (const std::string& word : words) {
    if (word == "far" || word == "very") continue;
    const auto found = place_words().find(word);
    if (found == place_words().end()) return {};
    const Place& place = found->second;
    if ((place.vertical != 0 && said.vertical == -place.vertical) ||
        (place.horizontal != 0 && said.horizontal == -place.horizontal))
      return {};  // "top bottom": not a place
    if (place.vertical != 0) said.vertical = place.vertical;
    if (place.horizontal != 0) said.horizontal = place.horizontal;
    said.middle = said.middle || place.middle;
  }
  if (map.rooms.empty() || (said.vertical == 0 && said.horizontal == 0 && !said.middle)) return {};
  std::vector<int> rooms(map.rooms.size());
  for (std::size_t r = 0; r < rooms.size(); ++r) rooms[r] = static_cast<int>(r);
  if (said.vertical != 0) keep_extreme(&rooms, map, true, said.vertical);
  if (said.horizontal != 0) keep_extreme(&rooms, map, false, said.horizontal);
  if (said.middle && !rooms.empty()) {
    if (said.vertical != 0 && said.horizontal != 0) return {};  // "the top left middle"
    bool vertical = said.horizontal != 0;                       // the axis not said
    if (said.vertical == 0 && said.horizontal == 0) {
      // Neither said: the middle along the axis the rooms spread on.
      double low_x = 1e9, high_x = -1e9, low_y = 1e9, high_y = -1e9;
      for (const int r : rooms) {
        low_x = std::min(low_x, centre_x(map.rooms[r]));
        high_x = std::max(high_x, centre_x(map.rooms[r]));
        low_y = std::min(low_y, centre_y(map.rooms[r]));
        high_y = std::max(high_y, centre_y(map.rooms[r]));
      }
      vertical = high_y - low_y > high_x - low_x;
    }
    keep_middle(&rooms, map, vertical);
  }
  return rooms;
}

}  // namespace strata::lifted
