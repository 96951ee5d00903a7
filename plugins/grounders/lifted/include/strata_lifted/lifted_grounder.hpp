#pragma once
// The "lifted" grounder: world-aware. It lifts the command's referring expressions (room
// colours, objects) to placeholders, predicts the goal's lifted structure with an ensemble of GRU
// networks trained on the corpus, substitutes the world's own rooms and blocks back, and scores
// every goal of the world's grammar that fits. Commands naming a room or object the world lacks are
// refused with what exists; "X, then Y" commands become goal sequences (see ground()).

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/nn/vocabulary.hpp"
#include "strata_lifted/lifted_network.hpp"
#include "strata_lifted/lifted_structure.hpp"
#include "strata_lifted/mentions.hpp"
#include "strata_lifted/word_table.hpp"
#include "strata_lifted/world_context.hpp"

namespace strata::lifted {

inline constexpr const char* kPluginName = "lifted";
// 2: the training layout; 3: joint head; 4: an ensemble of networks
inline constexpr std::uint32_t kModelFormatVersion = 4;
inline constexpr int kMaxEnsemble = 16;

struct LiftedOptions {
  int embedding_size = 30;
  int gru_size = 40;
  int hidden_size = 60;
  double keep_probability = 0.6;
  int batch_size = 32;
  int epochs = 40;
  /// Training takes at least this many minibatch steps: more epochs over a small corpus (the
  /// paper's corpus takes ~4,000 steps in 40 epochs).
  int min_steps = 2000;
  double learning_rate = 3e-3;
  double init_stddev = 0.3;
  std::uint64_t seed = 1;
  /// Synthetic "X then Y" commands added to training, as a fraction of the corpus.
  double synthetic_fraction = 0.1;
  /// A reading's probability mixes the joint head's (structures seen in training) with the
  /// factored heads' (any structure of the world's grammar) in this proportion.
  double joint_weight = 0.5;
  /// The model keeps an exponential moving average of its weights over the training steps,
  /// with this decay per step (0 = the last step's weights).
  double average_decay = 0.998;
  /// In training, the share of commands read with place tokens (each room slot followed by the
  /// training world's room it names), drawn afresh each epoch; the model then reads commands
  /// that way in worlds of the training layout. 0 = never.
  double place_token_rate = 0.5;
  /// Networks trained on their own seeds whose logits are averaged (1 = one network).
  int ensemble = 3;
};

/// One single-goal reading in a world: a level and either a move or an agent region and/or one
/// block's region (indices into the level's goal-grammar regions and the world's blocks).
struct LiftedReading {
  double probability = 0.0;
  int level = 0;
  int move = -1;          ///< 0..3 = north, south, east, west; -1 = not a move
  int agent_region = -1;  ///< -1 = no agent atom
  int block = -1;         ///< -1 = no block atom
  int block_region = -1;
  /// A region came from the training world's literal classes (a route told without naming the
  /// room), not from a room the command names.
  bool literal = false;
  /// Other blocks' goals this goal keeps: (block, region) put there by earlier goals of its
  /// sequence, so a later goal does not undo them.
  std::vector<std::pair<int, int>> kept = {};
};

/// Whether two readings are one goal (their levels aside): the same move, or the same agent
/// region and block in the same region.
inline bool same_goal(const LiftedReading& a, const LiftedReading& b) {
  return a.move == b.move && a.agent_region == b.agent_region && a.block == b.block &&
         (a.block < 0 || a.block_region == b.block_region);
}

/// What the regions of one column of the network's output mean in a world.
struct RegionMasses {
  std::vector<double> agent, block;  ///< per world region: rooms in map order, then doors
  std::vector<char> agent_literal, block_literal;  ///< more of it came from a literal class
  std::vector<int> meant_doors;  ///< where a door literal goes when literals do not transfer
  std::vector<int> candidates;   ///< the blocks the command may mean
  double block_share = 0.0;      ///< 1 / candidates
};

class LiftedGrounder : public Grounder {
 public:
  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  void train(const TrainingData& data, const TrainOptions& options) override;
  bool trained() const override { return !networks_.empty(); }
  void save(const std::filesystem::path& file) const override;
  void load(const std::filesystem::path& file) override;
  /// The readings of `text` in `world`. A command whose clauses are joined by connectives of
  /// succession ("then", "after that", ...) is read clause by clause into a sequence of goals
  /// when every clause is confidently a goal and the sequence either ends where the network's
  /// reading of the whole command ends (its last goal is then that reading) or holds a relative
  /// move no single goal can say; "go north twice" repeats its move.
  GroundingResult ground(std::string_view text, const GroundingWorld& world, int k) const override;

