// Goal resolution and evaluation for the Cleanup World.
#include "cleanup_goal.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace strata::cleanup {
namespace {

std::string known_regions(const WorldMap& map, bool rooms_only) {
  std::string names;
  for (const RoomSpec& room : map.rooms) names += (names.empty() ? "" : ", ") + room.name;
  if (!rooms_only) {
    for (const DoorSpec& door : map.doors) names += ", " + door.name;
  }
  return names;
}

int distance_to_rect(int x, int y, const Rect& rect) {
  const int dx = std::max({rect.left - x, 0, x - rect.right});
  const int dy = std::max({rect.bottom - y, 0, y - rect.top});
  return dx + dy;
}

}  // namespace

ResolvedGoal resolve_goal(const DomainData& data, const Goal& goal) {
  const WorldMap& map = data.map;
  const Geometry& geometry = data.geometry;
  if (goal.atoms.empty())
    throw std::invalid_argument("goal '" + to_string(goal) + "' has no atoms");
  ResolvedGoal resolved;
  resolved.level = goal.level;
  for (const GoalAtom& atom : goal.atoms) {
    ResolvedAtom out;
    out.predicate = atom.predicate;
    if (atom.predicate == Predicate::kGoDirection) {
      if (goal.level != Level::kL0) {
        throw std::invalid_argument("go* goals are L0 goals, not " + to_string(goal.level));
      }
      if (!atom.target_cell) {
        throw std::invalid_argument("goal '" + to_string(goal) +
                                    "' has no target cell: bind it to a start state first");
      }
      const auto [x, y] = *atom.target_cell;
      if (!geometry.in_grid(x, y)) {
        throw std::invalid_argument("go* target cell (" + std::to_string(x) + "," +
                                    std::to_string(y) + ") is outside the grid");
      }
      out.target_cell = geometry.cell(x, y);
      out.direction = static_cast<int>(atom.direction);
      resolved.atoms.push_back(out);
      continue;
    }
    const bool agent_atom =
        atom.predicate == Predicate::kAgentInRoom || atom.predicate == Predicate::kAgentInRegion;
    if (agent_atom) {
      if (atom.object != map.agent.name) {
        throw std::invalid_argument("goal object '" + atom.object +
                                    "' is not the agent (the world's agent is '" + map.agent.name +
                                    "')");
      }
    } else {
      for (std::size_t b = 0; b < map.blocks.size(); ++b) {
        if (map.blocks[b].name == atom.object) out.object = static_cast<int>(b);
      }
      if (out.object < 0) {
        std::string blocks;
        for (const BlockSpec& block : map.blocks)
          blocks += (blocks.empty() ? "" : ", ") + block.name;
        throw std::invalid_argument("goal object '" + atom.object + "' is not a block of world '" +
                                    map.name + "' (blocks: " + (blocks.empty() ? "none" : blocks) +
                                    ")");
      }
    }
    // Rooms are allowed everywhere; doors only as L1 regions.
    const bool doors_allowed =
        goal.level == Level::kL1 && (atom.predicate == Predicate::kAgentInRegion ||
                                     atom.predicate == Predicate::kBlockInRegion);
    for (int r = 0; r < geometry.num_rooms; ++r) {
      if (map.rooms[r].name == atom.region) {
        out.region_id = r;
        const Rect& room = map.rooms[r].bounds;
        out.target_rect = Rect{room.top - 1, room.left + 1, room.bottom + 1, room.right - 1};
      }
    }
    for (int d = 0; d < geometry.num_doors && out.region_id < 0; ++d) {
      if (map.doors[d].name == atom.region) {
        if (!doors_allowed) {
          throw std::invalid_argument("'" + atom.region + "' is a door; " +
                                      to_string(atom.predicate) + " at " + to_string(goal.level) +
                                      " needs a room (" + known_regions(map, true) + ")");
        }
        out.region_id = geometry.num_rooms + d;
        out.target_rect = map.doors[d].bounds;
      }
    }
    if (out.region_id < 0) {
      throw std::invalid_argument("'" + atom.region + "' is not a " +
                                  (doors_allowed ? "room or door" : "room") + " of world '" +
                                  map.name + "' (it has " + known_regions(map, !doors_allowed) +
                                  "); lifted names like roomIsBlue must be bound first");
    }
    resolved.atoms.push_back(out);
  }
  return resolved;
}

bool holds_on_grid(const Geometry& geometry, const ResolvedGoal& goal, const GridState& state) {
  for (const ResolvedAtom& atom : goal.atoms) {
    if (atom.predicate == Predicate::kGoDirection) {
      if (state.agent != atom.target_cell || state.facing != atom.direction) return false;
      continue;
    }
    const int cell = atom.object < 0 ? state.agent : state.blocks[atom.object];
    if (geometry.region[cell] != atom.region_id) return false;
  }
  return true;
}

bool holds_on_abstract(const ResolvedGoal& goal, const AbstractState& state) {
  for (const ResolvedAtom& atom : goal.atoms) {
    const int region = atom.object < 0 ? state.agent : state.blocks[atom.object];
    if (region != atom.region_id) return false;
  }
  return true;
}

int steps_lower_bound(const Geometry& geometry, const ResolvedGoal& goal, const GridState& state) {
  int steps = 0;
  const int ax = geometry.x_of(state.agent);
  const int ay = geometry.y_of(state.agent);
  for (const ResolvedAtom& atom : goal.atoms) {
    int atom_steps = 0;
    if (atom.predicate == Predicate::kGoDirection) {
      const int tx = geometry.x_of(atom.target_cell);
      const int ty = geometry.y_of(atom.target_cell);
      atom_steps = std::abs(ax - tx) + std::abs(ay - ty);
      if (atom_steps == 0 && state.facing != atom.direction) atom_steps = 1;
    } else if (atom.object < 0) {
      atom_steps = geometry.region[state.agent] == atom.region_id
                       ? 0
                       : std::max(1, distance_to_rect(ax, ay, atom.target_rect));
    } else {
      const int block = state.blocks[atom.object];
      if (geometry.region[block] != atom.region_id) {
        const int bx = geometry.x_of(block);
        const int by = geometry.y_of(block);
        const int to_block = std::abs(ax - bx) + std::abs(ay - by);
        atom_steps =
            std::max(0, to_block - 1) + std::max(1, distance_to_rect(bx, by, atom.target_rect));
      }
    }
    steps = std::max(steps, atom_steps);
  }
  return steps;
}

}  // namespace strata::cleanup
