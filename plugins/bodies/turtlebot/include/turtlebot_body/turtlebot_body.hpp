#pragma once
/// @file
/// The "turtlebot" body plugin: a URDF robot in Bullet, driven by closed-loop primitives
/// (forward / backward one cell, turn left / right 90 degrees) from wheel odometry.

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/velocity_commands.hpp"
#include "turtlebot_body/controller_config.hpp"
#include "turtlebot_body/diff_drive_controller.hpp"
#include "turtlebot_body/drive_geometry.hpp"
#include "turtlebot_body/odometry.hpp"
#include "turtlebot_body/physics_world.hpp"
#include "turtlebot_body/robot_description.hpp"
#include "turtlebot_body/top_down_renderer.hpp"
#include "turtlebot_body/turtlebot_body_params.hpp"

namespace strata::turtlebot {

// A mobile base driven by velocity: a bridge may forward its commanded velocities (cmd_vel).
class TurtlebotBody final : public Body, public CommandsBaseVelocity {
 public:
  TurtlebotBody();
  ~TurtlebotBody() override;

  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  ActionSet action_set() const override { return ActionSet::kDifferentialDrive; }
  void reset(const WorldMap& map, const WorldState& start) override;
  BodyStepResult execute(PrimitiveAction action) override;
  WorldState observe() const override { return observed_; }
  BodyPose pose() const override;
  std::vector<BodyPose> trajectory() const override { return trajectory_; }
  std::map<std::string, double> telemetry() const override;
  void set_observer(std::function<void(const BodySample&)> observer) override;
  bool start_recording(const std::filesystem::path& video_file, std::string* error) override;
  void stop_recording() override;

  /// The pose the controller believes (wheel odometry).
  BodyPose estimated_pose() const;
  const RobotDescription& robot_description() const { return description_; }
  const DriveGeometry& drive_geometry() const { return geometry_; }
  const ControllerConfig& controller_config() const { return controller_config_; }

 private:
  void require_reset() const;
  /// Runs the controller to `target`; returns the failure, kNone on success.
  Failure run_to(const BodyPose& target, int pushed_block, const std::string& primitive);
  /// One physics step under `command`, with odometry, sampling, recording and pacing.
  void advance(const Twist& command);
  /// A contact that ends the primitive (collision, jam), or kNone.
  Failure contact_failure(int pushed_block);
  void settle(int pushed_block);
  /// After a failed motion: drive back to the start cell's centre.
  void recover(const BodyPose& start_centre);
  void sample_outputs();
  void write_final_picture();

  // Configuration.
  RobotDescription description_;
  ControllerConfig controller_config_;
  DriveGeometry geometry_;
  PhysicsWorldOptions physics_options_;
  TurtlebotBodyParams params_;
  std::mt19937_64 start_generator_;

  // World state.
  std::optional<WorldMap> map_;
  std::unique_ptr<PhysicsWorld> physics_;
  std::unique_ptr<WheelOdometry> odometry_;
  std::unique_ptr<GoToPoseController> controller_;
  std::unique_ptr<TopDownRenderer> renderer_;
  WorldState observed_;
  Twist command_;
  double jammed_for_s_ = 0.0;

  // Outputs.
  std::vector<BodyPose> trajectory_;
  std::function<void(const BodySample&)> observer_;
  double next_sample_s_ = 0.0;
  VideoRecorder video_;
  std::optional<std::filesystem::path> picture_file_;
  double next_frame_s_ = 0.0;
  std::chrono::steady_clock::time_point pace_wall_start_;
  double pace_sim_start_s_ = 0.0;

  // Telemetry since reset.
  double wall_s_ = 0.0;
  double cpu_s_ = 0.0;
  int primitives_ = 0;
  int primitive_failures_ = 0;
  int primitives_within_tolerance_ = 0;
  double end_position_error_sum_m_ = 0.0;
  double end_position_error_max_m_ = 0.0;
  double end_heading_error_max_rad_ = 0.0;
  double absolute_error_max_m_ = 0.0;
  long long physics_steps_ = 0;
};

}  // namespace strata::turtlebot