 private:
  /// Every single-goal reading of column `column` of the network's output `p` for `lifted`,
  /// unsorted; `context` is the world's (its `literals`: the training world's literal regions
  /// mean the same places here).
  /// `preferred_block`: the block a clause without a block mention refers to (-1 = any).
  /// Conjunctions are enumerated only as far as the `limit` most probable readings need.
  std::vector<LiftedReading> score(const LiftedText& lifted,
                                   const std::array<nn::Matrix<float>, kHeads>& p, int column,
                                   const GroundingWorld& world, const WorldContext& context,
                                   int preferred_block, int limit) const;
  /// The goals of a multi-clause command (clause c lifted, its words, its network output in
  /// column c + 1 of `p`), or empty when it reads better as the one goal `whole`.
  std::vector<LiftedReading> sequence(const std::vector<LiftedText>& clauses,
                                      const std::vector<std::vector<std::string>>& words,
                                      const std::array<nn::Matrix<float>, kHeads>& p,
                                      const LiftedReading& whole, const GroundingWorld& world,
                                      const WorldContext& context) const;
  RegionMasses region_masses(const LiftedText& lifted, const nn::Matrix<float>& agent_head,
                             const nn::Matrix<float>& block_head, int column,
                             const GroundingWorld& world, const WorldContext& context,
                             int preferred_block) const;
  /// The joint head's readings of column `column` mixed into the factored `scored` ones (whose
  /// normaliser was `total`): each reading's probability becomes
  /// (1 - joint_weight) factored + joint_weight joint; readings only the joint head names are
  /// added.
  void mix_joint(const LiftedText& lifted, const std::array<nn::Matrix<float>, kHeads>& p,
                 int column, const GroundingWorld& world, const WorldContext& context,
                 const RegionMasses& masses, double total,
                 std::vector<LiftedReading>* scored) const;
  /// Why the command cannot be said in this world (an absent room or object), or empty.
  std::string refusal(const LiftedText& lifted, const WorldMap& map) const;

  /// Per head, class probabilities [classes x sentences]: column 0 (the whole command) from
  /// the ensemble's mean logits, the others (its clauses) from the first member's.
  std::array<nn::Matrix<float>, kHeads> predict(
      const std::vector<const std::vector<int>*>& sentences) const;
  /// After train() or load() set the model: the inference snapshot of its weights, the word ids'
  /// table and no world context of an older model.
  void prepare_inference();
  void prepare_word_ids();
  /// vocabulary_'s id of each of `lifted`'s tokens (kUnknown for a word it lacks); with
  /// `placed`, each room slot followed by its room's place token in that context (as
  /// with_place_tokens writes them, without making the strings).
  std::vector<int> word_ids(const LiftedText& lifted, const WorldContext* placed) const;
  /// The context of `world` for this model: the last one made when `world` matches it.
  std::shared_ptr<const WorldContext> world_context(const GroundingWorld& world) const;

  LiftedOptions options_;
  Lexicon lexicon_;
  RegionClasses regions_;
  JointClasses joint_;
  nn::Vocabulary vocabulary_;
  WordTable
      word_ids_;  ///< vocabulary_'s ids for ground()'s per-token lookups, by prepare_inference
  int max_length_ = 1;
  std::string training_layout_;  ///< layout_signature() of the training world
  bool place_tokens_ = false;    ///< the vocabulary has place tokens (see place_token_rate)
  std::vector<std::unique_ptr<LiftedNetwork<float>>> networks_;  ///< the ensemble's members
  std::vector<LiftedInference<float>> inferences_;  ///< networks_' weights for ground()
  mutable std::mutex world_context_mutex_;          ///< guards world_context_
  mutable std::shared_ptr<const WorldContext> world_context_;
};

}  // namespace strata::lifted
