#pragma once
// The "single_rnn" grounder: one GRU classifier over the level-tagged classes (spec §3.4),
// trained on the seed-21 Python-2-shuffled training list, 50 epochs in a fixed batch order.

#include <memory>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/nn/grounder_options.hpp"
#include "strata/nn/label_space.hpp"
#include "strata/nn/vocabulary.hpp"
#include "strata_single_rnn/single_rnn_network.hpp"

namespace strata::single_rnn {

inline constexpr const char* kPluginName = "single_rnn";
inline constexpr std::uint32_t kModelFormatVersion = 1;

class SingleRnnGrounder final : public Grounder {
 public:
  static ParameterSchema parameter_schema();

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  void train(const TrainingData& data, const TrainOptions& options) override;
  bool trained() const override { return !members_.empty(); }
  void save(const std::filesystem::path& file) const override;
  void load(const std::filesystem::path& file) override;
  /// The paper's grounder ignores the world: it ranks the corpus's classes.
  GroundingResult ground(std::string_view text, const GroundingWorld& world, int k) const override;
  /// The top `k` corpus classes for `text`.
  std::vector<GroundingHypothesis> rank(std::string_view text, int k) const;

  /// Mean training loss of each epoch of the first member (for tests and diagnostics).
  const std::vector<double>& epoch_losses() const { return epoch_losses_; }

 private:
  nn::GrounderOptions options_;
  nn::Vocabulary vocabulary_;
  nn::LabelSpace labels_;
  int max_length_ = 0;
  std::vector<std::unique_ptr<SingleRnnNetwork<float>>> members_;
  std::vector<double> epoch_losses_;
};

}  // namespace strata::single_rnn
