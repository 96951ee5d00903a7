#include "strata/runtime/command_server.hpp"

#include <cctype>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "strata/goal.hpp"
#include "strata/level.hpp"
#include "strata/runtime/scene_stream.hpp"
#include "strata/runtime/session.hpp"
#include "strata/stopwatch.hpp"

namespace strata {

/// A grounded command waiting for the worker.
struct QueuedCommand {
  CommandRequest request;
  std::vector<Goal> goals;  ///< the reading (lifted, in order); bound when it runs
  CommandResult answer;     ///< the grounding answer, completed with the run's figures
};

struct CommandServer::Impl {
  Impl(Session& session_in, Bridge& bridge_in, CommandServerOptions options_in)
      : session(session_in), bridge(bridge_in), options(std::move(options_in)) {}

  void handle(CommandRequest request);
  void stop_running(const CommandRequest& request);
  /// Fills `answer` from grounding or binding; false (with answer.message) when rejected.
  bool ground(const CommandRequest& request, CommandResult* answer, std::vector<Goal>* goals);
  void reject(CommandResult answer, const std::string& message);
  void work();
  void execute(QueuedCommand command);
  void publish_status(const std::string& id, CommandStatus status, const std::string& message) {
    bridge.publish_status(id, status, message);
    if (options.scene) options.scene->status(id, status, message);
  }
  void publish_result(const CommandResult& result) {
    bridge.publish_result(result);
    if (options.scene) options.scene->result(result);
  }
  void log(const std::string& line) const {
    if (options.log) options.log(line);
  }

  Session& session;
  Bridge& bridge;
  const CommandServerOptions options;

  mutable std::mutex mutex;  ///< guards queue, stopping, running_id, counters
  std::condition_variable wake;
  std::deque<QueuedCommand> queue;
  bool stopping = false;
  std::string running_id;
  std::atomic<bool> preempt_running{false};
  CommandServerCounters counters;
  std::thread worker;
};

bool CommandServer::is_stop_text(const std::string& text) {
  std::string word;
  for (const char c : text) {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!std::isspace(static_cast<unsigned char>(c)) &&
               !std::ispunct(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  return word == "stop" || word == "cancel";
}

CommandServer::CommandServer(Session& session, Bridge& bridge, CommandServerOptions options)
    : impl_(std::make_unique<Impl>(session, bridge, std::move(options))) {
  impl_->worker = std::thread([impl = impl_.get()] { impl->work(); });
}

CommandServer::~CommandServer() {
  std::deque<QueuedCommand> dropped;
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stopping = true;
    impl_->preempt_running = true;
    dropped.swap(impl_->queue);
  }
  impl_->wake.notify_all();
  impl_->worker.join();
  for (QueuedCommand& command : dropped) {
    command.answer.status = CommandStatus::kPreempted;
    command.answer.message = "the server stopped before this command ran";
    impl_->publish_status(command.request.id, CommandStatus::kPreempted, command.answer.message);
    impl_->publish_result(command.answer);
  }
}

void CommandServer::serve_once() {
  std::vector<CommandRequest> incoming;
  impl_->bridge.poll(&incoming, impl_->options.poll_timeout);
  for (CommandRequest& request : incoming) impl_->handle(std::move(request));
}

void CommandServer::serve(const std::atomic<bool>& stop) {
  while (!stop.load()) serve_once();
}

CommandServerCounters CommandServer::counters() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->counters;
}

void CommandServer::Impl::handle(CommandRequest request) {
  {
    const std::lock_guard<std::mutex> lock(mutex);
    ++counters.received;
  }
  if (!request.refusal.empty()) {  // the bridge refused it: answer and count it, run nothing
    CommandResult answer;
    answer.id = request.id;
    answer.text = request.text;
    reject(std::move(answer), request.refusal);
    return;
  }
  if (!request.is_goal && is_stop_text(request.text)) {
    stop_running(request);
    return;
  }
  CommandResult answer;
  std::vector<Goal> goals;
  const bool understood = ground(request, &answer, &goals);
  answer.status = CommandStatus::kGrounded;
  if (!understood) {
    const std::string message = answer.message;
    reject(std::move(answer), message);
    return;
  }
  if (options.ground_only) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      ++counters.grounded;
    }
    publish_status(request.id, CommandStatus::kGrounded, answer.grounded);
    publish_result(answer);
    return;
  }
  std::size_t waiting = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    waiting = queue.size();
  }
  // Only this thread adds to the queue, so the room seen here is still there below.
  if (waiting >= options.queue_depth) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      ++counters.queue_full;
    }
    reject(std::move(answer), "queue full (" + std::to_string(waiting) +
                                  " commands waiting; the limit is queue_depth " +
                                  std::to_string(options.queue_depth) + ")");
    return;
  }
  publish_status(request.id, CommandStatus::kGrounded, answer.grounded);
  publish_result(answer);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    ++counters.grounded;
    queue.push_back(QueuedCommand{std::move(request), std::move(goals), std::move(answer)});
  }
  wake.notify_one();
}

