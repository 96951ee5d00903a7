// The multi_nn plugin entry point.
#include "strata_multi_nn/multi_nn_grounder.hpp"

STRATA_PLUGIN(strata::multi_nn::MultiNnGrounder, kGrounder, "multi_nn", "1.0.0",
              "Multi-NN (Arumugam et al. 2017): bag-of-words network, level head + per-level heads")
