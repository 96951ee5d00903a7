// The Cleanup World's immutable domain data, its unpacked states and their 64-bit keys, and
// the exact L0 dynamics. Private to strata_domain.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cleanup_geometry.hpp"
#include "strata/action.hpp"
#include "strata/domain/cleanup_map_check.hpp"
#include "strata/mdp.hpp"
#include "strata/world.hpp"

namespace strata::cleanup {

/// Everything a level MDP needs; shared (read-only) by the hierarchy and its MDPs so an MDP
/// stays valid even if it outlives the hierarchy.
struct DomainData {
  WorldMap map;
  ActionSet action_set = ActionSet::kCardinal;
  Geometry geometry;
  int cell_bits = 1;    ///< L0: bits per cell index
  int region_bits = 1;  ///< L1: bits per region id
  int room_bits = 1;    ///< L2: bits per room index
  /// The body's primitives, in action-index order of the L0 MDP.
  std::vector<PrimitiveAction> primitives;
  /// discount^(d-1) for every step bound d the map allows, so L0 heuristics never call pow.
  std::vector<double> discount_powers;
};

/// An unpacked L0 state: cells are Geometry cell indices, facing is a direction index.
struct GridState {
  int agent = 0;
  int facing = 0;
  int num_blocks = 0;
  std::array<int, kMaxBlocks> blocks{};
  int block_at(int cell) const {
    for (int b = 0; b < num_blocks; ++b) {
      if (blocks[b] == cell) return b;
    }
    return -1;
  }
};

/// An unpacked L1 state (region ids) or L2 state (room indices).
struct AbstractState {
  int agent = 0;
  int num_blocks = 0;
  std::array<int, kMaxBlocks> blocks{};
};

void init_key_layout(DomainData* data);

StateKey encode(const DomainData& data, const GridState& state);
GridState decode_grid(const DomainData& data, StateKey key);

/// Throws std::invalid_argument when the state does not fit the map (block count, cells).
GridState grid_state_of(const DomainData& data, const WorldState& state);
WorldState world_state_of(const DomainData& data, const GridState& state);

/// The exact L0 dynamics of any primitive (cardinal moves with push, pull, forward with push,
/// backward, turns), in place.
void apply_primitive(const Geometry& geometry, PrimitiveAction action, GridState* state);

/// L1 abstraction: each object's region.
AbstractState abstract_l1(const Geometry& geometry, const GridState& state);
/// L2 abstraction: each object's room. The agent in a door counts as in the connected room it
/// faces (else the first connected room); a block in a door counts as in the agent's room when
/// that room is connected to the door (else the first connected room).
AbstractState abstract_l2(const Geometry& geometry, const GridState& state);

}  // namespace strata::cleanup
