// Every installed grounder, trained on the project's corpus, faces odd input: it must not crash
// or throw, and whatever it returns must be a sane ranking from its inventory.
#include <gtest/gtest.h>

#include <algorithm>

#include "grounding_test_support.hpp"

namespace strata {
namespace {

using testing::installed_grounders;
using testing::make_grounder;
using testing::project_corpus;
using testing::training_data;

void expect_sane(const std::vector<GroundingHypothesis>& hypotheses, int k,
                 const LabelInventory& inventory, const std::string& what) {
  EXPECT_LE(hypotheses.size(), static_cast<std::size_t>(k)) << what;
  // Most probable first, except that the multi-level models put their greedy (level first)
  // decode on top, as the paper does, which need not have the highest joint probability.
  double previous = 1.0;
  double total = 0.0;
  for (std::size_t index = 0; index < hypotheses.size(); ++index) {
    const GroundingHypothesis& hypothesis = hypotheses[index];
    EXPECT_GE(hypothesis.probability, 0.0) << what;
    EXPECT_LE(hypothesis.probability, 1.0) << what;
    if (index >= 2) {
      EXPECT_LE(hypothesis.probability, previous + 1e-12) << what << ": not sorted by probability";
    }
    previous = hypothesis.probability;
    total += hypothesis.probability;
    const auto tagged = std::make_pair(hypothesis.level, hypothesis.label);
    EXPECT_NE(std::find(inventory.classes.begin(), inventory.classes.end(), tagged),
              inventory.classes.end())
        << what << ": '" << hypothesis.label << "' is not a candidate";
  }
  // Rounding only: the networks compute in single precision (a less trained model spreads its
  // mass over more hypotheses, so their sum carries more of it).
  EXPECT_LE(total, 1.0 + 1e-6) << what;
}

TEST(GrounderBadInput, EveryGrounderSurvivesOddText) {
  PluginLoader loader;
  const std::vector<std::string> names = installed_grounders(&loader);
  ASSERT_FALSE(names.empty()) << "no grounder plugin found on " << loader.search_path().size()
                              << " folders";
  const Corpus corpus = project_corpus();
  const TrainingData data = training_data(corpus);
  std::string many_words;
  for (int i = 0; i < 10000; ++i)
    many_words += (i % 3 == 0 ? "red " : i % 3 == 1 ? "room " : "go ");
  const std::vector<std::pair<std::string, std::string>> inputs = {
      {"empty", ""},
      {"spaces", "   \t \n "},
      {"only unknown words", "qwzx plorf zzyzx blarg"},
      {"10,000 words", many_words},
      {"invalid UTF-8", std::string("go to the \xff\xfe\xc3 red room \xe2\x82")},
      {"control characters", std::string("go\x01 to\x1b[31m the\x7f blue\r room\x00!", 30)},
      {"punctuation only", "?!.,;:--"},
  };
  for (const std::string& name : names) {
    SCOPED_TRACE("grounder " + name);
    PluginPtr<Grounder> grounder =
        make_grounder(&loader, name, testing::quick_training(&loader, name));
    TrainOptions options;
    options.seed = 3;
    grounder->train(data, options);
    for (const auto& [what, text] : inputs) {
      std::vector<GroundingHypothesis> hypotheses;
      ASSERT_NO_THROW(hypotheses =
                          grounder->ground(text, strata::paper_grounding_world(), 5).hypotheses)
          << what;
      expect_sane(hypotheses, 5, data.inventory, what);
    }
    // A plain command still works afterwards and k is honoured.
    const std::vector<GroundingHypothesis> three =
        grounder->ground("go to the green room", strata::paper_grounding_world(), 3).hypotheses;
    EXPECT_EQ(three.size(), 3U);
    expect_sane(three, 3, data.inventory, "plain command");
    EXPECT_TRUE(grounder->ground("go to the green room", strata::paper_grounding_world(), 0)
                    .hypotheses.empty());
  }
}

TEST(GrounderDeterminism, SameSeedSameModel) {
  PluginLoader loader;
  const Corpus corpus = project_corpus();
  const TrainingData data = training_data(corpus);
  const std::vector<std::string> probes = {
      "go to the red room", "Take the chair to the blue room.", "go up 1",
      "push the chair through the left door into the green room"};
  for (const std::string& name : installed_grounders(&loader)) {
    SCOPED_TRACE("grounder " + name);
    PluginPtr<Grounder> first =
        make_grounder(&loader, name, testing::quick_training(&loader, name));
    PluginPtr<Grounder> second =
        make_grounder(&loader, name, testing::quick_training(&loader, name));
    TrainOptions options;
    options.seed = 11;
    options.threads = 1;
    first->train(data, options);
    second->train(data, options);
    for (const std::string& probe : probes) {
      const auto a = first->ground(probe, strata::paper_grounding_world(), 4).hypotheses;
      const auto b = second->ground(probe, strata::paper_grounding_world(), 4).hypotheses;
      ASSERT_EQ(a.size(), b.size()) << probe;
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].level, b[i].level) << probe;
        EXPECT_EQ(a[i].label, b[i].label) << probe;
        EXPECT_DOUBLE_EQ(a[i].probability, b[i].probability) << probe;
      }
    }
  }
}

TEST(GrounderOnProjectCorpus, Ibm2LearnsTheDefaultWorldsTasks) {
  PluginLoader loader;
  PluginPtr<Grounder> grounder = make_grounder(&loader, "ibm2");
  grounder->train(training_data(project_corpus()), TrainOptions{});
  // Unseen phrasings of attested tasks: the object and room are right (IBM2 on ~200 commands
  // often confuses the level, as it does in the paper, so the level is not checked here).
  const auto expect_goal = [&](const std::string& text, const std::string& object_and_room) {
    const auto best = grounder->ground(text, strata::paper_grounding_world(), 3).hypotheses;
    ASSERT_EQ(best.size(), 3U) << text;
    const std::string& label = best[0].label;
    EXPECT_EQ(label.substr(label.find(' ') + 1), object_and_room) << text << " -> " << label;
  };
  expect_goal("Please take the chair to the BLUE room!", "block0 roomIsBlue");
  expect_goal("go to the pink room", "agent0 roomIsRed");
  expect_goal("walk into the green room", "agent0 roomIsGreen");
  const auto north =
      grounder->ground("move 1 square north", strata::paper_grounding_world(), 1).hypotheses;
  ASSERT_EQ(north.size(), 1U);
  EXPECT_EQ(north[0].label, "goNorth");
}

}  // namespace
}  // namespace strata
