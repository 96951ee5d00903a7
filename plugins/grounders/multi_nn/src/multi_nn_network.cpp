// Multi-NN model-file sizes; the network itself is nn::MultiLevelNetwork.
#include "strata_multi_nn/multi_nn_network.hpp"

namespace strata::multi_nn {

void MultiNnSizes::write(BinaryWriter* writer) const {
  write_with_encoder_sizes(writer, {});
}

MultiNnSizes MultiNnSizes::read(BinaryReader* reader) {
  MultiNnSizes sizes;
  sizes.read_with_encoder_sizes(reader, {});
  return sizes;
}

}  // namespace strata::multi_nn
