// MCAP writer and reader (the format: magic, records of opcode + length + content, chunks,
// message indexes, a summary section with offsets, a footer, the magic again).
#include "strata/runtime/mcap_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>

namespace strata {

namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::size_t kMagicBytes = sizeof(kMagic);
enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
constexpr std::size_t kFooterRecordBytes = 1 + 8 + 8 + 8 + 4;

/// CRC-32 (IEEE, reflected), as zlib computes it; `crc` continues an earlier value.
std::uint32_t crc32(const char* data, std::size_t size, std::uint32_t crc = 0) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> entries{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t value = i;
      for (int bit = 0; bit < 8; ++bit)
        value = (value & 1) ? 0xEDB88320u ^ (value >> 1) : value >> 1;
      entries[i] = value;
    }
    return entries;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i)
    crc = table[(crc ^ static_cast<std::uint8_t>(data[i])) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void put_u8(std::string& out, std::uint8_t value) {
  out.push_back(static_cast<char>(value));
}
template <typename T>
void put_le(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}
void put_string(std::string& out, const std::string& text) {
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
  out += text;
}
std::string record(std::uint8_t opcode, const std::string& content) {
  std::string out;
  put_u8(out, opcode);
  put_le<std::uint64_t>(out, content.size());
  out += content;
  return out;
}
template <typename Value>
std::string u16_map(const std::map<std::uint16_t, Value>& entries) {
  std::string body;
  for (const auto& [key, value] : entries) {
    put_le<std::uint16_t>(body, key);
    put_le<Value>(body, value);
  }
  std::string out;
  put_string(out, body);
  return out;
}

/// Reads little-endian fields of a record, throwing McapError (file and offset) past its end.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::uint64_t base_offset, const fs::path& file)
      : bytes_(bytes), base_(base_offset), file_(file) {}
  bool done() const { return position_ >= bytes_.size(); }
  std::size_t position() const { return position_; }
  void need(std::uint64_t count, const char* what) const {
    if (count > bytes_.size() - position_) {
      throw McapError(file_.string() + ": truncated " + what + " at byte " +
                      std::to_string(base_ + position_) + " (" + std::to_string(count) +
                      " bytes needed, " + std::to_string(bytes_.size() - position_) + " left)");
    }
  }
  template <typename T>
  T le(const char* what) {
    need(sizeof(T), what);
    T value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      value |= static_cast<T>(static_cast<std::uint8_t>(bytes_[position_ + i])) << (8 * i);
    position_ += sizeof(T);
    return value;
  }
  std::string bytes(std::uint64_t count, const char* what) {
    need(count, what);
    std::string out = bytes_.substr(position_, count);
    position_ += count;
    return out;
  }
  std::string text(const char* what) { return bytes(le<std::uint32_t>(what), what); }

 private:
  const std::string& bytes_;
  std::uint64_t base_;
  const fs::path& file_;
  std::size_t position_ = 0;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Writer

struct McapWriter::Impl {
  fs::path file;
  fs::path partial;
  std::size_t chunk_bytes;
  int fd = -1;
  std::uint64_t offset = 0;  ///< bytes written so far
  std::uint32_t data_crc = 0;
  mutable std::mutex mutex;
  std::vector<MessageChannel> channels;
  std::map<std::uint16_t, std::uint16_t> schema_of_channel;
  std::string schema_records, channel_records;  ///< repeated in the summary
  std::uint16_t schema_count = 0;
  std::map<std::uint16_t, std::uint32_t> sequences;
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t message_count = 0, start_ns = UINT64_MAX, end_ns = 0;
  // The open chunk: its records and, per channel, (log time, offset in the records).
  std::string chunk;
  std::uint64_t chunk_start_ns = UINT64_MAX, chunk_end_ns = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index;
  std::string chunk_index_records;
  std::uint32_t chunk_count = 0;
  bool closed = false;

  void write(const std::string& bytes, bool data_section = true) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t written = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (written < 0 && errno == EINTR) continue;
      if (written < 0)
        throw McapError(partial.string() + ": cannot write: " + std::strerror(errno));
      done += static_cast<std::size_t>(written);
    }
    if (data_section) data_crc = crc32(bytes.data(), bytes.size(), data_crc);
    offset += bytes.size();
  }
  void flush_chunk();
  void finish();
};

