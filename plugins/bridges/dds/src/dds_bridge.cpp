#include "strata_dds/dds_bridge.hpp"

#include <unistd.h>

#include <iostream>
#include <sstream>
#include <thread>

#include "strata_dds/messages.hpp"

namespace strata::dds {

namespace {

constexpr std::size_t kMaxIdBytes = 256;
/// A bad id up to this long is answered under itself (the client waits for it); a longer one
/// under a server id.
constexpr std::size_t kMaxEchoedIdBytes = 4096;
constexpr std::size_t kTakeBatch = 32;
/// Samples the command readers hold before reliable flow control slows the writers down.
constexpr int kReaderMaxSamples = 256;
/// Statuses and results the server keeps for retransmission. Keep-last so that a client that
/// stops reading (its history full, never acknowledging) cannot stall the answers to everybody
/// else; a client that misses one asks again and is answered from memory.
constexpr int kAnswerHistoryDepth = 1024;
/// Statuses of one command its results list (a command has a few: received, grounded, then a
/// planning and an executing per goal and its final one).
constexpr std::size_t kMaxListedStatuses = 64;

void warn(const std::string& message) {
  std::cerr << "[dds] " << message << "\n";
}

/// Reliable, transient-local, keep-last 1: a server that starts later still reads it.
std::unique_ptr<Qos> server_announcement_qos() {
  auto qos = std::make_unique<Qos>();
  dds_qset_reliability(qos->get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos->get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos->get(), DDS_HISTORY_KEEP_LAST, 1);
  return qos;
}

}  // namespace

DdsBridge::DdsBridge() = default;

DdsBridge::~DdsBridge() {
  cleanup();
}

ParameterSchema DdsBridge::parameter_schema() {
  return bridge_parameter_schema();
}

void DdsBridge::configure(const PluginContext& context, const ParameterValues& parameters) {
  cleanup();
  params_ = read_bridge_params(context, parameters);
  names_ = topic_names(params_.robot_namespace);
  pose_period_s_ = params_.pose_rate_hz > 0.0 ? 1.0 / params_.pose_rate_hz : 0.0;
  std::ostringstream prefix;
  prefix << "srv" << std::hex << ::getpid() << "-"
         << (std::chrono::steady_clock::now().time_since_epoch().count() & 0xffffff) << "-";
  id_prefix_ = prefix.str();

  participant_ = std::make_unique<Participant>(params_.network);
  // Permissions documents written before the announcement topic existed may not allow it:
  // then run without the one-server check rather than refuse to start.
  bool announce = true;
  try {
    participant_->topic(std_msgs_msg_dds__String__desc, names_.server);
  } catch (const DdsError& error) {
    if (!params_.network.security) throw;
    announce = false;
    warn(std::string(error.what()) + ": the permissions do not allow " + names_.server +
         ", so this server cannot check for another one serving the same robot");
  }
  if (announce) refuse_if_already_served();
  accepted_ = std::make_unique<AcceptedIds>(params_.accepted_ids_file, params_.remembered_ids);
  const dds_entity_t pp = participant_->handle();
  const auto commands_qos = reliable_keep_all_qos(kReaderMaxSamples);
  const auto results_qos = reliable_keep_last_qos(kAnswerHistoryDepth);
  const auto pose_qos = sensor_data_qos();
  const auto default_qos = ros_default_qos();
  const auto reader = [&](const dds_topic_descriptor_t& type, const std::string& name,
                          const Qos& qos) {
    return check_dds(dds_create_reader(pp, participant_->topic(type, name), qos.get(), nullptr),
                     "creating the reader of " + name);
  };
  const auto writer = [&](const dds_topic_descriptor_t& type, const std::string& name,
                          const Qos& qos) {
    return check_dds(dds_create_writer(pp, participant_->topic(type, name), qos.get(), nullptr),
                     "creating the writer of " + name);
  };
  command_reader_ = reader(std_msgs_msg_dds__String__desc, names_.command, *commands_qos);
  request_reader_ =
      reader(strata_msgs_msg_dds__CommandRequest__desc, names_.request, *commands_qos);
  result_writer_ = writer(strata_msgs_msg_dds__CommandResult__desc, names_.result, *results_qos);
  status_writer_ = writer(strata_msgs_msg_dds__CommandStatus__desc, names_.status, *results_qos);
  pose_writer_ = writer(geometry_msgs_msg_dds__PoseStamped__desc, names_.pose, *pose_qos);
  if (params_.publish_cmd_vel == "true") {
    cmd_vel_writer_ = writer(geometry_msgs_msg_dds__Twist__desc, names_.cmd_vel, *default_qos);
  }
  waitset_ = check_dds(dds_create_waitset(pp), "creating a DDS waitset");
  for (const dds_entity_t command_reader : {command_reader_, request_reader_}) {
    const dds_entity_t condition = check_dds(
        dds_create_readcondition(command_reader, DDS_ANY_STATE), "creating a DDS read condition");
    check_dds(dds_waitset_attach(waitset_, condition, command_reader),
              "attaching to the DDS waitset");
  }
  if (announce) announce_server();
}

std::string DdsBridge::server_description() const {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  return "strata serve (pid " + std::to_string(::getpid()) + " on " + host + ", namespace '" +
         (params_.robot_namespace.empty() ? std::string("/") : "/" + params_.robot_namespace) +
         "', DDS domain " + std::to_string(participant_->domain_id()) + ")";
}

void DdsBridge::refuse_if_already_served() {
  if (params_.startup_check_s <= 0.0) return;
  const auto qos = server_announcement_qos();
  const dds_entity_t reader = check_dds(
      dds_create_reader(participant_->handle(),
                        participant_->topic(std_msgs_msg_dds__String__desc, names_.server),
                        qos->get(), nullptr),
      "creating the reader of " + names_.server);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(params_.startup_check_s));
  std::string other;
  while (other.empty() && std::chrono::steady_clock::now() < deadline) {
    void* samples[1] = {};
    dds_sample_info_t infos[1];
    const dds_return_t count = dds_take(reader, samples, infos, 1, 1);
    if (count > 0) {
      const auto* sample = static_cast<const std_msgs_msg_dds__String_*>(samples[0]);
      if (infos[0].valid_data && infos[0].instance_state == DDS_IST_ALIVE)
        other = sample->data == nullptr ? "another strata serve" : sample->data;
      dds_return_loan(reader, samples, count);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  // A server killed a moment ago still looks alive until its participant's lease (3 s) runs
  // out: give it that long to go away before refusing.
  const auto lease_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(4);
  while (!other.empty() && std::chrono::steady_clock::now() < lease_deadline) {
    dds_subscription_matched_status_t matched{};
    dds_get_subscription_matched_status(reader, &matched);
    if (matched.current_count == 0) other.clear();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  dds_delete(reader);
  if (!other.empty()) {
    throw DdsError("dds: " + other +
                   " already serves this robot; a second server would run every "
                   "command twice (stop that one, or give this one another `namespace` or domain)");
  }
}

void DdsBridge::announce_server() {
  const auto qos = server_announcement_qos();
  server_writer_ = check_dds(
      dds_create_writer(participant_->handle(),
                        participant_->topic(std_msgs_msg_dds__String__desc, names_.server),
                        qos->get(), nullptr),
      "creating the writer of " + names_.server);
  const std::string description = server_description();
  std_msgs_msg_dds__String_ sample{};
  sample.data = const_cast<char*>(description.c_str());
  check_dds(dds_write(server_writer_, &sample), "announcing the server on " + names_.server);
}

void DdsBridge::create_cmd_vel_writer() {
  const auto default_qos = ros_default_qos();
  cmd_vel_writer_ = check_dds(
      dds_create_writer(participant_->handle(),
                        participant_->topic(geometry_msgs_msg_dds__Twist__desc, names_.cmd_vel),
                        default_qos->get(), nullptr),
      "creating the writer of " + names_.cmd_vel);
}

void DdsBridge::forward_base_velocity() {
  if (participant_ != nullptr && params_.publish_cmd_vel == "auto" && cmd_vel_writer_ == 0)
    create_cmd_vel_writer();
}

void DdsBridge::cleanup() {
  participant_.reset();  // deletes every reader, writer, condition and waitset it owns
  command_reader_ = request_reader_ = result_writer_ = status_writer_ = 0;
  pose_writer_ = cmd_vel_writer_ = waitset_ = server_writer_ = 0;
  accepted_.reset();
  const std::lock_guard<std::mutex> lock(mutex_);
  answered_.clear();
  answer_order_.clear();
}

void DdsBridge::poll(std::vector<CommandRequest>* incoming,
                     const std::chrono::milliseconds timeout) {
  if (participant_ == nullptr) throw std::logic_error("dds bridge: poll before configure");
  const dds_return_t woken = dds_waitset_wait(
      waitset_, nullptr, 0,
      DDS_MSECS(std::max<std::int64_t>(0, static_cast<std::int64_t>(timeout.count()))));
  if (woken < 0) warn(std::string("waiting for commands failed: ") + dds_strretcode(woken));
  take_commands(incoming);
  take_requests(incoming);
}

void DdsBridge::take_commands(std::vector<CommandRequest>* incoming) {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  for (;;) {
    const dds_return_t count = dds_take(command_reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (count <= 0) {
      if (count < 0) warn(std::string("taking commands failed: ") + dds_strretcode(count));
      return;
    }
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* sample = static_cast<const std_msgs_msg_dds__String_*>(samples[i]);
      CommandRequest request;
      request.text = sample->data == nullptr ? "" : sample->data;
      std::ostringstream client;
      client << "ros-writer-" << std::hex << infos[i].publication_handle;
      request.client = client.str();
      admit(std::move(request), incoming);
    }
    dds_return_loan(command_reader_, samples, count);
  }
}

void DdsBridge::take_requests(std::vector<CommandRequest>* incoming) {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  for (;;) {
    const dds_return_t count = dds_take(request_reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (count <= 0) {
      if (count < 0) warn(std::string("taking requests failed: ") + dds_strretcode(count));
      return;
    }
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      admit(request_from_sample(
                *static_cast<const strata_msgs_msg_dds__CommandRequest_*>(samples[i])),
            incoming);
    }
    dds_return_loan(request_reader_, samples, count);
  }
}

void DdsBridge::admit(CommandRequest request, std::vector<CommandRequest>* incoming) {
  const std::uint64_t fingerprint = request_fingerprint(request);
  if (request.id.empty()) {
    request.id = generated_id();
  } else if (repeat_answer(request, fingerprint)) {
    return;
  } else if (const auto problem = command_text_problem(request.id, kMaxIdBytes)) {
    // Answer under the id the client sent (it matches on it), unless it is absurdly long.
    if (request.id.size() > kMaxEchoedIdBytes) request.id = generated_id();
    refuse(std::move(request), "bad request id: " + *problem, incoming);
    return;
  } else if (const auto earlier = accepted_->find(request.id)) {
    // Not in memory but in the durable record: an earlier run of this server accepted it.
    refuse(std::move(request),
           std::string("request id was already accepted by an earlier run of this server "
                       "(before a restart)") +
               (*earlier == fingerprint ? "" : " for a different command") +
               "; it is not run again (at most once): send it with a new id to run it",
           incoming);
    return;
  }
  if (const auto problem = command_text_problem(request.text, params_.max_command_bytes)) {
    // Never echo a huge or broken text back: keep a short, valid prefix for the client's logs.
    request.text = request.text.size() > 64 || command_text_problem(request.text, 1 << 20)
                       ? std::string("<malformed command>")
                       : request.text;
    refuse(std::move(request), *problem, incoming);
    return;
  }
  accepted_->add(request.id, fingerprint);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    remember(request.id).fingerprint = fingerprint;
  }
  publish_status(request.id, CommandStatus::kReceived, request.client);
  incoming->push_back(std::move(request));
}

void DdsBridge::refuse(CommandRequest request, const std::string& message,
                       std::vector<CommandRequest>* incoming) {
  {
    // Resends of the same refused request are answered from memory (the rejection the server
    // publishes for it), not refused again.
    const std::lock_guard<std::mutex> lock(mutex_);
    remember(request.id).fingerprint = request_fingerprint(request);
  }
  request.refusal = message;
  incoming->push_back(std::move(request));
}

void DdsBridge::refuse_reused_id(const CommandRequest& request, const std::string& message) {
  warn("refused " + request.id + " from " + request.client + ": " + message);
  // The only status of this answer (the id's own statuses belong to the other command).
  const std::vector<SentStatus> statuses{{0, CommandStatus::kRejected, message, now_stamp()}};
  write_status(request.id, statuses.front());
  CommandResult result;
  result.id = request.id;
  result.text = request.text.size() > 64 ? request.text.substr(0, 64) + "..." : request.text;
  result.status = CommandStatus::kRejected;
  result.message = message;
  write_result(result, statuses);
}

bool DdsBridge::repeat_answer(const CommandRequest& request, const std::uint64_t fingerprint) {
  std::vector<SentStatus> statuses;
  std::unique_ptr<CommandResult> result;
  std::string used_for;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto known = answered_.find(request.id);
    if (known == answered_.end()) return false;
    if (known->second.fingerprint && *known->second.fingerprint != fingerprint) {
      used_for = known->second.result ? known->second.result->text : std::string("another command");
    } else {
      statuses = known->second.statuses;
      if (known->second.result) result = std::make_unique<CommandResult>(*known->second.result);
    }
  }
  if (!used_for.empty()) {
    refuse_reused_id(request, "request id '" + request.id + "' was already used for '" + used_for +
                                  "'; a request id names one command (send this one with a new "
                                  "id; the same id and text again repeats the first answer)");
    return true;
  }
  // A resend (the client heard nothing yet, missed a status, or asks again): say again what was
  // last said; the result lists every status so far.
  if (!statuses.empty()) write_status(request.id, statuses.back());
  if (result) write_result(*result, statuses);
  return true;
}

DdsBridge::Answered& DdsBridge::remember(const std::string& id) {
  auto [entry, inserted] = answered_.try_emplace(id);
  if (inserted) {
    answer_order_.push_back(id);
    while (answer_order_.size() > params_.remembered_ids) {
      answered_.erase(answer_order_.front());
      answer_order_.pop_front();
    }
  }
  return answered_.at(id);
}

std::string DdsBridge::generated_id() {
  return id_prefix_ + std::to_string(next_id_++);
}

void DdsBridge::publish_status(const std::string& id, const CommandStatus status,
                               const std::string& message) {
  if (participant_ == nullptr) return;
  SentStatus sent{0, status, message, now_stamp()};
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    Answered& answer = remember(id);
    sent.sequence = answer.next_sequence++;
    answer.statuses.push_back(sent);
    if (answer.statuses.size() > kMaxListedStatuses) answer.statuses.erase(answer.statuses.begin());
  }
  write_status(id, sent);
}

