#include "strata/runtime/bridge_group.hpp"

namespace strata {

BridgeGroup::BridgeGroup(std::vector<Bridge*> bridges) : bridges_(std::move(bridges)) {}

BridgeGroup::~BridgeGroup() = default;

void BridgeGroup::poll(std::vector<CommandRequest>* incoming, std::chrono::milliseconds timeout) {
  // The others first, without waiting, so their commands are not held up by the first's wait.
  for (std::size_t i = 1; i < bridges_.size(); ++i)
    bridges_[i]->poll(incoming, std::chrono::milliseconds(0));
  if (!bridges_.empty()) {
    bridges_.front()->poll(incoming, incoming->empty() ? timeout : std::chrono::milliseconds(0));
  }
}

void BridgeGroup::publish_status(const std::string& id, CommandStatus status,
                                 const std::string& message) {
  for (Bridge* bridge : bridges_) bridge->publish_status(id, status, message);
}

void BridgeGroup::publish_result(const CommandResult& result) {
  for (Bridge* bridge : bridges_) bridge->publish_result(result);
}

void BridgeGroup::publish_pose(const BodySample& sample) {
  for (Bridge* bridge : bridges_) bridge->publish_pose(sample);
}

}  // namespace strata
