#include "turtlebot_body/turtlebot_body.hpp"

#include <dlfcn.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "strata/plugin.hpp"
#include "strata/stopwatch.hpp"
#include "turtlebot_body/state_discretiser.hpp"

namespace strata::turtlebot {

namespace {

constexpr double kSampleRateHz = 30.0;
constexpr double kVideoFps = 10.0;
// After a motion, wait this long at most for a pushed block to come to rest.
constexpr double kMaxSettleS = 1.0;
constexpr double kBlockAtRestMps = 0.005;
// A pushed block slower than this while pressed against an obstacle is not moving.
constexpr double kJammedBlockMps = 0.02;

std::filesystem::path plugin_directory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&plugin_directory), &info) == 0 || info.dli_fname == nullptr)
    return {};
  return std::filesystem::path(info.dli_fname).parent_path();
}

// A relative resource path is looked up next to the world file, in the source tree and in the
// installed share folder, in that order.
std::filesystem::path resolve_resource(const std::string& parameter, const std::string& value,
                                       const std::filesystem::path& config_dir) {
  const std::filesystem::path path(value);
  if (path.is_absolute()) {
    if (!std::filesystem::exists(path)) {
      throw std::runtime_error("parameter '" + parameter + "': file '" + value +
                               "' does not exist");
    }
    return path;
  }
  std::vector<std::filesystem::path> roots;
  if (!config_dir.empty()) {
    roots.push_back(config_dir);
    roots.push_back(config_dir.parent_path());
  }
  if (const char* source = std::getenv("STRATA_SOURCE_DIR")) roots.emplace_back(source);
  const std::filesystem::path plugins = plugin_directory();
  if (!plugins.empty())
    roots.push_back(plugins.parent_path().parent_path().parent_path() / "share" / "strata");
  roots.emplace_back(STRATA_TURTLEBOT_SOURCE_DIR);
  std::string tried;
  for (const std::filesystem::path& root : roots) {
    const std::filesystem::path candidate = root / path;
    if (std::filesystem::exists(candidate)) return std::filesystem::weakly_canonical(candidate);
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw std::runtime_error("parameter '" + parameter + "': cannot find '" + value + "' (tried " +
                           tried + ")");
}

// CPU time of this thread: the simulation's cost without what other processes take.

std::string cell_text(const Cell& cell) {
  return "(" + std::to_string(cell.first) + "," + std::to_string(cell.second) + ")";
}

Facing turned(Facing facing, bool left) {
  switch (facing) {
    case Facing::kNorth: return left ? Facing::kWest : Facing::kEast;
    case Facing::kWest: return left ? Facing::kSouth : Facing::kNorth;
    case Facing::kSouth: return left ? Facing::kEast : Facing::kWest;
    case Facing::kEast: return left ? Facing::kNorth : Facing::kSouth;
  }
  return facing;
}

}  // namespace

TurtlebotBody::TurtlebotBody() = default;

TurtlebotBody::~TurtlebotBody() {
  stop_recording();
}

ParameterSchema TurtlebotBody::parameter_schema() {
  return TurtlebotBodyParams::schema();
}

void TurtlebotBody::configure(const PluginContext& context, const ParameterValues& parameters) {
  params_ = TurtlebotBodyParams::from(parameters);
  const std::filesystem::path urdf = resolve_resource("urdf", params_.urdf, context.config_dir);
  std::filesystem::path controller;
  if (params_.controller.empty()) {
    controller = urdf.parent_path() / (urdf.stem().string() + "_controller.yaml");
    if (!std::filesystem::exists(controller)) {
      throw std::runtime_error("parameter 'controller' is empty and '" + controller.string() +
                               "' (the default beside the URDF) does not exist");
    }
  } else {
    controller = resolve_resource("controller", params_.controller, context.config_dir);
  }
  description_ = load_robot_description(urdf);
  controller_config_ = load_controller_config(controller);
  geometry_ = derive_drive_geometry(description_, controller_config_.left_wheel_joint,
                                    controller_config_.right_wheel_joint);
  const auto check_matches = [&](const char* key, double configured, double from_urdf) {
    if (std::abs(configured - from_urdf) > 1e-3) {
      std::ostringstream text;
      text << controller.string() << ": drive." << key << " is " << configured << " but the URDF '"
           << urdf.string() << "' gives " << from_urdf;
      throw std::runtime_error(text.str());
    }
  };
  check_matches("wheel_radius_m", controller_config_.wheel_radius_m, geometry_.wheel_radius_m);
  check_matches("wheel_separation_m", controller_config_.wheel_separation_m,
                geometry_.wheel_separation_m);

  start_generator_.seed(static_cast<std::uint64_t>(params_.seed) ^ 0x5eed5eedULL);
  physics_options_.physics_hz = params_.physics_hz;
  physics_options_.floor_friction = controller_config_.floor_friction;
  physics_options_.block_mass_kg = params_.block_mass_kg;
  physics_options_.block_friction = params_.block_friction;
}

