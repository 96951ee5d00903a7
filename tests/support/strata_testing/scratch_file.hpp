#pragma once
/// @file
/// Where a test writes the files it makes: <build>/test_output/<folder>/<name>.

#include <cstdlib>
#include <filesystem>
#include <string>

namespace strata::testing {

/// The path of `name` in the test's own output folder (created), under STRATA_BINARY_DIR (set by
/// ctest) or else the current folder.
inline std::filesystem::path scratch_file(const std::string& folder, const std::string& name) {
  const char* binary = std::getenv("STRATA_BINARY_DIR");
  const std::filesystem::path dir =
      std::filesystem::path(binary != nullptr ? binary : ".") / "test_output" / folder;
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace strata::testing
