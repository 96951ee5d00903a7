// Keys, conversions, dynamics and abstraction maps of Cleanup World states.
#include "cleanup_state.hpp"

#include <stdexcept>
#include <string>

namespace strata::cleanup {
namespace {

int bits_for(int count) {
  int bits = 1;
  while ((1 << bits) < count) ++bits;
  return bits;
}

// Cardinal move in `direction` with the spec's push rule; the facing is set by the caller.
void move_with_push(const Geometry& geometry, int direction, GridState* state) {
  const int next = geometry.next(state->agent, direction);
  if (next < 0) return;
  const int block = state->block_at(next);
  if (block < 0) {
    state->agent = next;
    return;
  }
  const int beyond = geometry.next(next, direction);
  if (beyond < 0 || state->block_at(beyond) >= 0) return;  // no chain pushing
  state->blocks[block] = beyond;
  state->agent = next;
}

constexpr int kTurnLeft[kNumDirections] = {3, 2, 0, 1};   // N->W, S->E, E->N, W->S
constexpr int kTurnRight[kNumDirections] = {2, 3, 1, 0};  // N->E, S->W, E->S, W->N

}  // namespace

void init_key_layout(DomainData* data) {
  data->cell_bits = bits_for(data->geometry.num_cells());
  data->region_bits = bits_for(data->geometry.num_regions());
  data->room_bits = bits_for(data->geometry.num_rooms);
  const int blocks = static_cast<int>(data->map.blocks.size());
  const int l0_bits = data->cell_bits * (1 + blocks) + 2;
  if (blocks > kMaxBlocks || l0_bits > 64 || data->region_bits * (1 + blocks) > 64) {
    throw std::invalid_argument(
        "map '" + data->map.name + "' is too large to pack into 64-bit state keys: " +
        std::to_string(data->map.width) + "x" + std::to_string(data->map.height) + " cells and " +
        std::to_string(blocks) + " blocks need " + std::to_string(l0_bits) + " bits");
  }
}

StateKey encode(const DomainData& data, const GridState& state) {
  StateKey key =
      static_cast<StateKey>(state.agent) | (static_cast<StateKey>(state.facing) << data.cell_bits);
  int shift = data.cell_bits + 2;
  for (int b = 0; b < state.num_blocks; ++b) {
    key |= static_cast<StateKey>(state.blocks[b]) << shift;
    shift += data.cell_bits;
  }
  return key;
}

GridState decode_grid(const DomainData& data, StateKey key) {
  const StateKey cell_mask = (StateKey{1} << data.cell_bits) - 1;
  GridState state;
  state.agent = static_cast<int>(key & cell_mask);
  state.facing = static_cast<int>((key >> data.cell_bits) & 3);
  state.num_blocks = static_cast<int>(data.map.blocks.size());
  int shift = data.cell_bits + 2;
  for (int b = 0; b < state.num_blocks; ++b) {
    state.blocks[b] = static_cast<int>((key >> shift) & cell_mask);
    shift += data.cell_bits;
  }
  return state;
}

GridState grid_state_of(const DomainData& data, const WorldState& state) {
  const Geometry& geometry = data.geometry;
  if (state.blocks.size() != data.map.blocks.size()) {
    throw std::invalid_argument("world state has " + std::to_string(state.blocks.size()) +
                                " blocks; map '" + data.map.name + "' has " +
                                std::to_string(data.map.blocks.size()));
  }
  const auto cell_of = [&](int x, int y, const std::string& what) {
    if (geometry.is_wall(x, y)) {
      throw std::invalid_argument(what + " at (" + std::to_string(x) + "," + std::to_string(y) +
                                  ") is in a wall or outside the " +
                                  std::to_string(geometry.width) + "x" +
                                  std::to_string(geometry.height) + " grid");
    }
    return geometry.cell(x, y);
  };
  GridState grid;
  grid.agent = cell_of(state.agent.x, state.agent.y, data.map.agent.name);
  grid.facing = static_cast<int>(state.agent.facing) & 3;
  grid.num_blocks = static_cast<int>(state.blocks.size());
  for (int b = 0; b < grid.num_blocks; ++b) {
    grid.blocks[b] = cell_of(state.blocks[b].x, state.blocks[b].y, data.map.blocks[b].name);
  }
  return grid;
}

WorldState world_state_of(const DomainData& data, const GridState& state) {
  const Geometry& geometry = data.geometry;
  WorldState world;
  world.agent = AgentState{geometry.x_of(state.agent), geometry.y_of(state.agent),
                           static_cast<Facing>(state.facing)};
  world.blocks.reserve(state.num_blocks);
  for (int b = 0; b < state.num_blocks; ++b) {
    world.blocks.push_back(
        BlockState{geometry.x_of(state.blocks[b]), geometry.y_of(state.blocks[b])});
  }
  return world;
}

void apply_primitive(const Geometry& geometry, PrimitiveAction action, GridState* state) {
  switch (action) {
    case PrimitiveAction::kNorth:
    case PrimitiveAction::kSouth:
    case PrimitiveAction::kEast:
    case PrimitiveAction::kWest: {
      const int direction = static_cast<int>(action);
      state->facing = direction;  // set even when the move is blocked (spec §2)
      move_with_push(geometry, direction, state);
      return;
    }
    case PrimitiveAction::kPull: {
      const int front = geometry.next(state->agent, state->facing);
      const int block = front < 0 ? -1 : state->block_at(front);
      if (block < 0) return;
      state->blocks[block] = state->agent;
      state->agent = front;
      state->facing = opposite_direction(state->facing);
      return;
    }
    case PrimitiveAction::kForward: move_with_push(geometry, state->facing, state); return;
    case PrimitiveAction::kBackward: {
      const int behind = geometry.next(state->agent, opposite_direction(state->facing));
      if (behind >= 0 && state->block_at(behind) < 0) state->agent = behind;
      return;
    }
    case PrimitiveAction::kTurnLeft: state->facing = kTurnLeft[state->facing]; return;
    case PrimitiveAction::kTurnRight: state->facing = kTurnRight[state->facing]; return;
  }
}

AbstractState abstract_l1(const Geometry& geometry, const GridState& state) {
  AbstractState abstract;
  abstract.agent = geometry.region[state.agent];
  abstract.num_blocks = state.num_blocks;
  for (int b = 0; b < state.num_blocks; ++b) abstract.blocks[b] = geometry.region[state.blocks[b]];
  return abstract;
}

AbstractState abstract_l2(const Geometry& geometry, const GridState& state) {
  AbstractState abstract;
  const int agent_region = geometry.region[state.agent];
  int faced_room = -1;
  const int front = geometry.next(state.agent, state.facing);
  if (front >= 0 && geometry.region_is_room(geometry.region[front])) {
    faced_room = geometry.region[front];
  }
  abstract.agent = room_for_region(geometry, agent_region, faced_room);
  abstract.num_blocks = state.num_blocks;
  for (int b = 0; b < state.num_blocks; ++b) {
    abstract.blocks[b] =
        room_for_region(geometry, geometry.region[state.blocks[b]], abstract.agent);
  }
  return abstract;
}

}  // namespace strata::cleanup