void TurtlebotBody::require_reset() const {
  if (!physics_) throw std::logic_error("turtlebot body: reset() must be called before use");
}

void TurtlebotBody::reset(const WorldMap& map, const WorldState& start) {
  if (!(map.cell_size_m > 0.0))
    throw std::invalid_argument("turtlebot body: cell_size_m must be positive");
  const double clearance = 0.5 * map.cell_size_m - geometry_.footprint_radius_m;
  if (clearance < 0.005) {
    std::ostringstream text;
    text << "turtlebot body: cells of " << map.cell_size_m << " m are too small for the robot '"
         << description_.name << "' (turning needs a cell of at least "
         << 2.0 * geometry_.footprint_radius_m + 0.01 << " m)";
    throw std::invalid_argument(text.str());
  }
  if (start.blocks.size() != map.blocks.size()) {
    throw std::invalid_argument("turtlebot body: the start state has " +
                                std::to_string(start.blocks.size()) + " blocks but the map has " +
                                std::to_string(map.blocks.size()));
  }
  const std::vector<Cell> walls = PhysicsWorld::wall_cells(map);
  const auto check_cell = [&](const std::string& what, int x, int y) {
    if (x < 0 || y < 0 || x >= map.width || y >= map.height) {
      throw std::invalid_argument("turtlebot body: " + what + " at " + cell_text({x, y}) +
                                  " is off the grid");
    }
    if (std::find(walls.begin(), walls.end(), Cell{x, y}) != walls.end()) {
      throw std::invalid_argument("turtlebot body: " + what + " at " + cell_text({x, y}) +
                                  " is in a wall");
    }
  };
  check_cell("the agent", start.agent.x, start.agent.y);
  WorldMap placed = map;
  for (std::size_t index = 0; index < map.blocks.size(); ++index) {
    check_cell(map.blocks[index].name, start.blocks[index].x, start.blocks[index].y);
    placed.blocks[index].x = start.blocks[index].x;
    placed.blocks[index].y = start.blocks[index].y;
  }
  stop_recording();
  map_ = map;
  PhysicsWorldOptions options = physics_options_;
  options.block_size_m = params_.block_size_fraction * map.cell_size_m;
  physics_ = std::make_unique<PhysicsWorld>(placed, options);
  std::vector<double> friction(description_.bodies.size(), controller_config_.chassis_friction);
  friction[geometry_.left_wheel_body] = controller_config_.wheel_friction;
  friction[geometry_.right_wheel_body] = controller_config_.wheel_friction;
  BodyPose start_pose =
      cell_centre_pose(start.agent.x, start.agent.y, start.agent.facing, map.cell_size_m);
  if (params_.start_position_noise_m > 0.0 || params_.start_heading_noise_rad > 0.0) {
    std::normal_distribution<double> unit(0.0, 1.0);
    start_pose.x_m += params_.start_position_noise_m * unit(start_generator_);
    start_pose.y_m += params_.start_position_noise_m * unit(start_generator_);
    start_pose.yaw_rad += params_.start_heading_noise_rad * unit(start_generator_);
  }
  physics_->add_robot(description_, friction, start_pose);
  physics_->robot().add_velocity_motor(geometry_.left_wheel_body);
  physics_->robot().add_velocity_motor(geometry_.right_wheel_body);
  odometry_ = std::make_unique<WheelOdometry>(geometry_.wheel_radius_m,
                                              geometry_.wheel_separation_m, params_.odometry_noise,
                                              static_cast<std::uint64_t>(params_.seed));
  controller_ = std::make_unique<GoToPoseController>(controller_config_);
  renderer_ =
      std::make_unique<TopDownRenderer>(map, geometry_.footprint_radius_m, options.block_size_m);
  command_ = Twist{};
  trajectory_.clear();
  wall_s_ = 0.0;
  cpu_s_ = 0.0;
  primitives_ = primitive_failures_ = primitives_within_tolerance_ = 0;
  end_position_error_sum_m_ = end_position_error_max_m_ = end_heading_error_max_rad_ = 0.0;
  absolute_error_max_m_ = 0.0;
  physics_steps_ = 0;
  next_sample_s_ = 0.0;
  next_frame_s_ = 0.0;
  // Let the robot settle onto its wheels before the encoders are zeroed.
  for (int step = 0; step < static_cast<int>(0.25 * options.physics_hz); ++step) {
    physics_->robot().set_motor(geometry_.left_wheel_body, 0.0,
                                controller_config_.max_wheel_torque_nm, physics_->dt_s());
    physics_->robot().set_motor(geometry_.right_wheel_body, 0.0,
                                controller_config_.max_wheel_torque_nm, physics_->dt_s());
    physics_->step();
  }
  odometry_->reset(
      physics_->robot_pose(),
      geometry_.left_forward_sign * physics_->robot().joint_position(geometry_.left_wheel_body),
      geometry_.right_forward_sign * physics_->robot().joint_position(geometry_.right_wheel_body));
  observed_ = start;
  sample_outputs();
}