void CommandServer::Impl::stop_running(const CommandRequest& request) {
  std::string message;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (running_id.empty()) {
      message = "nothing is running";
    } else {
      preempt_running = true;
      message = "preempting " + running_id;
    }
  }
  log(request.id + ": " + request.text + " -> " + message);
  CommandResult result;
  result.id = request.id;
  result.text = request.text;
  result.status = CommandStatus::kSucceeded;
  result.message = message;
  publish_status(request.id, CommandStatus::kSucceeded, message);
  publish_result(result);
}

bool CommandServer::Impl::ground(const CommandRequest& request, CommandResult* answer,
                                 std::vector<Goal>* goals) {
  answer->id = request.id;
  answer->text = request.text;
  const auto start = std::chrono::steady_clock::now();
  try {
    if (request.is_goal) {
      const Goal lifted = parse_goal(request.text);
      const Goal grounded = session.bind(lifted);  // fails here if the world lacks a referent
      answer->ground_ms = milliseconds_since(start);
      answer->level = to_string(lifted.level);
      answer->lifted = label_of(lifted);
      answer->grounded = to_string(grounded);
      answer->probability = 1.0;
      *goals = {lifted};
      return true;
    }
    const GroundingReport report = session.ground(request.text, 5);
    answer->ground_ms = report.ground_ms > 0.0 ? report.ground_ms : milliseconds_since(start);
    if (!report.hypotheses.empty()) {
      answer->level = to_string(report.lifted.level);
      answer->lifted = label_of(report.lifted);
      answer->grounded = report.accepted ? to_string(report.grounded) : "";
      answer->probability = report.probability;
    }
    for (std::size_t i = 1; i < report.hypotheses.size(); ++i) {
      const GroundingHypothesis& hypothesis = report.hypotheses[i];
      CommandAlternative alternative{
          to_string(hypothesis.level), hypothesis.label, hypothesis.probability, {}};
      for (const GroundedGoal& later : hypothesis.then)
        alternative.then.push_back({to_string(later.level), later.label});
      answer->alternatives.push_back(std::move(alternative));
    }
    if (!report.accepted) {
      answer->message = report.message.empty() ? "not understood" : report.message;
      return false;
    }
    *goals = report.goals;
    return true;
  } catch (const std::exception& error) {
    answer->ground_ms = milliseconds_since(start);
    answer->message = error.what();
    return false;
  }
}

void CommandServer::Impl::reject(CommandResult answer, const std::string& message) {
  {
    const std::lock_guard<std::mutex> lock(mutex);
    ++counters.rejected;
  }
  log(answer.id + ": rejected: " + message);
  answer.status = CommandStatus::kRejected;
  answer.message = message;
  publish_status(answer.id, CommandStatus::kRejected, message);
  publish_result(answer);
}

void CommandServer::Impl::work() {
  for (;;) {
    QueuedCommand command;
    {
      std::unique_lock<std::mutex> lock(mutex);
      wake.wait(lock, [&] { return stopping || !queue.empty(); });
      if (stopping) return;
      command = std::move(queue.front());
      queue.pop_front();
      running_id = command.request.id;
      preempt_running = false;
    }
    execute(std::move(command));
    const std::lock_guard<std::mutex> lock(mutex);
    running_id.clear();
  }
}

void CommandServer::Impl::execute(QueuedCommand command) {
  const std::string id = command.request.id;
  CommandStatus last_status = CommandStatus::kPlanning;
  publish_status(id, CommandStatus::kPlanning, command.answer.grounded);
  RunRequest run;
  run.goals = std::move(command.goals);
  run.cancelled = [this] { return preempt_running.load(); };
  // The executor's phases: passed on once per change; this server is their only publisher.
  run.on_progress = [&](const CommandStatus status, const std::string& message) {
    if (status != last_status) {
      last_status = status;
      publish_status(id, status, message);
    }
  };
  run.on_sample = [this](const BodySample& sample) {
    bridge.publish_pose(sample);
    if (options.scene) options.scene->sample(sample);
  };
  if (options.scene) {
    SceneStream& scene = *options.scene;
    run.on_plan = [&scene, &id](const WorldState& start, const std::vector<PlanStep>& steps) {
      scene.plan(id, start, steps);
    };
    run.on_primitive = [&scene, &id](std::size_t index, PrimitiveAction action) {
      scene.primitive(id, index, action);
    };
    run.on_step = [&scene](const WorldState& observed) { scene.state(observed); };
  }
  CommandResult result = std::move(command.answer);
  try {
    const RunReport report = session.run(run);
    fill_command_result(report, &result);
    BodySample final_sample;
    final_sample.pose = report.final_pose;
    bridge.publish_pose(final_sample);
  } catch (const std::exception& error) {
    result.status = CommandStatus::kFailed;
    result.message = error.what();
  }
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (result.status == CommandStatus::kSucceeded) ++counters.succeeded;
    if (result.status == CommandStatus::kFailed) ++counters.failed;
    if (result.status == CommandStatus::kPreempted) ++counters.preempted;
    if (result.status == CommandStatus::kRejected) ++counters.rejected;
  }
  log(id + ": " + to_string(result.status) + ": " + result.message);
  publish_status(id, result.status, result.message);
  publish_result(result);
}

}  // namespace strata
