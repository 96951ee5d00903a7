#pragma once
/// @file
/// Where the running program is, for finding what is installed beside it.

#include <filesystem>

#include "strata/export.hpp"

namespace strata {

/// The folder of the running program (from /proc/self/exe); empty if it cannot be read.
STRATA_EXPORT std::filesystem::path executable_dir();

}  // namespace strata