BodyPose TurtlebotBody::pose() const {
  require_reset();
  return physics_->robot_pose();
}

BodyPose TurtlebotBody::estimated_pose() const {
  require_reset();
  return odometry_->pose();
}

void TurtlebotBody::sample_outputs() {
  const double now = physics_->time_s();
  if (now + 1e-9 >= next_sample_s_) {
    next_sample_s_ = now + 1.0 / kSampleRateHz;
    const BodyPose truth = physics_->robot_pose();
    append_trajectory_pose(trajectory_, truth);
    if (observer_) observer_(BodySample{now, truth, command_.linear_mps, command_.angular_radps});
  }
  if (video_.is_open() && now + 1e-9 >= next_frame_s_) {
    next_frame_s_ = now + 1.0 / kVideoFps;
    video_.write(renderer_->render(
        SceneSnapshot{now, physics_->robot_pose(), physics_->block_poses(), nullptr}));
  }
}

void TurtlebotBody::advance(const Twist& command) {
  command_ = command;
  const double max_wheel_rate =
      std::max(controller_config_.max_linear_velocity_mps,
               0.5 * controller_config_.max_angular_velocity_radps * geometry_.wheel_separation_m) /
      geometry_.wheel_radius_m;
  const WheelRates rates = wheel_rates_of(command, geometry_.wheel_radius_m,
                                          geometry_.wheel_separation_m, max_wheel_rate);
  BulletRobot& robot = physics_->robot();
  const double dt = physics_->dt_s();
  robot.set_motor(geometry_.left_wheel_body, geometry_.left_forward_sign * rates.left_radps,
                  controller_config_.max_wheel_torque_nm, dt);
  robot.set_motor(geometry_.right_wheel_body, geometry_.right_forward_sign * rates.right_radps,
                  controller_config_.max_wheel_torque_nm, dt);
  physics_->step();
  ++physics_steps_;
  odometry_->update(geometry_.left_forward_sign * robot.joint_position(geometry_.left_wheel_body),
                    geometry_.right_forward_sign * robot.joint_position(geometry_.right_wheel_body),
                    dt);
  sample_outputs();
  if (params_.realtime) {
    const auto due = pace_wall_start_ +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(physics_->time_s() - pace_sim_start_s_));
    std::this_thread::sleep_until(due);
  }
}

