#pragma once
/// @file
/// Body plugins: execute primitive actions and report the observed discrete state.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "strata/action.hpp"
#include "strata/export.hpp"
#include "strata/plugin.hpp"
#include "strata/world.hpp"

namespace strata {

/// A continuous pose in the world frame (metres, radians; x east, y north, yaw from east).
struct BodyPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// What a body reports while it moves (for bridges and recorders).
struct BodySample {
  double sim_time_s = 0.0;
  BodyPose pose;                       ///< ground truth
  double linear_velocity_mps = 0.0;    ///< commanded
  double angular_velocity_radps = 0.0; ///< commanded
};

struct BodyStepResult {
  bool ok = true;
  std::string failure;   ///< when !ok: e.g. "block jammed at (3,4)"
  WorldState observed;   ///< the discrete state after the primitive
};

class STRATA_EXPORT Body : public Plugin {
 public:
  ~Body() override;
  /// The primitives this body executes; the L0 MDP is built from them.
  virtual ActionSet action_set() const = 0;
  /// Places the world and the robot. Throws if the state is not placeable.
  virtual void reset(const WorldMap& map, const WorldState& start) = 0;
  /// Executes one primitive to completion (or failure) and observes.
  virtual BodyStepResult execute(PrimitiveAction action) = 0;
  virtual WorldState observe() const = 0;
  /// Ground-truth continuous pose (the grid body reports the cell centre).
  virtual BodyPose pose() const = 0;
  /// Poses since reset, densely sampled where the body is continuous.
  virtual std::vector<BodyPose> trajectory() const = 0;
  /// Extra figures for --json, e.g. {"sim_s": 12.5}.
  virtual std::map<std::string, double> telemetry() const;
  /// Called while the body moves (at the body's own rate). Empty function = none.
  virtual void set_observer(std::function<void(const BodySample&)> observer);
  /// Records a top-down video of what follows, until stop_recording. Returns false (with
  /// `error` set) when the body cannot record.
  virtual bool start_recording(const std::filesystem::path& video_file, std::string* error);
  virtual void stop_recording();
};

}  // namespace strata
