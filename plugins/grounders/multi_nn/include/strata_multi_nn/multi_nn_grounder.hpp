#pragma once
// The "multi_nn" grounder: Multi-NN (bag of words) with greedy level-first decoding.

#include "strata/nn/multi_level_grounder.hpp"
#include "strata_multi_nn/multi_nn_network.hpp"

namespace strata::multi_nn {

inline constexpr const char* kPluginName = "multi_nn";
inline constexpr std::uint32_t kModelFormatVersion = 1;

class MultiNnGrounder final : public nn::MultiLevelGrounder<MultiNnNetwork<float>> {
 public:
  MultiNnGrounder()
      : nn::MultiLevelGrounder<MultiNnNetwork<float>>(kPluginName, nn::NeuralModel::kMultiNn,
                                                      kModelFormatVersion) {}
  static ParameterSchema parameter_schema() {
    return nn::GrounderOptions::schema(nn::NeuralModel::kMultiNn);
  }
};

}  // namespace strata::multi_nn
