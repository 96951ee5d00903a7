#include "strata_dds/cyclone_config.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace strata::dds {

namespace {

std::string xml_escaped(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

std::string file_uri(const std::filesystem::path& file) {
  if (file.empty()) return "";
  return "file:" + xml_escaped(std::filesystem::absolute(file).lexically_normal().string());
}

bool is_loopback_name(const std::string& name) {
  return name == "lo" || name == "127.0.0.1" || name == "localhost";
}

void require_readable(const std::filesystem::path& file, const std::string& what) {
  if (file.empty()) throw std::invalid_argument("dds security: " + what + " is not set");
  std::ifstream stream(file);
  if (!stream) {
    throw std::invalid_argument("dds security: " + what + " '" + file.string() +
                                "' cannot be read");
  }
}

/// Strict dotted quad: four decimal parts 0..255, nothing else ("1.2.3" would otherwise be
/// read as 1.2.0.3 by the classic parsers).
bool is_dotted_quad(const std::string& text) {
  in_addr address{};
  return ::inet_pton(AF_INET, text.c_str(), &address) == 1;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "none" : text;
}

}  // namespace

std::vector<std::string> local_interface_names() {
  std::vector<std::string> names;
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return names;
  for (const ifaddrs* entry = list; entry != nullptr; entry = entry->ifa_next) {
    if (entry->ifa_name != nullptr &&
        std::find(names.begin(), names.end(), entry->ifa_name) == names.end()) {
      names.emplace_back(entry->ifa_name);
    }
  }
  ::freeifaddrs(list);
  return names;
}

int resolve_domain_id(const int configured) {
  if (configured >= 0) return configured;
  const char* const text = std::getenv("ROS_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 232) {
    throw std::invalid_argument(std::string("ROS_DOMAIN_ID='") + text +
                                "' is not a DDS domain id (expected an integer in 0..232)");
  }
  return static_cast<int>(value);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string current;
  for (const char c : text + ",") {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!current.empty()) items.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  return items;
}

std::filesystem::path default_security_plugin_dir() {
  return "/usr/lib/x86_64-linux-gnu/libddsc0debian";
}

void check_network_options(const NetworkOptions& options,
                           const std::vector<std::string>& existing_interfaces) {
  if (options.interfaces.empty()) {
    throw std::invalid_argument("dds: no network interface given (expected e.g. \"lo\")");
  }
  for (const std::string& name : options.interfaces) {
    const bool exists = std::find(existing_interfaces.begin(), existing_interfaces.end(), name) !=
                        existing_interfaces.end();
    if (!exists && !is_dotted_quad(name) && name != "localhost") {
      throw std::invalid_argument(
          "dds: network interface '" + name +
          "' does not exist on this host (it has: " + joined(existing_interfaces) + ")");
    }
  }
  for (const std::string& peer : options.peers) {
    if (!is_dotted_quad(peer)) {
      throw std::invalid_argument("dds: peer '" + peer +
                                  "' is not an IPv4 address (expected a dotted quad such as "
                                  "10.0.0.2: four numbers 0..255)");
    }
  }
  bool loopback_only = true;
  for (const std::string& name : options.interfaces) loopback_only &= is_loopback_name(name);
  if (!loopback_only && !options.allow_multicast && options.peers.empty()) {
    throw std::invalid_argument(
        "dds: interfaces are not loopback-only but allow_multicast is false and no peers are "
        "given, so no other host could be discovered (set allow_multicast: true or peers: ...)");
  }
  if (options.max_sample_bytes < 1024) {
    throw std::invalid_argument("dds: max_sample_bytes " +
                                std::to_string(options.max_sample_bytes) +
                                " is too small (expected >= 1024)");
  }
  if (options.security) {
    const SecurityFiles& files = *options.security;
    require_readable(files.identity_ca, "identity_ca");
    require_readable(files.identity_certificate, "identity_certificate");
    require_readable(files.private_key, "private_key");
    require_readable(files.permissions_ca, "permissions_ca");
    require_readable(files.governance, "governance");
    require_readable(files.permissions, "permissions");
  }
}

std::string cyclone_config_xml(const NetworkOptions& options) {
  std::ostringstream xml;
  xml << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\"><General><Interfaces>";
  for (const std::string& name : options.interfaces) {
    xml << "<NetworkInterface name=\"" << xml_escaped(name) << "\"/>";
  }
  xml << "</Interfaces><AllowMulticast>" << (options.allow_multicast ? "true" : "false")
      << "</AllowMulticast></General>";
  // Many clients on one host: each participant needs its own unicast port index.
  xml << "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex><Peers>";
  bool has_loopback = false;
  for (const std::string& name : options.interfaces) has_loopback |= is_loopback_name(name);
  if (has_loopback) xml << "<Peer address=\"127.0.0.1\"/>";
  for (const std::string& peer : options.peers) {
    xml << "<Peer address=\"" << xml_escaped(peer) << "\"/>";
  }
  xml << "</Peers></Discovery>";
  // A fixed write-history watermark: Cyclone's adaptive one stays at its 30 kB start while a
  // reader that never acknowledges keeps the writer retransmitting, and every later write then
  // blocks and times out, for all readers. The answer writers are keep-last (well below this).
  xml << "<Internal><MaxSampleSize>" << options.max_sample_bytes
      << "B</MaxSampleSize><Watermarks><WhcAdaptive>false</WhcAdaptive><WhcHigh>4MB</WhcHigh>"
         "<WhcHighInit>4MB</WhcHighInit></Watermarks></Internal>";
  if (options.security) {
    const SecurityFiles& files = *options.security;
    const std::filesystem::path plugin_dir =
        files.plugin_dir.empty() ? default_security_plugin_dir() : files.plugin_dir;
    const auto library = [&](const std::string& file, const std::string& name) {
      return "<Library path=\"" + xml_escaped((plugin_dir / file).string()) +
             "\" initFunction=\"init_" + name + "\" finalizeFunction=\"finalize_" + name + "\"/>";
    };
    xml << "<Security><Authentication>" << library("libdds_security_auth.so", "authentication")
        << "<IdentityCA>" << file_uri(files.identity_ca) << "</IdentityCA><IdentityCertificate>"
        << file_uri(files.identity_certificate) << "</IdentityCertificate><PrivateKey>"
        << file_uri(files.private_key) << "</PrivateKey></Authentication><AccessControl>"
        << library("libdds_security_ac.so", "access_control") << "<PermissionsCA>"
        << file_uri(files.permissions_ca) << "</PermissionsCA><Governance>"
        << file_uri(files.governance) << "</Governance><Permissions>" << file_uri(files.permissions)
        << "</Permissions></AccessControl><Cryptographic>"
        << library("libdds_security_crypto.so", "crypto") << "</Cryptographic></Security>";
  }
  xml << "</Domain></CycloneDDS>";
  return xml.str();
}

}  // namespace strata::dds
