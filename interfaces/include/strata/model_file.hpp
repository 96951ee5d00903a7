#pragma once
/// @file
/// Versioned, checksummed model files written atomically, and a small binary payload codec.
///
/// Layout: magic "STRATAMF", u32 container version, plugin name, u32 model format version,
/// u64 payload size, payload, u64 FNV-1a checksum of everything before it.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/export.hpp"

namespace strata {

class STRATA_EXPORT ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // Out of line: the vtable and destructor live in the SDK, so an error a plugin threw
  // can be destroyed after the plugin is unloaded.
  ~ModelFileError() override;
};

/// A model file of the right plugin written in another format version (an older or newer
/// build): a cache of such a file may be retrained, a corrupt one may not.
class STRATA_EXPORT ModelFormatVersionError : public ModelFileError {
 public:
  ModelFormatVersionError(const std::string& what, std::uint32_t found, std::uint32_t expected)
      : ModelFileError(what), found_(found), expected_(expected) {}
  ~ModelFormatVersionError() override;
  std::uint32_t found() const { return found_; }
  std::uint32_t expected() const { return expected_; }

 private:
  std::uint32_t found_;
  std::uint32_t expected_;
};

/// Writes to a temporary file beside `file`, fsyncs, then renames: a crash leaves the old file.
STRATA_EXPORT void write_model_file(const std::filesystem::path& file,
                                    const std::string& plugin_name, std::uint32_t format_version,
                                    const std::string& payload);

/// Reads and checks a model file: magic, checksum, truncation, plugin name, format version.
/// Throws ModelFileError naming the file and what was wrong.
STRATA_EXPORT std::string read_model_file(const std::filesystem::path& file,
                                          const std::string& expected_plugin,
                                          std::uint32_t expected_format_version);

/// Appends little-endian values to a byte string.
class STRATA_EXPORT BinaryWriter {
 public:
  void u32(std::uint32_t value);
  void u64(std::uint64_t value);
  void f64(double value);
  void str(const std::string& value);
  void f32s(const std::vector<float>& values);
  void f64s(const std::vector<double>& values);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads what BinaryWriter wrote; throws ModelFileError on truncation.
class STRATA_EXPORT BinaryReader {
 public:
  explicit BinaryReader(const std::string& bytes) : bytes_(bytes) {}
  std::uint32_t u32();
  std::uint64_t u64();
  double f64();
  std::string str();
  std::vector<float> f32s();
  std::vector<double> f64s();
  bool at_end() const { return offset_ == bytes_.size(); }
  /// Bytes not read yet (bounds what a payload can still describe).
  std::size_t remaining() const { return bytes_.size() - offset_; }

 private:
  void need(std::size_t count) const;
  const std::string& bytes_;
  std::size_t offset_ = 0;
};

}  // namespace strata
