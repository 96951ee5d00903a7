// Optimiser, schedules, vocabulary, label space, codecs and ranking of the neural grounders.
#include <gtest/gtest.h>

#include <cmath>

#include "strata/nn/adam.hpp"
#include "strata/nn/hypotheses.hpp"
#include "strata/nn/label_space.hpp"
#include "strata/nn/minibatches.hpp"
#include "strata/nn/multi_level_schedule.hpp"
#include "strata/nn/parameter_average.hpp"
#include "strata/nn/parameter_io.hpp"
#include "strata/nn/random.hpp"
#include "strata/nn/vocabulary.hpp"

namespace strata::nn {
namespace {

TEST(Adam, MatchesTensorFlowsUpdateForTwoSteps) {
  Parameter<double> parameter("w", 1, 2);
  parameter.value << 1.0, -2.0;
  Parameter<double> untouched("v", 1, 1);
  untouched.value << 5.0;
  Adam<double> adam({&parameter, &untouched}, AdamOptions{});
  double m = 0.0, v = 0.0, w = 1.0;
  for (int t = 1; t <= 2; ++t) {
    const double g = 0.5 * t;
    parameter.gradient << g, 0.0;
    untouched.gradient << 100.0;
    adam.step({&parameter});
    m = 0.9 * m + 0.1 * g;
    v = 0.999 * v + 0.001 * g * g;
    const double lr_t = 1e-3 * std::sqrt(1.0 - std::pow(0.999, t)) / (1.0 - std::pow(0.9, t));
    w -= lr_t * m / (std::sqrt(v) + 1e-8);
    EXPECT_NEAR(parameter.value(0, 0), w, 1e-15);
  }
  EXPECT_DOUBLE_EQ(parameter.value(0, 1), -2.0);  // zero gradient: no move
  EXPECT_DOUBLE_EQ(untouched.value(0, 0), 5.0);   // not in the step's list
  EXPECT_EQ(adam.steps_taken(), 2);
  Parameter<double> stranger("x", 1, 1);
  EXPECT_THROW(adam.step({&stranger}), std::logic_error);
}

TEST(ParameterAverage, IsTheMeanOfTheValuesThenTheirExponentialMovingAverage) {
  Parameter<double> weight("w", 1, 2);
  weight.value << 100.0, 100.0;  // the initial weights: not part of the average
  ParameterAverage<double> average({&weight}, 0.6);
  const double values[4][2] = {{3.0, 1.0}, {5.0, -1.0}, {10.0, 0.0}, {20.0, 8.0}};
  for (const auto& value : values) {
    weight.value << value[0], value[1];
    average.update();
  }
  average.apply();
  // Updates 1 and 2: the mean (4, 0). Update 3: min(0.6, 2/3) = 0.6 -> 0.6 * 4 + 0.4 * 10 = 6.4;
  // update 4: 0.6 * 6.4 + 0.4 * 20 = 11.84 (and 0.6 * 0 + 0.4 * 0 = 0, then 3.2).
  EXPECT_DOUBLE_EQ(weight.value(0, 0), 11.84);
  EXPECT_DOUBLE_EQ(weight.value(0, 1), 3.2);
  // Decay 0 keeps the last value; a decay of 1 or more never moves, so it is refused.
  ParameterAverage<double> last({&weight}, 0.0);
  weight.value << 7.0, 7.0;
  last.update();
  weight.value << 9.0, 9.0;
  last.update();
  last.apply();
  EXPECT_EQ(weight.value(0, 1), 9.0);
  EXPECT_THROW(ParameterAverage<double>({&weight}, 1.0), std::invalid_argument);
  EXPECT_THROW(ParameterAverage<double>({&weight}, -0.1), std::invalid_argument);
}

TEST(PaperMinibatches, DropTheTailAndTheBatchEndingAtN) {
  EXPECT_EQ(paper_minibatches(2744, 16).size(), 171u);  // spec §2.4
  EXPECT_EQ(paper_minibatches(1179, 16).size(), 73u);
  EXPECT_EQ(paper_minibatches(785, 16).size(), 49u);
  EXPECT_EQ(paper_minibatches(780, 16).size(), 48u);
  EXPECT_EQ(paper_minibatches(32, 16).size(), 1u);  // [16, 32) ends at n: dropped
  EXPECT_EQ(paper_minibatches(5, 16), (std::vector<std::pair<int, int>>{{0, 5}}));
  EXPECT_TRUE(paper_minibatches(0, 16).empty());
}

TEST(MultiLevelSchedule, InterleavesLevelsBatchByBatch) {
  const std::vector<LevelStep> steps = multi_level_schedule({1179, 785, 780}, 16);
  std::array<int, 3> per_level{};
  for (const LevelStep& step : steps) ++per_level[step.level];
  EXPECT_EQ(per_level, (std::array<int, 3>{73, 49, 48}));
  ASSERT_GE(steps.size(), 4u);
  EXPECT_EQ(steps[0].level, 0);
  EXPECT_EQ(steps[1].level, 1);
  EXPECT_EQ(steps[2].level, 2);
  EXPECT_EQ(steps[3].level, 0);
  EXPECT_EQ(steps[3].begin, 16);
  EXPECT_EQ(steps.back().level, 0);  // L0 has the most batches
}

TEST(Vocabulary, PadUnknownThenFirstAppearanceAndRoundTrip) {
  const Vocabulary vocabulary = Vocabulary::build({{"go", "north"}, {"go", "to", "red"}});
  EXPECT_EQ(vocabulary.size(), 6);
  EXPECT_EQ(vocabulary.id("go"), 2);
  EXPECT_EQ(vocabulary.id("red"), 5);
  EXPECT_EQ(vocabulary.id("purple"), Vocabulary::kUnknown);
  BinaryWriter writer;
  vocabulary.write(&writer);
  BinaryReader reader(writer.bytes());
  const Vocabulary read = Vocabulary::read(&reader);
  EXPECT_EQ(read.ids({"to", "north", "x"}), (std::vector<int>{4, 3, 1}));
  BinaryWriter bad;
  bad.u64(2);
  bad.str("a");
  bad.str("a");
  BinaryReader bad_reader(bad.bytes());
  EXPECT_THROW(Vocabulary::read(&bad_reader), ModelFileError);
}

TEST(LabelSpace, KeepsInventoryOrderAndRefusesUnknownClasses) {
  TrainingData data;
  data.inventory.classes = {{Level::kL0, "goNorth"},
                            {Level::kL1, "agentInRegion agent0 roomIsRed"},
                            {Level::kL2, "agentInRegion agent0 roomIsRed"},
                            {Level::kL0, "goSouth"}};
  data.examples = {{"go up", Level::kL0, "goNorth"}};
  const LabelSpace space = LabelSpace::from_training_data(data);
  EXPECT_EQ(space.size(), 4);
  EXPECT_EQ(space.level_classes(Level::kL0), (std::vector<int>{0, 3}));
  EXPECT_EQ(space.index_in_level(3), 1);
  EXPECT_EQ(*space.find(Level::kL2, "agentInRegion agent0 roomIsRed"), 2);
  data.examples.push_back({"go to red", Level::kL1, "agentInRegion agent0 roomIsBlue"});
  try {
    LabelSpace::from_training_data(data);
    FAIL() << "an example outside the inventory must be refused";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("roomIsBlue"), std::string::npos) << error.what();
  }
  data.inventory.classes.clear();  // derived from the examples instead
  EXPECT_EQ(LabelSpace::from_training_data(data).size(), 2);
}

TEST(ParameterIo, RoundTripsAndNamesAMismatchedShape) {
  Parameter<float> a("a", 2, 3), b("b", 1, 1);
  a.value << 1, 2, 3, 4, 5, 6;
  b.value << -7;
  BinaryWriter writer;
  write_parameters(&writer, {&a, &b});
  Parameter<float> a2("a", 2, 3), b2("b", 1, 1);
  BinaryReader reader(writer.bytes());
  read_parameters(&reader, {&a2, &b2});
  EXPECT_EQ(a2.value, a.value);
  EXPECT_EQ(b2.value, b.value);
  Parameter<float> wrong("a", 3, 2);
  BinaryReader again(writer.bytes());
  try {
    read_parameters(&again, {&wrong, &b2});
    FAIL();
  } catch (const ModelFileError& error) {
    EXPECT_NE(std::string(error.what()).find("'a' is 2x3, expected 3x2"), std::string::npos)
        << error.what();
  }
}

// Found by fuzz_model_single_rnn: huge finite weights overflowed the logits and made the
// probabilities NaN. NaN, inf and implausibly large weights are refused at load, naming where.
TEST(ParameterIo, RefusesNonFiniteAndImplausiblyLargeWeights) {
  for (const float bad : {std::nanf(""), INFINITY, 3e30F, -2e4F}) {
    Parameter<float> a("a", 1, 2);
    a.value << 0.5F, bad;
    BinaryWriter writer;
    write_parameters(&writer, {&a});
    Parameter<float> loaded("a", 1, 2);
    BinaryReader reader(writer.bytes());
    try {
      read_parameters(&reader, {&loaded});
      FAIL() << "weight " << bad << " was accepted";
    } catch (const ModelFileError& error) {
      EXPECT_NE(std::string(error.what()).find("'a' holds"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("at index 1"), std::string::npos) << error.what();
    }
  }
}

TEST(Random, IsDeterministicForASeed) {
  Random first(123), second(123), other(124);
  for (int i = 0; i < 5; ++i) {
    const std::uint64_t value = first.next_u64();
    EXPECT_EQ(value, second.next_u64());
    EXPECT_NE(value, other.next_u64());
  }
  double sum = 0.0, squares = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = first.truncated_normal(0.5);
    ASSERT_LE(std::abs(x), 1.0);
    sum += x;
    squares += x * x;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.02);
  // A normal truncated at 2 sigma has variance 0.774 sigma^2.
  EXPECT_NEAR(squares / 20000, 0.774 * 0.25, 0.01);
}

TEST(RankLevelFirst, TopOneIsGreedyEvenWhenAJointHypothesisIsLikelier) {
  const LabelSpace space({{Level::kL0, "a"}, {Level::kL0, "b"}, {Level::kL1, "c"}});
  // p(L0) = 0.4 with a flat head; p(L1) = 0.35 with a sure head; greedy picks L0 first.
  const auto ranked = rank_level_first(space, {0.4, 0.35, 0.25}, {{{0.5, 0.5}, {1.0}, {}}}, 3);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked[0].level, Level::kL0);
  EXPECT_EQ(ranked[0].label, "a");
  // L2 has no classes, so its mass is spread over the others: 0.4 / 0.75.
  EXPECT_NEAR(ranked[0].probability, 0.4 / 0.75 * 0.5, 1e-12);
  EXPECT_EQ(ranked[1].label, "c");
  EXPECT_EQ(ranked[2].label, "b");
  EXPECT_EQ(rank_joint_classes(space, {0.2, 0.7, 0.1}, 1).front().label, "b");
  EXPECT_TRUE(rank_joint_classes(space, {0.2, 0.7, 0.1}, 0).empty());
}

}  // namespace
}  // namespace strata::nn
