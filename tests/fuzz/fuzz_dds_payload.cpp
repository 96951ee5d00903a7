// libFuzzer target: DDS payloads as they arrive from the network. The first byte picks the
// topic type (command text, command request, status, result, pose); the rest is the sample's
// CDR body. It goes through Cyclone's own validation (dds_stream_normalize_data, which every
// received sample passes), is read into the generated C struct, and then through what the
// server and the clients do with it: the command-text checks, the request fingerprint, the
// decoding into Strata's values and the line/JSON the client programs print.
// With STRATA_FUZZ_SEED_DIR set, LLVMFuzzerInitialize writes well-formed samples of each type
// there as seeds (serialised with Cyclone's writer).
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "strata_dds/accepted_ids.hpp"
#include "strata_dds/client_events.hpp"
#include "strata_dds/event_format.hpp"
#include "strata_dds/messages.hpp"

namespace {

using strata::dds::ClientEvent;

const dds_topic_descriptor_t* const kTypes[] = {
    &std_msgs_msg_dds__String__desc, &strata_msgs_msg_dds__CommandRequest__desc,
    &strata_msgs_msg_dds__CommandStatus__desc, &strata_msgs_msg_dds__CommandResult__desc,
    &geometry_msgs_msg_dds__PoseStamped__desc};
constexpr std::size_t kTypeCount = sizeof kTypes / sizeof kTypes[0];
constexpr std::size_t kMaxIdBytes = 128;
constexpr std::size_t kMaxCommandBytes = 4096;

/// Both client outputs must be producible from anything a server sends.
void print_event(const ClientEvent& event) {
  const std::string line = strata::dds::event_line(event);
  const std::string json = strata::dds::event_json(event);
  if (json.empty() || json.front() != '{') __builtin_trap();
}

void use_sample(const std::size_t type, const void* data) {
  switch (type) {
    case 0: {
      const auto* sample = static_cast<const std_msgs_msg_dds__String_*>(data);
      const std::string text = sample->data == nullptr ? "" : sample->data;
      strata::dds::command_text_problem(text, kMaxCommandBytes);
      break;
    }
    case 1: {
      const auto* sample = static_cast<const strata_msgs_msg_dds__CommandRequest_*>(data);
      const strata::CommandRequest request = strata::dds::request_from_sample(*sample);
      strata::dds::request_fingerprint(request);
      const bool id_ok = !strata::dds::command_text_problem(request.id, kMaxIdBytes);
      const bool text_ok = !strata::dds::command_text_problem(request.text, kMaxCommandBytes);
      // What passes the checks is short, valid text: it must print as it is.
      if (id_ok && text_ok) {
        ClientEvent event;
        event.id = request.id;
        event.message = request.text;
        print_event(event);
      }
      break;
    }
    case 2: {
      const auto* sample = static_cast<const strata_msgs_msg_dds__CommandStatus_*>(data);
      print_event(strata::dds::status_event(*sample));
      break;
    }
    case 3: {
      // As a client shows it: the statuses it lists (put in order, repeats dropped), then it.
      const auto* sample = static_cast<const strata_msgs_msg_dds__CommandResult_*>(data);
      const ClientEvent event = strata::dds::result_event(*sample);
      strata::dds::StatusLedger ledger;
      std::size_t results = 0;
      for (const ClientEvent& shown : ledger.admit(event)) {
        print_event(shown);
        if (shown.kind == ClientEvent::Kind::kResult) ++results;
      }
      if (results != 1) __builtin_trap();  // a fresh ledger shows every result once
      break;
    }
    default: {
      const auto* sample = static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(data);
      ClientEvent event;
      event.kind = ClientEvent::Kind::kPose;
      event.pose = strata::dds::pose_from_sample(*sample);
      print_event(event);
    }
  }
}

/// A well-formed CDR body of `sample` of type `type`.
std::string serialised(const dds_topic_descriptor_t& type, const void* sample) {
  dds_ostream_t stream;
  dds_ostream_init(&stream, 0, CDR_ENC_VERSION_1);
  dds_stream_write(&stream, static_cast<const char*>(sample), type.m_ops);
  const std::string bytes(reinterpret_cast<const char*>(stream.m_buffer), stream.m_index);
  dds_ostream_fini(&stream);
  return bytes;
}

void write_seed(const std::string& directory, const std::string& name, const std::size_t type,
                const void* sample) {
  std::ofstream file(directory + "/" + name, std::ios::binary);
  file << static_cast<char>(type) << serialised(*kTypes[type], sample);
}

void write_seeds(const std::string& directory) {
  std_msgs_msg_dds__String_ text{};
  text.data = const_cast<char*>("take the chair to the blue room");
  write_seed(directory, "command_text", 0, &text);

  strata_msgs_msg_dds__CommandRequest_ request{};
  request.id = const_cast<char*>("cli-1");
  request.text = const_cast<char*>("L2 blockInRegion block0 roomIsBlue");
  request.is_goal = true;
  request.client = const_cast<char*>("strata-send");
  write_seed(directory, "request", 1, &request);

  strata_msgs_msg_dds__CommandStatus_ status{};
  status.id = const_cast<char*>("cli-1");
  status.status = 3;
  status.status_name = const_cast<char*>("planning");
  status.message = const_cast<char*>("L2 blockInRegion block0 roomIsBlue");
  status.sequence_number = 2;
  write_seed(directory, "status", 2, &status);

  strata::CommandResult result;
  result.id = "cli-1";
  result.text = "take the chair to the blue room";
  result.status = strata::CommandStatus::kSucceeded;
  result.level = "L2";
  result.lifted = "blockInRegion block0 roomIsBlue";
  result.alternatives = {{"L1", "blockInRegion block0 door0", 0.1, {{"L0", "goNorth"}}}};
  result.goals = {{"L2", "blockInRegion block0 roomIsBlue", "blockInRegion block0 room2", true, "",
                   "", 13, 0.2}};
  const std::vector<strata::dds::SentStatus> statuses{
      {0, strata::CommandStatus::kReceived, "strata-send", {}},
      {1, strata::CommandStatus::kGrounded, "blockInRegion block0 room2", {}},
      {2, strata::CommandStatus::kSucceeded, "", {}}};
  const strata::dds::ResultSample result_sample(result, statuses);
  write_seed(directory, "result", 3, result_sample.get());

  const auto pose = strata::dds::pose_sample({1.5, 2.5, 0.3}, "map");
  write_seed(directory, "pose", 4, &pose);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* directory = std::getenv("STRATA_FUZZ_SEED_DIR")) write_seeds(directory);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > (1u << 20)) return 0;
  const std::size_t type = data[0] % kTypeCount;
  const dds_topic_descriptor_t& descriptor = *kTypes[type];
  // Cyclone normalises in place, on a 4-byte aligned copy of the body.
  const auto body_size = static_cast<std::uint32_t>(size - 1);
  std::vector<std::uint32_t> body((body_size + 3) / 4 + 1, 0);
  std::memcpy(body.data(), data + 1, body_size);
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(reinterpret_cast<char*>(body.data()), &offset, body_size, false,
                                CDR_ENC_VERSION_1, descriptor.m_ops) == nullptr) {
    return 0;  // refused by Cyclone's validation, as on receipt
  }
  std::vector<std::uint64_t> sample((descriptor.m_size + 7) / 8, 0);
  dds_istream_t stream;
  dds_istream_init(&stream, body_size, body.data(), CDR_ENC_VERSION_1);
  dds_stream_read(&stream, reinterpret_cast<char*>(sample.data()), descriptor.m_ops);
  dds_istream_fini(&stream);
  use_sample(type, sample.data());
  dds_stream_free_sample(sample.data(), descriptor.m_ops);
  return 0;
}
