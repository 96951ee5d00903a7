#pragma once
/// @file
/// A world session: the world config with its plugins instantiated, running commands and goals
/// end to end (ground -> bind -> plan -> execute). Used by `strata run`, `strata serve`, tests.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/bridge.hpp"
#include "strata/command_status.hpp"
#include "strata/export.hpp"
#include "strata/failure.hpp"
#include "strata/goal.hpp"
#include "strata/grounder.hpp"
#include "strata/planner.hpp"
#include "strata/runtime/executor.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata {

class PluginLoader;
class CleanupHierarchy;

struct SessionOptions {
  std::string body_id;      ///< empty = the config's default
  std::string grounder_id;  ///< empty = the config's default
  /// Train and cache a grounder model when its file is missing (with progress on stderr).
  bool train_missing_model = true;
  std::filesystem::path corpus_dir;  ///< for training a missing model; empty = the default
  std::function<void(std::int64_t, std::int64_t)> training_progress;
  /// Parameters set on the body instance over the config's, e.g. {"realtime", true}; keys the
  /// body's schema does not declare are ignored (so --realtime is harmless on the grid).
  std::map<std::string, ParameterValue> body_overrides;
  std::filesystem::path plugin_dir;  ///< extra plugin folder searched first; empty = none
};

/// The grounder's reading of a command, bound to the world.
struct GroundingReport {
  std::string text;
  std::vector<GroundingHypothesis> hypotheses;  ///< top k, best first
  /// The chosen reading: its goals in execution order (lifted), a single goal = a list of one.
  std::vector<Goal> goals;
  Goal lifted;    ///< the chosen reading's first goal
  Goal grounded;  ///< that goal bound to this world
  double probability = 0.0;
  double ground_ms = 0.0;
  bool accepted = false;  ///< probability >= the confidence floor and binding succeeded
  /// The grounder refused: the command names something this world lacks (message says what).
  bool refused = false;
  std::string message;  ///< why not accepted
};

/// What to run: exactly one of a formal goal, a command (grounded first), or goals already read
/// (lifted, in order; e.g. a reading the command server queued). Goals are bound to the world
/// when their turn comes.
struct RunRequest {
  /// A formal goal "L2 blockInRegion block0 roomIsBlue", or a sequence of them separated by
  /// ';' ("L2 agentInRegion agent0 roomIsRed ; L0 goNorth"), or
  std::string goal;
  std::string command;                   ///< natural-language text (grounded first), or
  std::vector<Goal> goals;               ///< lifted goals, executed in order
  std::string planner_id;                ///< empty = the config's default
  std::optional<double> min_confidence;  ///< overrides the config's floor
  std::function<bool()> cancelled;       ///< polled between steps; true = preempt
  /// The executor's progress (kPlanning, kExecuting) while a goal runs; the final outcome is
  /// the report, so a caller that publishes statuses owns them all.
  std::function<void(CommandStatus, const std::string&)> on_progress;
  std::function<void(const BodySample&)> on_sample;
  /// Each plan before it runs and each primitive as it starts (see ExecutionOptions), and the
  /// observed state after every primitive: for live views and recordings.
  std::function<void(const WorldState& start, const std::vector<PlanStep>& steps)> on_plan;
  std::function<void(std::size_t index, PrimitiveAction action)> on_primitive;
  std::function<void(const WorldState& observed)> on_step;
};

/// One goal of a run: as read, as bound, and how its execution went.
struct GoalRun {
  Goal lifted;
  Goal grounded;
  ExecutionReport execution;
};

/// The outcome of a run: the reading (when a command was given), or why nothing was executed,
/// then every goal executed in order (a run stops at the first goal not reached).
struct STRATA_EXPORT RunReport {
  std::optional<GroundingReport> grounding;  ///< when a command was given
  bool rejected = false;  ///< nothing was executed: the reading was refused or could not be bound
  std::string reason;     ///< why rejected
  /// kRejected (refused: a referent the world lacks, low confidence) or kBadInput (a formal
  /// goal that does not parse).
  FailureKind rejection = FailureKind::kRejected;
  std::vector<GoalRun> goals;
  std::string planner_id;
  std::string body_id;
  WorldState start;                         ///< the body's state before the run
  std::map<std::string, double> telemetry;  ///< the body's figures (sim_s, ...)
  BodyPose final_pose;

  /// Every goal of the reading was executed and reached.
  bool reached() const;
  bool preempted() const;
  /// Why not reached: the rejection, or the first goal's failure ("" when reached).
  std::string failure() const;
  int steps() const;
  int replans() const;
  double plan_ms() const;
  double execute_ms() const;
  std::vector<PlanStep> executed() const;  ///< every goal's steps, in order
  std::vector<WorldState> states() const;  ///< start state then one per step
};

/// The typed failure of one goal's execution (kind kNone when it was reached).
STRATA_EXPORT Failure failure_of(const GoalRun& goal);
/// The typed failure of a run: its rejection kind with the reason, or its first unreached goal's failure.
STRATA_EXPORT Failure failure_of(const RunReport& report);
/// Completes a bridge result from a run's report: status, message, figures and every goal's
/// outcome. The one place a report becomes a CommandResult.
STRATA_EXPORT void fill_command_result(const RunReport& report, CommandResult* result);

class STRATA_EXPORT Session {
 public:
  /// Loads the world file and instantiates the body (and grounder when one is configured
  /// and the model file exists or can be trained). Throws ConfigError / PluginLoadError.
  static std::unique_ptr<Session> open(const std::filesystem::path& world_file,
                                       const SessionOptions& options = {});
  ~Session();

  const WorldConfig& config() const;
  const CleanupHierarchy& hierarchy() const;
  Body& body();
  /// The planner instance of an ID (created on first use). Throws ConfigError if unknown.
  Planner& planner(const std::string& id);
  /// The session's grounder, or nullptr if the world has none.
  Grounder* grounder();
  PluginLoader& loader();

  /// Grounds and binds text (no planning, no execution). Never throws for odd text.
  /// Loads (or trains) the grounder on first use.
  GroundingReport ground(const std::string& text, int k = 5,
                         std::optional<double> min_confidence = std::nullopt);
  /// Parses and binds a formal goal against the current state. Throws GoalSyntaxError/BindError.
  Goal bind(const std::string& goal_text) const;
  /// Binds a lifted goal against the current state. Throws BindError.
  Goal bind(const Goal& lifted) const;
  /// Ground/bind, plan, execute from the body's current state; replans on drift.
  RunReport run(const RunRequest& request);
  /// Puts the body back at the world's start state.
  void reset();
  /// Executes one primitive on the body, for callers that drive the loop themselves, and keeps
  /// the state it observed for binding. A primitive the body lacks is a kBadInput failure.
  BodyStepResult step(PrimitiveAction action);

 private:
  Session();
  std::vector<Goal> read_goals(const RunRequest& request, RunReport* report);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata
