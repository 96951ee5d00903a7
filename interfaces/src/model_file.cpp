// Model files: atomic write (temp + fsync + rename), checked read.
#include "strata/model_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

#include "strata/input_file.hpp"

namespace strata {

namespace {

constexpr char kMagic[8] = {'S', 'T', 'R', 'A', 'T', 'A', 'M', 'F'};
constexpr std::uint32_t kContainerVersion = 1;

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace

void BinaryWriter::u32(std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}
void BinaryWriter::u64(std::uint64_t value) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}
void BinaryWriter::f64(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  u64(bits);
}
void BinaryWriter::str(const std::string& value) {
  u64(value.size());
  bytes_ += value;
}
void BinaryWriter::f32s(const std::vector<float>& values) {
  u64(values.size());
  for (const float value : values) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    u32(bits);
  }
}
void BinaryWriter::f64s(const std::vector<double>& values) {
  u64(values.size());
  for (const double value : values) f64(value);
}

void BinaryReader::need(std::size_t count) const {
  if (count > bytes_.size() - offset_) {
    throw ModelFileError("model payload truncated: needed " + std::to_string(count) +
                         " more bytes at offset " + std::to_string(offset_) + " of " +
                         std::to_string(bytes_.size()));
  }
}
std::uint32_t BinaryReader::u32() {
  need(4);
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) {
    value |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes_[offset_ + i])) << (8 * i);
  }
  offset_ += 4;
  return value;
}
std::uint64_t BinaryReader::u64() {
  need(8);
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) {
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[offset_ + i])) << (8 * i);
  }
  offset_ += 8;
  return value;
}
double BinaryReader::f64() {
  const std::uint64_t bits = u64();
  double value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
std::string BinaryReader::str() {
  const std::uint64_t size = u64();
  need(size);
  std::string value = bytes_.substr(offset_, size);
  offset_ += size;
  return value;
}
std::vector<float> BinaryReader::f32s() {
  const std::uint64_t count = u64();
  // Checked by division: count * 4 can wrap for a corrupt count.
  if (count > (bytes_.size() - offset_) / 4) need(bytes_.size() - offset_ + 1);
  std::vector<float> values(count);
  for (float& value : values) {
    const std::uint32_t bits = u32();
    std::memcpy(&value, &bits, sizeof value);
  }
  return values;
}
std::vector<double> BinaryReader::f64s() {
  const std::uint64_t count = u64();
  if (count > (bytes_.size() - offset_) / 8) need(bytes_.size() - offset_ + 1);
  std::vector<double> values(count);
  for (double& value : values) value = f64();
  return values;
}

void write_model_file(const std::filesystem::path& file, const std::string& plugin_name,
                      std::uint32_t format_version, const std::string& payload) {
  BinaryWriter header;
  std::string bytes(kMagic, sizeof kMagic);
  header.u32(kContainerVersion);
  header.str(plugin_name);
  header.u32(format_version);
  header.u64(payload.size());
  bytes += header.bytes();
  bytes += payload;
  BinaryWriter trailer;
  trailer.u64(fnv1a(bytes.data(), bytes.size()));
  bytes += trailer.bytes();

  const std::filesystem::path directory = file.has_parent_path() ? file.parent_path() : ".";
  std::error_code ignored;
  if (std::filesystem::is_directory(file, ignored)) {
    throw ModelFileError("cannot write model file " + file.string() +
                         ": it is a directory (give a file path)");
  }
  std::filesystem::create_directories(directory, ignored);
  std::random_device entropy;
  const std::filesystem::path temporary =
      directory / ("." + file.filename().string() + ".tmp" + std::to_string(entropy()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw ModelFileError("cannot write model file " + file.string() + ": " + std::strerror(errno));
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      std::filesystem::remove(temporary, ignored);
      throw ModelFileError("cannot write model file " + file.string() + ": " + reason);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::filesystem::remove(temporary, ignored);
    throw ModelFileError("cannot flush model file " + file.string());
  }
  std::error_code renamed;
  std::filesystem::rename(temporary, file, renamed);
  if (renamed) {
    std::filesystem::remove(temporary, ignored);
    throw ModelFileError("cannot write model file " + file.string() + ": " + renamed.message());
  }
}

std::string read_model_file(const std::filesystem::path& file, const std::string& expected_plugin,
                            std::uint32_t expected_format_version) {
  std::string bytes;
  try {
    bytes = read_bounded_file(file, kMaxModelFileBytes, "model file");
  } catch (const InputFileError& error) {
    throw ModelFileError(error.what());
  }
  const std::string where = "model file " + file.string() + ": ";
  if (bytes.size() < sizeof kMagic + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw ModelFileError(where + "not a Strata model file (bad magic)");
  }
  const std::string body = bytes.substr(sizeof kMagic, bytes.size() - sizeof kMagic - 8);
  const std::string tail = bytes.substr(bytes.size() - 8);
  std::uint32_t container = 0;
  std::string plugin;
  std::uint32_t format = 0;
  std::uint64_t payload_size = 0;
  try {
    BinaryReader reader(body);
    container = reader.u32();
    if (container != kContainerVersion) {
      throw ModelFileError(where + "container version " + std::to_string(container) +
                           ", this build reads version " + std::to_string(kContainerVersion));
    }
    plugin = reader.str();
    format = reader.u32();
    payload_size = reader.u64();
  } catch (const ModelFileError& error) {
    const std::string message = error.what();
    if (message.rfind(where, 0) == 0) throw;
    throw ModelFileError(where + "truncated header (" + message + ")");
  }
  const std::size_t header_size = 4 + 8 + plugin.size() + 4 + 8;
  if (header_size + payload_size != body.size()) {
    throw ModelFileError(where + "truncated or padded: payload says " +
                         std::to_string(payload_size) + " bytes, file holds " +
                         std::to_string(body.size() - std::min(body.size(), header_size)));
  }
  BinaryReader tail_reader(tail);
  const std::uint64_t stored = tail_reader.u64();
  const std::string checked = bytes.substr(0, bytes.size() - 8);
  if (stored != fnv1a(checked.data(), checked.size())) {
    throw ModelFileError(where + "checksum mismatch (the file is corrupt)");
  }
  if (plugin != expected_plugin) {
    throw ModelFileError(where + "was written by grounder '" + plugin + "', not '" +
                         expected_plugin + "'");
  }
  if (format != expected_format_version) {
    throw ModelFormatVersionError(where + "format version " + std::to_string(format) +
                                      ", plugin '" + expected_plugin + "' reads version " +
                                      std::to_string(expected_format_version) + "; retrain it",
                                  format, expected_format_version);
  }
  return body.substr(header_size, payload_size);
}

ModelFileError::~ModelFileError() = default;
ModelFormatVersionError::~ModelFormatVersionError() = default;

}  // namespace strata
