// A world session: config + plugins + domain, and the ground -> bind -> plan -> execute pipeline.
#include "strata/runtime/session.hpp"

#include <chrono>
#include <iostream>
#include <mutex>

#include "strata/domain/binder.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/evaluation/corpus.hpp"
#include "strata/executable_dir.hpp"
#include "strata/runtime/executor.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/stopwatch.hpp"

namespace strata {

namespace fs = std::filesystem;

namespace {

// The project's own corpus: in the source tree, or installed beside the program.
fs::path project_corpus_dir() {
  const fs::path candidates[] = {fs::path(STRATA_SOURCE_DIR_DEFINE) / "corpus",
                                 executable_dir() / ".." / "share" / "strata" / "corpus"};
  for (const fs::path& candidate : candidates) {
    if (fs::exists(candidate / "L0.en")) return candidate.lexically_normal();
  }
  return {};
}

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

  fs::path resolve(const fs::path& path) const {
    if (path.empty() || path.is_absolute()) return path;
    return (config.file.parent_path() / path).lexically_normal();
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
    const fs::path model = resolve(instance.model_file);
    if (!model.empty() && fs::exists(model)) {
      made->load(model);
    } else {
      if (!options.train_missing_model) {
        throw std::runtime_error("grounder '" + id + "': model file " + model.string() +
                                 " does not exist (train one with `strata train`)");
      }
      fs::path corpus_dir =
          !options.corpus_dir.empty() ? options.corpus_dir : resolve(instance.train_corpus);
      if (corpus_dir.empty()) corpus_dir = locate_paper_corpus();
      if (corpus_dir.empty()) corpus_dir = project_corpus_dir();
      if (corpus_dir.empty()) {
        throw std::runtime_error("grounder '" + id +
                                 "' has no model file and no corpus to train one from "
                                 "(set STRATA_CORPUS or pass --corpus)");
      }
      const Corpus corpus = read_corpus(corpus_dir);
      std::cerr << "strata: no model file for grounder '" << id << "'; training " << instance.plugin
                << " on " << corpus.size() << " commands from " << corpus_dir.string() << "\n";
      TrainingData data;
      data.examples = corpus.all_examples();
      data.inventory = corpus.inventory();
      TrainOptions train_options;
      train_options.progress = options.training_progress;
      made->train(data, train_options);
      if (!model.empty()) {
        made->save(model);
        std::cerr << "strata: cached the model in " << model.string() << "\n";
      }
    }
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

Goal Session::bind(const std::string& goal_text) const {
  return bind_goal(parse_goal(goal_text), impl_->config.map, impl_->snapshot());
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
  try {
    report.lifted = parse_goal_label(best.level, best.label);
    report.grounded = bind_goal(report.lifted, impl_->config.map, impl_->snapshot());
  } catch (const std::exception& error) {
    report.message = std::string("cannot bind '") + to_string(best.level) + " " + best.label +
                     "': " + error.what();
    return report;
  }
  if (best.probability < floor) {
    report.message = "not understood: best reading '" + to_string(report.lifted) +
                     "' has probability " + std::to_string(best.probability) +
                     ", below the confidence floor " + std::to_string(floor);
    return report;
  }
  report.accepted = true;
  return report;
}

RunReport Session::run(const RunRequest& request) {
  RunReport report;
  report.body_id = impl_->body_id;
  report.final_pose = impl_->body->pose();
  report.states.push_back(impl_->body->observe());
  report.planner_id =
      request.planner_id.empty() ? impl_->config.default_planner : request.planner_id;
  const auto status = [&](CommandStatus value, const std::string& message) {
    if (request.on_status) request.on_status(value, message);
  };
  if (request.goal.empty() == request.command.empty()) {
    report.failure = "give exactly one of a goal or a command";
    return report;
  }
  if (!request.command.empty()) {
    GroundingReport grounding = ground(request.command, 5, request.min_confidence);
    report.grounding = grounding;
    if (!grounding.accepted) {
      report.failure = grounding.message;
      status(CommandStatus::kRejected, grounding.message);
      return report;
    }
    report.lifted = grounding.lifted;
    report.grounded = grounding.grounded;
    status(CommandStatus::kGrounded, to_string(grounding.grounded));
  } else {
    try {
      report.lifted = parse_goal(request.goal);
      report.grounded = bind_goal(report.lifted, impl_->config.map, impl_->body->observe());
    } catch (const std::exception& error) {
      report.failure = error.what();
      status(CommandStatus::kRejected, report.failure);
      return report;
    }
  }
  Planner& chosen = planner(report.planner_id);
  impl_->body->set_observer(request.on_sample);
  ExecutionOptions options;
  options.max_steps = impl_->config.max_steps;
  options.max_replans = impl_->config.max_replans;
  options.cancelled = request.cancelled;
  options.on_status = request.on_status;
  options.on_step = [this](const WorldState& state) { impl_->set_snapshot(state); };
  ExecutionReport execution;
  try {
    execution = execute_goal(*impl_->hierarchy, chosen, *impl_->body, report.grounded, options);
  } catch (...) {
    impl_->body->set_observer({});
    throw;
  }
  impl_->body->set_observer({});
  impl_->set_snapshot(impl_->body->observe());
  report.reached = execution.reached;
  report.preempted = execution.preempted();
  report.failure = execution.failure.detail;
  report.failure_kind = execution.failure.kind;
  report.plan_ms = execution.plan_ms;
  report.execute_ms = execution.execute_ms;
  report.steps = execution.steps;
  report.replans = execution.replans;
  report.executed = std::move(execution.executed);
  report.states = std::move(execution.states);
  report.plan_trace = std::move(execution.trace);
  report.telemetry = impl_->body->telemetry();
  report.final_pose = impl_->body->pose();
  if (report.reached) {
    status(CommandStatus::kSucceeded, "reached " + to_string(report.grounded) + " in " +
                                          std::to_string(report.steps) + " steps");
  } else if (report.preempted) {
    status(CommandStatus::kPreempted, "preempted after " + std::to_string(report.steps) + " steps");
  } else {
    status(CommandStatus::kFailed, report.failure);
  }
  return report;
}

}  // namespace strata
