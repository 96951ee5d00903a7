#pragma once
/// @file
/// The closed-loop go-to-pose controller behind every primitive: drive to a point (forwards or
/// backwards, whichever faces it), then turn in place to a heading, under the robot's speed and
/// acceleration limits, from a pose estimate.

#include "strata/body.hpp"
#include "turtlebot_body/controller_config.hpp"

namespace strata::turtlebot {

struct Twist {
  double linear_mps = 0.0;
  double angular_radps = 0.0;
};

struct WheelRates {
  double left_radps = 0.0;
  double right_radps = 0.0;
};

/// Differential-drive kinematics, with the faster wheel capped at `max_wheel_rate_radps`
/// (both scaled together so the path's curvature is kept).
WheelRates wheel_rates_of(const Twist& twist, double wheel_radius_m, double wheel_separation_m,
                          double max_wheel_rate_radps);

class GoToPoseController {
 public:
  explicit GoToPoseController(const ControllerConfig& config);

  /// Starts a motion to `target` (position and final heading), from the current command.
  void start(const BodyPose& target);
  /// One control step from the estimate and the measured (odometry) velocities; returns the
  /// twist to command, already limited in speed and acceleration.
  Twist update(const BodyPose& estimate, double linear_mps, double angular_radps, double dt_s);
  /// The target is reached within the tolerances and the robot has settled.
  bool done() const { return phase_ == Phase::kDone; }
  const BodyPose& target() const { return target_; }
  /// Stops (zero command) without resetting the acceleration limiter.
  void stop();

 private:
  enum class Phase { kDrive, kAlign, kDone };
  Twist drive(const BodyPose& estimate, double distance_m);
  Twist align(const BodyPose& estimate, double linear_mps, double angular_radps, double distance_m);
  Twist limit(const Twist& wanted, double dt_s);

  ControllerConfig config_;
  BodyPose target_;
  Phase phase_ = Phase::kDone;
  int drive_attempts_ = 0;
  Twist command_;
};

}  // namespace strata::turtlebot
