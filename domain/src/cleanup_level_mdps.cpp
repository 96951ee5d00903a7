// L0, L1 and L2 MDPs of the Cleanup World. Outcomes are deterministic; the hot paths
// (applicable_actions, outcomes, is_terminal, upper_bound) decode keys onto the stack and do
// not allocate beyond the caller's vectors.
#include "cleanup_level_mdps.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace strata::cleanup {
namespace {

class GridMdp final : public CleanupLevelMdp {
 public:
  using CleanupLevelMdp::CleanupLevelMdp;

  /// Makes every state whose L1 abstraction is not `regions` (and the goal fails) terminal.
  void end_outside(const AbstractState& regions) {
    bounded_ = true;
    start_regions_ = regions;
  }

  int num_actions() const override { return static_cast<int>(data_->primitives.size()); }

  void applicable_actions(StateKey key, std::vector<int>* out) const override {
    out->clear();
    const GridState state = decode_grid(*data_, key);
    const std::vector<PrimitiveAction>& primitives = data_->primitives;
    for (int a = 0; a < static_cast<int>(primitives.size()); ++a) {
      if (primitives[a] == PrimitiveAction::kPull) {
        // Pull does something only with a block directly in front.
        const int front = data_->geometry.next(state.agent, state.facing);
        if (front < 0 || state.block_at(front) < 0) continue;
      }
      out->push_back(a);
    }
  }

  void outcomes(StateKey key, int action, std::vector<Outcome>* out) const override {
    out->clear();
    GridState state = decode_grid(*data_, key);
    apply_primitive(data_->geometry, data_->primitives.at(action), &state);
    const StateKey next = encode(*data_, state);
    const double reward = holds_on_grid(data_->geometry, resolved_, state) ? 1.0 : 0.0;
    out->push_back(Outcome{next, 1.0, reward});
  }

  bool is_terminal(StateKey key) const override {
    const GridState state = decode_grid(*data_, key);
    return holds_on_grid(data_->geometry, resolved_, state) || left_start_region(state);
  }

  double upper_bound(StateKey key) const override {
    const GridState state = decode_grid(*data_, key);
    if (holds_on_grid(data_->geometry, resolved_, state) || left_start_region(state)) return 0.0;
    if (heuristic_ == Heuristic::kNone) return 1.0;
    const int steps = steps_lower_bound(data_->geometry, resolved_, state);
    const std::vector<double>& powers = data_->discount_powers;
    if (steps < static_cast<int>(powers.size())) return powers[steps];
    return std::pow(kDiscount, steps - 1);
  }

  StateKey key_of(const WorldState& state) const override {
    return encode(*data_, grid_state_of(*data_, state));
  }
  WorldState world_state_of(StateKey key) const override {
    return cleanup::world_state_of(*data_, decode_grid(*data_, key));
  }
  PrimitiveAction primitive_of(int action) const override { return data_->primitives.at(action); }
  std::string action_name(int action) const override {
    return to_string(data_->primitives.at(action));
  }
  std::string state_name(StateKey key) const override {
    return to_string(cleanup::world_state_of(*data_, decode_grid(*data_, key)));
  }

 private:
  // On every new state's hot path: compares regions without building the L1 state.
  bool left_start_region(const GridState& state) const {
    if (!bounded_) return false;
    const auto& region = data_->geometry.region;
    if (region[state.agent] != start_regions_.agent) return true;
    for (int b = 0; b < state.num_blocks; ++b) {
      if (region[state.blocks[b]] != start_regions_.blocks[b]) return true;
    }
    return false;
  }

  bool bounded_ = false;
  AbstractState start_regions_;
};

class AbstractMdp final : public CleanupLevelMdp {
 public:
  using CleanupLevelMdp::CleanupLevelMdp;

  /// Keys hold the agent and the `tracked` blocks (ascending indices); the other blocks stay
  /// where `start` (the initial state) has them and take no action, so the state count does not
  /// grow with them.
  void track(std::vector<int> tracked, const AbstractState& start) {
    tracked_ = std::move(tracked);
    fixed_ = start;
    start_ = pack(start);
  }

  int bits() const { return level_ == Level::kL1 ? data_->region_bits : data_->room_bits; }

  StateKey pack(const AbstractState& state) const {
    StateKey key = static_cast<StateKey>(state.agent);
    int shift = bits();
    for (const int b : tracked_) {
      key |= static_cast<StateKey>(state.blocks[b]) << shift;
      shift += bits();
    }
    return key;
  }

  AbstractState unpack(StateKey key) const {
    const StateKey mask = (StateKey{1} << bits()) - 1;
    AbstractState state = fixed_;
    state.agent = static_cast<int>(key & mask);
    int shift = bits();
    for (const int b : tracked_) {
      state.blocks[b] = static_cast<int>((key >> shift) & mask);
      shift += bits();
    }
    return state;
  }

  int num_actions() const override { return num_abstract_actions(*data_, level_); }

