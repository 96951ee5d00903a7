// The grid body plugin (see grid_body.hpp).
#include "strata_grid_body/grid_body.hpp"

#include <cmath>
#include <stdexcept>

namespace strata::grid_body {
namespace {

bool is_cardinal_move(PrimitiveAction action) {
  return action == PrimitiveAction::kNorth || action == PrimitiveAction::kSouth ||
         action == PrimitiveAction::kEast || action == PrimitiveAction::kWest;
}

double yaw_of(Facing facing) {
  switch (facing) {
    case Facing::kEast: return 0.0;
    case Facing::kNorth: return M_PI / 2.0;
    case Facing::kWest: return M_PI;
    case Facing::kSouth: return -M_PI / 2.0;
  }
  return 0.0;
}

}  // namespace

ParameterSchema GridBody::parameter_schema() {
  return GridBodyParams::schema();
}

void GridBody::configure(const PluginContext& context, const ParameterValues& parameters) {
  params_ = GridBodyParams::from(parameters);
  if (!(params_.slip >= 0.0 && params_.slip < 1.0)) {
    throw std::invalid_argument("grid body: slip " + std::to_string(params_.slip) +
                                " is not in [0, 1)");
  }
  if (context.map != nullptr) reset(*context.map, initial_state(*context.map));
}

void GridBody::reset(const WorldMap& map, const WorldState& start) {
  auto hierarchy = std::make_unique<CleanupHierarchy>(map, ActionSet::kCardinal);
  // Placeability: the dynamics reject walls, wrong block counts and off-grid cells.
  hierarchy->step(start, PrimitiveAction::kPull);
  for (std::size_t i = 0; i < start.blocks.size(); ++i) {
    const BlockState& block = start.blocks[i];
    if (block.x == start.agent.x && block.y == start.agent.y) {
      throw std::invalid_argument("grid body: " + map.blocks[i].name + " is on the agent's cell");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (start.blocks[j] == block) {
        throw std::invalid_argument("grid body: " + map.blocks[i].name + " and " +
                                    map.blocks[j].name + " share cell (" + std::to_string(block.x) +
                                    "," + std::to_string(block.y) + ")");
      }
    }
  }
  hierarchy_ = std::move(hierarchy);
  state_ = start;
  rng_state_ = static_cast<std::uint64_t>(params_.seed);
  steps_ = 0;
  slips_ = 0;
  trajectory_.assign(1, pose_of(state_));
}

double GridBody::next_uniform() {
  rng_state_ += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = rng_state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

BodyStepResult GridBody::execute(PrimitiveAction action) {
  BodyStepResult result;
  if (hierarchy_ == nullptr) {
    result.failure = {FailureKind::kInternal, "grid body: execute before reset (no world placed)"};
    return result;
  }
  if (!is_cardinal_move(action) && action != PrimitiveAction::kPull) {
    result.failure = {FailureKind::kBadInput,
                      "grid body: '" + to_string(action) +
                          "' is not a cardinal primitive (north, south, east, west, pull)"};
    result.observed = state_;
    return result;
  }
  PrimitiveAction executed = action;
  if (params_.slip > 0.0 && is_cardinal_move(action) && next_uniform() < params_.slip) {
    // One of the three other moves, uniformly.
    const int pick = static_cast<int>(next_uniform() * 3.0);
    int other = 0;
    int seen = 0;
    for (int candidate = 0; candidate < 4; ++candidate) {
      if (candidate == static_cast<int>(action)) continue;
      if (seen++ == pick) other = candidate;
    }
    executed = static_cast<PrimitiveAction>(other);
    ++slips_;
  }
  const WorldState before = state_;
  state_ = hierarchy_->step(state_, executed);
  ++steps_;
  // A move the dynamics refuse (a wall, or a block that cannot be pushed) leaves the state as it
  // was: the body is stuck. A slipped move that is blocked is just slip.
  if (executed == action && is_cardinal_move(action) && state_ == before) {
    result.failure = {FailureKind::kBodyStuck, "grid body: " + to_string(action) + " from (" +
                                                   std::to_string(before.agent.x) + "," +
                                                   std::to_string(before.agent.y) + ") is blocked"};
  }
  const BodyPose pose = pose_of(state_);
  append_trajectory_pose(trajectory_, pose);
  if (observer_) {
    BodySample sample;
    sample.sim_time_s = static_cast<double>(steps_);
    sample.pose = pose;
    observer_(sample);
  }
  result.observed = state_;
  return result;
}

WorldState GridBody::observe() const {
  return state_;
}

BodyPose GridBody::pose_of(const WorldState& state) const {
  const double cell = hierarchy_ ? hierarchy_->map().cell_size_m : 1.0;
  return BodyPose{(state.agent.x + 0.5) * cell, (state.agent.y + 0.5) * cell,
                  yaw_of(state.agent.facing)};
}

BodyPose GridBody::pose() const {
  return pose_of(state_);
}

std::map<std::string, double> GridBody::telemetry() const {
  return {{"slips", static_cast<double>(slips_)}, {"steps", static_cast<double>(steps_)}};
}

void GridBody::set_observer(std::function<void(const BodySample&)> observer) {
  observer_ = std::move(observer);
}

}  // namespace strata::grid_body

STRATA_PLUGIN(
    strata::grid_body::GridBody, kBody, "grid", "1.0.0",
    "exact discrete Cleanup World dynamics (cardinal moves, push, pull), optional seeded slip")
