#pragma once
/// @file
/// The Cyclone DDS configuration a Strata participant runs with: network interfaces (loopback
/// by default), discovery peers, sample size limit and, when asked, DDS Security.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::dds {

/// The six documents DDS Security needs (PEM certificates/keys, S/MIME-signed XML).
struct SecurityFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path identity_certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;
  /// Where Cyclone's authentication, access-control and crypto plugins are; empty = Debian's.
  std::filesystem::path plugin_dir;
};

/// How a participant reaches others.
struct NetworkOptions {
  /// -1 = ROS_DOMAIN_ID from the environment, or 0 when unset (as ROS 2 does).
  int domain_id = -1;
  std::vector<std::string> interfaces{"lo"};
  /// Unicast discovery addresses (needed across hosts when multicast is off).
  std::vector<std::string> peers;
  bool allow_multicast = false;
  /// Cyclone drops larger samples (both directions) before Strata sees them.
  std::int64_t max_sample_bytes = 2 * 1024 * 1024;
  std::optional<SecurityFiles> security;
};

/// The domain id to use: `configured` when >= 0, else ROS_DOMAIN_ID, else 0. Throws
/// std::invalid_argument naming the value when ROS_DOMAIN_ID is not an integer in [0, 232].
int resolve_domain_id(int configured);

/// Splits "lo, eth0" or "lo eth0" into names; empty entries are dropped.
std::vector<std::string> split_list(const std::string& text);

/// Debian's folder of Cyclone's security plugins (libddsc0debian).
std::filesystem::path default_security_plugin_dir();

/// The names of this host's network interfaces ("lo", "eth0", ...).
std::vector<std::string> local_interface_names();

/// Checks the options (interfaces given and among `existing_interfaces` or an IPv4 address;
/// peers strict dotted quads; every security file readable; discovery possible) and throws
/// std::invalid_argument saying what is wrong.
void check_network_options(
    const NetworkOptions& options,
    const std::vector<std::string>& existing_interfaces = local_interface_names());

/// The Cyclone XML configuration for `options` (for dds_create_domain).
std::string cyclone_config_xml(const NetworkOptions& options);

}  // namespace strata::dds
