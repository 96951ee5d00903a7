// A world session: config + plugins + domain, and the ground -> bind -> plan -> execute pipeline.
#include "strata/runtime/session.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <mutex>

#include "strata/domain/binder.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/executor.hpp"
#include "strata/runtime/grounder_models.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/stopwatch.hpp"

namespace strata {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> search_path_with(const fs::path& extra) {
  std::vector<fs::path> path = PluginLoader::default_search_path();
  if (!extra.empty()) path.insert(path.begin(), extra);
  return path;
}

template <class T>
void shut_down(T& plugin) {
  if (!plugin) return;
  try {
    plugin->deactivate();
    plugin->cleanup();
  } catch (const std::exception& error) {
    std::cerr << "strata: warning: plugin shutdown: " << error.what() << "\n";
  }
}

}  // namespace

struct Session::Impl {
  explicit Impl(const SessionOptions& session_options)
      : options(session_options), loader(search_path_with(session_options.plugin_dir)) {}
  ~Impl() {
    for (auto& [id, planner] : planners) shut_down(planner);
    shut_down(grounder);
    shut_down(body);
  }

  PluginContext context_for(const std::string& id) {
    PluginContext context;
    context.instance_id = id;
    context.config_dir = config.file.has_parent_path() ? config.file.parent_path() : fs::path(".");
    context.map = &config.map;
    context.make_planner = [this, id](const std::string& plugin_name,
                                      const std::map<std::string, ParameterValue>& parameters) {
      PluginContext inner = context_for(id + "/" + plugin_name);
      return loader.instantiate_as<Planner>(PluginKind::kPlanner, plugin_name, parameters, inner);
    };
    return context;
  }

  void load_grounder() {
    if (grounder_loaded) return;
    grounder_loaded = true;
    const std::string id =
        options.grounder_id.empty() ? config.default_grounder : options.grounder_id;
    if (id.empty()) {
      grounder_problem =
          "the world " + config.file.string() + " has no grounder (add a `grounders:` section)";
      return;
    }
    const PluginInstanceConfig& instance = config.instance(PluginKind::kGrounder, id);
    const std::map<std::string, ParameterValue> parameters =
        require_validated(config, instance, loader);
    PluginPtr<Grounder> made = loader.instantiate_as<Grounder>(
        PluginKind::kGrounder, instance.plugin, parameters, context_for(id));
    GrounderModelRequest model;
    model.instance_id = id;
    model.plugin = instance.plugin;
    // Already resolved against the world file's folder by load_world_config.
    model.model_file = instance.model_file;
    model.train_corpus = instance.train_corpus;
    model.corpus_override = options.corpus_dir;
    model.train_missing_model = options.train_missing_model;
    model.training_progress = options.training_progress;
    model.parameters = parameters;
    load_or_train_grounder_model(*made, model, std::cerr);
    grounder = std::move(made);
  }

  SessionOptions options;
  PluginLoader loader;
  WorldConfig config;
  std::unique_ptr<CleanupHierarchy> hierarchy;
  std::string body_id;
  PluginPtr<Body> body;
  std::map<std::string, PluginPtr<Planner>> planners;
  PluginPtr<Grounder> grounder;
  bool grounder_loaded = false;
  std::string grounder_problem;
  std::mutex grounder_mutex;  // ground() may run beside run() (the bridge's receive thread)
  mutable std::mutex state_mutex;
  WorldState state_snapshot;  // the body's last observed state, for binding without the body

  void set_snapshot(const WorldState& state) {
    const std::lock_guard<std::mutex> lock(state_mutex);
    state_snapshot = state;
  }
  WorldState snapshot() const {
    const std::lock_guard<std::mutex> lock(state_mutex);
    return state_snapshot;
  }
};

Session::Session() = default;
Session::~Session() = default;

std::unique_ptr<Session> Session::open(const fs::path& world_file, const SessionOptions& options) {
  std::unique_ptr<Session> session(new Session());
  session->impl_ = std::make_unique<Impl>(options);
  Impl& impl = *session->impl_;
  impl.config = load_world_config(world_file, &impl.loader);
  impl.body_id = options.body_id.empty() ? impl.config.default_body : options.body_id;
  const PluginInstanceConfig& body_instance = impl.config.instance(PluginKind::kBody, impl.body_id);
  std::map<std::string, ParameterValue> body_parameters =
      require_validated(impl.config, body_instance, impl.loader);
  if (!options.body_overrides.empty()) {
    const PluginInfo info = impl.loader.find(PluginKind::kBody, body_instance.plugin);
    for (const auto& [key, value] : options.body_overrides) {
      for (const ParameterSpec& spec : info.schema) {
        if (spec.name == key) body_parameters[key] = value;
      }
    }
  }
  impl.body = impl.loader.instantiate_as<Body>(PluginKind::kBody, body_instance.plugin,
                                               body_parameters, impl.context_for(impl.body_id));
  impl.hierarchy = std::make_unique<CleanupHierarchy>(impl.config.map, impl.body->action_set());
  impl.body->reset(impl.config.map, initial_state(impl.config.map));
  impl.set_snapshot(impl.body->observe());
  return session;
}

