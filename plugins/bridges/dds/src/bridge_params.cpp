#include "strata_dds/bridge_params.hpp"

#include <cstdlib>
#include <stdexcept>

#include "strata_dds/participant.hpp"

namespace strata::dds {

ParameterSchema bridge_parameter_schema() {
  using Spec = ParameterSpec;
  return {
      Spec::integer("domain_id", "DDS domain id; -1 = ROS_DOMAIN_ID, or 0 when unset", -1, -1, 232),
      Spec::text("namespace",
                 "ROS 2 namespace of this robot's topics (rt/<namespace>/strata/command, "
                 "rt/<namespace>/cmd_vel, ...); empty = the root namespace",
                 ""),
      Spec::text("interfaces", "network interfaces, comma-separated (loopback only by default)",
                 "lo"),
      Spec::text("peers", "unicast discovery addresses (dotted quads), comma-separated", ""),
      Spec::boolean("allow_multicast", "use multicast discovery (off: loopback peers or `peers`)",
                    false),
      Spec::integer("queue_depth",
                    "commands waiting for execution; more are rejected ('queue full')", 16, 1,
                    10000),
      Spec::integer("max_command_bytes", "longest accepted command text; longer ones are rejected",
                    4096, 1, 1 << 20),
      Spec::integer("max_sample_bytes", "Cyclone drops samples larger than this (both directions)",
                    2 * 1024 * 1024, 1024, 64 * 1024 * 1024),
      Spec::integer("remembered_ids", "request ids whose answers are kept for resending clients",
                    4096, 16, 1 << 20),
      Spec::text("accepted_ids_file",
                 "durable record of accepted request ids, so a restarted server never runs one "
                 "again (at-most-once); empty = $XDG_STATE_HOME/strata/dds-accepted-<domain>-"
                 "<namespace>.ids, 'none' = keep ids in memory only",
                 ""),
      Spec::real("startup_check_s",
                 "how long a starting server looks for another one on the same namespace", 1.5, 0.0,
                 60.0),
      Spec::real("pose_rate_hz", "most pose samples published per second of wall time (0 = all)",
                 30.0, 0.0, 10000.0),
      Spec::text("publish_cmd_vel",
                 "publish the commanded velocity as geometry_msgs/Twist on rt/<namespace>/cmd_vel: "
                 "true, false, or auto (when the served body drives a base by velocity)",
                 "auto", {"auto", "true", "false"}),
      Spec::text("frame_id", "frame of the published poses", "map"),
      Spec::boolean("security", "DDS Security: authentication, access control and encryption",
                    false),
      Spec::text("identity_ca", "security: identity CA certificate (PEM)", ""),
      Spec::text("identity_certificate", "security: this participant's certificate (PEM)", ""),
      Spec::text("private_key", "security: this participant's private key (PEM)", ""),
      Spec::text("permissions_ca", "security: permissions CA certificate (PEM)", ""),
      Spec::text("governance", "security: signed governance document (S/MIME)", ""),
      Spec::text("permissions", "security: signed permissions document (S/MIME)", ""),
      Spec::text("security_plugin_dir", "folder of Cyclone's security plugins; empty = Debian's",
                 ""),
  };
}

std::filesystem::path default_accepted_ids_file(const int domain_id,
                                                const std::string& robot_namespace) {
  std::filesystem::path folder;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state != nullptr && *state != '\0') {
    folder = std::filesystem::path(state) / "strata";
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    folder = std::filesystem::path(home) / ".local" / "state" / "strata";
  } else {
    folder = std::filesystem::temp_directory_path() / "strata";
  }
  std::string name = "dds-accepted-" + std::to_string(domain_id);
  const std::string space = normalized_namespace(robot_namespace);
  if (!space.empty()) name += "-";
  for (const char c : space) name += c == '/' ? '.' : c;
  return folder / (name + ".ids");
}

BridgeParams read_bridge_params(const PluginContext& context, const ParameterValues& parameters) {
  const auto resolved = [&](const std::string& key) -> std::filesystem::path {
    const std::filesystem::path file = parameters.get_string(key);
    if (file.empty() || file.is_absolute()) return file;
    return context.config_dir / file;
  };
  BridgeParams params;
  NetworkOptions& network = params.network;
  network.domain_id = static_cast<int>(parameters.get_int("domain_id"));
  network.interfaces = split_list(parameters.get_string("interfaces"));
  network.peers = split_list(parameters.get_string("peers"));
  network.allow_multicast = parameters.get_bool("allow_multicast");
  network.max_sample_bytes = parameters.get_int("max_sample_bytes");
  if (parameters.get_bool("security")) {
    SecurityFiles files;
    files.identity_ca = resolved("identity_ca");
    files.identity_certificate = resolved("identity_certificate");
    files.private_key = resolved("private_key");
    files.permissions_ca = resolved("permissions_ca");
    files.governance = resolved("governance");
    files.permissions = resolved("permissions");
    files.plugin_dir = resolved("security_plugin_dir");
    network.security = files;
  }
  params.robot_namespace = parameters.get_string("namespace");
  if (const std::string problem = namespace_problem(params.robot_namespace); !problem.empty()) {
    throw std::invalid_argument("dds bridge parameter 'namespace': " + problem);
  }
  params.robot_namespace = normalized_namespace(params.robot_namespace);
  params.queue_depth = static_cast<std::size_t>(parameters.get_int("queue_depth"));
  params.max_command_bytes = static_cast<std::size_t>(parameters.get_int("max_command_bytes"));
  params.remembered_ids = static_cast<std::size_t>(parameters.get_int("remembered_ids"));
  params.pose_rate_hz = parameters.get_double("pose_rate_hz");
  params.publish_cmd_vel = parameters.get_string("publish_cmd_vel");
  params.frame_id = parameters.get_string("frame_id");
  params.startup_check_s = parameters.get_double("startup_check_s");
  const std::string record = parameters.get_string("accepted_ids_file");
  if (record == "none") {
    params.accepted_ids_file.clear();
  } else if (record.empty()) {
    params.accepted_ids_file =
        default_accepted_ids_file(resolve_domain_id(network.domain_id), params.robot_namespace);
  } else {
    params.accepted_ids_file = resolved("accepted_ids_file");
  }
  return params;
}

}  // namespace strata::dds
