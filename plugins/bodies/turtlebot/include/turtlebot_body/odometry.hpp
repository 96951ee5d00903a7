#pragma once
/// @file
/// Wheel odometry: dead reckoning from the wheel encoders, optionally with seeded noise.

#include <cstdint>
#include <random>

#include "strata/body.hpp"

namespace strata::turtlebot {

class WheelOdometry {
 public:
  /// `relative_noise` is the standard deviation of each wheel increment as a fraction of it
  /// (0 = exact encoders); the noise is drawn from a generator seeded with `seed`.
  WheelOdometry(double wheel_radius_m, double wheel_separation_m, double relative_noise,
                std::uint64_t seed);

  /// Starts dead reckoning at `pose` with the encoders at these angles.
  void reset(const BodyPose& pose, double left_wheel_rad, double right_wheel_rad);
  /// Integrates the encoder change since the last call, `dt_s` later.
  void update(double left_wheel_rad, double right_wheel_rad, double dt_s);

  const BodyPose& pose() const { return pose_; }
  double linear_velocity_mps() const { return linear_velocity_mps_; }
  double angular_velocity_radps() const { return angular_velocity_radps_; }

 private:
  double wheel_radius_m_;
  double wheel_separation_m_;
  double relative_noise_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  BodyPose pose_;
  double left_rad_ = 0.0;
  double right_rad_ = 0.0;
  double linear_velocity_mps_ = 0.0;
  double angular_velocity_radps_ = 0.0;
};

/// Wraps an angle to (-pi, pi].
double wrap_angle(double angle_rad);

}  // namespace strata::turtlebot