const WorldConfig& Session::config() const {
  return impl_->config;
}
const CleanupHierarchy& Session::hierarchy() const {
  return *impl_->hierarchy;
}
Body& Session::body() {
  return *impl_->body;
}
PluginLoader& Session::loader() {
  return impl_->loader;
}

Planner& Session::planner(const std::string& id) {
  const std::string& chosen = id.empty() ? impl_->config.default_planner : id;
  auto it = impl_->planners.find(chosen);
  if (it != impl_->planners.end()) return *it->second;
  const PluginInstanceConfig& instance = impl_->config.instance(PluginKind::kPlanner, chosen);
  const std::map<std::string, ParameterValue> parameters =
      require_validated(impl_->config, instance, impl_->loader);
  PluginPtr<Planner> planner = impl_->loader.instantiate_as<Planner>(
      PluginKind::kPlanner, instance.plugin, parameters, impl_->context_for(chosen));
  Planner& reference = *planner;
  impl_->planners.emplace(chosen, std::move(planner));
  return reference;
}

Grounder* Session::grounder() {
  const std::lock_guard<std::mutex> lock(impl_->grounder_mutex);
  impl_->load_grounder();
  return impl_->grounder.get();
}

void Session::reset() {
  impl_->body->reset(impl_->config.map, initial_state(impl_->config.map));
  impl_->set_snapshot(impl_->body->observe());
}

BodyStepResult Session::step(PrimitiveAction action) {
  BodyStepResult result = impl_->body->execute(action);
  impl_->set_snapshot(impl_->body->observe());
  return result;
}

Goal Session::bind(const std::string& goal_text) const {
  return bind(parse_goal(goal_text));
}

Goal Session::bind(const Goal& lifted) const {
  return bind_goal(lifted, impl_->config.map, impl_->snapshot());
}

GroundingReport Session::ground(const std::string& text, int k,
                                std::optional<double> min_confidence) {
  GroundingReport report;
  report.text = text;
  Grounder* const model = grounder();
  if (model == nullptr) {
    report.message = impl_->grounder_problem;
    return report;
  }
  const auto start = std::chrono::steady_clock::now();
  const GroundingWorld world{impl_->config.map, impl_->snapshot()};
  GroundingResult result = model->ground(text, world, std::max(1, k));
  report.ground_ms = milliseconds_since(start);
  report.hypotheses = std::move(result.hypotheses);
  if (result.refused()) {
    report.refused = true;
    report.message = "refused: " + result.refusal;
    return report;
  }
  if (report.hypotheses.empty()) {
    report.message = "not understood: the grounder has no reading of this text";
    return report;
  }
  const GroundingHypothesis& best = report.hypotheses.front();
  report.probability = best.probability;
  const double floor = min_confidence.value_or(impl_->config.min_confidence);
  // Every goal of the reading must bind here, so one naming something absent refuses it all.
  for (const GroundedGoal& goal : goals_of(best)) {
    try {
      report.goals.push_back(parse_goal_label(goal.level, goal.label));
      const Goal grounded = bind(report.goals.back());
      if (report.goals.size() == 1) report.grounded = grounded;
    } catch (const std::exception& error) {
      report.message = std::string("cannot bind '") + to_string(goal.level) + " " + goal.label +
                       "': " + error.what();
      return report;
    }
  }
  report.lifted = report.goals.front();
  if (best.probability < floor) {
    report.message = "not understood: best reading '" + to_string(report.lifted) +
                     "' has probability " + std::to_string(best.probability) +
                     ", below the confidence floor " + std::to_string(floor);
    return report;
  }
  report.accepted = true;
  return report;
}

