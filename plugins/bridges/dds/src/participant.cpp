#include "strata_dds/participant.hpp"

#include <mutex>

namespace strata::dds {

dds_return_t check_dds(const dds_return_t code, const std::string& what) {
  if (code < 0) throw DdsError(what + ": " + dds_strretcode(code));
  return code;
}

Qos::Qos() : qos_(dds_create_qos()) {}
Qos::~Qos() {
  dds_delete_qos(qos_);
}

std::unique_ptr<Qos> ros_default_qos() {
  auto qos = std::make_unique<Qos>();
  dds_qset_reliability(qos->get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos->get(), DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos->get(), DDS_HISTORY_KEEP_LAST, 10);
  return qos;
}

std::unique_ptr<Qos> sensor_data_qos() {
  auto qos = std::make_unique<Qos>();
  dds_qset_reliability(qos->get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(qos->get(), DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos->get(), DDS_HISTORY_KEEP_LAST, 5);
  return qos;
}

std::unique_ptr<Qos> reliable_keep_all_qos(const int max_samples) {
  auto qos = std::make_unique<Qos>();
  dds_qset_reliability(qos->get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos->get(), DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos->get(), DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(qos->get(), max_samples, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  // Above Cyclone's SynchronousDeliveryPriorityThreshold (0): readers get these samples on the
  // receive thread itself instead of through a delivery thread, one hand-off less per hop
  // (measured: command -> result p90 3 ms -> 0.3 ms on a busy 2-core machine).
  dds_qset_transport_priority(qos->get(), 1);
  return qos;
}

std::unique_ptr<Qos> reliable_keep_last_qos(const int depth) {
  auto qos = reliable_keep_all_qos(DDS_LENGTH_UNLIMITED);
  dds_qset_history(qos->get(), DDS_HISTORY_KEEP_LAST, depth);
  return qos;
}

// Cyclone keeps one domain instance per id and process; it is created from our XML once and
// deleted with its last participant.
struct Participant::Domain {
  int id = 0;
  std::string config;
  dds_entity_t handle = 0;
  ~Domain() { dds_delete(handle); }
};

namespace {

std::mutex& domains_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::string normalized_namespace(const std::string& robot_namespace) {
  const std::size_t begin = robot_namespace.find_first_not_of('/');
  if (begin == std::string::npos) return "";
  const std::size_t end = robot_namespace.find_last_not_of('/');
  return robot_namespace.substr(begin, end - begin + 1);
}

std::string namespace_problem(const std::string& robot_namespace) {
  const std::string name = normalized_namespace(robot_namespace);
  bool part_start = true;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (c == '/') {
      if (part_start) return "namespace '" + robot_namespace + "' has an empty part ('//')";
      part_start = true;
      continue;
    }
    if (!letter && !digit) {
      return "namespace '" + robot_namespace + "' has '" + std::string(1, c) + "' at byte " +
             std::to_string(i) + " (ROS 2 namespaces use letters, digits, '_' and '/')";
    }
    if (part_start && digit) {
      return "namespace '" + robot_namespace + "' has a part starting with a digit at byte " +
             std::to_string(i) + " (ROS 2 names may not)";
    }
    part_start = false;
  }
  return "";
}

TopicNames topic_names(const std::string& robot_namespace) {
  if (const std::string problem = namespace_problem(robot_namespace); !problem.empty()) {
    throw std::invalid_argument("dds: " + problem);
  }
  const std::string name = normalized_namespace(robot_namespace);
  const std::string prefix = name.empty() ? "rt/" : "rt/" + name + "/";
  TopicNames names;
  names.command = prefix + "strata/command";
  names.request = prefix + "strata/request";
  names.result = prefix + "strata/result";
  names.status = prefix + "strata/status";
  names.pose = prefix + "strata/pose";
  names.cmd_vel = prefix + "cmd_vel";
  names.server = prefix + "strata/server";
  return names;
}

Participant::Participant(const NetworkOptions& options) {
  check_network_options(options);
  domain_id_ = resolve_domain_id(options.domain_id);
  const std::string config = cyclone_config_xml(options);
  {
    static std::map<int, std::weak_ptr<Domain>> domains;
    const std::lock_guard<std::mutex> lock(domains_mutex());
    domain_ = domains[domain_id_].lock();
    if (domain_ && domain_->config != config) {
      throw DdsError("DDS domain " + std::to_string(domain_id_) +
                     " is already open in this process with another configuration");
    }
    if (!domain_) {
      auto domain = std::make_shared<Domain>();
      domain->id = domain_id_;
      domain->config = config;
      domain->handle = dds_create_domain(static_cast<dds_domainid_t>(domain_id_), config.c_str());
      if (domain->handle < 0) {
        throw DdsError("cannot create DDS domain " + std::to_string(domain_id_) + ": " +
                       dds_strretcode(domain->handle) + " (check the network interfaces: " +
                       std::to_string(options.interfaces.size()) + " given)");
      }
      domains[domain_id_] = domain;
      domain_ = domain;
    }
  }
  // A short lease, so a client that vanishes is forgotten within seconds.
  const Qos qos;
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, DDS_SECS(3));
  participant_ =
      dds_create_participant(static_cast<dds_domainid_t>(domain_id_), qos.get(), nullptr);
  if (participant_ < 0) {
    const std::string reason = dds_strretcode(participant_);
    domain_.reset();
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(domain_id_) +
                   ": " + reason +
                   (options.security ? " (DDS Security is on: check the identity certificate, "
                                       "private key, governance and permissions documents)"
                                     : ""));
  }
}

Participant::~Participant() {
  dds_delete(participant_);
  const std::lock_guard<std::mutex> lock(domains_mutex());
  domain_.reset();
}

dds_entity_t Participant::topic(const dds_topic_descriptor_t& descriptor, const std::string& name) {
  const auto found = topics_.find(name);
  if (found != topics_.end()) return found->second;
  const dds_entity_t topic =
      check_dds(dds_create_topic(participant_, &descriptor, name.c_str(), nullptr, nullptr),
                "creating DDS topic " + name);
  topics_[name] = topic;
  return topic;
}

}  // namespace strata::dds
