#include "strata_dds/dds_bridge.hpp"

#include <unistd.h>

#include <iostream>
#include <sstream>

#include "strata_dds/messages.hpp"

namespace strata::dds {

namespace {

constexpr std::size_t kMaxIdBytes = 256;
constexpr std::size_t kTakeBatch = 32;
/// Samples the command readers hold before reliable flow control slows the writers down.
constexpr int kReaderMaxSamples = 256;

void warn(const std::string& message) {
  std::cerr << "[dds] " << message << "\n";
}

}  // namespace

DdsBridge::DdsBridge() = default;

DdsBridge::~DdsBridge() {
  cleanup();
}

ParameterSchema DdsBridge::parameter_schema() {
  const auto text = [](std::string name, std::string description, std::string value) {
    ParameterSpec spec;
    spec.name = std::move(name);
    spec.type = ParameterType::kString;
    spec.description = std::move(description);
    spec.default_value = std::move(value);
    return spec;
  };
  const auto integer = [](std::string name, std::string description, std::int64_t value,
                          double minimum, double maximum) {
    ParameterSpec spec;
    spec.name = std::move(name);
    spec.type = ParameterType::kInt;
    spec.description = std::move(description);
    spec.default_value = value;
    spec.minimum = minimum;
    spec.maximum = maximum;
    return spec;
  };
  const auto flag = [](std::string name, std::string description, bool value) {
    ParameterSpec spec;
    spec.name = std::move(name);
    spec.type = ParameterType::kBool;
    spec.description = std::move(description);
    spec.default_value = value;
    return spec;
  };
  ParameterSpec pose_rate;
  pose_rate.name = "pose_rate_hz";
  pose_rate.type = ParameterType::kDouble;
  pose_rate.description = "most pose samples published per second of wall time (0 = all)";
  pose_rate.default_value = 30.0;
  pose_rate.minimum = 0.0;
  pose_rate.maximum = 10000.0;
  ParameterSpec cmd_vel = text(
      "publish_cmd_vel",
      "publish the commanded velocity as geometry_msgs/Twist on rt/cmd_vel: true, false, or auto "
      "(when the served body drives a base by velocity)",
      "auto");
  cmd_vel.choices = {"auto", "true", "false"};
  return {
      integer("domain_id", "DDS domain id; -1 = ROS_DOMAIN_ID, or 0 when unset", -1, -1, 232),
      text("interfaces", "network interfaces, comma-separated (loopback only by default)", "lo"),
      text("peers", "unicast discovery addresses, comma-separated", ""),
      flag("allow_multicast", "use multicast discovery (off: loopback peers or `peers`)", false),
      integer("queue_depth", "commands waiting for execution; more are rejected ('queue full')", 16,
              1, 10000),
      integer("max_command_bytes", "longest accepted command text; longer ones are rejected", 4096,
              1, 1 << 20),
      integer("max_sample_bytes", "Cyclone drops samples larger than this (both directions)",
              2 * 1024 * 1024, 1024, 64 * 1024 * 1024),
      integer("remembered_ids", "request ids whose answers are kept for resending clients", 4096,
              16, 1 << 20),
      pose_rate,
      cmd_vel,
      text("frame_id", "frame of the published poses", "map"),
      flag("security", "DDS Security: authentication, access control and encryption", false),
      text("identity_ca", "security: identity CA certificate (PEM)", ""),
      text("identity_certificate", "security: this participant's certificate (PEM)", ""),
      text("private_key", "security: this participant's private key (PEM)", ""),
      text("permissions_ca", "security: permissions CA certificate (PEM)", ""),
      text("governance", "security: signed governance document (S/MIME)", ""),
      text("permissions", "security: signed permissions document (S/MIME)", ""),
      text("security_plugin_dir", "folder of Cyclone's security plugins; empty = Debian's", ""),
  };
}

void DdsBridge::configure(const PluginContext& context, const ParameterValues& parameters) {
  cleanup();
  const auto resolved = [&](const std::string& key) -> std::filesystem::path {
    const std::filesystem::path file = parameters.get_string(key);
    if (file.empty() || file.is_absolute()) return file;
    return context.config_dir / file;
  };
  NetworkOptions network;
  network.domain_id = static_cast<int>(parameters.get_int("domain_id"));
  network.interfaces = split_list(parameters.get_string("interfaces"));
  network.peers = split_list(parameters.get_string("peers"));
  network.allow_multicast = parameters.get_bool("allow_multicast");
  network.max_sample_bytes = parameters.get_int("max_sample_bytes");
  if (parameters.get_bool("security")) {
    SecurityFiles files;
    files.identity_ca = resolved("identity_ca");
    files.identity_certificate = resolved("identity_certificate");
    files.private_key = resolved("private_key");
    files.permissions_ca = resolved("permissions_ca");
    files.governance = resolved("governance");
    files.permissions = resolved("permissions");
    files.plugin_dir = resolved("security_plugin_dir");
    network.security = files;
  }
  max_command_bytes_ = static_cast<std::size_t>(parameters.get_int("max_command_bytes"));
  remembered_ids_ = static_cast<std::size_t>(parameters.get_int("remembered_ids"));
  const double pose_rate = parameters.get_double("pose_rate_hz");
  pose_period_s_ = pose_rate > 0.0 ? 1.0 / pose_rate : 0.0;
  frame_id_ = parameters.get_string("frame_id");
  std::ostringstream prefix;
  prefix << "srv" << std::hex << ::getpid() << "-"
         << (std::chrono::steady_clock::now().time_since_epoch().count() & 0xffffff) << "-";
  id_prefix_ = prefix.str();

  participant_ = std::make_unique<Participant>(network);
  const dds_entity_t pp = participant_->handle();
  const auto commands_qos = reliable_keep_all_qos(kReaderMaxSamples);
  const auto results_qos = reliable_keep_all_qos(DDS_LENGTH_UNLIMITED);
  const auto pose_qos = sensor_data_qos();
  command_reader_ = check_dds(
      dds_create_reader(pp, participant_->topic(std_msgs_msg_dds__String__desc, kCommandTopic),
                        commands_qos->get(), nullptr),
      "creating the reader of " + std::string(kCommandTopic));
  request_reader_ = check_dds(
      dds_create_reader(
          pp, participant_->topic(strata_msgs_msg_dds__CommandRequest__desc, kRequestTopic),
          commands_qos->get(), nullptr),
      "creating the reader of " + std::string(kRequestTopic));
  result_writer_ =
      check_dds(dds_create_writer(
                    pp, participant_->topic(strata_msgs_msg_dds__CommandResult__desc, kResultTopic),
                    results_qos->get(), nullptr),
                "creating the writer of " + std::string(kResultTopic));
  status_writer_ =
      check_dds(dds_create_writer(
                    pp, participant_->topic(strata_msgs_msg_dds__CommandStatus__desc, kStatusTopic),
                    results_qos->get(), nullptr),
                "creating the writer of " + std::string(kStatusTopic));
  pose_writer_ =
      check_dds(dds_create_writer(
                    pp, participant_->topic(geometry_msgs_msg_dds__PoseStamped__desc, kPoseTopic),
                    pose_qos->get(), nullptr),
                "creating the writer of " + std::string(kPoseTopic));
  cmd_vel_mode_ = parameters.get_string("publish_cmd_vel");
  if (cmd_vel_mode_ == "true") create_cmd_vel_writer();
  waitset_ = check_dds(dds_create_waitset(pp), "creating a DDS waitset");
  for (const dds_entity_t reader : {command_reader_, request_reader_}) {
    const dds_entity_t condition =
        check_dds(dds_create_readcondition(reader, DDS_ANY_STATE), "creating a DDS read condition");
    check_dds(dds_waitset_attach(waitset_, condition, reader), "attaching to the DDS waitset");
  }
}

void DdsBridge::create_cmd_vel_writer() {
  const auto default_qos = ros_default_qos();
  cmd_vel_writer_ = check_dds(
      dds_create_writer(participant_->handle(),
                        participant_->topic(geometry_msgs_msg_dds__Twist__desc, kCmdVelTopic),
                        default_qos->get(), nullptr),
      "creating the writer of " + std::string(kCmdVelTopic));
}

void DdsBridge::forward_base_velocity() {
  if (participant_ != nullptr && cmd_vel_mode_ == "auto" && cmd_vel_writer_ == 0)
    create_cmd_vel_writer();
}

void DdsBridge::cleanup() {
  participant_.reset();  // deletes every reader, writer, condition and waitset it owns
  command_reader_ = request_reader_ = result_writer_ = status_writer_ = 0;
  pose_writer_ = cmd_vel_writer_ = waitset_ = 0;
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
  if (request.id.empty()) {
    request.id = generated_id();
  } else if (const auto problem = command_text_problem(request.id, kMaxIdBytes)) {
    const std::string bad_id = *problem;
    request.id = generated_id();
    reject(request, "bad request id: " + bad_id);
    return;
  }
  if (repeat_answer(request.id)) return;
  if (const auto problem = command_text_problem(request.text, max_command_bytes_)) {
    // Never echo a huge or broken text back: keep a short, valid prefix for the client's logs.
    request.text = request.text.size() > 64 || command_text_problem(request.text, 1 << 20)
                       ? std::string("<malformed command>")
                       : request.text;
    reject(request, *problem);
    return;
  }
  publish_status(request.id, CommandStatus::kReceived, request.client);
  incoming->push_back(std::move(request));
}

void DdsBridge::reject(const CommandRequest& request, const std::string& message) {
  warn("rejected " + request.id + " from " + request.client + ": " + message);
  publish_status(request.id, CommandStatus::kRejected, message);
  CommandResult result;
  result.id = request.id;
  result.text = request.text;
  result.status = CommandStatus::kRejected;
  result.message = message;
  publish_result(result);
}

bool DdsBridge::repeat_answer(const std::string& id) {
  CommandStatus status = CommandStatus::kReceived;
  std::string message;
  std::unique_ptr<CommandResult> result;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto known = answered_.find(id);
    if (known == answered_.end()) return false;
    status = known->second.status;
    message = known->second.status_message;
    if (known->second.result) result = std::make_unique<CommandResult>(*known->second.result);
  }
  // A resend (the client heard nothing yet): say again what was last said.
  write_status(id, status, message);
  if (result) write_result(*result);
  return true;
}

