#include "turtlebot_body/odometry.hpp"

#include <cmath>

namespace strata::turtlebot {

double wrap_angle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

WheelOdometry::WheelOdometry(double wheel_radius_m, double wheel_separation_m,
                             double relative_noise, std::uint64_t seed)
    : wheel_radius_m_(wheel_radius_m),
      wheel_separation_m_(wheel_separation_m),
      relative_noise_(relative_noise),
      generator_(seed) {}

void WheelOdometry::reset(const BodyPose& pose, double left_wheel_rad, double right_wheel_rad) {
  pose_ = pose;
  left_rad_ = left_wheel_rad;
  right_rad_ = right_wheel_rad;
  linear_velocity_mps_ = 0.0;
  angular_velocity_radps_ = 0.0;
}

void WheelOdometry::update(double left_wheel_rad, double right_wheel_rad, double dt_s) {
  double left_m = (left_wheel_rad - left_rad_) * wheel_radius_m_;
  double right_m = (right_wheel_rad - right_rad_) * wheel_radius_m_;
  left_rad_ = left_wheel_rad;
  right_rad_ = right_wheel_rad;
  if (relative_noise_ > 0.0) {
    left_m *= 1.0 + relative_noise_ * unit_normal_(generator_);
    right_m *= 1.0 + relative_noise_ * unit_normal_(generator_);
  }
  const double distance_m = 0.5 * (left_m + right_m);
  const double turn_rad = (right_m - left_m) / wheel_separation_m_;
  // Midpoint integration: exact for arcs to second order at 240 Hz.
  const double mid_yaw = pose_.yaw_rad + 0.5 * turn_rad;
  pose_.x_m += distance_m * std::cos(mid_yaw);
  pose_.y_m += distance_m * std::sin(mid_yaw);
  pose_.yaw_rad = wrap_angle(pose_.yaw_rad + turn_rad);
  if (dt_s > 0.0) {
    linear_velocity_mps_ = distance_m / dt_s;
    angular_velocity_radps_ = turn_rad / dt_s;
  }
}

}  // namespace strata::turtlebot
