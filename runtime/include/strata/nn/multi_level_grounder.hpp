#pragma once
/// @file
/// The Multi models' Grounder (Multi-NN, Multi-RNN), generic over the network: training with
/// the interleaved per-level schedule and one shared Adam (spec §3.1), greedy level-first
/// decoding (spec §2.5), the model file and grounding. A plugin supplies the Network:
///
///   struct Network::Sizes { int vocabulary; ...; void write(BinaryWriter*) const;
///                           static Sizes read(BinaryReader*); };
///   static Sizes Network::make_sizes(const GrounderOptions&, int vocabulary,
///                                    const std::array<int, kNumLevels>& classes);
///   Network(const Sizes&); void initialize(double stddev, Random*);
///   float train_step(sentences, level, labels_in_level, max_length, Random*);
///   MultiLevelHeads<float>::Prediction predict(sentences, max_length) const;
///   ParameterList<float> level_parameters(int level), parameters(); const Sizes& sizes() const;

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/grounder.hpp"
#include "strata/model_file.hpp"
#include "strata/nn/adam.hpp"
#include "strata/nn/allocator_tuning.hpp"
#include "strata/nn/grounder_options.hpp"
#include "strata/nn/hypotheses.hpp"
#include "strata/nn/label_space.hpp"
#include "strata/nn/multi_level_heads.hpp"
#include "strata/nn/multi_level_schedule.hpp"
#include "strata/nn/parallel_for.hpp"
#include "strata/nn/parameter_io.hpp"
#include "strata/nn/vocabulary.hpp"
#include "strata/text.hpp"

namespace strata::nn {

template <class Network>
class MultiLevelGrounder : public Grounder {
 public:
  MultiLevelGrounder(std::string plugin_name, NeuralModel model, std::uint32_t format_version)
      : plugin_name_(std::move(plugin_name)), model_(model), format_version_(format_version) {}

  void configure(const PluginContext& /*context*/, const ParameterValues& parameters) override {
    options_ = GrounderOptions::from(parameters, model_);
  }

  bool trained() const override { return !members_.empty(); }

  void train(const TrainingData& data, const TrainOptions& train_options) override {
    if (data.examples.empty()) throw std::invalid_argument(plugin_name_ + ": no training examples");
    tune_allocator_for_training();
    LabelSpace labels = LabelSpace::from_training_data(data);
    std::vector<std::vector<std::string>> tokens;
    for (const TrainingExample& example : data.examples) {
      tokens.push_back(
          tokenize(example.text, options_.tokenizer, std::numeric_limits<std::size_t>::max()));
    }
    Vocabulary vocabulary = Vocabulary::build(tokens);
    // Each level's examples in the given (protocol) order; never reshuffled.
    std::array<std::vector<std::vector<int>>, kNumLevels> sentences;
    std::array<std::vector<int>, kNumLevels> targets;
    int max_length = 1;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const TrainingExample& example = data.examples[i];
      const int level = static_cast<int>(example.level);
      sentences[level].push_back(vocabulary.ids(tokens[i]));
      targets[level].push_back(labels.index_in_level(*labels.find(example.level, example.label)));
      max_length = std::max(max_length, static_cast<int>(tokens[i].size()));
    }
    std::array<int, kNumLevels> level_sizes{};
    std::array<int, kNumLevels> classes{};
    for (int level = 0; level < kNumLevels; ++level) {
      level_sizes[level] = static_cast<int>(sentences[level].size());
      classes[level] = static_cast<int>(labels.level_classes(static_cast<Level>(level)).size());
    }
    const std::vector<LevelStep> schedule = multi_level_schedule(level_sizes, options_.batch_size);
    const typename Network::Sizes sizes = Network::make_sizes(options_, vocabulary.size(), classes);
    const std::uint64_t seed = train_options.seed != 0 ? train_options.seed : options_.seed;

    const int members = options_.ensemble;
    const std::int64_t total = static_cast<std::int64_t>(members) * options_.epochs *
                               static_cast<std::int64_t>(schedule.size());
    std::atomic<std::int64_t> done{0};
    std::mutex progress_mutex;
    std::vector<std::unique_ptr<Network>> trained_members(static_cast<std::size_t>(members));
    parallel_for(members, train_options.threads, [&](int member) {
      Random random(seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(member));
      auto network = std::make_unique<Network>(sizes);
      network->initialize(options_.init_stddev, &random);
      AdamOptions adam_options;
      adam_options.learning_rate = options_.learning_rate;
      Adam<float> adam(network->parameters(), adam_options);
      std::array<ParameterList<float>, kNumLevels> level_parameters;
      for (int level = 0; level < kNumLevels; ++level) {
        level_parameters[level] = network->level_parameters(level);
      }
      std::vector<const std::vector<int>*> batch;
      std::vector<int> batch_targets;
      for (int epoch = 0; epoch < options_.epochs; ++epoch) {
        for (const LevelStep& step : schedule) {
          batch.clear();
          batch_targets.clear();
          for (int i = step.begin; i < step.end; ++i) {
            batch.push_back(&sentences[step.level][i]);
            batch_targets.push_back(targets[step.level][i]);
          }
          zero_gradients(level_parameters[step.level]);
          network->train_step(batch, step.level, batch_targets, max_length, &random);
          adam.step(level_parameters[step.level]);
        }
        const std::int64_t now = done += static_cast<std::int64_t>(schedule.size());
        if (train_options.progress) {
          const std::lock_guard<std::mutex> lock(progress_mutex);
          train_options.progress(now, total);
        }
      }
      trained_members[member] = std::move(network);
    });
    vocabulary_ = std::move(vocabulary);
    labels_ = std::move(labels);
    max_length_ = max_length;
    members_ = std::move(trained_members);
  }

