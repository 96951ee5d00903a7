#include "strata_dds/bridge_client.hpp"

#include <unistd.h>

#include <random>
#include <sstream>
#include <thread>

#include "strata_dds/messages.hpp"

namespace strata::dds {

namespace {

constexpr std::size_t kTakeBatch = 64;
/// The server's limit on request ids.
constexpr std::size_t kMaxRequestIdBytes = 256;

}  // namespace

BridgeClient::BridgeClient(ClientOptions options)
    : options_(std::move(options)), names_(topic_names(options_.robot_namespace)) {
  participant_ = std::make_unique<Participant>(options_.network);
  const dds_entity_t pp = participant_->handle();
  // Keep-all readers: a client must not lose the answer it waits for behind other clients'.
  const auto answers_qos = reliable_keep_all_qos(DDS_LENGTH_UNLIMITED);
  const auto writer_qos = reliable_keep_all_qos(DDS_LENGTH_UNLIMITED);
  const auto ros_qos = ros_default_qos();
  request_writer_ = check_dds(
      dds_create_writer(
          pp, participant_->topic(strata_msgs_msg_dds__CommandRequest__desc, names_.request),
          writer_qos->get(), nullptr),
      "creating the writer of " + names_.request);
  command_writer_ = check_dds(
      dds_create_writer(pp, participant_->topic(std_msgs_msg_dds__String__desc, names_.command),
                        ros_qos->get(), nullptr),
      "creating the writer of " + names_.command);
  result_reader_ = check_dds(
      dds_create_reader(
          pp, participant_->topic(strata_msgs_msg_dds__CommandResult__desc, names_.result),
          answers_qos->get(), nullptr),
      "creating the reader of " + names_.result);
  status_reader_ = check_dds(
      dds_create_reader(
          pp, participant_->topic(strata_msgs_msg_dds__CommandStatus__desc, names_.status),
          answers_qos->get(), nullptr),
      "creating the reader of " + names_.status);
  waitset_ = check_dds(dds_create_waitset(pp), "creating a DDS waitset");
  std::vector<dds_entity_t> readers{result_reader_, status_reader_};
  if (options_.listen_to_poses) {
    const auto pose_qos = sensor_data_qos();
    pose_reader_ = check_dds(
        dds_create_reader(
            pp, participant_->topic(geometry_msgs_msg_dds__PoseStamped__desc, names_.pose),
            pose_qos->get(), nullptr),
        "creating the reader of " + names_.pose);
    readers.push_back(pose_reader_);
  }
  for (const dds_entity_t reader : readers) {
    const dds_entity_t condition =
        check_dds(dds_create_readcondition(reader, DDS_ANY_STATE), "creating a read condition");
    check_dds(dds_waitset_attach(waitset_, condition, reader), "attaching to the DDS waitset");
  }
  std::random_device entropy;
  std::ostringstream prefix;
  prefix << options_.name << "-" << ::getpid() << "-" << std::hex << (entropy() & 0xffff) << "-";
  id_prefix_ = prefix.str();
}

BridgeClient::~BridgeClient() = default;

bool BridgeClient::server_matched() const {
  dds_publication_matched_status_t requests{};
  dds_subscription_matched_status_t results{};
  dds_subscription_matched_status_t statuses{};
  dds_get_publication_matched_status(request_writer_, &requests);
  dds_get_subscription_matched_status(result_reader_, &results);
  dds_get_subscription_matched_status(status_reader_, &statuses);
  return requests.current_count > 0 && results.current_count > 0 && statuses.current_count > 0;
}

bool BridgeClient::wait_for_server(const std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (server_matched()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string BridgeClient::next_id() {
  return id_prefix_ + std::to_string(next_id_++);
}

void BridgeClient::send(const CommandRequest& request) {
  const std::string client = request.client.empty() ? options_.name : request.client;
  strata_msgs_msg_dds__CommandRequest_ sample{};
  sample.id = const_cast<char*>(request.id.c_str());
  sample.text = const_cast<char*>(request.text.c_str());
  sample.is_goal = request.is_goal;
  sample.client = const_cast<char*>(client.c_str());
  check_dds(dds_write(request_writer_, &sample), "publishing on " + names_.request);
}

void BridgeClient::send_text(const std::string& text) {
  // The size limit is the server's to check; what no server accepts is refused here.
  if (const auto problem = command_text_problem(text, std::string::npos)) {
    throw std::invalid_argument("not sent: " + *problem);
  }
  std_msgs_msg_dds__String_ sample{};
  sample.data = const_cast<char*>(text.c_str());
  check_dds(dds_write(command_writer_, &sample), "publishing on " + names_.command);
}

std::vector<ClientEvent> BridgeClient::receive(const std::chrono::milliseconds timeout) {
  // Results first: a result lists its command's statuses up to it, so a status taken in the
  // same batch is either listed there already or came after it.
  std::vector<ClientEvent> events;
  take_results(&events);
  take_statuses(&events);
  if (pose_reader_ != 0) take_poses(&events);
  if (!events.empty()) return events;
  dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(std::max<std::int64_t>(0, timeout.count())));
  take_results(&events);
  take_statuses(&events);
  if (pose_reader_ != 0) take_poses(&events);
  return events;
}

void BridgeClient::take_results(std::vector<ClientEvent>* events) {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  for (;;) {
    const dds_return_t count = dds_take(result_reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (count <= 0) return;
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      events->push_back(
          result_event(*static_cast<const strata_msgs_msg_dds__CommandResult_*>(samples[i])));
    }
    dds_return_loan(result_reader_, samples, count);
  }
}

void BridgeClient::take_statuses(std::vector<ClientEvent>* events) {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  for (;;) {
    const dds_return_t count = dds_take(status_reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (count <= 0) return;
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      events->push_back(
          status_event(*static_cast<const strata_msgs_msg_dds__CommandStatus_*>(samples[i])));
    }
    dds_return_loan(status_reader_, samples, count);
  }
}

void BridgeClient::take_poses(std::vector<ClientEvent>* events) {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  for (;;) {
    const dds_return_t count = dds_take(pose_reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (count <= 0) return;
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* sample = static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(samples[i]);
      ClientEvent event;
      event.kind = ClientEvent::Kind::kPose;
      event.pose = pose_from_sample(*sample);
      event.stamp_s = static_cast<double>(sample->header.stamp.sec) +
                      1e-9 * static_cast<double>(sample->header.stamp.nanosec);
      events->push_back(std::move(event));
    }
    dds_return_loan(pose_reader_, samples, count);
  }
}

CallOutcome BridgeClient::call(const CommandRequest& request, const bool until_final,
                               const std::chrono::milliseconds timeout,
                               const std::function<void(const ClientEvent&)>& on_event) {
  if (const auto problem = command_text_problem(request.id, kMaxRequestIdBytes);
      problem && !request.id.empty()) {
    throw std::invalid_argument("request id not sent: " + *problem);
  }
  CallOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + timeout;
  auto last_heard = start;
  StatusLedger ledger;
  // Liveliness: the server's participant lease is a few seconds; when it runs out Cyclone
  // unmatches its endpoints, and waiting longer cannot bring an answer from that server.
  const bool was_matched = server_matched();
  send(request);
  while (std::chrono::steady_clock::now() < deadline) {
    if (was_matched && !server_matched()) {
      outcome.server_lost = true;
      outcome.problem = "lost the server on DDS domain " + std::to_string(domain_id()) +
                        " while waiting for " + request.id +
                        " (its liveliness lease ran out: it stopped or was killed); the "
                        "command's outcome is unknown";
      return outcome;
    }
    const auto now = std::chrono::steady_clock::now();
    const auto wait =
        std::min(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now),
                 options_.resend_after);
    for (const ClientEvent& heard : receive(std::max(wait, std::chrono::milliseconds(1)))) {
      if (heard.kind == ClientEvent::Kind::kPose || heard.id != request.id) continue;
      // A status held back behind a gap is not "heard": after resend_after the request goes
      // again, and the server's answer (its last result) lists the statuses missed.
      for (const ClientEvent& event : ledger.admit(heard)) {
        last_heard = std::chrono::steady_clock::now();
        if (on_event) on_event(event);
        if (event.kind == ClientEvent::Kind::kResult &&
            (!until_final || is_terminal(event.result.status))) {
          outcome.answered = true;
          outcome.result = event.result;
          return outcome;
        }
      }
    }
    if (std::chrono::steady_clock::now() - last_heard >= options_.resend_after) {
      send(request);
      ++outcome.resends;
      last_heard = std::chrono::steady_clock::now();
    }
  }
  outcome.problem =
      "no " + std::string(until_final ? "final " : "") + "result for " + request.id + " in time";
  return outcome;
}

}  // namespace strata::dds
