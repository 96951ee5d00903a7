#pragma once
// The "multi_rnn" grounder: Multi-RNN (GRU encoder) with greedy level-first decoding.

#include "strata/nn/multi_level_grounder.hpp"
#include "strata_multi_rnn/multi_rnn_network.hpp"

namespace strata::multi_rnn {

inline constexpr const char* kPluginName = "multi_rnn";
inline constexpr std::uint32_t kModelFormatVersion = 1;

class MultiRnnGrounder final : public nn::MultiLevelGrounder<MultiRnnNetwork<float>> {
 public:
  MultiRnnGrounder()
      : nn::MultiLevelGrounder<MultiRnnNetwork<float>>(kPluginName, nn::NeuralModel::kMultiRnn,
                                                       kModelFormatVersion) {}
  static ParameterSchema parameter_schema() {
    return nn::GrounderOptions::schema(nn::NeuralModel::kMultiRnn);
  }
};

}  // namespace strata::multi_rnn
