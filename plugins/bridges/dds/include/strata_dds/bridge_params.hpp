#pragma once
/// @file
/// The dds bridge's parameters: the schema (SDK named constructors) and the typed values,
/// read once when the bridge is configured.

#include <cstddef>
#include <filesystem>
#include <string>

#include "strata/parameters.hpp"
#include "strata/plugin.hpp"
#include "strata_dds/cyclone_config.hpp"

namespace strata::dds {

struct BridgeParams {
  NetworkOptions network;
  std::string robot_namespace;  ///< "" = the ROS 2 root namespace
  std::size_t queue_depth = 16;
  std::size_t max_command_bytes = 4096;
  std::size_t remembered_ids = 4096;
  double pose_rate_hz = 30.0;            ///< 0 = every sample
  std::string publish_cmd_vel = "auto";  ///< auto (when the body drives by velocity), true, false
  std::string frame_id = "map";
  /// The durable record of accepted request ids (at-most-once across restarts); empty = none.
  std::filesystem::path accepted_ids_file;
  /// How long a starting server looks for another one serving the same namespace.
  double startup_check_s = 1.5;
};

/// Every parameter of the dds bridge, with its description, default and range.
ParameterSchema bridge_parameter_schema();

/// The typed values (relative files resolve against `context.config_dir`). Throws
/// std::invalid_argument naming the key for a bad namespace.
BridgeParams read_bridge_params(const PluginContext& context, const ParameterValues& parameters);

/// Where the accepted-ids record lives by default: $XDG_STATE_HOME/strata (else
/// ~/.local/state/strata, else the temp folder) / dds-accepted-<domain>[-<namespace>].ids.
std::filesystem::path default_accepted_ids_file(int domain_id, const std::string& robot_namespace);

}  // namespace strata::dds
