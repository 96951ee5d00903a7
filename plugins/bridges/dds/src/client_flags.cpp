#include "strata_dds/client_flags.hpp"

#include <stdexcept>

#include "strata_dds/participant.hpp"

namespace strata::dds {

namespace {

const std::vector<std::string>& security_flags() {
  static const std::vector<std::string> flags{"--identity-ca", "--identity-certificate",
                                              "--private-key", "--permissions-ca",
                                              "--governance",  "--permissions"};
  return flags;
}

long long integer_flag(const std::string& flag, const std::string& text) {
  try {
    std::size_t used = 0;
    const long long value = std::stoll(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(flag + ": expected an integer, got '" + text + "'");
}

}  // namespace

std::vector<std::string> client_value_flags() {
  std::vector<std::string> flags{"--domain",           "--interfaces",          "--peers",
                                 "--max-sample-bytes", "--security-plugin-dir", "--robot"};
  flags.insert(flags.end(), security_flags().begin(), security_flags().end());
  return flags;
}

std::vector<std::string> client_bool_flags() {
  return {"--multicast"};
}

std::string client_flags_usage() {
  return "DDS options:\n"
         "  --domain N             DDS domain id (default: ROS_DOMAIN_ID, else 0)\n"
         "  --robot NS             the robot's ROS 2 namespace (its bridge's `namespace`)\n"
         "  --interfaces LIST      network interfaces, comma-separated (default: lo)\n"
         "  --peers LIST           unicast discovery addresses, comma-separated\n"
         "  --multicast            allow multicast discovery (needed on networks without --peers)\n"
         "  --max-sample-bytes N   largest sample accepted (default 2097152)\n"
         "DDS Security (all six, or none):\n"
         "  --identity-ca F --identity-certificate F --private-key F\n"
         "  --permissions-ca F --governance F --permissions F   [--security-plugin-dir D]";
}

std::string robot_namespace_from_flags(const std::map<std::string, std::string>& flags) {
  const auto found = flags.find("--robot");
  if (found == flags.end()) return "";
  if (const std::string problem = namespace_problem(found->second); !problem.empty()) {
    throw std::invalid_argument("--robot: " + problem);
  }
  return normalized_namespace(found->second);
}

NetworkOptions network_options_from_flags(const std::map<std::string, std::string>& flags) {
  const auto value = [&](const std::string& flag) -> std::string {
    const auto found = flags.find(flag);
    return found == flags.end() ? std::string() : found->second;
  };
  NetworkOptions options;
  if (flags.count("--domain")) {
    const long long domain = integer_flag("--domain", value("--domain"));
    if (domain < 0 || domain > 232) {
      throw std::invalid_argument("--domain: " + value("--domain") + " is not in 0..232");
    }
    options.domain_id = static_cast<int>(domain);
  }
  if (flags.count("--interfaces")) options.interfaces = split_list(value("--interfaces"));
  if (flags.count("--peers")) options.peers = split_list(value("--peers"));
  options.allow_multicast = flags.count("--multicast") != 0;
  if (flags.count("--max-sample-bytes")) {
    options.max_sample_bytes = integer_flag("--max-sample-bytes", value("--max-sample-bytes"));
  }
  bool any_security = false;
  for (const std::string& flag : security_flags()) any_security |= flags.count(flag) != 0;
  if (any_security) {
    for (const std::string& flag : security_flags()) {
      if (value(flag).empty()) {
        throw std::invalid_argument(flag + " is missing (DDS Security needs all six files)");
      }
    }
    SecurityFiles files;
    files.identity_ca = value("--identity-ca");
    files.identity_certificate = value("--identity-certificate");
    files.private_key = value("--private-key");
    files.permissions_ca = value("--permissions-ca");
    files.governance = value("--governance");
    files.permissions = value("--permissions");
    files.plugin_dir = value("--security-plugin-dir");
    options.security = files;
  }
  return options;
}

}  // namespace strata::dds
