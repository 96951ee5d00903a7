#include "strata_dds/accepted_ids.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace strata::dds {

namespace {

/// One line per id: 16 hex digits, a space, the id. Ids have no control characters, so no
/// newline can be inside one.
std::optional<std::pair<std::string, std::uint64_t>> parse_line(const std::string& line) {
  if (line.size() < 18 || line[16] != ' ') return std::nullopt;
  std::uint64_t fingerprint = 0;
  for (std::size_t i = 0; i < 16; ++i) {
    const char c = line[i];
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (digit < 0) return std::nullopt;
    fingerprint = fingerprint * 16 + static_cast<std::uint64_t>(digit);
  }
  return std::make_pair(line.substr(17), fingerprint);
}

std::string format_line(const std::string& id, const std::uint64_t fingerprint) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fingerprint));
  return std::string(hex) + " " + id + "\n";
}

}  // namespace

std::uint64_t request_fingerprint(const CommandRequest& request) {
  std::uint64_t hash = 14695981039346656037ull;
  const auto mix = [&](const unsigned char byte) {
    hash ^= byte;
    hash *= 1099511628211ull;
  };
  mix(request.is_goal ? 'g' : 't');
  for (const char c : request.text) mix(static_cast<unsigned char>(c));
  return hash;
}

AcceptedIds::AcceptedIds(std::filesystem::path file, const std::size_t capacity)
    : file_(std::move(file)), capacity_(std::max<std::size_t>(1, capacity)) {
  if (file_.empty()) return;
  std::error_code error;
  if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path(), error);
  if (error) {
    throw std::runtime_error("dds: cannot make the folder of the accepted-ids record " +
                             file_.string() + ": " + error.message());
  }
  {
    std::ifstream in(file_);
    std::string line;
    while (in && std::getline(in, line)) {
      ++lines_in_file_;
      if (const auto entry = parse_line(line)) {
        insert(entry->first, entry->second);
      } else {
        ++skipped_lines_;
      }
    }
  }
  out_.open(file_, std::ios::app);
  if (!out_) {
    throw std::runtime_error("dds: cannot write the accepted-ids record " + file_.string() +
                             " (set the bridge's accepted_ids_file to a writable file, or "
                             "'none')");
  }
  if (lines_in_file_ > 2 * capacity_) compact();
}

std::optional<std::uint64_t> AcceptedIds::find(const std::string& id) const {
  const auto found = fingerprints_.find(id);
  if (found == fingerprints_.end()) return std::nullopt;
  return found->second;
}

void AcceptedIds::insert(const std::string& id, const std::uint64_t fingerprint) {
  const auto [entry, inserted] = fingerprints_.insert_or_assign(id, fingerprint);
  if (inserted) order_.push_back(id);
  while (order_.size() > capacity_) {
    fingerprints_.erase(order_.front());
    order_.pop_front();
  }
}

void AcceptedIds::add(const std::string& id, const std::uint64_t fingerprint) {
  insert(id, fingerprint);
  if (file_.empty()) return;
  out_ << format_line(id, fingerprint);
  out_.flush();  // in the kernel's hands: survives the process being killed
  if (!out_)
    throw std::runtime_error("dds: writing the accepted-ids record " + file_.string() + " failed");
  if (++lines_in_file_ > 2 * capacity_) compact();
}

void AcceptedIds::compact() {
  const std::filesystem::path temporary = file_.string() + ".tmp";
  {
    std::ofstream rewritten(temporary, std::ios::trunc);
    for (const std::string& id : order_) rewritten << format_line(id, fingerprints_.at(id));
    rewritten.flush();
    if (!rewritten) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      return;  // the old, longer file is still correct
    }
  }
  out_.close();
  std::error_code error;
  std::filesystem::rename(temporary, file_, error);
  out_.open(file_, std::ios::app);
  lines_in_file_ = error ? lines_in_file_ : order_.size();
}

}  // namespace strata::dds
