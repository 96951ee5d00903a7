#pragma once
/// @file
/// The grid body's parameters (the world file's `body.parameters`), declared once: the schema
/// the loader validates against and the typed values the body reads once in configure().

#include <cstdint>

#include "strata/parameters.hpp"

namespace strata::grid_body {

struct GridBodyParams {
  /// Probability, in [0, 1), that a cardinal move is replaced by a uniformly chosen other
  /// cardinal move. Default 0: the exact dynamics.
  double slip = 0.0;
  /// Seed of the slip random stream, re-seeded on every reset. Default 1.
  std::int64_t seed = 1;

  /// The schema, with the defaults above.
  static ParameterSchema schema();
  /// Reads values validated against schema().
  static GridBodyParams from(const ParameterValues& values);
};

}  // namespace strata::grid_body
