#include "turtlebot_body/controller_config.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>

#include "strata/input_file.hpp"

namespace strata::turtlebot {

namespace {

class SectionReader {
 public:
  SectionReader(const YAML::Node& root, const std::string& section, const std::string& file)
      : file_(file), section_(section) {
    node_ = root[section];
    if (!node_ || !node_.IsMap()) fail(root, "missing section '" + section + "' (a map)");
  }
  ~SectionReader() noexcept(false) {
    if (std::uncaught_exceptions() > 0) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (read_.count(key) == 0) fail(entry.first, "unknown key '" + section_ + "." + key + "'");
    }
  }

  /// A number above `minimum` (or at least it, when `inclusive`).
  double number(const std::string& key, double minimum, bool inclusive = false) {
    const YAML::Node value = required(key);
    double number = 0.0;
    try {
      number = value.as<double>();
    } catch (const YAML::Exception&) {
      fail(value, "'" + section_ + "." + key + "' is '" + value.as<std::string>("?") +
                      "', expected a number");
    }
    if (!(inclusive ? number >= minimum : number > minimum)) {
      fail(value, "'" + section_ + "." + key + "' is " + value.as<std::string>("?") +
                      ", expected " + (inclusive ? ">= " : "> ") + std::to_string(minimum));
    }
    return number;
  }

  std::string text(const std::string& key) {
    const YAML::Node value = required(key);
    if (!value.IsScalar() || value.as<std::string>().empty()) {
      fail(value, "'" + section_ + "." + key + "' must be a non-empty string");
    }
    return value.as<std::string>();
  }

 private:
  YAML::Node required(const std::string& key) {
    read_.insert(key);
    const YAML::Node value = node_[key];
    if (!value) fail(node_, "missing key '" + section_ + "." + key + "'");
    return value;
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    throw ControllerConfigError(file_ + ":" + std::to_string(node.Mark().line + 1) + ": " + what);
  }

  std::string file_;
  std::string section_;
  YAML::Node node_;
  std::set<std::string> read_;
};

}  // namespace

ControllerConfig load_controller_config(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::string text;
  try {
    text = read_bounded_file(file, kMaxConfigFileBytes, "controller file");
  } catch (const InputFileError& error) {
    throw ControllerConfigError(error.what());
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& error) {
    throw ControllerConfigError(name + ":" + std::to_string(error.mark.line + 1) +
                                ": YAML nesting deeper than " + std::to_string(error.depth()) +
                                " levels (expected sections of values)");
  } catch (const YAML::Exception& error) {
    throw ControllerConfigError(name + ":" + std::to_string(error.mark.line + 1) + ": " +
                                error.msg);
  }
  if (!root.IsMap()) throw ControllerConfigError(name + ": expected a map of sections");
  static const std::set<std::string> kSections = {"drive", "limits", "gains", "tolerances",
                                                  "contact"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (kSections.count(key) == 0) {
      throw ControllerConfigError(name + ":" + std::to_string(entry.first.Mark().line + 1) +
                                  ": unknown section '" + key +
                                  "' (expected drive, limits, gains, tolerances, contact)");
    }
  }
  ControllerConfig config;
  config.file = file;
  {
    SectionReader drive(root, "drive", name);
    config.left_wheel_joint = drive.text("left_wheel_joint");
    config.right_wheel_joint = drive.text("right_wheel_joint");
    config.wheel_radius_m = drive.number("wheel_radius_m", 0.0);
    config.wheel_separation_m = drive.number("wheel_separation_m", 0.0);
  }
  {
    SectionReader limits(root, "limits", name);
    config.max_linear_velocity_mps = limits.number("max_linear_velocity_mps", 0.0);
    config.max_angular_velocity_radps = limits.number("max_angular_velocity_radps", 0.0);
    config.max_linear_acceleration_mps2 = limits.number("max_linear_acceleration_mps2", 0.0);
    config.max_angular_acceleration_radps2 = limits.number("max_angular_acceleration_radps2", 0.0);
    config.max_wheel_torque_nm = limits.number("max_wheel_torque_nm", 0.0);
  }
  {
    SectionReader gains(root, "gains", name);
    config.linear_gain_per_s = gains.number("linear_per_s", 0.0);
    config.heading_gain_per_s = gains.number("heading_per_s", 0.0);
    config.bearing_gain_per_s = gains.number("bearing_per_s", 0.0);
    config.max_drive_bearing_rad = gains.number("max_drive_bearing_rad", 0.0);
  }
  {
    SectionReader tolerances(root, "tolerances", name);
    config.position_tolerance_m = tolerances.number("position_m", 0.0);
    config.heading_tolerance_rad = tolerances.number("heading_rad", 0.0);
    config.settled_linear_mps = tolerances.number("settled_linear_mps", 0.0);
    config.settled_angular_radps = tolerances.number("settled_angular_radps", 0.0);
    config.cardinal_tolerance_rad = tolerances.number("cardinal_rad", 0.0);
  }
  {
    SectionReader contact(root, "contact", name);
    config.wheel_friction = contact.number("wheel_friction", 0.0);
    config.chassis_friction = contact.number("chassis_friction", 0.0, true);
    config.floor_friction = contact.number("floor_friction", 0.0);
    config.jam_time_s = contact.number("jam_time_s", 0.0);
  }
  return config;
}

}  // namespace strata::turtlebot