McapWriter::McapWriter(fs::path file, std::size_t chunk_bytes) : impl_(std::make_unique<Impl>()) {
  impl_->file = std::move(file);
  impl_->chunk_bytes = std::max<std::size_t>(chunk_bytes, 1024);
  const fs::path folder = impl_->file.has_parent_path() ? impl_->file.parent_path() : ".";
  if (!fs::is_directory(folder))
    throw McapError(impl_->file.string() + ": the folder " + folder.string() + " does not exist");
  impl_->partial =
      folder / ("." + impl_->file.filename().string() + ".partial-" + std::to_string(::getpid()));
  impl_->fd = ::open(impl_->partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (impl_->fd < 0)
    throw McapError(impl_->partial.string() + ": cannot create: " + std::strerror(errno));
  std::string header;
  put_string(header, "");  // profile: none (JSON messages, not ROS 2)
  put_string(header, "strata");
  impl_->write(std::string(kMagic, kMagicBytes) + record(kHeader, header));
}

McapWriter::~McapWriter() {
  if (impl_->closed) return;
  try {
    close();
  } catch (const std::exception& error) {
    std::cerr << "[record] " << error.what() << "\n";
  }
}

void McapWriter::advertise_channels(const std::vector<MessageChannel>& channels) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  std::map<std::pair<std::string, std::string>, std::uint16_t> schema_ids;
  std::string records;
  for (const MessageChannel& channel : channels) {
    if (channel.id == 0 || impl_->schema_of_channel.count(channel.id) != 0)
      throw McapError(impl_->file.string() + ": channel id " + std::to_string(channel.id) + " of " +
                      channel.topic + " is 0 or used twice");
    auto [it, added] = schema_ids.emplace(std::make_pair(channel.schema_name, channel.schema),
                                          static_cast<std::uint16_t>(impl_->schema_count + 1));
    if (added) {
      ++impl_->schema_count;
      std::string schema;
      put_le<std::uint16_t>(schema, it->second);
      put_string(schema, channel.schema_name);
      put_string(schema, channel.schema_encoding);
      put_string(schema, channel.schema);
      impl_->schema_records += record(kSchema, schema);
    }
    impl_->schema_of_channel[channel.id] = it->second;
    std::string content;
    put_le<std::uint16_t>(content, channel.id);
    put_le<std::uint16_t>(content, it->second);
    put_string(content, channel.topic);
    put_string(content, channel.message_encoding);
    put_le<std::uint32_t>(content, 0);  // metadata: none
    impl_->channel_records += record(kChannel, content);
    impl_->channels.push_back(channel);
  }
  // Schemas and channels go before any message, outside chunks, and again in the summary.
  impl_->write(impl_->schema_records + impl_->channel_records);
}

void McapWriter::publish_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                                 const std::string& payload) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->closed) return;
  if (impl_->schema_of_channel.count(channel_id) == 0)
    throw McapError(impl_->file.string() + ": message on channel " + std::to_string(channel_id) +
                    ", which was not advertised");
  std::string content;
  put_le<std::uint16_t>(content, channel_id);
  put_le<std::uint32_t>(content, impl_->sequences[channel_id]++);
  put_le<std::uint64_t>(content, log_time_ns);
  put_le<std::uint64_t>(content, log_time_ns);  // publish time: the same simulated clock
  content += payload;
  impl_->chunk_index[channel_id].emplace_back(log_time_ns, impl_->chunk.size());
  impl_->chunk += record(kMessage, content);
  impl_->chunk_start_ns = std::min(impl_->chunk_start_ns, log_time_ns);
  impl_->chunk_end_ns = std::max(impl_->chunk_end_ns, log_time_ns);
  impl_->start_ns = std::min(impl_->start_ns, log_time_ns);
  impl_->end_ns = std::max(impl_->end_ns, log_time_ns);
  ++impl_->counts[channel_id];
  ++impl_->message_count;
  if (impl_->chunk.size() >= impl_->chunk_bytes) impl_->flush_chunk();
}

