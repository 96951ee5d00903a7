// Generated building worlds (see strata/runtime/building_world.hpp).
#include "strata/runtime/building_world.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace strata {
namespace {

constexpr int kStride = kBuildingRoomCells + 1;  // a room's free cells and one wall

void check_range(const std::string& what, int value, int minimum, int maximum) {
  if (value < minimum || value > maximum) {
    throw std::invalid_argument(what + " must be in [" + std::to_string(minimum) + ", " +
                                std::to_string(maximum) + "], got " + std::to_string(value));
  }
}

// Distinct colour words: the palette, then the palette again with a number.
std::string palette_colour(int room) {
  static const std::vector<std::string> palette = {
      "red",  "green", "blue",  "yellow", "orange", "purple", "pink",   "brown",
      "grey", "white", "black", "cyan",   "violet", "gold",   "silver", "olive"};
  const int round = room / static_cast<int>(palette.size());
  const std::string& word = palette[room % palette.size()];
  return round == 0 ? word : word + std::to_string(round + 1);
}

std::string rect(int top, int left, int bottom, int right) {
  return "top: " + std::to_string(top) + ", left: " + std::to_string(left) +
         ", bottom: " + std::to_string(bottom) + ", right: " + std::to_string(right);
}

}  // namespace

int building_block_room(const BuildingOptions& options, int block) {
  const int rooms = options.rows * options.cols;
  return block < rooms ? block : 0;
}

std::string building_world_yaml(const BuildingOptions& options) {
  check_range("rows", options.rows, 1, 20);
  check_range("cols", options.cols, 1, 20);
  check_range("blocks", options.blocks, 0, 3);
  if (options.rows * options.cols == 1 && options.blocks > 1) {
    throw std::invalid_argument("a one-room building holds at most one block, got " +
                                std::to_string(options.blocks));
  }
  const int width = options.cols * kStride + 1;
  const int height = options.rows * kStride + 1;
  std::ostringstream out;
  out << "# A generated building: " << options.rows << " x " << options.cols << " rooms of "
      << kBuildingRoomCells << " x " << kBuildingRoomCells
      << " cells, one door in the middle of every shared wall\n"
      << "# (strata world building " << options.rows << " " << options.cols << " --blocks "
      << options.blocks << ").\n"
      << "name: building_" << options.rows << "x" << options.cols << "\n"
      << "grid: {width: " << width << ", height: " << height << ", cell_size_m: 0.3048}\n"
      << "rooms:\n";
  for (int row = 0; row < options.rows; ++row) {
    for (int col = 0; col < options.cols; ++col) {
      const int room = row * options.cols + col;
      out << "  - {name: room" << room << ", colour: " << palette_colour(room) << ", "
          << rect((row + 1) * kStride, col * kStride, row * kStride, (col + 1) * kStride) << "}\n";
    }
  }
  const int doors = options.rows * (options.cols - 1) + (options.rows - 1) * options.cols;
  out << "doors:" << (doors == 0 ? " []" : "") << "\n";
  int door = 0;
  const int middle = kBuildingRoomCells / 2;
  for (int row = 0; row < options.rows; ++row) {
    for (int col = 0; col < options.cols; ++col) {
      if (col + 1 < options.cols) {  // east wall
        const int x = (col + 1) * kStride;
        const int y = row * kStride + middle;
        out << "  - {name: door" << door++ << ", " << rect(y, x, y, x) << "}\n";
      }
      if (row + 1 < options.rows) {  // north wall
        const int x = col * kStride + middle;
        const int y = (row + 1) * kStride;
        out << "  - {name: door" << door++ << ", " << rect(y, x, y, x) << "}\n";
      }
    }
  }

  const char* shapes[] = {"chair", "basket", "lamp"};
  out << "blocks:" << (options.blocks == 0 ? " []" : "") << "\n";
  for (int b = 0; b < options.blocks; ++b) {
    // In the middle of its room, one cell off the centre line so it can be pushed both ways.
    const int room = building_block_room(options, b);
    const int x = (room % options.cols) * kStride + middle + (room == 0 ? b : 0);
    const int y = (room / options.cols) * kStride + middle + 1;
    out << "  - {name: block" << b << ", shape: " << shapes[b] << ", colour: " << palette_colour(b)
        << ", x: " << x << ", y: " << y << "}\n";
  }
  out << "agent: {name: agent0, x: 1, y: 1, facing: north}\n"
      << "planners:\n"
      << "  amdp: {plugin: amdp, heuristic: manhattan}\n"
      << "  nh:   {plugin: amdp, heuristic: none}\n"
      << "  base: {plugin: brtdp}\n"
      << "bodies:\n"
      << "  grid: {plugin: grid}\n"
      << "defaults: {planner: amdp, body: grid}\n"
      << "run: {max_steps: " << 2 * width * height << ", max_replans: 20}\n";
  return out.str();
}

}  // namespace strata
