#pragma once
/// @file
/// Bridge plugins: carry commands in and status, results and poses out (e.g. over DDS).

#include <chrono>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/command_status.hpp"
#include "strata/export.hpp"
#include "strata/plugin.hpp"

namespace strata {

/// A command from a client. `text` is natural language, or a formal goal when `is_goal`.
struct CommandRequest {
  std::string id;  ///< client-chosen; generated when the client gave none
  std::string text;
  bool is_goal = false;  ///< text is "L2 blockInRegion block0 roomIsBlue"
  std::string client;    ///< who sent it, for logs
  /// Set by a bridge that refused the request itself (malformed text or id, an id already
  /// used): the server then only answers it as rejected with this reason (and counts it).
  std::string refusal;
};

/// A goal after the first of a sequence reading ("..., then go north twice").
struct CommandAlternativeGoal {
  std::string level;
  std::string lifted;
  bool operator==(const CommandAlternativeGoal&) const = default;
};

/// Another reading of a command: its first goal, its probability and its later goals in order.
struct CommandAlternative {
  std::string level;
  std::string lifted;
  double probability = 0.0;
  std::vector<CommandAlternativeGoal> then;  ///< empty for a reading of one goal
};

/// The outcome of one goal of a command; a command is an ordered list of goals (often one).
struct CommandGoalResult {
  std::string level;     ///< "L0", "L1", "L2"
  std::string lifted;    ///< label, e.g. "agentInRegion agent0 roomIsRed"
  std::string grounded;  ///< label bound to the world, e.g. "agentInRegion agent0 room0"
  bool reached = false;
  std::string failure_kind;  ///< a FailureKind name (strata/failure.hpp); "none" when reached
  std::string failure_detail;
  int steps = 0;
  double plan_ms = 0.0;
};

struct CommandResult {
  std::string id;
  std::string text;
  CommandStatus status = CommandStatus::kReceived;
  std::string message;
  std::string level;
  std::string lifted;
  std::string grounded;
  double probability = 0.0;
  std::vector<CommandAlternative> alternatives;
  double ground_ms = 0.0;
  double plan_ms = 0.0;
  double execute_ms = 0.0;
  int steps = 0;
  std::vector<CommandGoalResult> goals;  ///< per goal, in order, once executed
};

class STRATA_EXPORT Bridge : public Plugin {
 public:
  ~Bridge() override;
  /// Waits up to `timeout` for commands and appends them to `incoming`.
  virtual void poll(std::vector<CommandRequest>* incoming, std::chrono::milliseconds timeout) = 0;
  virtual void publish_status(const std::string& id, CommandStatus status,
                              const std::string& message) = 0;
  virtual void publish_result(const CommandResult& result) = 0;
  virtual void publish_pose(const BodySample& sample) = 0;
};

}  // namespace strata
