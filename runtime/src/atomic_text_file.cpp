// Whole-or-nothing text outputs.
#include "strata/runtime/atomic_text_file.hpp"

#include <fstream>
#include <string>
#include <system_error>

namespace strata {

void write_text_file_atomically(const std::filesystem::path& file, const std::string_view text) {
  const std::filesystem::path temporary = file.string() + ".partial";
  std::error_code ignored;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::filesystem::remove(temporary, ignored);
      throw OutputFileError("cannot write " + file.string());
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, ignored);
    throw OutputFileError("cannot write " + file.string() + ": " + error.message());
  }
}

}  // namespace strata
