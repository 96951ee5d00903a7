#include "strata_dds/robot_discovery.hpp"

namespace strata::dds {

std::optional<std::string> robot_of_status_topic(const std::string& topic) {
  static const std::string kPrefix = "rt/";
  static const std::string kSuffix = "strata/status";
  if (topic.size() < kPrefix.size() + kSuffix.size() || topic.rfind(kPrefix, 0) != 0 ||
      topic.compare(topic.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) {
    return std::nullopt;
  }
  std::string robot = topic.substr(kPrefix.size(), topic.size() - kPrefix.size() - kSuffix.size());
  if (robot.empty()) return robot;
  if (robot.back() != '/') return std::nullopt;  // e.g. "rt/xstrata/status"
  robot.pop_back();
  if (robot.empty() || !namespace_problem(robot).empty()) return std::nullopt;
  return normalized_namespace(robot);
}

RobotDiscovery::RobotDiscovery(const NetworkOptions& network)
    : participant_(std::make_unique<Participant>(network)) {
  publications_ = check_dds(dds_create_reader(participant_->handle(),
                                              DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                            "creating the reader of the DDS publications");
}

RobotDiscovery::~RobotDiscovery() {
  if (publications_ > 0) dds_delete(publications_);
}

std::vector<std::string> RobotDiscovery::newly_found() {
  constexpr int kBatch = 32;
  std::vector<std::string> found;
  for (;;) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t count = dds_take(publications_, samples, infos, kBatch, kBatch);
    if (count <= 0) break;
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      if (endpoint->topic_name == nullptr) continue;
      const auto robot = robot_of_status_topic(endpoint->topic_name);
      if (robot && found_.insert(*robot).second) found.push_back(*robot);
    }
    dds_return_loan(publications_, samples, count);
  }
  return found;
}

}  // namespace strata::dds
