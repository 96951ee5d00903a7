#pragma once
// The "lifted" grounder: world-aware. It lifts the command's referring expressions (room
// colours, objects) to placeholders, predicts the goal's lifted structure with a GRU network
// trained on the corpus, substitutes the world's own rooms and blocks back, and scores every
// goal of the world's grammar that fits. Commands naming a room or object the world lacks are
// refused with what exists; "X, then Y" commands with a relative move become goal sequences.

#include <cstdint>
#include <memory>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/nn/vocabulary.hpp"
#include "strata_lifted/lifted_network.hpp"
#include "strata_lifted/lifted_structure.hpp"
#include "strata_lifted/mentions.hpp"

namespace strata::lifted {

struct LiftedOptions {
  int embedding_size = 30;
  int gru_size = 50;
  int hidden_size = 60;
  double keep_probability = 0.5;
  int batch_size = 16;
  int epochs = 40;
  double learning_rate = 2e-3;
  double init_stddev = 0.3;
  std::uint64_t seed = 1;
  /// Synthetic "X then Y" commands added to training, as a fraction of the corpus.
  double synthetic_fraction = 0.25;
};

class LiftedGrounder : public Grounder {
 public:
  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  void train(const TrainingData& data, const TrainOptions& options) override;
  bool trained() const override { return network_ != nullptr; }
  void save(const std::filesystem::path& file) const override;
  void load(const std::filesystem::path& file) override;
  GroundingResult ground(std::string_view text, const GroundingWorld& world, int k) const override;

 private:
  /// Every single-goal reading of already tokenised text, most probable first.
  std::vector<GroundingHypothesis> readings(const std::vector<std::string>& tokens,
                                            const LiftedText& lifted, const GroundingWorld& world,
                                            int k) const;
  /// Why the command cannot be said in this world (an absent room or object), or empty.
  std::string refusal(const LiftedText& lifted, const WorldMap& map) const;

  LiftedOptions options_;
  Lexicon lexicon_;
  RegionClasses regions_;
  nn::Vocabulary vocabulary_;
  int max_length_ = 1;
  std::unique_ptr<LiftedNetwork<float>> network_;
};

}  // namespace strata::lifted
