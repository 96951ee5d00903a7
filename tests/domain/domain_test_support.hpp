// Shared helpers of the domain tests: the shipped worlds and small state builders.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata::testing {

inline std::filesystem::path source_dir() {
  const char* from_env = std::getenv("STRATA_SOURCE_DIR");
  return from_env != nullptr ? std::filesystem::path(from_env)
                             : std::filesystem::path(STRATA_TEST_SOURCE_DIR);
}

inline std::filesystem::path world_file(const std::string& name) {
  return source_dir() / "worlds" / (name + ".yaml");
}

inline WorldMap load_map(const std::string& name) {
  return load_world_config(world_file(name), nullptr).map;
}

inline WorldState state_of(int agent_x, int agent_y, Facing facing, int block_x, int block_y) {
  WorldState state;
  state.agent = AgentState{agent_x, agent_y, facing};
  state.blocks.push_back(BlockState{block_x, block_y});
  return state;
}

}  // namespace strata::testing
