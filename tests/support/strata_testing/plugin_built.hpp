#pragma once
/// @file
/// Whether a plugin was built into this tree (tests that need an optional one skip without it).

#include <exception>
#include <string>

#include "strata/runtime/plugin_loader.hpp"

namespace strata::testing {

inline bool plugin_is_built(const PluginKind kind, const std::string& name) {
  try {
    PluginLoader().find(kind, name);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace strata::testing
