// The whole Single-RNN loss against central finite differences (double precision), and the
// plugin's schema defaults.
#include "strata_single_rnn/single_rnn_network.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "strata/nn/grounder_options.hpp"
#include "strata_testing/gradient_check.hpp"

namespace strata::single_rnn {
namespace {

TEST(SingleRnnNetwork, WholeLossGradientMatchesFiniteDifferences) {
  SingleRnnSizes sizes;
  sizes.vocabulary = 9;
  sizes.embedding = 4;
  sizes.gru = 5;
  sizes.hidden1 = 6;
  sizes.hidden2 = 5;
  sizes.classes = 4;
  SingleRnnNetwork<double> network(sizes);
  nn::Random init(3);
  network.initialize(0.5, &init);
  const std::vector<int> a = {2, 3, 4, 3}, b = {5}, c = {6, 7, 1}, d = {8, 2};
  const std::vector<const std::vector<int>*> batch = {&a, &b, &c, &d};
  const std::vector<int> labels = {0, 3, 1, 3};
  const int max_length = 3;  // cuts sentence a, as at grounding
  const auto loss = [&]() {
    nn::Random dropout(17);
    SingleRnnNetwork<double> copy = network;
    return copy.train_step(batch, labels, max_length, &dropout);
  };
  const nn::ParameterList<double> parameters = network.parameters();
  nn::zero_gradients(parameters);
  nn::Random dropout(17);
  const double value = network.train_step(batch, labels, max_length, &dropout);
  EXPECT_NEAR(value, loss(), 1e-12);
  nn::testing::expect_network_gradients_match(parameters, parameters, loss, 30);
}

TEST(SingleRnnGrounder, SchemaHasThePapersDefaults) {
  std::map<std::string, ParameterValue> defaults;
  for (const ParameterSpec& spec : nn::GrounderOptions::schema(nn::NeuralModel::kSingleRnn)) {
    ASSERT_TRUE(spec.default_value.has_value()) << spec.name;
    defaults[spec.name] = *spec.default_value;
  }
  EXPECT_EQ(std::get<std::int64_t>(defaults.at("embedding_size")), 30);
  EXPECT_EQ(std::get<std::int64_t>(defaults.at("gru_size")), 50);
  EXPECT_EQ(std::get<std::int64_t>(defaults.at("hidden1_size")), 60);
  EXPECT_EQ(std::get<std::int64_t>(defaults.at("hidden2_size")), 50);
  EXPECT_EQ(std::get<std::int64_t>(defaults.at("batch_size")), 16);
  EXPECT_EQ(std::get<std::int64_t>(defaults.at("epochs")), 50);
  EXPECT_EQ(std::get<std::int64_t>(defaults.at("shuffle_seed")), 21);
  EXPECT_DOUBLE_EQ(std::get<double>(defaults.at("keep_probability")), 0.5);
  EXPECT_DOUBLE_EQ(std::get<double>(defaults.at("learning_rate")), 1e-3);
  EXPECT_EQ(defaults.count("level_hidden_size"), 0u);  // no level head in Single-RNN
}

}  // namespace
}  // namespace strata::single_rnn