void McapWriter::Impl::flush_chunk() {
  if (chunk.empty()) return;
  std::string content;
  put_le<std::uint64_t>(content, chunk_start_ns);
  put_le<std::uint64_t>(content, chunk_end_ns);
  put_le<std::uint64_t>(content, chunk.size());
  put_le<std::uint32_t>(content, crc32(chunk.data(), chunk.size()));
  put_string(content, "");  // uncompressed
  put_le<std::uint64_t>(content, chunk.size());
  content += chunk;
  const std::uint64_t chunk_start = offset;
  const std::string chunk_record = record(kChunk, content);
  write(chunk_record);
  std::map<std::uint16_t, std::uint64_t> index_offsets;
  std::string indexes;
  for (const auto& [channel, entries] : chunk_index) {
    std::string body;
    for (const auto& [time, position] : entries) {
      put_le<std::uint64_t>(body, time);
      put_le<std::uint64_t>(body, position);
    }
    std::string index;
    put_le<std::uint16_t>(index, channel);
    put_string(index, body);
    index_offsets[channel] = chunk_start + chunk_record.size() + indexes.size();  // absolute
    indexes += record(kMessageIndex, index);
  }
  write(indexes);
  std::string chunk_index_content;
  put_le<std::uint64_t>(chunk_index_content, chunk_start_ns);
  put_le<std::uint64_t>(chunk_index_content, chunk_end_ns);
  put_le<std::uint64_t>(chunk_index_content, chunk_start);
  put_le<std::uint64_t>(chunk_index_content, chunk_record.size());
  chunk_index_content += u16_map(index_offsets);
  put_le<std::uint64_t>(chunk_index_content, indexes.size());
  put_string(chunk_index_content, "");
  put_le<std::uint64_t>(chunk_index_content, chunk.size());  // compressed = uncompressed
  put_le<std::uint64_t>(chunk_index_content, chunk.size());
  chunk_index_records += record(kChunkIndex, chunk_index_content);
  ++chunk_count;
  chunk.clear();
  chunk_index.clear();
  chunk_start_ns = UINT64_MAX;
  chunk_end_ns = 0;
}

void McapWriter::Impl::finish() {
  flush_chunk();
  std::string data_end;
  put_le<std::uint32_t>(data_end, data_crc);
  write(record(kDataEnd, data_end));
  // The summary: schemas, channels, statistics, chunk indexes; then where each group starts.
  const std::uint64_t summary_start = offset;
  std::string statistics;
  put_le<std::uint64_t>(statistics, message_count);
  put_le<std::uint16_t>(statistics, schema_count);
  put_le<std::uint32_t>(statistics, static_cast<std::uint32_t>(channels.size()));
  put_le<std::uint32_t>(statistics, 0);  // attachments
  put_le<std::uint32_t>(statistics, 0);  // metadata
  put_le<std::uint32_t>(statistics, chunk_count);
  put_le<std::uint64_t>(statistics, message_count == 0 ? 0 : start_ns);
  put_le<std::uint64_t>(statistics, end_ns);
  statistics += u16_map(counts);
  const std::pair<std::uint8_t, std::string> groups[] = {
      {kSchema, schema_records},
      {kChannel, channel_records},
      {kStatistics, record(kStatistics, statistics)},
      {kChunkIndex, chunk_index_records}};
  std::string summary, offsets;
  for (const auto& [opcode, bytes] : groups) {
    if (bytes.empty()) continue;
    std::string group;
    put_u8(group, opcode);
    put_le<std::uint64_t>(group, summary_start + summary.size());
    put_le<std::uint64_t>(group, bytes.size());
    offsets += record(kSummaryOffset, group);
    summary += bytes;
  }
  std::string footer;
  put_u8(footer, kFooter);
  put_le<std::uint64_t>(footer, 8 + 8 + 4);
  put_le<std::uint64_t>(footer, summary_start);
  put_le<std::uint64_t>(footer, summary_start + summary.size());
  // The summary CRC covers the summary, the offsets and the footer up to the CRC itself.
  const std::string covered = summary + offsets + footer;
  put_le<std::uint32_t>(footer, crc32(covered.data(), covered.size()));
  write(summary + offsets + footer + std::string(kMagic, kMagicBytes), false);
}

void McapWriter::close() {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->closed) return;
  impl_->closed = true;
  try {
    impl_->finish();
    if (::fsync(impl_->fd) != 0)
      throw McapError(impl_->partial.string() + ": cannot sync: " + std::strerror(errno));
  } catch (...) {
    ::close(impl_->fd);
    std::error_code ignored;
    fs::remove(impl_->partial, ignored);  // never leave a half-written recording behind
    throw;
  }
  ::close(impl_->fd);
  std::error_code error;
  fs::rename(impl_->partial, impl_->file, error);
  if (error) {
    fs::remove(impl_->partial, error);
    throw McapError(impl_->file.string() + ": cannot rename the finished recording into place");
  }
  // The rename itself is durable once the folder is synced.
  const fs::path folder = impl_->file.has_parent_path() ? impl_->file.parent_path() : ".";
  const int folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder_fd >= 0) {
    ::fsync(folder_fd);
    ::close(folder_fd);
  }
}

const fs::path& McapWriter::file() const {
  return impl_->file;
}

