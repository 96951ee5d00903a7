#pragma once
/// @file
/// Several bridges serving one command queue (e.g. DDS and a Foxglove live view): commands from
/// any of them go to the same server, and every status, result and pose goes to all of them.

#include <vector>

#include "strata/bridge.hpp"
#include "strata/export.hpp"

namespace strata {

class STRATA_EXPORT BridgeGroup : public Bridge {
 public:
  /// The bridges must outlive the group; the first one is polled with the full timeout, the
  /// others without waiting.
  explicit BridgeGroup(std::vector<Bridge*> bridges);
  ~BridgeGroup() override;
  static ParameterSchema parameter_schema() { return {}; }
  void configure(const PluginContext&, const ParameterValues&) override {}

  void poll(std::vector<CommandRequest>* incoming, std::chrono::milliseconds timeout) override;
  void publish_status(const std::string& id, CommandStatus status,
                      const std::string& message) override;
  void publish_result(const CommandResult& result) override;
  void publish_pose(const BodySample& sample) override;

 private:
  std::vector<Bridge*> bridges_;
};

}  // namespace strata
