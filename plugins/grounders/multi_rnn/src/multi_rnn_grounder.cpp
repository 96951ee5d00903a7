// The multi_rnn plugin entry point.
#include "strata_multi_rnn/multi_rnn_grounder.hpp"

STRATA_PLUGIN(strata::multi_rnn::MultiRnnGrounder, kGrounder, "multi_rnn", "1.0.0",
              "Multi-RNN (Arumugam et al. 2017): GRU encoder, level head + per-level heads")
