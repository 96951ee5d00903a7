#pragma once
/// @file
/// The grid body: executes cardinal primitives with the exact L0 dynamics of the Cleanup World.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata_grid_body/grid_body_params.hpp"

namespace strata::grid_body {

/// A cell-exact simulated robot. With `slip` > 0, each move is replaced, with that probability,
/// by a uniformly chosen other cardinal move (seeded by `seed`, re-seeded on reset), so that
/// planners must replan; pull never slips.
class GridBody : public Body {
 public:
  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  ActionSet action_set() const override { return ActionSet::kCardinal; }
  void reset(const WorldMap& map, const WorldState& start) override;
  BodyStepResult execute(PrimitiveAction action) override;
  WorldState observe() const override;
  BodyPose pose() const override;
  std::vector<BodyPose> trajectory() const override { return trajectory_; }
  std::map<std::string, double> telemetry() const override;
  void set_observer(std::function<void(const BodySample&)> observer) override;

 private:
  /// Uniform in [0, 1) from a splitmix64 stream: reproducible on every platform.
  double next_uniform();
  BodyPose pose_of(const WorldState& state) const;

  GridBodyParams params_;
  std::uint64_t rng_state_ = 0;
  std::unique_ptr<CleanupHierarchy> hierarchy_;
  WorldState state_;
  std::vector<BodyPose> trajectory_;
  std::int64_t steps_ = 0;
  std::int64_t slips_ = 0;
  std::function<void(const BodySample&)> observer_;
};

}  // namespace strata::grid_body