Failure TurtlebotBody::contact_failure(int pushed_block) {
  const ContactSummary contacts = physics_->contacts();
  const auto block_name = [this](int index) { return map_->blocks[index].name; };
  const auto block_cell = [this](int index) {
    const BodyPose pose = physics_->block_poses()[index];
    return Cell{cell_of(pose.x_m, map_->cell_size_m), cell_of(pose.y_m, map_->cell_size_m)};
  };
  if (contacts.robot_wall_cell)
    return {FailureKind::kCollision,
            "collided with the wall at " + cell_text(*contacts.robot_wall_cell)};
  for (std::size_t index = 0; index < contacts.robot_touches_block.size(); ++index) {
    if (contacts.robot_touches_block[index] && static_cast<int>(index) != pushed_block) {
      return {FailureKind::kCollision, "bumped into " + block_name(static_cast<int>(index)) +
                                           " at " + cell_text(block_cell(static_cast<int>(index)))};
    }
  }
  if (pushed_block < 0) return {};
  const std::optional<Cell>& obstacle = contacts.block_pressed_at[pushed_block];
  if (!obstacle) {
    jammed_for_s_ = 0.0;
    return {};
  }
  for (std::size_t other = 0; other < map_->blocks.size(); ++other) {
    if (static_cast<int>(other) != pushed_block &&
        block_cell(static_cast<int>(other)) == *obstacle) {
      return {FailureKind::kBodyStuck, block_name(pushed_block) + " at " +
                                           cell_text(block_cell(pushed_block)) + " ran into " +
                                           block_name(static_cast<int>(other)) +
                                           " (blocks are not pushed in chains)"};
    }
  }
  if (contacts.robot_touches_block[pushed_block] &&
      physics_->block_speed_mps(pushed_block) < kJammedBlockMps) {
    jammed_for_s_ += physics_->dt_s();
  } else {
    jammed_for_s_ = 0.0;
  }
  if (jammed_for_s_ >= controller_config_.jam_time_s) {
    return {FailureKind::kBodyStuck, block_name(pushed_block) + " jammed at " +
                                         cell_text(block_cell(pushed_block)) +
                                         " against the wall at " + cell_text(*obstacle)};
  }
  return {};
}

Failure TurtlebotBody::run_to(const BodyPose& target, int pushed_block,
                              const std::string& primitive) {
  controller_->start(target);
  jammed_for_s_ = 0.0;
  const double deadline_s = physics_->time_s() + params_.primitive_timeout_s;
  const double dt = physics_->dt_s();
  while (!controller_->done()) {
    if (physics_->time_s() >= deadline_s) {
      std::ostringstream text;
      text << primitive << " timed out after " << params_.primitive_timeout_s << " s (simulated)";
      return {FailureKind::kPrimitiveTimeout, text.str()};
    }
    const Twist command = controller_->update(odometry_->pose(), odometry_->linear_velocity_mps(),
                                              odometry_->angular_velocity_radps(), dt);
    advance(command);
    Failure failure = contact_failure(pushed_block);
    if (failure) return failure;
  }
  return {};
}

void TurtlebotBody::recover(const BodyPose& start_centre) {
  // Back to where the primitive started, without contact checks: the robot may still touch
  // what stopped it. A recovery that cannot finish simply ends at its timeout.
  controller_->start(start_centre);
  const double deadline_s = physics_->time_s() + 0.25 * params_.primitive_timeout_s;
  while (!controller_->done() && physics_->time_s() < deadline_s) {
    advance(controller_->update(odometry_->pose(), odometry_->linear_velocity_mps(),
                                odometry_->angular_velocity_radps(), physics_->dt_s()));
  }
  controller_->stop();
  settle(-1);
}