  void applicable_actions(StateKey key, std::vector<int>* out) const override {
    out->clear();
    const AbstractState state = unpack(key);
    const Geometry& g = data_->geometry;
    const int rooms = g.num_rooms;
    const int doors = g.num_doors;
    const int num_blocks = state.num_blocks;
    if (level_ == Level::kL2) {
      for (const int r : g.rooms_next_to_room[state.agent]) out->push_back(r);
      for (const int b : tracked_) {
        if (state.blocks[b] != state.agent) continue;  // the agent must be with the block
        for (const int r : g.rooms_next_to_room[state.blocks[b]])
          out->push_back(rooms + b * rooms + r);
      }
      return;
    }
    if (g.region_is_room(state.agent)) {
      for (const int d : g.doors_of_room[state.agent]) out->push_back(d);
    } else {
      for (const int r : g.rooms_of_door[state.agent - rooms]) out->push_back(doors + r);
    }
    const int block_base = doors + rooms;
    for (const int b : tracked_) {
      const int block_region = state.blocks[b];
      if (g.region_is_room(block_region)) {
        if (state.agent != block_region) continue;
        for (const int d : g.doors_of_room[block_region])
          out->push_back(block_base + b * doors + d);
      } else {
        const int door = block_region - rooms;
        bool agent_ok = state.agent == block_region;
        for (const int r : g.rooms_of_door[door]) agent_ok = agent_ok || state.agent == r;
        if (!agent_ok) continue;
        for (const int r : g.rooms_of_door[door]) {
          out->push_back(block_base + num_blocks * doors + b * rooms + r);
        }
      }
    }
  }

  void outcomes(StateKey key, int action, std::vector<Outcome>* out) const override {
    out->clear();
    AbstractState state = unpack(key);
    const AbstractAction decoded = decode_abstract_action(*data_, level_, action);
    const int rooms = data_->geometry.num_rooms;
    // Region ids at L1 put doors after rooms; at L2 targets are rooms.
    switch (decoded.kind) {
      case AbstractAction::Kind::kAgentToDoor: state.agent = rooms + decoded.target; break;
      case AbstractAction::Kind::kAgentToRoom: state.agent = decoded.target; break;
      case AbstractAction::Kind::kBlockToDoor:
        // The agent stays in the room the block came from.
        state.blocks[decoded.block] = rooms + decoded.target;
        break;
      case AbstractAction::Kind::kBlockToRoom:
        if (level_ == Level::kL1) {
          state.agent = state.blocks[decoded.block];  // the door the block came from
        } else {
          state.agent = decoded.target;
        }
        state.blocks[decoded.block] = decoded.target;
        break;
    }
    const double reward = holds_on_abstract(resolved_, state) ? 1.0 : 0.0;
    out->push_back(Outcome{pack(state), 1.0, reward});
  }

  bool is_terminal(StateKey key) const override {
    return holds_on_abstract(resolved_, unpack(key));
  }

  double upper_bound(StateKey key) const override { return is_terminal(key) ? 0.0 : 1.0; }

  StateKey key_of(const WorldState& world) const override {
    const GridState grid = grid_state_of(*data_, world);
    return pack(level_ == Level::kL1 ? abstract_l1(data_->geometry, grid)
                                     : abstract_l2(data_->geometry, grid));
  }
  WorldState world_state_of(StateKey) const override {
    throw std::logic_error("world_state_of: an " + to_string(level_) +
                           " state stands for many world states (L0 only)");
  }
  PrimitiveAction primitive_of(int action) const override {
    throw std::logic_error("primitive_of(" + std::to_string(action) + "): " + to_string(level_) +
                           " actions are abstract (L0 only)");
  }
  std::string action_name(int action) const override {
    return abstract_action_name(*data_, decode_abstract_action(*data_, level_, action));
  }
  std::string state_name(StateKey key) const override {
    const AbstractState state = unpack(key);
    const WorldMap& map = data_->map;
    const auto region_name = [&](int id) -> std::string {
      if (level_ == Level::kL2 || data_->geometry.region_is_room(id)) return map.rooms.at(id).name;
      return map.doors.at(id - data_->geometry.num_rooms).name;
    };
    std::string text = map.agent.name + " in " + region_name(state.agent);
    for (const int b : tracked_) {
      text += "; " + map.blocks[b].name + " in " + region_name(state.blocks[b]);
    }
    return text;
  }

 private:
  std::vector<int> tracked_;
  AbstractState fixed_;
};

// The blocks an abstract MDP for `goal` tracks: those the goal names and, at L1, any block
// standing in a door (it is in the way there and may have to be moved). Other blocks stay in
// their rooms as far as the level can tell; the L0 subtasks still respect them cell by cell.
std::vector<int> tracked_blocks(const Geometry& geometry, Level level, const ResolvedGoal& goal,
                                const GridState& grid) {
  std::vector<int> tracked;
  for (int b = 0; b < grid.num_blocks; ++b) {
    bool named = false;
    for (const ResolvedAtom& atom : goal.atoms) named = named || atom.object == b;
    const bool in_door =
        level == Level::kL1 && !geometry.region_is_room(geometry.region[grid.blocks[b]]);
    if (named || in_door) tracked.push_back(b);
  }
  return tracked;
}

}  // namespace

