#pragma once
// `strata bench planning --scale`: AMDP and BASE in generated buildings of growing size.

#include "cli_command.hpp"

namespace strata::cli {

int run_bench_planning_scale(const Arguments& arguments);

}  // namespace strata::cli