  void save(const std::filesystem::path& file) const override {
    if (!trained()) throw std::logic_error(plugin_name_ + ": save() before train() or load()");
    BinaryWriter writer;
    writer.u32(static_cast<std::uint32_t>(options_.tokenizer));
    writer.u32(static_cast<std::uint32_t>(max_length_));
    members_.front()->sizes().write(&writer);
    vocabulary_.write(&writer);
    labels_.write(&writer);
    writer.u32(static_cast<std::uint32_t>(members_.size()));
    for (const auto& member : members_) write_parameters(&writer, member->parameters());
    write_model_file(file, plugin_name_, format_version_, writer.bytes());
  }

  void load(const std::filesystem::path& file) override {
    const std::string payload = read_model_file(file, plugin_name_, format_version_);
    const auto fail = [&file](const std::string& what) {
      throw ModelFileError(file.string() + ": " + what);
    };
    try {
      BinaryReader reader(payload);
      const std::uint32_t tokenizer = reader.u32();
      if (tokenizer > 1) fail("unknown tokenizer code " + std::to_string(tokenizer));
      const int max_length = static_cast<int>(reader.u32());
      const typename Network::Sizes sizes = Network::Sizes::read(&reader);
      Vocabulary vocabulary = Vocabulary::read(&reader);
      LabelSpace labels = LabelSpace::read(&reader);
      if (vocabulary.size() != sizes.vocabulary) fail("vocabulary size disagrees with the network");
      for (int level = 0; level < kNumLevels; ++level) {
        if (static_cast<int>(labels.level_classes(static_cast<Level>(level)).size()) !=
            sizes.classes[level]) {
          fail("class count of level " + std::to_string(level) + " disagrees with the network");
        }
      }
      const std::uint32_t members = reader.u32();
      if (members == 0 || members > 64)
        fail("implausible ensemble size " + std::to_string(members));
      std::vector<std::unique_ptr<Network>> networks;
      for (std::uint32_t m = 0; m < members; ++m) {
        networks.push_back(std::make_unique<Network>(sizes));
        read_parameters(&reader, networks.back()->parameters());
      }
      if (!reader.at_end()) fail("unexpected bytes after the parameters");
      options_.tokenizer = static_cast<TokenizerMode>(tokenizer);
      vocabulary_ = std::move(vocabulary);
      labels_ = std::move(labels);
      max_length_ = max_length;
      members_ = std::move(networks);
    } catch (const ModelFileError& error) {
      const std::string message = error.what();
      if (message.rfind(file.string(), 0) == 0) throw;
      throw ModelFileError(file.string() + ": " + message);
    }
  }

  /// The paper's grounders ignore the world: they rank the corpus's classes.
  GroundingResult ground(std::string_view text, const GroundingWorld& /*world*/,
                         int k) const override {
    return GroundingResult{rank(text, k), {}};
  }

  /// The top `k` corpus classes for `text`, level first.
  std::vector<GroundingHypothesis> rank(std::string_view text, int k) const {
    if (!trained() || k <= 0) return {};
    try {
      const std::vector<std::string> tokens = tokenize(text, options_.tokenizer, kMaxGroundTokens);
      if (tokens.empty()) return {};
      const std::vector<int> ids = vocabulary_.ids(tokens);
      std::array<double, kNumLevels> level_probabilities{};
      std::array<std::vector<double>, kNumLevels> label_probabilities;
      for (int level = 0; level < kNumLevels; ++level) {
        label_probabilities[level].assign(labels_.level_classes(static_cast<Level>(level)).size(),
                                          0.0);
      }
      const double share = 1.0 / static_cast<double>(members_.size());
      for (const auto& member : members_) {
        const MultiLevelHeads<float>::Prediction prediction = member->predict({&ids}, max_length_);
        for (int level = 0; level < kNumLevels; ++level) {
          level_probabilities[level] += share * prediction.level_probabilities(level, 0);
          for (std::size_t c = 0; c < label_probabilities[level].size(); ++c) {
            label_probabilities[level][c] +=
                share * prediction.label_probabilities[level](static_cast<Eigen::Index>(c), 0);
          }
        }
      }
      return rank_level_first(labels_, level_probabilities, label_probabilities, k);
    } catch (const std::exception&) {
      return {};
    }
  }

 private:
  static constexpr std::size_t kMaxGroundTokens = 4096;

  std::string plugin_name_;
  NeuralModel model_;
  std::uint32_t format_version_;
  GrounderOptions options_;
  Vocabulary vocabulary_;
  LabelSpace labels_;
  int max_length_ = 0;
  std::vector<std::unique_ptr<Network>> members_;
};

}  // namespace strata::nn
