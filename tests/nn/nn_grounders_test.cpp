// Behaviour every neural grounder plugin shares, checked through the plugin loader: it learns,
// it is deterministic for a seed, its model file round-trips and refuses bad files, and odd
// text never throws.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "strata/grounder.hpp"
#include "strata/model_file.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "synthetic_commands.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;

class NeuralGrounder : public ::testing::TestWithParam<std::string> {
 protected:
  PluginPtr<Grounder> make(std::map<std::string, ParameterValue> parameters = {}) {
    parameters.emplace("epochs", std::int64_t{25});
    parameters.emplace("tokenizer", std::string("normalized"));
    return loader_.instantiate_as<Grounder>(PluginKind::kGrounder, GetParam(), parameters,
                                            PluginContext{});
  }
  PluginPtr<Grounder> trained(std::map<std::string, ParameterValue> parameters = {}) {
    PluginPtr<Grounder> grounder = make(std::move(parameters));
    grounder->train(nn::testing::synthetic_commands(), TrainOptions{});
    return grounder;
  }
  fs::path temp_file(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("strata_nn_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / (GetParam() + "_" + name);
  }
  PluginLoader loader_;
};

TEST_P(NeuralGrounder, LearnsTheTrainingCommandsWithLevels) {
  // A tiny corpus gives only a few minibatches per epoch, so train for longer.
  const PluginPtr<Grounder> grounder = trained({{"epochs", std::int64_t{100}}});
  ASSERT_TRUE(grounder->trained());
  const TrainingData data = nn::testing::synthetic_commands();
  int correct = 0;
  for (const TrainingExample& example : data.examples) {
    const auto hypotheses =
        grounder->ground(example.text, strata::paper_grounding_world(), 1).hypotheses;
    ASSERT_EQ(hypotheses.size(), 1u) << example.text;
    correct += hypotheses[0].level == example.level && hypotheses[0].label == example.label;
  }
  EXPECT_GE(correct, static_cast<int>(0.9 * data.examples.size()))
      << correct << " of " << data.examples.size();
  // Raw user text goes through the normalising tokenizer.
  const auto raw =
      grounder->ground("Please, STEP north!", strata::paper_grounding_world(), 1).hypotheses;
  ASSERT_FALSE(raw.empty());
  EXPECT_EQ(raw[0].label, "goNorth");
  EXPECT_EQ(raw[0].level, Level::kL0);
}

TEST_P(NeuralGrounder, TopKIsSortedWithProbabilitiesThatSumToAtMostOne) {
  const PluginPtr<Grounder> grounder = trained();
  const auto all = grounder
                       ->ground("push the chair through the door into blue",
                                strata::paper_grounding_world(), 100)
                       .hypotheses;
  ASSERT_EQ(all.size(), nn::testing::synthetic_commands().inventory.classes.size());
  double total = 0.0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_GE(all[i].probability, 0.0);
    EXPECT_LE(all[i].probability, 1.0);
    if (i >= 2) {
      EXPECT_GE(all[i - 1].probability, all[i].probability);
    }
    total += all[i].probability;
  }
  EXPECT_NEAR(total, 1.0, 1e-4);
  EXPECT_EQ(grounder->ground("red room", strata::paper_grounding_world(), 3).hypotheses.size(), 3u);
}

TEST_P(NeuralGrounder, IsDeterministicForASeed) {
  const auto probabilities = [](const Grounder& grounder) {
    std::vector<double> values;
    for (const auto& h :
         grounder.ground("now go to red", strata::paper_grounding_world(), 20).hypotheses)
      values.push_back(h.probability);
    return values;
  };
  const PluginPtr<Grounder> first = trained({{"seed", std::int64_t{5}}});
  const PluginPtr<Grounder> second = trained({{"seed", std::int64_t{5}}});
  const PluginPtr<Grounder> other = trained({{"seed", std::int64_t{6}}});
  EXPECT_EQ(probabilities(*first), probabilities(*second));
  EXPECT_NE(probabilities(*first), probabilities(*other));
}

TEST_P(NeuralGrounder, SavedModelLoadsAndGroundsIdentically) {
  const PluginPtr<Grounder> grounder = trained();
  const fs::path file = temp_file("model.bin");
  grounder->save(file);
  const PluginPtr<Grounder> loaded = make({{"tokenizer", std::string("whitespace")}});
  EXPECT_FALSE(loaded->trained());
  EXPECT_TRUE(loaded->ground("red room", strata::paper_grounding_world(), 1)
                  .hypotheses.empty());  // untrained: nothing, no throw
  loaded->load(file);
  ASSERT_TRUE(loaded->trained());
  // The tokenizer comes from the model file, so raw text behaves as before.
  for (const char* text : {"red room", "Please, STEP north!", "move the block via the doorway"}) {
    const auto before = grounder->ground(text, strata::paper_grounding_world(), 10).hypotheses;
    const auto after = loaded->ground(text, strata::paper_grounding_world(), 10).hypotheses;
    ASSERT_EQ(before.size(), after.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
      EXPECT_EQ(before[i].label, after[i].label);
      EXPECT_EQ(before[i].level, after[i].level);
      EXPECT_EQ(before[i].probability, after[i].probability);
    }
  }
  fs::remove(file);
}

