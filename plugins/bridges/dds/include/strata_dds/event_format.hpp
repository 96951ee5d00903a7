#pragma once
/// @file
/// How client programs print what they hear: one human-readable line, or one JSON object.

#include <string>

#include "strata_dds/bridge_client.hpp"

namespace strata::dds {

/// e.g. "grounded   cli-1  L2 blockInRegion block0 roomIsBlue -> ... (p 0.93, 1.2 ms)".
std::string event_line(const ClientEvent& event);
/// One JSON object (no newline): {"type": "result", "id": ..., ...}.
std::string event_json(const ClientEvent& event);

}  // namespace strata::dds