std::uint64_t McapWriter::message_count() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->message_count;
}

// ---------------------------------------------------------------------------------------------
// Reader

struct McapReader::Impl {
  struct ChunkEntry {
    std::uint64_t start_ns = 0, end_ns = 0, offset = 0, length = 0;
  };
  fs::path file;
  mutable std::ifstream in;
  std::uint64_t size = 0;
  std::vector<MessageChannel> channels;
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t message_count = 0, start_ns = 0, end_ns = 0;
  std::vector<ChunkEntry> chunks;

  std::string read_at(std::uint64_t at, std::uint64_t count, const char* what) const {
    if (at > size || count > size - at) {
      throw McapError(file.string() + ": " + what + " at byte " + std::to_string(at) + " (" +
                      std::to_string(count) + " bytes) lies past the end of the file (" +
                      std::to_string(size) + " bytes)");
    }
    std::string bytes(count, '\0');
    in.seekg(static_cast<std::streamoff>(at));
    in.read(bytes.data(), static_cast<std::streamsize>(count));
    if (!in) throw McapError(file.string() + ": cannot read " + what);
    return bytes;
  }
  void read_summary(const std::string& summary, std::uint64_t summary_start);
};

McapReader::McapReader(fs::path file) : impl_(std::make_unique<Impl>()) {
  impl_->file = std::move(file);
  impl_->in.open(impl_->file, std::ios::binary);
  if (!impl_->in) throw McapError(impl_->file.string() + ": cannot open");
  std::error_code error;
  impl_->size = fs::file_size(impl_->file, error);
  if (error || impl_->size < 2 * kMagicBytes + kFooterRecordBytes)
    throw McapError(impl_->file.string() + ": too short to be an MCAP file");
  const std::string magic = std::string(kMagic, kMagicBytes);
  if (impl_->read_at(0, kMagicBytes, "the leading magic") != magic)
    throw McapError(impl_->file.string() + ": not an MCAP file (bad magic at byte 0)");
  const std::uint64_t footer_at = impl_->size - kMagicBytes - kFooterRecordBytes;
  if (impl_->read_at(impl_->size - kMagicBytes, kMagicBytes, "the trailing magic") != magic)
    throw McapError(impl_->file.string() + ": truncated or not finished (no trailing magic)");
  const std::string footer = impl_->read_at(footer_at, kFooterRecordBytes, "the footer");
  Cursor cursor(footer, footer_at, impl_->file);
  if (cursor.le<std::uint8_t>("footer") != kFooter || cursor.le<std::uint64_t>("footer") != 20)
    throw McapError(impl_->file.string() + ": no footer record at byte " +
                    std::to_string(footer_at));
  const std::uint64_t summary_start = cursor.le<std::uint64_t>("footer");
  cursor.le<std::uint64_t>("footer");  // summary offsets: the summary is read whole
  const std::uint32_t summary_crc = cursor.le<std::uint32_t>("footer");
  if (summary_start == 0 || summary_start > footer_at)
    throw McapError(impl_->file.string() + ": no summary section (the footer points to " +
                    std::to_string(summary_start) + ")");
  const std::string covered =
      impl_->read_at(summary_start, footer_at + 1 + 8 + 16 - summary_start, "the summary section");
  if (summary_crc != 0 && crc32(covered.data(), covered.size()) != summary_crc)
    throw McapError(impl_->file.string() + ": the summary section's CRC does not match");
  impl_->read_summary(covered.substr(0, footer_at - summary_start), summary_start);
}

