#pragma once
/// @file
/// The SDK's job pool (strata/parallel_for.hpp), under the neural layers' namespace.

#include "strata/parallel_for.hpp"

namespace strata::nn {

using strata::parallel_for;

}  // namespace strata::nn
