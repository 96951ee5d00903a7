#pragma once
/// @file
/// Body plugins: execute primitive actions and report the observed discrete state.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "strata/action.hpp"
#include "strata/export.hpp"
#include "strata/failure.hpp"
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
  BodyPose pose;                        ///< ground truth
  double linear_velocity_mps = 0.0;     ///< commanded
  double angular_velocity_radps = 0.0;  ///< commanded
};

/// A body keeps the latest poses of its trajectory, not all of them: a session that runs
/// commands for days (stdin, `strata serve`) must not grow with their number. Once it holds
/// 2 * kMaxTrajectoryPoses poses, the oldest kMaxTrajectoryPoses are dropped.
inline constexpr std::size_t kMaxTrajectoryPoses = 50000;

/// Appends `pose` to a body's trajectory, keeping it within 2 * kMaxTrajectoryPoses.
inline void append_trajectory_pose(std::vector<BodyPose>& trajectory, const BodyPose& pose) {
  if (trajectory.size() >= 2 * kMaxTrajectoryPoses) {
    trajectory.erase(trajectory.begin(),
                     trajectory.begin() + static_cast<std::ptrdiff_t>(kMaxTrajectoryPoses));
  }
  trajectory.push_back(pose);
}

/// What one primitive did. A failed primitive says why as a kind the executor (and a DDS client)
/// can branch on: kBodyStuck (blocked, jammed, drifted off the cell), kPrimitiveTimeout,
/// kCollision, kBadInput (a primitive this body does not execute) or kInternal.
struct BodyStepResult {
  Failure failure;      ///< kNone on success; else the kind and e.g. "block0 jammed at (3,4)"
  WorldState observed;  ///< the discrete state after the primitive
  bool ok() const { return !failure; }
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
  /// Poses since reset (the latest, see kMaxTrajectoryPoses), densely sampled where the body
  /// is continuous.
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
