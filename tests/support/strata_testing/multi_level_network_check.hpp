#pragma once
// Checks every Multi model's network and Sizes must pass (Multi-NN, Multi-RNN).

#include <gtest/gtest.h>

#include <vector>

#include "strata/model_file.hpp"
#include "strata/nn/multi_level_sizes.hpp"
#include "strata/nn/random.hpp"
#include "strata_testing/gradient_check.hpp"

namespace strata::nn::testing {

/// Small enough for the finite differences to check nearly every entry.
inline MultiLevelSizes small_multi_level_sizes() {
  return MultiLevelSizes{.vocabulary = 9,
                         .embedding = 4,
                         .hidden1 = 6,
                         .hidden2 = 5,
                         .level_hidden = 3,
                         .classes = {3, 4, 2}};
}

/// The whole loss of a level-`level` training step against central finite differences: the
/// level's head, the level head, the shared layers and the encoder get exact gradients, the
/// other heads none.
template <class Network>
void expect_level_step_gradients_match(const typename Network::Sizes& sizes, int level) {
  Network network(sizes);
  Random init(3);
  network.initialize(0.5, &init);
  const std::vector<int> a = {2, 3, 4, 3}, b = {5}, c = {6, 7, 1};
  const std::vector<const std::vector<int>*> batch = {&a, &b, &c};
  const std::vector<int> labels = {1, 0, 1};
  const int max_length = 3;
  const auto loss = [&]() {
    Random dropout(17);
    Network copy = network;
    return copy.train_step(batch, level, labels, max_length, &dropout);
  };
  const ParameterList<double> all = network.parameters();
  const ParameterList<double> stepped = network.level_parameters(level);
  zero_gradients(all);
  Random dropout(17);
  network.train_step(batch, level, labels, max_length, &dropout);
  expect_network_gradients_match(all, stepped, loss, 30);
}

/// A model file's Sizes read back as written; a zero hidden layer is refused.
template <class Sizes>
void expect_sizes_round_trip_and_refuse_zero_sizes() {
  Sizes sizes;
  sizes.vocabulary = 40;
  sizes.classes = {19, 35, 15};
  BinaryWriter writer;
  sizes.write(&writer);
  BinaryReader reader(writer.bytes());
  const Sizes read = Sizes::read(&reader);
  EXPECT_EQ(read.vocabulary, 40);
  EXPECT_EQ(read.classes, sizes.classes);
  EXPECT_TRUE(reader.at_end());
  sizes.hidden1 = 0;
  BinaryWriter zero;
  sizes.write(&zero);
  BinaryReader zero_reader(zero.bytes());
  EXPECT_THROW(Sizes::read(&zero_reader), ModelFileError);
}

}  // namespace strata::nn::testing
