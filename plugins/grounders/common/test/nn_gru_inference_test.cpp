// GruInference (the per-word projection table and the aligned step weights) against the
// encoder it is made from: the same final states to rounding at widths below, at and between
// whole lanes, for empty, cut and unequal sentences, and a snapshot that follows new weights
// only when made again.
#include <gtest/gtest.h>

#include <vector>

#include "strata/nn/gru_encoder.hpp"
#include "strata/nn/gru_inference.hpp"

namespace strata::nn {
namespace {

template <class Scalar>
double largest_difference(const Matrix<Scalar>& a, const Matrix<Scalar>& b) {
  return static_cast<double>((a - b).cwiseAbs().maxCoeff());
}

std::vector<std::vector<int>> sentences_over(int vocabulary) {
  std::vector<std::vector<int>> sentences = {{}, {1}, {0, 2, 3}};
  std::vector<int> long_one;
  for (int t = 0; t < 40; ++t) long_one.push_back((t * 7 + 3) % vocabulary);
  sentences.push_back(long_one);
  sentences.push_back({vocabulary - 1, vocabulary - 1, 0, 1, vocabulary - 1});
  // Beginnings of other sentences and a repeat, which share their steps.
  sentences.push_back({long_one.begin(), long_one.begin() + 7});
  sentences.push_back({long_one.front()});
  sentences.push_back({0, 2, 3});
  sentences.push_back({0, 2});
  return sentences;
}

template <class Scalar>
void expect_inference_matches_the_encoder(double tolerance) {
  // Widths below one lane, at one, just past one and at the lifted model's 50.
  for (const int hidden : {1, 3, 7, 8, 9, 16, 50}) {
    for (const int max_length : {0, 5}) {
      GruEncoder<Scalar> encoder(11, 6, hidden, 0.5);
      Random random(static_cast<std::uint64_t>(hidden) * 31 + 7);
      encoder.initialize(0.8, &random);
      const std::vector<std::vector<int>> sentences = sentences_over(11);
      std::vector<const std::vector<int>*> batch;
      for (const auto& sentence : sentences) batch.push_back(&sentence);
      const Matrix<Scalar> direct = encoder.forward(batch, max_length, nullptr, nullptr);
      const GruInference<Scalar> inference = encoder.inference();
      const Matrix<Scalar> fast = inference.encode(batch, max_length);
      ASSERT_EQ(fast.rows(), hidden);
      ASSERT_EQ(fast.cols(), static_cast<Eigen::Index>(sentences.size()));
      EXPECT_LT(largest_difference(fast, direct), tolerance)
          << "hidden " << hidden << ", max length " << max_length;
      EXPECT_EQ(fast.col(0).cwiseAbs().maxCoeff(), Scalar(0)) << "an empty sentence is zeros";
      // One sentence alone: the same state as in the batch.
      const std::vector<const std::vector<int>*> alone = {&sentences[3]};
      EXPECT_LT(largest_difference<Scalar>(inference.encode(alone, max_length), fast.col(3)),
                tolerance);
    }
  }
}

TEST(GruInference, MatchesTheEncoderInSinglePrecision) {
  expect_inference_matches_the_encoder<float>(1e-5);
}

TEST(GruInference, MatchesTheEncoderInDoublePrecision) {
  expect_inference_matches_the_encoder<double>(1e-12);
}

// Sentences read two at a time (a weight lane loaded once for both columns) give each the very
// state it has when read alone: the same operations in the same order.
template <class Scalar>
void expect_sentences_read_together_as_alone() {
  for (const int hidden : {1, 7, 8, 9, 50}) {
    GruEncoder<Scalar> encoder(11, 6, hidden, 0.5);
    Random random(static_cast<std::uint64_t>(hidden) * 17 + 3);
    encoder.initialize(0.8, &random);
    const GruInference<Scalar> inference = encoder.inference();
    const std::vector<std::vector<int>> sentences = sentences_over(11);
    std::vector<const std::vector<int>*> batch;
    for (const auto& sentence : sentences) batch.push_back(&sentence);
    // Every pair, and the whole batch (columns refilled as their sentences end).
    for (std::size_t a = 0; a < sentences.size(); ++a) {
      for (std::size_t b = 0; b < sentences.size(); ++b) {
        const Matrix<Scalar> pair = inference.encode({&sentences[a], &sentences[b]}, 0);
        EXPECT_EQ(pair.col(0), inference.encode({&sentences[a]}, 0).col(0)) << a << ", " << b;
        EXPECT_EQ(pair.col(1), inference.encode({&sentences[b]}, 0).col(0)) << a << ", " << b;
      }
    }
    const Matrix<Scalar> together = inference.encode(batch, 0);
    for (std::size_t b = 0; b < sentences.size(); ++b)
      EXPECT_EQ(together.col(static_cast<Eigen::Index>(b)),
                inference.encode({&sentences[b]}, 0).col(0))
          << "hidden " << hidden << ", sentence " << b;
  }
}

TEST(GruInference, ReadsSentencesTogetherExactlyAsAlone) {
  expect_sentences_read_together_as_alone<float>();
  expect_sentences_read_together_as_alone<double>();
}

TEST(GruInference, IsASnapshotOfTheWeightsItWasMadeFrom) {
  GruEncoder<float> encoder(9, 4, 10, 1.0);
  Random random(5);
  encoder.initialize(0.5, &random);
  const std::vector<int> sentence = {2, 3, 4, 8};
  const std::vector<const std::vector<int>*> batch = {&sentence};
  const GruInference<float> before = encoder.inference();
  for (Parameter<float>* parameter : encoder.parameters()) parameter->value *= 1.5f;
  const Matrix<float> direct = encoder.forward(batch, 0, nullptr, nullptr);
  EXPECT_GT(largest_difference(before.encode(batch, 0), direct), 1e-3)
      << "the weights changed, the old snapshot must not follow them";
  EXPECT_LT(largest_difference(encoder.inference().encode(batch, 0), direct), 1e-5);
}

TEST(GruInference, RefusesIdsOutsideTheVocabularyAndShapesThatDisagree) {
  GruEncoder<float> encoder(5, 3, 4, 1.0);
  Random random(2);
  encoder.initialize(0.5, &random);
  const GruInference<float> inference = encoder.inference();
  EXPECT_EQ(inference.vocabulary(), 5);
  EXPECT_EQ(inference.hidden(), 4);
  for (const int id : {-1, 5}) {
    const std::vector<int> sentence = {0, id};
    EXPECT_THROW(inference.encode({&sentence}, 0), std::out_of_range) << id;
  }
  const Matrix<float> embedding = Matrix<float>::Zero(3, 5);
  EXPECT_THROW(GruInference<float>(embedding, Matrix<float>::Zero(12, 2),
                                   Matrix<float>::Zero(12, 4), Matrix<float>::Zero(12, 1)),
               std::invalid_argument);
  EXPECT_THROW(GruInference<float>(embedding, Matrix<float>::Zero(12, 3),
                                   Matrix<float>::Zero(12, 5), Matrix<float>::Zero(12, 1)),
               std::invalid_argument);
  EXPECT_TRUE(GruInference<float>().empty());
}

}  // namespace
}  // namespace strata::nn