DdsBridge::Answered& DdsBridge::remember(const std::string& id) {
  auto [entry, inserted] = answered_.try_emplace(id);
  if (inserted) {
    answer_order_.push_back(id);
    while (answer_order_.size() > remembered_ids_) {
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
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    Answered& answer = remember(id);
    answer.status = status;
    answer.status_message = message;
  }
  write_status(id, status, message);
}

void DdsBridge::publish_result(const CommandResult& result) {
  if (participant_ == nullptr) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    remember(result.id).result = std::make_unique<CommandResult>(result);
  }
  write_result(result);
}

void DdsBridge::write_status(const std::string& id, const CommandStatus status,
                             const std::string& message) {
  const std::string name = status_name(status);
  strata_msgs_msg_dds__CommandStatus_ sample{};
  sample.stamp = now_stamp();
  sample.id = const_cast<char*>(id.c_str());
  sample.status = static_cast<std::uint8_t>(status);
  sample.status_name = const_cast<char*>(name.c_str());
  sample.message = const_cast<char*>(message.c_str());
  const dds_return_t written = dds_write(status_writer_, &sample);
  if (written < 0) warn("publishing status of " + id + " failed: " + dds_strretcode(written));
}

void DdsBridge::write_result(const CommandResult& result) {
  const ResultSample sample(result);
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
  const geometry_msgs_msg_dds__PoseStamped_ pose = pose_sample(sample.pose, frame_id_.c_str());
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
