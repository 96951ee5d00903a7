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
#include "strata/export.hpp"
#include "strata/failure.hpp"
#include "strata/goal.hpp"
#include "strata/grounder.hpp"
#include "strata/planner.hpp"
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
  Goal lifted;                                  ///< of the best hypothesis
  Goal grounded;                                ///< bound to this world
  double probability = 0.0;
  double ground_ms = 0.0;
  bool accepted = false;  ///< probability >= the confidence floor and binding succeeded
  /// The grounder refused: the command names something this world lacks (message says what).
  bool refused = false;
  std::string message;  ///< why not accepted
};

struct RunRequest {
  std::string goal;                      ///< a formal goal "L2 blockInRegion block0 roomIsBlue", or
  std::string command;                   ///< natural-language text (grounded first)
  std::string planner_id;                ///< empty = the config's default
  std::optional<double> min_confidence;  ///< overrides the config's floor
  std::function<bool()> cancelled;       ///< polled between steps; true = preempt
  std::function<void(CommandStatus, const std::string&)> on_status;
  std::function<void(const BodySample&)> on_sample;
};

struct RunReport {
  bool reached = false;
  bool preempted = false;
  std::string failure;  ///< why not reached
  FailureKind failure_kind = FailureKind::kNone;  ///< what kind of failure, when not reached
  std::optional<GroundingReport> grounding;  ///< when a command was given
  Goal lifted;
  Goal grounded;
  std::string planner_id;
  std::string body_id;
  double plan_ms = 0.0;  ///< total, including replans
  double execute_ms = 0.0;
  int steps = 0;
  int replans = 0;
  std::vector<PlanStep> executed;  ///< action and observed state of every executed step
  std::vector<WorldState> states;  ///< start state then one per step
  std::vector<std::string> plan_trace;
  std::map<std::string, double> telemetry;  ///< the body's figures (sim_s, ...)
  BodyPose final_pose;
};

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
  /// Ground/bind, plan, execute from the body's current state; replans on drift.
  RunReport run(const RunRequest& request);
  /// Puts the body back at the world's start state.
  void reset();

 private:
  Session();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata
