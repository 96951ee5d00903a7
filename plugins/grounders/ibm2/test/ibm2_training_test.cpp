// IBM2 training and scoring checked against a direct transcription of the paper's procedure.
#include "strata_ibm2/ibm2_training.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "strata/py_random.hpp"
#include "strata_ibm2/ibm2_model.hpp"
#include "strata_ibm2/ibm2_scoring.hpp"

namespace strata::ibm2 {
namespace {

TEST(PythonRandom, Seed21MatchesPython) {
  PythonRandom random(21);
  EXPECT_DOUBLE_EQ(random.random(), 0.16494947983319797);
  EXPECT_DOUBLE_EQ(random.random(), 0.6897669242175674);
  EXPECT_DOUBLE_EQ(random.random(), 0.6349999404047206);
}

TEST(PythonRandom, Python2ShuffleOfRange10) {
  std::vector<int> items(10);
  std::iota(items.begin(), items.end(), 0);
  PythonRandom random(21);
  random.python2_shuffle(&items);
  EXPECT_EQ(items, (std::vector<int>{0, 2, 7, 4, 8, 9, 3, 5, 6, 1}));
}

// The paper's loop, written the slow, obvious way: dictionaries, M-step over every parameter
// seen so far after every pair.
struct ReferenceEm {
  std::map<std::pair<int, int>, double> tau;               // (e, f)
  std::map<std::tuple<int, int, int, int>, double> delta;  // (i, j, l, m)
  double uniform_tau = 0.0;

  double t(int e, int f) const {
    const auto it = tau.find({e, f});
    return it == tau.end() ? uniform_tau : it->second;
  }
  double d(int i, int j, int l, int m) const { return delta.at({i, j, l, m}); }

  void run(const std::vector<IdPair>& pairs, int english_size, int ibm1, int ibm2) {
    uniform_tau = 1.0 / english_size;
    for (const IdPair& pair : pairs) {
      const int l = static_cast<int>(pair.source.size()) - 1;
      const int m = static_cast<int>(pair.english.size());
      for (int i = 0; i <= l; ++i)
        for (int j = 1; j <= m; ++j) delta[{i, j, l, m}] = 1.0 / (l + 1);
    }
    for (int iteration = 0; iteration < ibm1 + ibm2; ++iteration) {
      const bool with_delta = iteration >= ibm1;
      std::map<std::pair<int, int>, double> count;
      std::map<int, double> total;
      std::map<std::tuple<int, int, int, int>, double> count_d;
      std::map<std::tuple<int, int, int>, double> total_d;
      for (const IdPair& pair : pairs) {
        const int l = static_cast<int>(pair.source.size()) - 1;
        const int m = static_cast<int>(pair.english.size());
        std::map<int, double> normaliser;
        for (int j = 1; j <= m; ++j)
          for (int i = 0; i <= l; ++i)
            normaliser[pair.english[j - 1]] +=
                t(pair.english[j - 1], pair.source[i]) * (with_delta ? d(i, j, l, m) : 1.0);
        std::map<std::pair<int, int>, double> pair_counts;
        for (int j = 1; j <= m; ++j) {
          for (int i = 0; i <= l; ++i) {
            const int e = pair.english[j - 1];
            const double c =
                t(e, pair.source[i]) * (with_delta ? d(i, j, l, m) : 1.0) / normaliser[e];
            count[{e, pair.source[i]}] += c;
            total[pair.source[i]] += c;
            if (with_delta) {
              count_d[{i, j, l, m}] += c;
              total_d[{j, l, m}] += c;
            }
          }
        }
        for (const auto& [key, value] : count)
          tau[key] = std::max(value / total[key.second], kMinProbability);
        for (const auto& [key, value] : count_d) {
          const auto [i, j, ll, mm] = key;
          delta[key] = std::max(value / total_d[{j, ll, mm}], kMinProbability);
        }
      }
    }
  }
};

std::vector<IdPair> toy_pairs() {
  // english ids: 0 go 1 to 2 red 3 room 4 green 5 take 6 chair 7 the ; source: 0 NULL, 1 L2,
  // 2 agentInRegion, 3 agent0, 4 roomIsRed, 5 roomIsGreen, 6 blockInRegion, 7 block0
  return {
      {{0, 1, 7, 2, 3}, {0, 1, 2, 3, 4}},
      {{0, 1, 4, 3}, {0, 1, 2, 3, 5}},
      {{5, 7, 6, 1, 7, 2, 3}, {0, 1, 6, 7, 4}},
      {{5, 6, 1, 4}, {0, 1, 6, 7, 5}},
      {{0, 4}, {0, 1, 2, 3, 5}},
      {{2, 2, 3, 0}, {0, 1, 2, 3, 4}},
      {{7, 6, 1, 7, 4, 3}, {0, 1, 6, 7, 5}},
  };
}

TEST(Ibm2Training, LazyOnlineEmEqualsThePapersLoop) {
  const std::vector<IdPair> pairs = toy_pairs();
  const Ibm2Tables tables = train_ibm2(pairs, 8, 8, EmSchedule{3, 4}, nullptr);
  ReferenceEm reference;
  reference.run(pairs, 8, 3, 4);
  for (int e = 0; e < 8; ++e) {
    for (int f = 0; f < 8; ++f) {
      EXPECT_NEAR(tables.translation.at(e, f), reference.t(e, f), 1e-15 + 1e-12 * reference.t(e, f))
          << "tau(" << e << "|" << f << ")";
    }
  }
  for (const auto& [key, value] : reference.delta) {
    const auto [i, j, l, m] = key;
    EXPECT_NEAR(tables.distortion.at(i, j, l, m), value, 1e-12 * value)
        << i << " " << j << " " << l << " " << m;
  }
  // Pairs that never co-occur keep the uniform start: 1/|V_en|.
  EXPECT_DOUBLE_EQ(tables.translation.at(6, 4 + 1), reference.t(6, 5));
  EXPECT_DOUBLE_EQ(tables.translation.at(-1, 2), kMinProbability);
}

TEST(Ibm2Training, LengthModelIsUnsmoothedMle) {
  const Ibm2Tables tables = train_ibm2(toy_pairs(), 8, 8, EmSchedule{1, 1}, nullptr);
  // l = 4 for every pair; m = 5, 4, 7, 4, 2, 4, 6 -> eta(4 | 4) = 3/7, eta(3 | 4) = 0.
  EXPECT_DOUBLE_EQ(tables.length.at(4, 4), 3.0 / 7.0);
  EXPECT_DOUBLE_EQ(tables.length.at(4, 3), 0.0);
  EXPECT_DOUBLE_EQ(tables.length.at(9, 4), 0.0);
  EXPECT_EQ(additive_score(tables, {0, 1, 2}, {0, 1, 2, 3, 4}), 0.0);
}

TEST(Ibm2Scoring, AdditiveIsTheSumOverAllPositionPairs) {
  const std::vector<IdPair> pairs = toy_pairs();
  const Ibm2Tables tables = train_ibm2(pairs, 8, 8, EmSchedule{10, 15}, nullptr);
  const std::vector<int> english = {0, 1, 7, 2, 3};
  const std::vector<int> source = {0, 1, 2, 3, 4};
  double sum = 0.0;
  double log_likelihood = std::log(tables.length.at(4, 5));
  for (int j = 1; j <= 5; ++j) {
    double word = 0.0;
    for (int i = 0; i <= 4; ++i)
      word += tables.distortion.at(i, j, 4, 5) * tables.translation.at(english[j - 1], source[i]);
    sum += word;
    log_likelihood += std::log(word);
  }
  EXPECT_DOUBLE_EQ(additive_score(tables, english, source), tables.length.at(4, 5) * sum);
  EXPECT_NEAR(log_likelihood_score(tables, english, source), log_likelihood, 1e-12);
  // Sampling is deterministic for a seed and positive where the likelihood is.
  const double sampled = sampled_score(tables, english, source, 500, 7);
  EXPECT_GT(sampled, 0.0);
  EXPECT_EQ(sampled, sampled_score(tables, english, source, 500, 7));
}

TrainingData toy_training_data() {
  TrainingData data;
  data.inventory.classes = {{Level::kL2, "agentInRegion agent0 roomIsRed"},
                            {Level::kL2, "agentInRegion agent0 roomIsGreen"},
                            {Level::kL2, "blockInRegion block0 roomIsRed"},
                            {Level::kL2, "blockInRegion block0 roomIsGreen"}};
  const char* const agent[] = {"go to the", "walk into the", "move to the", "enter the",
                               "go into the"};
  const char* const block[] = {"take the chair to the", "push the chair into the",
                               "move the chair to the", "bring the chair to the",
                               "carry the chair into the"};
  for (const char* const colour : {"red", "green"}) {
    const std::string suffix = std::string(" ") + colour + " room";
    const std::string room = std::string(colour) == "red" ? "roomIsRed" : "roomIsGreen";
    for (const char* phrase : agent)
      data.examples.push_back({phrase + suffix, Level::kL2, "agentInRegion agent0 " + room});
    for (const char* phrase : block)
      data.examples.push_back({phrase + suffix, Level::kL2, "blockInRegion block0 " + room});
  }
  return data;
}

TEST(Ibm2Model, GroundsItsTrainingTasks) {
  ModelSettings settings;
  settings.tokenizer = TokenizerMode::kNormalized;
  const Ibm2Model model = Ibm2Model::train(toy_training_data(), settings, nullptr);
  for (const ScorerKind scorer : {ScorerKind::kLikelihood, ScorerKind::kAdditive}) {
    const std::vector<RankedClass> ranked =
        model.rank("Take the chair to the GREEN room.", scorer, 100);
    ASSERT_EQ(ranked.size(), 4U);
    EXPECT_EQ(ranked.front().class_index, 3) << "scorer " << static_cast<int>(scorer);
    double total = 0.0;
    for (const RankedClass& entry : ranked) {
      EXPECT_GE(entry.probability, 0.0);
      EXPECT_LE(entry.probability, 1.0);
      total += entry.probability;
    }
    EXPECT_NEAR(total, 1.0, 1e-9);
  }
  EXPECT_EQ(model.rank("walk into the red room", ScorerKind::kLikelihood, 1).front().class_index,
            0);
}

TEST(Ibm2Model, TiesGoToTheLaterCandidate) {
  ModelSettings settings;
  const Ibm2Model model = Ibm2Model::train(toy_training_data(), settings, nullptr);
  // Only unknown words, an unseen length: every score is 0, so the last candidate wins.
  const std::vector<RankedClass> ranked =
      model.rank("zzz qqq xxx yyy www vvv uuu ttt sss rrr ooo", ScorerKind::kAdditive, 1);
  ASSERT_FALSE(ranked.empty());
  EXPECT_EQ(ranked.front().class_index, 3);
  EXPECT_DOUBLE_EQ(ranked.front().probability, 0.25);
  EXPECT_TRUE(model.rank("  ", ScorerKind::kAdditive, 1).empty());
}

TEST(Ibm2Model, TrainingIsDeterministic) {
  const Ibm2Model first = Ibm2Model::train(toy_training_data(), ModelSettings{}, nullptr);
  const Ibm2Model second = Ibm2Model::train(toy_training_data(), ModelSettings{}, nullptr);
  EXPECT_EQ(first.tables().translation.values, second.tables().translation.values);
  EXPECT_EQ(first.tables().distortion.values, second.tables().distortion.values);
  ModelSettings other_seed;
  other_seed.shuffle_seed = 22;
  const Ibm2Model third = Ibm2Model::train(toy_training_data(), other_seed, nullptr);
  EXPECT_NE(first.tables().translation.values, third.tables().translation.values)
      << "order should matter (online EM)";
}

TEST(Ibm2Model, RejectsLabelsOutsideTheInventory) {
  TrainingData data = toy_training_data();
  data.examples.push_back({"go north", Level::kL0, "goNorth"});
  EXPECT_THROW(Ibm2Model::train(data, ModelSettings{}, nullptr), std::invalid_argument);
  data.inventory.classes.clear();
  EXPECT_THROW(Ibm2Model::train(data, ModelSettings{}, nullptr), std::invalid_argument);
}

// Found by fuzz_model_ibm2: a model file whose source vocabulary lacks a level tag ended in
// an escaped std::out_of_range; it must be an invalid_argument (a ModelFileError to the user).
TEST(Ibm2Model, RebuildingFromPartsWithoutALevelTagIsAnError) {
  ModelSettings settings;
  settings.level_tag = true;
  const Ibm2Model model = Ibm2Model::train(toy_training_data(), settings, nullptr);
  std::vector<std::string> source = model.source_words();
  const auto tag = std::find(source.begin(), source.end(), "L2");
  ASSERT_NE(tag, source.end());
  *tag = "not_a_level";
  try {
    Ibm2Model::from_parts(settings, toy_training_data().inventory, model.english_words(), source,
                          model.tables());
    FAIL() << "a model without its level tag was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'L2'"), std::string::npos) << error.what();
  }
}

// Found by fuzz_model_ibm2: a table value outside [0, 1] (or NaN) gave probabilities outside
// [0, 1]; the tables hold probabilities, so such a model is inconsistent.
TEST(Ibm2Model, RebuildingFromPartsWithANonProbabilityIsAnError) {
  const Ibm2Model model = Ibm2Model::train(toy_training_data(), ModelSettings{}, nullptr);
  for (const double bad : {-0.5, 1.5, std::nan("")}) {
    Ibm2Tables tables = model.tables();
    tables.length.values.back() = bad;
    try {
      Ibm2Model::from_parts(model.settings(), toy_training_data().inventory, model.english_words(),
                            model.source_words(), tables);
      FAIL() << "a length table holding " << bad << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("length table holds"), std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace strata::ibm2