void TurtlebotBody::settle(int pushed_block) {
  const double until_s = physics_->time_s() + kMaxSettleS;
  // Brake within the acceleration limits, then wait for a pushed block to stop sliding.
  Twist command = command_;
  const double dt = physics_->dt_s();
  while (physics_->time_s() < until_s) {
    command.linear_mps -=
        std::clamp(command.linear_mps, -controller_config_.max_linear_acceleration_mps2 * dt,
                   controller_config_.max_linear_acceleration_mps2 * dt);
    command.angular_radps -=
        std::clamp(command.angular_radps, -controller_config_.max_angular_acceleration_radps2 * dt,
                   controller_config_.max_angular_acceleration_radps2 * dt);
    const bool stopped = command.linear_mps == 0.0 && command.angular_radps == 0.0 &&
                         physics_->robot_speed_mps() < controller_config_.settled_linear_mps;
    const bool block_at_rest =
        pushed_block < 0 || physics_->block_speed_mps(pushed_block) < kBlockAtRestMps;
    if (stopped && block_at_rest) break;
    advance(command);
  }
}

BodyStepResult TurtlebotBody::execute(PrimitiveAction action) {
  require_reset();
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  pace_wall_start_ = wall_start;
  pace_sim_start_s_ = physics_->time_s();
  const WorldMap& map = *map_;
  const double cell = map.cell_size_m;
  const AgentState agent = observed_.agent;
  int dx = 0;
  int dy = 0;
  facing_delta(agent.facing, &dx, &dy);

  // The motion as targets: cell centres (and, for a push, a point past one).
  std::vector<BodyPose> targets;
  int pushed_block = -1;
  switch (action) {
    case PrimitiveAction::kTurnLeft:
    case PrimitiveAction::kTurnRight:
      targets.push_back(cell_centre_pose(
          agent.x, agent.y, turned(agent.facing, action == PrimitiveAction::kTurnLeft), cell));
      break;
    case PrimitiveAction::kForward: {
      const BodyPose next = cell_centre_pose(agent.x + dx, agent.y + dy, agent.facing, cell);
      for (std::size_t index = 0; index < observed_.blocks.size(); ++index) {
        if (observed_.blocks[index].x == agent.x + dx &&
            observed_.blocks[index].y == agent.y + dy) {
          pushed_block = static_cast<int>(index);
        }
      }
      if (pushed_block >= 0) {
        // Drive on until the block (touched by the robot's front) is centred on the cell
        // beyond, then back off to this cell's centre, so blocks always end on cell centres.
        const double block_half = 0.5 * params_.block_size_fraction * cell;
        const double past_m = cell - block_half - geometry_.front_extent_m;
        targets.push_back(BodyPose{next.x_m + past_m * dx, next.y_m + past_m * dy, next.yaw_rad});
      }
      targets.push_back(next);
      break;
    }
    case PrimitiveAction::kBackward:
      targets.push_back(cell_centre_pose(agent.x - dx, agent.y - dy, agent.facing, cell));
      break;
    default: {
      BodyStepResult refused;
      refused.failure = {
          FailureKind::kBadInput,
          "the turtlebot body executes forward, backward, turn_left and turn_right, not " +
              to_string(action)};
      refused.observed = observed_;
      return refused;
    }
  }

  const BodyPose truth_at_start = physics_->robot_pose();
  const BodyPose estimate_at_start = odometry_->pose();
  Failure failure;
  for (const BodyPose& target : targets) {
    failure = run_to(target, pushed_block, to_string(action));
    if (failure) break;
  }
  controller_->stop();
  settle(pushed_block);
  if (failure) recover(cell_centre_pose(agent.x, agent.y, agent.facing, cell));

  const Discretisation seen = discretise(physics_->robot_pose(), physics_->block_poses(), map,
                                         controller_config_.cardinal_tolerance_rad);
  observed_ = seen.state;
  ++primitives_;
  BodyStepResult result;
  result.observed = observed_;
  if (!failure && seen.problem.empty()) {
    // What this primitive added to the error: the end error against its target, less the
    // odometry error the robot already carried when it started (drift is reported apart).
    const BodyPose truth = physics_->robot_pose();
    const BodyPose& goal = targets.back();
    const double carried_x = truth_at_start.x_m - estimate_at_start.x_m;
    const double carried_y = truth_at_start.y_m - estimate_at_start.y_m;
    const double carried_yaw = wrap_angle(truth_at_start.yaw_rad - estimate_at_start.yaw_rad);
    const double position_error =
        std::hypot(truth.x_m - goal.x_m - carried_x, truth.y_m - goal.y_m - carried_y);
    const double heading_error = std::abs(wrap_angle(truth.yaw_rad - goal.yaw_rad - carried_yaw));
    const double absolute_error = std::hypot(truth.x_m - goal.x_m, truth.y_m - goal.y_m);
    absolute_error_max_m_ = std::max(absolute_error_max_m_, absolute_error);
    end_position_error_sum_m_ += position_error;
    end_position_error_max_m_ = std::max(end_position_error_max_m_, position_error);
    end_heading_error_max_rad_ = std::max(end_heading_error_max_rad_, heading_error);
    if (position_error <= controller_config_.position_tolerance_m &&
        heading_error <= controller_config_.heading_tolerance_rad) {
      ++primitives_within_tolerance_;
    }
  } else {
    ++primitive_failures_;
    // Off the cell or the heading after the motion: the robot drifted and cannot go on.
    result.failure = failure ? failure : Failure{FailureKind::kBodyStuck, seen.problem};
  }
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  cpu_s_ += thread_cpu_seconds() - cpu_start;
  return result;
}

