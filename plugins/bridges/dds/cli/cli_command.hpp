#pragma once
// The DDS client commands are external commands (strata-send, strata-watch, strata-bench-bridge):
// one Command each, with the SDK's command-line helpers.

#include "strata/command_line.hpp"
