#pragma once
// The brtdp plugin's parameters: declared once, read once into a typed struct.

#include "strata/parameters.hpp"
#include "strata_brtdp/bounded_rtdp.hpp"

namespace strata::brtdp {

struct BrtdpParams {
  BrtdpSettings solver;      ///< the Bounded RTDP settings, heuristic included
  int max_plan_steps = 255;  ///< primitive steps of an extracted plan at most

  /// The declared schema: names, docs, defaults and ranges.
  static ParameterSchema schema();
  /// Reads validated values; throws ParameterError for settings that contradict each other.
  static BrtdpParams read(const ParameterValues& values);
};

}  // namespace strata::brtdp