std::map<std::string, double> TurtlebotBody::telemetry() const {
  std::map<std::string, double> figures;
  if (!physics_) return figures;
  const BodyPose truth = physics_->robot_pose();
  const BodyPose estimate = odometry_->pose();
  const int succeeded = primitives_ - primitive_failures_;
  figures["sim_s"] = physics_->time_s();
  figures["wall_s"] = wall_s_;
  figures["real_time_factor"] = wall_s_ > 0.0 ? physics_->time_s() / wall_s_ : 0.0;
  figures["cpu_s"] = cpu_s_;
  figures["physics_steps"] = static_cast<double>(physics_steps_);
  figures["primitives"] = primitives_;
  figures["primitive_failures"] = primitive_failures_;
  figures["primitives_within_tolerance"] = primitives_within_tolerance_;
  figures["end_position_error_mean_m"] =
      succeeded > 0 ? end_position_error_sum_m_ / succeeded : 0.0;
  figures["end_position_error_max_m"] = end_position_error_max_m_;
  figures["end_heading_error_max_rad"] = end_heading_error_max_rad_;
  figures["end_position_error_absolute_max_m"] = absolute_error_max_m_;
  figures["pose_error_m"] = std::hypot(truth.x_m - estimate.x_m, truth.y_m - estimate.y_m);
  figures["heading_error_rad"] = std::abs(wrap_angle(truth.yaw_rad - estimate.yaw_rad));
  return figures;
}

void TurtlebotBody::set_observer(std::function<void(const BodySample&)> observer) {
  observer_ = std::move(observer);
}

bool TurtlebotBody::start_recording(const std::filesystem::path& video_file, std::string* error) {
  if (!physics_) {
    if (error != nullptr) *error = "turtlebot body: reset() before start_recording()";
    return false;
  }
  stop_recording();
  std::string extension = video_file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".png") {
    // A picture, not a video: the final frame with the trajectory, written at stop_recording.
    picture_file_ = video_file;
    return true;
  }
  if (!video_.open(video_file, renderer_->frame_size(), kVideoFps, error)) return false;
  next_frame_s_ = physics_->time_s();
  sample_outputs();
  return true;
}

void TurtlebotBody::write_final_picture() {
  if (!picture_file_ || !physics_) return;
  const cv::Mat frame = renderer_->render(SceneSnapshot{physics_->time_s(), physics_->robot_pose(),
                                                        physics_->block_poses(), &trajectory_});
  cv::imwrite(picture_file_->string(), frame);
  picture_file_.reset();
}

void TurtlebotBody::stop_recording() {
  write_final_picture();
  if (video_.is_open() && physics_) {
    video_.write(renderer_->render(SceneSnapshot{physics_->time_s(), physics_->robot_pose(),
                                                 physics_->block_poses(), &trajectory_}));
  }
  video_.close();
}

}  // namespace strata::turtlebot

STRATA_PLUGIN(
    strata::turtlebot::TurtlebotBody, kBody, "turtlebot", "0.1.0",
    "TurtleBot3 Burger in Bullet physics (URDF), closed-loop forward/backward/turn primitives")
