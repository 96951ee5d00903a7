#pragma once
/// Text outputs (reports, generated worlds) written whole or not at all.

#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "strata/export.hpp"

namespace strata {

/// Raised when an output file cannot be written; says which file and why.
class STRATA_EXPORT OutputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `text` to a temporary file beside `file`, then renames it into place, so a reader
/// never sees half a file and a failure leaves the old one untouched. Throws OutputFileError.
STRATA_EXPORT void write_text_file_atomically(const std::filesystem::path& file,
                                              std::string_view text);

}  // namespace strata
