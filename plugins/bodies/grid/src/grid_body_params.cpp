// The grid body's parameter schema and its typed values (see grid_body_params.hpp).
#include "strata_grid_body/grid_body_params.hpp"

namespace strata::grid_body {

ParameterSchema GridBodyParams::schema() {
  const GridBodyParams defaults;
  return {
      ParameterSpec::real("slip",
                          "probability that a move is replaced by a random other cardinal move",
                          defaults.slip, 0.0, 0.999999),
      ParameterSpec::integer("seed", "seed of the slip random stream (re-seeded on every reset)",
                             defaults.seed),
  };
}

GridBodyParams GridBodyParams::from(const ParameterValues& values) {
  GridBodyParams params;
  params.slip = values.get_double("slip");
  params.seed = values.get_int("seed");
  return params;
}

}  // namespace strata::grid_body
