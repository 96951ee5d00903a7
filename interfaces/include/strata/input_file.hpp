#pragma once
/// @file
/// Reading a file a user handed us (world YAML, URDF, model, controller config, corpus) with a
/// size limit, so that /dev/zero, a FIFO or a directory gives a clear error instead of an
/// unbounded read.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "strata/export.hpp"

namespace strata {

/// Size limits of the files Strata reads; generous for real inputs, far below memory.
inline constexpr std::size_t kMaxConfigFileBytes = 16u << 20;   ///< world YAML, controller config
inline constexpr std::size_t kMaxUrdfFileBytes = 16u << 20;     ///< robot descriptions
inline constexpr std::size_t kMaxCorpusFileBytes = 256u << 20;  ///< command / goal corpora
inline constexpr std::size_t kMaxModelFileBytes = 1u << 30;     ///< trained grounder models

/// A file that could not be read within its limit; the message names the file and says why.
class STRATA_EXPORT InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // Out of line: the vtable and destructor live in the SDK, so an error a plugin threw
  // can be destroyed after the plugin is unloaded.
  ~InputFileError() override;
};

/// The whole content of `file`, which must be a regular file (or a symlink to one) of at most
/// `limit_bytes`. `what` names the file's role in messages ("world file", "URDF file", ...).
/// Throws InputFileError "<file>: cannot read the <what>: <reason>" for a missing or unreadable
/// file, a directory, a device or FIFO, or one larger than the limit (checked before and while
/// reading, so a file that grows while read is refused as well).
STRATA_EXPORT std::string read_bounded_file(const std::filesystem::path& file,
                                            std::size_t limit_bytes, const std::string& what);

}  // namespace strata
