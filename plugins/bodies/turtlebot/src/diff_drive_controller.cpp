#include "turtlebot_body/diff_drive_controller.hpp"

#include <algorithm>
#include <cmath>

#include "turtlebot_body/odometry.hpp"

namespace strata::turtlebot {

namespace {

double clamp_magnitude(double value, double limit) {
  return std::clamp(value, -limit, limit);
}

// Beyond this distance the controller steers towards the point; closer, the bearing is too
// noisy to steer by, so it only closes the remaining distance along its heading.
constexpr double kSteeringRadiusInTolerances = 3.0;
// Re-drives allowed when turning in place pushed the robot off its point.
constexpr int kMaxDriveAttempts = 3;
constexpr double kRedriveInTolerances = 0.5;
// The controller aims for a quarter of the tolerances, leaving the rest for what the wheels
// slip and the settling adds.
constexpr double kAimInTolerances = 0.25;
// Near the point the robot drives only when aimed at it this well.
constexpr double kCloseAimRad = 0.15;

}  // namespace

WheelRates wheel_rates_of(const Twist& twist, double wheel_radius_m, double wheel_separation_m,
                          double max_wheel_rate_radps) {
  WheelRates rates;
  rates.left_radps =
      (twist.linear_mps - 0.5 * twist.angular_radps * wheel_separation_m) / wheel_radius_m;
  rates.right_radps =
      (twist.linear_mps + 0.5 * twist.angular_radps * wheel_separation_m) / wheel_radius_m;
  const double fastest = std::max(std::abs(rates.left_radps), std::abs(rates.right_radps));
  if (fastest > max_wheel_rate_radps) {
    const double scale = max_wheel_rate_radps / fastest;
    rates.left_radps *= scale;
    rates.right_radps *= scale;
  }
  return rates;
}

GoToPoseController::GoToPoseController(const ControllerConfig& config) : config_(config) {}

void GoToPoseController::start(const BodyPose& target) {
  target_ = target;
  phase_ = Phase::kDrive;
  drive_attempts_ = 0;
}

void GoToPoseController::stop() {
  phase_ = Phase::kDone;
  command_ = Twist{};
}

Twist GoToPoseController::update(const BodyPose& estimate, double linear_mps, double angular_radps,
                                 double dt_s) {
  const double distance_m = std::hypot(target_.x_m - estimate.x_m, target_.y_m - estimate.y_m);
  Twist wanted;
  if (phase_ == Phase::kDrive) {
    if (distance_m < kAimInTolerances * config_.position_tolerance_m) {
      phase_ = Phase::kAlign;
    } else {
      wanted = drive(estimate, distance_m);
    }
  }
  if (phase_ == Phase::kAlign) wanted = align(estimate, linear_mps, angular_radps, distance_m);
  if (phase_ == Phase::kDone) wanted = Twist{};
  command_ = limit(wanted, dt_s);
  return command_;
}

Twist GoToPoseController::drive(const BodyPose& estimate, double distance_m) {
  const double bearing = std::atan2(target_.y_m - estimate.y_m, target_.x_m - estimate.x_m);
  double bearing_error = wrap_angle(bearing - estimate.yaw_rad);
  double direction = 1.0;
  if (std::abs(bearing_error) > 0.5 * M_PI) {  // the point is behind: reverse to it
    direction = -1.0;
    bearing_error = wrap_angle(bearing_error + M_PI);
  }
  // Signed distance along the heading; overshooting the point ends the drive.
  const double along_m = direction * (std::cos(estimate.yaw_rad) * (target_.x_m - estimate.x_m) +
                                      std::sin(estimate.yaw_rad) * (target_.y_m - estimate.y_m));
  const double steering_radius_m = kSteeringRadiusInTolerances * config_.position_tolerance_m;
  // Turn towards the point at a rate that can still stop in time (no overshoot).
  const double turn_rate = std::copysign(
      std::min({config_.max_angular_velocity_radps,
                config_.bearing_gain_per_s * std::abs(bearing_error),
                std::sqrt(config_.max_angular_acceleration_radps2 * std::abs(bearing_error))}),
      bearing_error);
  // Stop in time: v <= sqrt(2 a d), with half the acceleration limit kept as a margin.
  const double braking_speed =
      std::sqrt(config_.max_linear_acceleration_mps2 * std::max(along_m, 0.0));
  double speed = std::min(
      {config_.max_linear_velocity_mps, config_.linear_gain_per_s * along_m, braking_speed});
  speed = std::max(speed, 0.0);
  Twist wanted;
  if (distance_m < steering_radius_m) {
    // Close: drive straight along the heading, so the bearing's jumps near the point do not
    // make the robot circle; turn to aim only if it would pass the point too far to the side.
    const double lateral_m = distance_m * std::sin(std::abs(bearing_error));
    const double aim_m = kAimInTolerances * config_.position_tolerance_m;
    if (lateral_m > aim_m && std::abs(bearing_error) > kCloseAimRad) {
      speed = 0.0;
      wanted.angular_radps = turn_rate;
    } else if (along_m < aim_m) {
      phase_ = Phase::kAlign;
      return Twist{};
    }
  } else {
    if (std::abs(bearing_error) > config_.max_drive_bearing_rad)
      speed = 0.0;  // face it first
    else
      speed *= std::cos(bearing_error);
    wanted.angular_radps = turn_rate;
  }
  wanted.linear_mps = direction * speed;
  return wanted;
}

Twist GoToPoseController::align(const BodyPose& estimate, double linear_mps, double angular_radps,
                                double distance_m) {
  if (distance_m > kRedriveInTolerances * config_.position_tolerance_m &&
      drive_attempts_ < kMaxDriveAttempts) {
    ++drive_attempts_;
    phase_ = Phase::kDrive;
    return drive(estimate, distance_m);
  }
  const double heading_error = wrap_angle(target_.yaw_rad - estimate.yaw_rad);
  const bool settled = std::abs(linear_mps) < config_.settled_linear_mps &&
                       std::abs(angular_radps) < config_.settled_angular_radps;
  if (std::abs(heading_error) < kAimInTolerances * config_.heading_tolerance_rad && settled) {
    phase_ = Phase::kDone;
    return Twist{};
  }
  const double braking_rate =
      std::sqrt(config_.max_angular_acceleration_radps2 * std::abs(heading_error));
  const double rate =
      std::min({config_.max_angular_velocity_radps,
                config_.heading_gain_per_s * std::abs(heading_error), braking_rate});
  Twist wanted;
  wanted.angular_radps = std::copysign(rate, heading_error);
  return wanted;
}

Twist GoToPoseController::limit(const Twist& wanted, double dt_s) {
  Twist limited;
  limited.linear_mps =
      command_.linear_mps + clamp_magnitude(wanted.linear_mps - command_.linear_mps,
                                            config_.max_linear_acceleration_mps2 * dt_s);
  limited.angular_radps =
      command_.angular_radps + clamp_magnitude(wanted.angular_radps - command_.angular_radps,
                                               config_.max_angular_acceleration_radps2 * dt_s);
  limited.linear_mps = clamp_magnitude(limited.linear_mps, config_.max_linear_velocity_mps);
  limited.angular_radps =
      clamp_magnitude(limited.angular_radps, config_.max_angular_velocity_radps);
  return limited;
}

}  // namespace strata::turtlebot
