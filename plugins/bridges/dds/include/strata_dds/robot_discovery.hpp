#pragma once
/// @file
/// Finds the robots served on a DDS domain from the built-in publication topic: every
/// `strata serve` writes `rt/[<ns>/]strata/status`, so its namespace shows up there.

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "strata_dds/participant.hpp"

namespace strata::dds {

/// The robot namespace of a bridge topic name ("rt/robot1/strata/status" -> "robot1",
/// "rt/strata/status" -> ""), or nullopt when `topic` is not a server's status topic.
std::optional<std::string> robot_of_status_topic(const std::string& topic);

/// Watches discovery for servers; each robot is reported once, when first seen.
class RobotDiscovery {
 public:
  explicit RobotDiscovery(const NetworkOptions& network);
  ~RobotDiscovery();
  RobotDiscovery(const RobotDiscovery&) = delete;
  RobotDiscovery& operator=(const RobotDiscovery&) = delete;

  /// Namespaces of servers discovered since the last call (normalized, "" = the root one).
  std::vector<std::string> newly_found();

 private:
  std::unique_ptr<Participant> participant_;
  dds_entity_t publications_ = 0;
  std::set<std::string> found_;
};

}  // namespace strata::dds
