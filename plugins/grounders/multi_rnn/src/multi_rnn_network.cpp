// Multi-RNN model-file sizes; the network itself is nn::MultiLevelNetwork.
#include "strata_multi_rnn/multi_rnn_network.hpp"

namespace strata::multi_rnn {

// The GRU size sits right after the embedding size in the model file.
void MultiRnnSizes::write(BinaryWriter* writer) const {
  write_with_encoder_sizes(writer, {gru});
}

MultiRnnSizes MultiRnnSizes::read(BinaryReader* reader) {
  MultiRnnSizes sizes;
  sizes.read_with_encoder_sizes(reader, {&sizes.gru});
  return sizes;
}

}  // namespace strata::multi_rnn
