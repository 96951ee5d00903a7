#pragma once
/// @file
/// MCAP recordings (the public log format Foxglove and ROS 2 read): a writer that takes channel
/// messages and a reader for `strata replay` and tests. Messages go in uncompressed chunks with
/// message indexes; the summary holds the schemas, channels, statistics and chunk indexes, so a
/// reader can seek by time. Every chunk and the summary carry a CRC32.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/message_channels.hpp"

namespace strata {

/// A recording that cannot be written or read; the message names the file and what was wrong.
class STRATA_EXPORT McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes a recording atomically: everything goes to a temporary file beside `file`, which is
/// flushed to disk and renamed to `file` by close(). A run killed before close() leaves no
/// `file` (only the temporary one, named `.<file>.partial-<pid>`).
class STRATA_EXPORT McapWriter : public PublishesChannels {
 public:
  /// Chunks are closed when their records reach `chunk_bytes`. Throws McapError when the
  /// folder is missing or not writable.
  explicit McapWriter(std::filesystem::path file, std::size_t chunk_bytes = 1 << 20);
  ~McapWriter() override;  ///< closes, if close() was not called (errors are then only logged)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  void advertise_channels(const std::vector<MessageChannel>& channels) override;
  void publish_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                       const std::string& payload) override;
  /// Writes the last chunk, the summary and the footer, syncs and renames. Throws McapError.
  void close();
  const std::filesystem::path& file() const;
  std::uint64_t message_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::string data;
};

/// A recording read through its summary: channels, counts and messages by time.
class STRATA_EXPORT McapReader {
 public:
  /// Reads the footer, summary and chunk indexes and checks their CRCs. Throws McapError
  /// naming the file and the offset of what is wrong (not MCAP, truncated, bad CRC, ...).
  explicit McapReader(std::filesystem::path file);
  ~McapReader();

  const std::vector<MessageChannel>& channels() const;  ///< with their schemas
  std::uint64_t message_count() const;
  std::map<std::uint16_t, std::uint64_t> message_counts() const;  ///< per channel
  std::uint64_t start_time_ns() const;
  std::uint64_t end_time_ns() const;
  std::size_t chunk_count() const;
  /// Every message with log time in [start_ns, end_ns], in log-time order; only the chunks
  /// overlapping the range are read (and CRC-checked).
  std::vector<McapMessage> messages(std::uint64_t start_ns = 0,
                                    std::uint64_t end_ns = UINT64_MAX) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strata
