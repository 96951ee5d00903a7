// The whole MultiNn loss of each level's training step against central finite differences (double
// precision): the level's head, the level head and the shared layers get exact gradients, the
// other heads none.
#include "strata_multi_nn/multi_nn_network.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace strata::multi_nn {
namespace {

class MultiNnLevelStep : public ::testing::TestWithParam<int> {};

TEST_P(MultiNnLevelStep, WholeLossGradientMatchesFiniteDifferences) {
  const int level = GetParam();
  MultiNnSizes sizes;
  sizes.vocabulary = 9;
  sizes.embedding = 4;

  sizes.hidden1 = 6;
  sizes.hidden2 = 5;
  sizes.level_hidden = 3;
  sizes.classes = {3, 4, 2};
  MultiNnNetwork<double> network(sizes);
  nn::Random init(3);
  network.initialize(0.5, &init);
  const std::vector<int> a = {2, 3, 4, 3}, b = {5}, c = {6, 7, 1};
  const std::vector<const std::vector<int>*> batch = {&a, &b, &c};
  const std::vector<int> labels = {1, 0, 1};
  const auto loss = [&]() {
    nn::Random dropout(17);
    MultiNnNetwork<double> copy = network;
    return copy.train_step(batch, level, labels, 3, &dropout);
  };
  const nn::ParameterList<double> all = network.parameters();
  const nn::ParameterList<double> stepped = network.level_parameters(level);
  nn::zero_gradients(all);
  nn::Random dropout(17);
  network.train_step(batch, level, labels, 3, &dropout);
  for (nn::Parameter<double>* parameter : all) {
    if (std::find(stepped.begin(), stepped.end(), parameter) == stepped.end()) {
      EXPECT_TRUE(parameter->gradient.isZero()) << parameter->name;
      continue;
    }
    const nn::Matrix<double> analytic = parameter->gradient;
    const Eigen::Index stride = std::max<Eigen::Index>(1, parameter->value.size() / 30);
    for (Eigen::Index i = 0; i < parameter->value.size(); i += stride) {
      double& entry = parameter->value.data()[i];
      const double saved = entry;
      entry = saved + 1e-6;
      const double plus = loss();
      entry = saved - 1e-6;
      const double minus = loss();
      entry = saved;
      const double numeric = (plus - minus) / 2e-6;
      EXPECT_NEAR(analytic.data()[i], numeric,
                  1e-6 + 1e-4 * std::max(std::abs(numeric), std::abs(analytic.data()[i])))
          << parameter->name << " entry " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, MultiNnLevelStep, ::testing::Values(0, 1, 2));

TEST(MultiNnSizes, RoundTripAndRefuseZeroSizes) {
  MultiNnSizes sizes;
  sizes.vocabulary = 40;
  sizes.classes = {19, 35, 15};
  BinaryWriter writer;
  sizes.write(&writer);
  BinaryReader reader(writer.bytes());
  const MultiNnSizes read = MultiNnSizes::read(&reader);
  EXPECT_EQ(read.vocabulary, 40);
  EXPECT_EQ(read.classes, sizes.classes);
  EXPECT_TRUE(reader.at_end());
  sizes.hidden1 = 0;
  BinaryWriter zero;
  sizes.write(&zero);
  BinaryReader zero_reader(zero.bytes());
  EXPECT_THROW(MultiNnSizes::read(&zero_reader), ModelFileError);
}

}  // namespace
}  // namespace strata::multi_nn