void McapReader::Impl::read_summary(const std::string& summary, std::uint64_t summary_start) {
  std::map<std::uint16_t, MessageChannel> schemas;  // schema id -> name, encoding, text
  std::vector<std::pair<MessageChannel, std::uint16_t>> read_channels;
  Cursor cursor(summary, summary_start, file);
  while (!cursor.done()) {
    const auto opcode = cursor.le<std::uint8_t>("record opcode");
    const std::string content = cursor.bytes(cursor.le<std::uint64_t>("record length"), "record");
    Cursor fields(content, summary_start + cursor.position() - content.size(), file);
    if (opcode == kSchema) {
      MessageChannel schema;
      const auto id = fields.le<std::uint16_t>("schema");
      schema.schema_name = fields.text("schema name");
      schema.schema_encoding = fields.text("schema encoding");
      schema.schema = fields.text("schema data");
      schemas[id] = schema;
    } else if (opcode == kChannel) {
      MessageChannel channel;
      channel.id = fields.le<std::uint16_t>("channel");
      const auto schema_id = fields.le<std::uint16_t>("channel");
      channel.topic = fields.text("channel topic");
      channel.message_encoding = fields.text("channel encoding");
      read_channels.emplace_back(channel, schema_id);
    } else if (opcode == kStatistics) {
      message_count = fields.le<std::uint64_t>("statistics");
      fields.bytes(2 + 4 + 4 + 4 + 4, "statistics");
      start_ns = fields.le<std::uint64_t>("statistics");
      end_ns = fields.le<std::uint64_t>("statistics");
      const std::string entries = fields.text("statistics channel counts");
      Cursor counted(entries, 0, file);
      while (!counted.done()) {
        const auto channel = counted.le<std::uint16_t>("channel count");
        counts[channel] = counted.le<std::uint64_t>("channel count");
      }
    } else if (opcode == kChunkIndex) {
      ChunkEntry entry;
      entry.start_ns = fields.le<std::uint64_t>("chunk index");
      entry.end_ns = fields.le<std::uint64_t>("chunk index");
      entry.offset = fields.le<std::uint64_t>("chunk index");
      entry.length = fields.le<std::uint64_t>("chunk index");
      chunks.push_back(entry);
    }
  }
  for (auto& [channel, schema_id] : read_channels) {
    const auto schema = schemas.find(schema_id);
    if (schema == schemas.end())
      throw McapError(file.string() + ": channel " + channel.topic + " names schema " +
                      std::to_string(schema_id) + ", which the summary lacks");
    channel.schema_name = schema->second.schema_name;
    channel.schema_encoding = schema->second.schema_encoding;
    channel.schema = schema->second.schema;
    channels.push_back(channel);
  }
}

McapReader::~McapReader() = default;

const std::vector<MessageChannel>& McapReader::channels() const {
  return impl_->channels;
}
std::uint64_t McapReader::message_count() const {
  return impl_->message_count;
}
std::map<std::uint16_t, std::uint64_t> McapReader::message_counts() const {
  return impl_->counts;
}
std::uint64_t McapReader::start_time_ns() const {
  return impl_->start_ns;
}
std::uint64_t McapReader::end_time_ns() const {
  return impl_->end_ns;
}
std::size_t McapReader::chunk_count() const {
  return impl_->chunks.size();
}

std::vector<McapMessage> McapReader::messages(std::uint64_t start_ns, std::uint64_t end_ns) const {
  std::vector<McapMessage> out;
  for (const Impl::ChunkEntry& entry : impl_->chunks) {
    if (entry.end_ns < start_ns || entry.start_ns > end_ns) continue;  // seek: skip the chunk
    const std::string chunk = impl_->read_at(entry.offset, entry.length, "a chunk");
    Cursor cursor(chunk, entry.offset, impl_->file);
    if (cursor.le<std::uint8_t>("chunk") != kChunk)
      throw McapError(impl_->file.string() + ": the chunk index points to byte " +
                      std::to_string(entry.offset) + ", which is not a chunk");
    cursor.le<std::uint64_t>("chunk");
    cursor.bytes(8 + 8 + 8, "chunk");
    const auto crc = cursor.le<std::uint32_t>("chunk");
    if (!cursor.text("chunk compression").empty())
      throw McapError(impl_->file.string() + ": compressed chunks are not supported");
    const std::string records = cursor.bytes(cursor.le<std::uint64_t>("chunk"), "chunk records");
    if (crc != 0 && crc32(records.data(), records.size()) != crc)
      throw McapError(impl_->file.string() + ": the CRC of the chunk at byte " +
                      std::to_string(entry.offset) + " does not match");
    Cursor inner(records, entry.offset, impl_->file);
    while (!inner.done()) {
      const auto opcode = inner.le<std::uint8_t>("record opcode");
      const std::string content = inner.bytes(inner.le<std::uint64_t>("record length"), "record");
      if (opcode != kMessage) continue;
      Cursor fields(content, entry.offset, impl_->file);
      McapMessage message;
      message.channel_id = fields.le<std::uint16_t>("message");
      message.sequence = fields.le<std::uint32_t>("message");
      message.log_time_ns = fields.le<std::uint64_t>("message");
      fields.le<std::uint64_t>("message");
      message.data = content.substr(fields.position());
      if (message.log_time_ns >= start_ns && message.log_time_ns <= end_ns)
        out.push_back(std::move(message));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const McapMessage& a, const McapMessage& b) {
    return a.log_time_ns < b.log_time_ns;
  });
  return out;
}

}  // namespace strata
