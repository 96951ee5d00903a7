#pragma once
// The IBM2 model file: strata/model_file.hpp's container (versioned, checksummed, atomic)
// around this plugin's payload.

#include <cstdint>
#include <filesystem>

#include "strata_ibm2/ibm2_model.hpp"

namespace strata::ibm2 {

inline constexpr const char* kPluginName = "ibm2";
/// Bump when the payload layout changes; older files are then refused with a clear message.
inline constexpr std::uint32_t kModelFormatVersion = 1;

void save_model(const Ibm2Model& model, const std::filesystem::path& file);
/// Throws ModelFileError naming the file and what is wrong.
Ibm2Model load_model(const std::filesystem::path& file);

}  // namespace strata::ibm2
