#pragma once
/// @file
/// The request ids a server has accepted, with a fingerprint of what each asked for, kept in
/// an append-only file so that a restarted server still knows them (at-most-once execution).

#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unordered_map>

#include "strata/bridge.hpp"

namespace strata::dds {

/// A stable 64-bit fingerprint (FNV-1a) of what a request asks for: its kind and its text.
std::uint64_t request_fingerprint(const CommandRequest& request);

class AcceptedIds {
 public:
  /// Reads `file` (creating it and its folders when missing); an empty path keeps the ids in
  /// memory only. Keeps the newest `capacity` ids. Throws std::runtime_error naming the file
  /// when it cannot be read or written.
  AcceptedIds(std::filesystem::path file, std::size_t capacity);

  /// The fingerprint recorded for `id`, or nullopt for an id never accepted.
  std::optional<std::uint64_t> find(const std::string& id) const;
  /// Records `id` (a valid UTF-8 id without control characters) and flushes it to the file,
  /// so it survives a SIGKILL right after.
  void add(const std::string& id, std::uint64_t fingerprint);

  std::size_t size() const { return fingerprints_.size(); }
  /// Lines of the file that could not be read (e.g. one cut short by a power loss).
  std::size_t skipped_lines() const { return skipped_lines_; }

 private:
  void insert(const std::string& id, std::uint64_t fingerprint);
  /// Rewrites the file with the ids kept in memory (when it has grown to twice that).
  void compact();

  std::filesystem::path file_;
  std::size_t capacity_;
  std::ofstream out_;
  std::size_t lines_in_file_ = 0;
  std::size_t skipped_lines_ = 0;
  std::unordered_map<std::string, std::uint64_t> fingerprints_;
  std::deque<std::string> order_;
};

}  // namespace strata::dds
