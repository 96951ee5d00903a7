#pragma once
/// @file
/// The command-line flags every DDS client program shares (domain, interfaces, security) and
/// how they become NetworkOptions.

#include <map>
#include <string>
#include <vector>

#include "strata_dds/cyclone_config.hpp"

namespace strata::dds {

/// Flags that take a value: --domain --robot --interfaces --peers --max-sample-bytes and the six
/// security files (--identity-ca --identity-certificate --private-key --permissions-ca
/// --governance --permissions) plus --security-plugin-dir.
std::vector<std::string> client_value_flags();
/// Flags without a value: --multicast.
std::vector<std::string> client_bool_flags();
/// Usage text for those flags.
std::string client_flags_usage();

/// NetworkOptions from the given flag values (flag name -> value; absent = default). Security
/// is on when any security file is given; all six are then required. Throws
/// std::invalid_argument naming the flag and value.
/// The robot namespace of --robot (normalized; "" when absent). Throws std::invalid_argument
/// for a name that is not a ROS 2 namespace.
std::string robot_namespace_from_flags(const std::map<std::string, std::string>& flags);

NetworkOptions network_options_from_flags(const std::map<std::string, std::string>& flags);

}  // namespace strata::dds