// The lifted goals a request asks for, or why there are none (report.rejected).
std::vector<Goal> Session::read_goals(const RunRequest& request, RunReport* report) {
  const int given =
      int(!request.goal.empty()) + int(!request.command.empty()) + int(!request.goals.empty());
  if (given != 1) {
    report->rejected = true;
    report->reason = "give exactly one of a goal, a command or a list of goals";
    return {};
  }
  if (!request.goals.empty()) return request.goals;
  if (!request.command.empty()) {
    report->grounding = ground(request.command, 5, request.min_confidence);
    if (!report->grounding->accepted) {
      report->rejected = true;
      report->reason = report->grounding->message;
      return {};
    }
    return report->grounding->goals;
  }
  try {
    // A formal sequence is written "L2 agentInRegion agent0 roomIsRed ; L0 goNorth".
    std::vector<Goal> goals;
    std::size_t begin = 0;
    while (begin <= request.goal.size()) {
      const std::size_t end = std::min(request.goal.find(';', begin), request.goal.size());
      goals.push_back(parse_goal(request.goal.substr(begin, end - begin)));
      begin = end + 1;
    }
    return goals;
  } catch (const GoalSyntaxError& error) {
    report->rejected = true;
    report->rejection = FailureKind::kBadInput;
    report->reason = error.what();
    return {};
  } catch (const std::exception& error) {
    report->rejected = true;
    report->reason = error.what();
    return {};
  }
}

RunReport Session::run(const RunRequest& request) {
  RunReport report;
  report.body_id = impl_->body_id;
  report.final_pose = impl_->body->pose();
  report.start = impl_->body->observe();
  report.planner_id =
      request.planner_id.empty() ? impl_->config.default_planner : request.planner_id;
  const std::vector<Goal> lifted_goals = read_goals(request, &report);
  if (report.rejected) return report;
  // Bind every goal before moving, so a reading naming something the world lacks runs nothing.
  std::vector<Goal> grounded_goals;
  for (const Goal& lifted : lifted_goals) {
    try {
      grounded_goals.push_back(bind(lifted));
    } catch (const std::exception& error) {
      report.rejected = true;
      report.reason = "cannot bind '" + to_string(lifted) + "': " + error.what();
      return report;
    }
  }
  Planner& chosen = planner(report.planner_id);
  ExecutionOptions options;
  options.max_steps = impl_->config.max_steps;
  options.max_replans = impl_->config.max_replans;
  options.cancelled = request.cancelled;
  options.on_status = request.on_progress;
  options.on_step = [this, &request](const WorldState& state) {
    impl_->set_snapshot(state);
    if (request.on_step) request.on_step(state);
  };
  options.on_plan = request.on_plan;
  options.on_primitive = request.on_primitive;
  impl_->body->set_observer(request.on_sample);
  try {
    for (std::size_t i = 0; i < lifted_goals.size(); ++i) {
      // A later goal is bound again from the state the earlier ones left.
      const Goal grounded = i == 0 ? grounded_goals[0] : bind(lifted_goals[i]);
      GoalRun goal_run{lifted_goals[i], grounded, {}};
      goal_run.execution = execute_goal(*impl_->hierarchy, chosen, *impl_->body, grounded, options);
      const bool reached = goal_run.execution.reached;
      report.goals.push_back(std::move(goal_run));
      if (!reached) break;
    }
  } catch (...) {
    impl_->body->set_observer({});
    throw;
  }
  impl_->body->set_observer({});
  impl_->set_snapshot(impl_->body->observe());
  report.telemetry = impl_->body->telemetry();
  report.final_pose = impl_->body->pose();
  return report;
}

bool RunReport::reached() const {
  if (rejected || goals.empty()) return false;
  for (const GoalRun& goal : goals) {
    if (!goal.execution.reached) return false;
  }
  return true;
}

bool RunReport::preempted() const {
  return !goals.empty() && goals.back().execution.preempted();
}

std::string RunReport::failure() const {
  if (rejected) return reason;
  for (const GoalRun& goal : goals) {
    if (!goal.execution.reached) return goal.execution.failure.detail;
  }
  return "";
}

int RunReport::steps() const {
  int total = 0;
  for (const GoalRun& goal : goals) total += goal.execution.steps;
  return total;
}

int RunReport::replans() const {
  int total = 0;
  for (const GoalRun& goal : goals) total += goal.execution.replans;
  return total;
}

double RunReport::plan_ms() const {
  double total = 0.0;
  for (const GoalRun& goal : goals) total += goal.execution.plan_ms;
  return total;
}

double RunReport::execute_ms() const {
  double total = 0.0;
  for (const GoalRun& goal : goals) total += goal.execution.execute_ms;
  return total;
}

std::vector<PlanStep> RunReport::executed() const {
  std::vector<PlanStep> steps;
  for (const GoalRun& goal : goals) {
    steps.insert(steps.end(), goal.execution.executed.begin(), goal.execution.executed.end());
  }
  return steps;
}

std::vector<WorldState> RunReport::states() const {
  std::vector<WorldState> states{start};
  for (const GoalRun& goal : goals) {
    if (goal.execution.states.size() > 1) {
      states.insert(states.end(), goal.execution.states.begin() + 1, goal.execution.states.end());
    }
  }
  return states;
}

}  // namespace strata