void init_level_tables(DomainData* data) {
  data->primitives = primitive_actions(data->action_set);
  // An agent->block->region bound stays below 3 * (w + h) steps on any map.
  const int longest = 3 * (data->geometry.width + data->geometry.height) + 2;
  data->discount_powers.resize(longest + 1);
  for (int d = 0; d <= longest; ++d)
    data->discount_powers[d] = std::pow(kDiscount, std::max(0, d - 1));
}

int num_abstract_actions(const DomainData& data, Level level) {
  const int rooms = data.geometry.num_rooms;
  const int doors = data.geometry.num_doors;
  const int blocks = static_cast<int>(data.map.blocks.size());
  if (level == Level::kL2) return rooms + blocks * rooms;
  return doors + rooms + blocks * (doors + rooms);
}

AbstractAction decode_abstract_action(const DomainData& data, Level level, int action) {
  const int rooms = data.geometry.num_rooms;
  const int doors = data.geometry.num_doors;
  const int blocks = static_cast<int>(data.map.blocks.size());
  if (action < 0 || action >= num_abstract_actions(data, level)) {
    throw std::out_of_range("action index " + std::to_string(action) + " is not an " +
                            to_string(level) + " action (0.." +
                            std::to_string(num_abstract_actions(data, level) - 1) + ")");
  }
  if (level == Level::kL2) {
    if (action < rooms) return AbstractAction{AbstractAction::Kind::kAgentToRoom, -1, action};
    const int rest = action - rooms;
    return AbstractAction{AbstractAction::Kind::kBlockToRoom, rest / rooms, rest % rooms};
  }
  if (action < doors) return AbstractAction{AbstractAction::Kind::kAgentToDoor, -1, action};
  if (action < doors + rooms)
    return AbstractAction{AbstractAction::Kind::kAgentToRoom, -1, action - doors};
  int rest = action - doors - rooms;
  if (rest < blocks * doors) {
    return AbstractAction{AbstractAction::Kind::kBlockToDoor, rest / doors, rest % doors};
  }
  rest -= blocks * doors;
  return AbstractAction{AbstractAction::Kind::kBlockToRoom, rest / rooms, rest % rooms};
}

std::string abstract_action_name(const DomainData& data, const AbstractAction& action) {
  const WorldMap& map = data.map;
  switch (action.kind) {
    case AbstractAction::Kind::kAgentToDoor:
      return "agentToDoor(" + map.doors[action.target].name + ")";
    case AbstractAction::Kind::kAgentToRoom:
      return "agentToRoom(" + map.rooms[action.target].name + ")";
    case AbstractAction::Kind::kBlockToDoor:
      return "blockToDoor(" + map.blocks[action.block].name + ", " + map.doors[action.target].name +
             ")";
    case AbstractAction::Kind::kBlockToRoom:
      return "blockToRoom(" + map.blocks[action.block].name + ", " + map.rooms[action.target].name +
             ")";
  }
  return "?";
}

CleanupLevelMdp::CleanupLevelMdp(std::shared_ptr<const DomainData> data, Level level, Goal goal,
                                 ResolvedGoal resolved, StateKey start, Heuristic heuristic)
    : data_(std::move(data)),
      level_(level),
      goal_(std::move(goal)),
      resolved_(std::move(resolved)),
      start_(start),
      heuristic_(heuristic) {}

std::unique_ptr<LevelMdp> make_level_mdp(std::shared_ptr<const DomainData> data, Level level,
                                         const Goal& goal, const WorldState& start,
                                         Heuristic heuristic, Termination termination) {
  if (static_cast<int>(goal.level) < static_cast<int>(level)) {
    throw std::invalid_argument("make_mdp: goal '" + to_string(goal) + "' is at " +
                                to_string(goal.level) + ", below the MDP's level " +
                                to_string(level));
  }
  ResolvedGoal resolved = resolve_goal(*data, goal);
  const GridState grid = grid_state_of(*data, start);
  if (level == Level::kL0) {
    const StateKey key = encode(*data, grid);
    auto mdp = std::make_unique<GridMdp>(data, level, goal, std::move(resolved), key, heuristic);
    if (termination == Termination::kGoalOrLeftStartRegion) {
      mdp->end_outside(abstract_l1(data->geometry, grid));
    }
    return mdp;
  }
  const AbstractState state =
      level == Level::kL1 ? abstract_l1(data->geometry, grid) : abstract_l2(data->geometry, grid);
  std::vector<int> tracked = tracked_blocks(data->geometry, level, resolved, grid);
  auto mdp = std::make_unique<AbstractMdp>(data, level, goal, std::move(resolved), 0, heuristic);
  mdp->track(std::move(tracked), state);
  return mdp;
}

}  // namespace strata::cleanup