TEST_P(NeuralGrounder, RefusesCorruptTruncatedWrongVersionAndWrongPluginFiles) {
  const PluginPtr<Grounder> grounder = trained({{"epochs", std::int64_t{1}}});
  const fs::path file = temp_file("good.bin");
  grounder->save(file);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto expect_refused = [&](const std::string& content, const std::string& what) {
    const fs::path bad = temp_file("bad.bin");
    {
      std::ofstream out(bad, std::ios::binary);
      out << content;
    }
    const PluginPtr<Grounder> fresh = make();
    try {
      fresh->load(bad);
      ADD_FAILURE() << what << " was accepted";
    } catch (const ModelFileError& error) {
      EXPECT_NE(std::string(error.what()).find(bad.string()), std::string::npos)
          << what << ": " << error.what();
    }
    EXPECT_FALSE(fresh->trained()) << what;
    fs::remove(bad);
  };
  std::string corrupt = bytes;
  corrupt[corrupt.size() / 2] ^= 0x5A;
  expect_refused(corrupt, "a flipped byte");
  expect_refused(bytes.substr(0, bytes.size() - 20), "a truncated file");
  expect_refused("", "an empty file");

  const fs::path other = temp_file("other.bin");
  write_model_file(other, GetParam() == "multi_nn" ? "multi_rnn" : "multi_nn", 1, "payload");
  {
    std::ifstream in(other, std::ios::binary);
    expect_refused(std::string(std::istreambuf_iterator<char>(in), {}), "another plugin's model");
  }
  write_model_file(other, GetParam(), 999, "payload");
  {
    std::ifstream in(other, std::ios::binary);
    expect_refused(std::string(std::istreambuf_iterator<char>(in), {}), "a future format");
  }
  write_model_file(other, GetParam(), 1, "not a model payload");
  {
    std::ifstream in(other, std::ios::binary);
    expect_refused(std::string(std::istreambuf_iterator<char>(in), {}), "a garbage payload");
  }
  fs::remove(other);
  fs::remove(file);
}

TEST_P(NeuralGrounder, OddTextNeverThrows) {
  const PluginPtr<Grounder> grounder = trained({{"epochs", std::int64_t{2}}});
  std::string huge;
  for (int i = 0; i < 10000; ++i) huge += "north red door ";
  const std::vector<std::string> texts = {
      "",  "   ", "\xff\xfe\xfd", std::string("go\0north", 8), "\x01\x02\x1b[31m", "zzyzx qwertz",
      huge};
  for (const std::string& text : texts) {
    std::vector<GroundingHypothesis> hypotheses;
    EXPECT_NO_THROW(hypotheses =
                        grounder->ground(text, strata::paper_grounding_world(), 5).hypotheses)
        << text.substr(0, 20);
    for (const auto& h : hypotheses) {
      EXPECT_GE(h.probability, 0.0);
      EXPECT_LE(h.probability, 1.0);
    }
  }
  EXPECT_TRUE(grounder->ground("", strata::paper_grounding_world(), 5).hypotheses.empty());
  EXPECT_EQ(grounder->ground("zzyzx qwertz", strata::paper_grounding_world(), 5).hypotheses.size(),
            5u);  // unknown words: low-confidence
  EXPECT_EQ(grounder->ground(huge, strata::paper_grounding_world(), 2).hypotheses.size(), 2u);
  EXPECT_TRUE(grounder->ground("red room", strata::paper_grounding_world(), 0).hypotheses.empty());
}

TEST_P(NeuralGrounder, EnsembleMembersTrainInParallelDeterministicallyAndRoundTrip) {
  const auto ensemble = [&]() {
    PluginPtr<Grounder> grounder = make({{"ensemble", std::int64_t{2}}});
    TrainOptions options;
    options.threads = 2;
    grounder->train(nn::testing::synthetic_commands(), options);
    return grounder;
  };
  const PluginPtr<Grounder> first = ensemble();
  const PluginPtr<Grounder> second = ensemble();
  const PluginPtr<Grounder> single = trained();
  const auto top = [](const Grounder& grounder) {
    return grounder.ground("go to red", strata::paper_grounding_world(), 1).hypotheses.at(0);
  };
  EXPECT_EQ(top(*first).probability, top(*second).probability);
  EXPECT_NE(top(*first).probability, top(*single).probability);  // the average of two members
  const fs::path file = temp_file("ensemble.bin");
  first->save(file);
  const PluginPtr<Grounder> loaded = make();
  loaded->load(file);
  EXPECT_EQ(top(*loaded).probability, top(*first).probability);
  EXPECT_EQ(top(*loaded).label, top(*first).label);
  fs::remove(file);
}

TEST_P(NeuralGrounder, RefusesTrainingExamplesOutsideTheInventory) {
  PluginPtr<Grounder> grounder = make();
  TrainingData data = nn::testing::synthetic_commands();
  data.examples.push_back({"fly away", Level::kL2, "agentInRegion agent0 roomIsPurple"});
  try {
    grounder->train(data, TrainOptions{});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("roomIsPurple"), std::string::npos);
  }
  EXPECT_THROW(grounder->train(TrainingData{}, TrainOptions{}), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Plugins, NeuralGrounder,
                         ::testing::Values("multi_nn", "multi_rnn", "single_rnn"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace strata