void DdsBridge::publish_result(const CommandResult& result) {
  if (participant_ == nullptr) return;
  std::vector<SentStatus> statuses;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    Answered& answer = remember(result.id);
    answer.result = std::make_unique<CommandResult>(result);
    statuses = answer.statuses;
  }
  write_result(result, statuses);
}

void DdsBridge::write_status(const std::string& id, const SentStatus& status) {
  const std::string name = status_name(status.status);
  const strata_msgs_msg_dds__CommandStatus_ sample = status_sample(id, status, name);
  const dds_return_t written = dds_write(status_writer_, &sample);
  if (written < 0) warn("publishing status of " + id + " failed: " + dds_strretcode(written));
}

void DdsBridge::write_result(const CommandResult& result, const std::vector<SentStatus>& statuses) {
  const ResultSample sample(result, statuses);
  const dds_return_t written = dds_write(result_writer_, sample.get());
  if (written < 0)
    warn("publishing result of " + result.id + " failed: " + dds_strretcode(written));
}

void DdsBridge::publish_pose(const BodySample& sample) {
  if (participant_ == nullptr) return;
  {
    const auto now = std::chrono::steady_clock::now();
    const std::lock_guard<std::mutex> lock(mutex_);
    if (pose_period_s_ > 0.0 &&
        std::chrono::duration<double>(now - last_pose_time_).count() < pose_period_s_) {
      return;
    }
    last_pose_time_ = now;
  }
  const geometry_msgs_msg_dds__PoseStamped_ pose =
      pose_sample(sample.pose, params_.frame_id.c_str());
  const dds_return_t written = dds_write(pose_writer_, &pose);
  if (written < 0) warn(std::string("publishing the pose failed: ") + dds_strretcode(written));
  if (cmd_vel_writer_ != 0) {
    const geometry_msgs_msg_dds__Twist_ twist = twist_sample(sample);
    const dds_return_t sent = dds_write(cmd_vel_writer_, &twist);
    if (sent < 0) warn(std::string("publishing cmd_vel failed: ") + dds_strretcode(sent));
  }
}

}  // namespace strata::dds

STRATA_PLUGIN(strata::dds::DdsBridge, kBridge, "dds", "0.1.0",
              "Cyclone DDS bridge: ROS 2-compatible command, result, status and pose topics")
