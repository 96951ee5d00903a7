// The single_rnn plugin: training schedule, model file and grounding.
#include "strata_single_rnn/single_rnn_grounder.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <numeric>

#include "strata/model_file.hpp"
#include "strata/nn/adam.hpp"
#include "strata/nn/allocator_tuning.hpp"
#include "strata/nn/ensemble.hpp"
#include "strata/nn/hypotheses.hpp"
#include "strata/nn/minibatches.hpp"
#include "strata/nn/parameter_io.hpp"
#include "strata/py_random.hpp"
#include "strata/text.hpp"

namespace strata::single_rnn {

namespace {

// Grounding reads at most this many tokens before cutting to the model's max length.
constexpr std::size_t kMaxGroundTokens = 4096;

}  // namespace

ParameterSchema SingleRnnGrounder::parameter_schema() {
  return nn::GrounderOptions::schema(nn::NeuralModel::kSingleRnn);
}

void SingleRnnGrounder::configure(const PluginContext& /*context*/,
                                  const ParameterValues& parameters) {
  options_ = nn::GrounderOptions::from(parameters, nn::NeuralModel::kSingleRnn);
}

void SingleRnnGrounder::train(const TrainingData& data, const TrainOptions& train_options) {
  if (data.examples.empty()) throw std::invalid_argument("single_rnn: no training examples");
  nn::tune_allocator_for_training();
  nn::LabelSpace labels = nn::LabelSpace::from_training_data(data);

  std::vector<std::vector<std::string>> tokens;
  tokens.reserve(data.examples.size());
  for (const TrainingExample& example : data.examples) {
    tokens.push_back(
        tokenize(example.text, options_.tokenizer, std::numeric_limits<std::size_t>::max()));
  }
  nn::Vocabulary vocabulary = nn::Vocabulary::build(tokens);
  std::vector<std::vector<int>> sentences;
  std::vector<int> targets;
  int max_length = 1;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    sentences.push_back(vocabulary.ids(tokens[i]));
    max_length = std::max(max_length, static_cast<int>(tokens[i].size()));
    targets.push_back(*labels.find(data.examples[i].level, data.examples[i].label));
  }
  // The paper: concatenate the levels' lists, random.seed(21), Python 2 shuffle, once.
  std::vector<int> order(sentences.size());
  std::iota(order.begin(), order.end(), 0);
  PythonRandom shuffle_random(options_.shuffle_seed);
  shuffle_random.python2_shuffle(&order);
  const auto batches = nn::paper_minibatches(static_cast<int>(order.size()), options_.batch_size);

  SingleRnnSizes sizes;
  sizes.vocabulary = vocabulary.size();
  sizes.embedding = options_.embedding_size;
  sizes.gru = options_.gru_size;
  sizes.hidden1 = options_.hidden1_size;
  sizes.hidden2 = options_.hidden2_size;
  sizes.classes = labels.size();
  sizes.keep_probability = options_.keep_probability;
  const std::uint64_t seed = train_options.seed != 0 ? train_options.seed : options_.seed;

  nn::EnsembleTraining training;
  training.members = options_.ensemble;
  training.threads = train_options.threads;
  training.seed = seed;
  training.epochs = options_.epochs;
  training.steps_per_epoch = static_cast<std::int64_t>(batches.size());
  training.progress = train_options.progress;
  std::vector<std::unique_ptr<SingleRnnNetwork<float>>> trained(options_.ensemble);
  std::vector<double> first_member_losses;
  nn::train_ensemble(
      training, [&](int member, nn::Random* random, const std::function<void()>& end_epoch) {
        auto network = std::make_unique<SingleRnnNetwork<float>>(sizes);
        network->initialize(options_.init_stddev, random);
        nn::AdamOptions adam_options;
        adam_options.learning_rate = options_.learning_rate;
        const nn::ParameterList<float> parameters = network->parameters();
        nn::Adam<float> adam(parameters, adam_options);
        std::vector<const std::vector<int>*> batch_sentences;
        std::vector<int> batch_targets;
        for (int epoch = 0; epoch < options_.epochs; ++epoch) {
          double epoch_loss = 0.0;
          for (const auto& [begin, end] : batches) {
            batch_sentences.clear();
            batch_targets.clear();
            for (int i = begin; i < end; ++i) {
              batch_sentences.push_back(&sentences[order[i]]);
              batch_targets.push_back(targets[order[i]]);
            }
            nn::zero_gradients(parameters);
            epoch_loss += network->train_step(batch_sentences, batch_targets, max_length, random);
            adam.step();
          }
          if (member == 0)
            first_member_losses.push_back(epoch_loss / std::max<std::size_t>(1, batches.size()));
          end_epoch();
        }
        trained[member] = std::move(network);
      });

  vocabulary_ = std::move(vocabulary);
  labels_ = std::move(labels);
  max_length_ = max_length;
  members_ = std::move(trained);
  epoch_losses_ = std::move(first_member_losses);
}

void SingleRnnGrounder::save(const std::filesystem::path& file) const {
  if (!trained()) throw std::logic_error("single_rnn: save() before train() or load()");
  BinaryWriter writer;
  const SingleRnnSizes& sizes = members_.front()->sizes();
  writer.u32(static_cast<std::uint32_t>(options_.tokenizer));
  writer.u32(static_cast<std::uint32_t>(max_length_));
  for (const int size : {sizes.vocabulary, sizes.embedding, sizes.gru, sizes.hidden1, sizes.hidden2,
                         sizes.classes}) {
    writer.u32(static_cast<std::uint32_t>(size));
  }
  writer.f64(sizes.keep_probability);
  vocabulary_.write(&writer);
  labels_.write(&writer);
  writer.u32(static_cast<std::uint32_t>(members_.size()));
  for (const auto& member : members_) nn::write_parameters(&writer, member->parameters());
  write_model_file(file, kPluginName, kModelFormatVersion, writer.bytes());
}

void SingleRnnGrounder::load(const std::filesystem::path& file) {
  const std::string payload = read_model_file(file, kPluginName, kModelFormatVersion);
  const auto fail = [&file](const std::string& what) {
    throw ModelFileError(file.string() + ": " + what);
  };
  try {
    BinaryReader reader(payload);
    const std::uint32_t tokenizer = reader.u32();
    if (tokenizer > 1) fail("unknown tokenizer code " + std::to_string(tokenizer));
    const int max_length = static_cast<int>(reader.u32());
    SingleRnnSizes sizes;
    for (int* size : {&sizes.vocabulary, &sizes.embedding, &sizes.gru, &sizes.hidden1,
                      &sizes.hidden2, &sizes.classes}) {
      const std::uint32_t value = reader.u32();
      if (value == 0 || value > (1u << 24)) fail("implausible layer size " + std::to_string(value));
      *size = static_cast<int>(value);
    }
    sizes.keep_probability = reader.f64();
    if (!(sizes.keep_probability > 0.0 && sizes.keep_probability <= 1.0)) {
      throw ModelFileError("dropout keep probability " + std::to_string(sizes.keep_probability) +
                           " is not in (0, 1]");
    }
    nn::Vocabulary vocabulary = nn::Vocabulary::read(&reader);
    nn::LabelSpace labels = nn::LabelSpace::read(&reader);
    if (vocabulary.size() != sizes.vocabulary) fail("vocabulary size disagrees with the network");
    if (labels.size() != sizes.classes) fail("class count disagrees with the network");
    const std::uint32_t members = reader.u32();
    if (members == 0 || members > 64) fail("implausible ensemble size " + std::to_string(members));
    const auto size = [](int value) { return static_cast<std::uint64_t>(value); };
    nn::check_layer_sizes_fit(
        reader, members,
        {{"vocabulary", size(sizes.vocabulary), "embedding", size(sizes.embedding)},
         {"embedding", size(sizes.embedding), "gru", size(sizes.gru)},
         {"gru", size(sizes.gru), "hidden1", size(sizes.hidden1)},
         {"hidden1", size(sizes.hidden1), "hidden2", size(sizes.hidden2)},
         {"hidden2", size(sizes.hidden2), "classes", size(sizes.classes)}});
    std::vector<std::unique_ptr<SingleRnnNetwork<float>>> networks;
    for (std::uint32_t m = 0; m < members; ++m) {
      networks.push_back(std::make_unique<SingleRnnNetwork<float>>(sizes));
      nn::read_parameters(&reader, networks.back()->parameters());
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

GroundingResult SingleRnnGrounder::ground(std::string_view text, const GroundingWorld& /*world*/,
                                          int k) const {
  return GroundingResult{rank(text, k), {}};
}

std::vector<GroundingHypothesis> SingleRnnGrounder::rank(std::string_view text, int k) const {
  if (!trained() || k <= 0) return {};
  try {
    const std::vector<std::string> tokens = tokenize(text, options_.tokenizer, kMaxGroundTokens);
    if (tokens.empty()) return {};
    const std::vector<int> ids = vocabulary_.ids(tokens);
    std::vector<double> probabilities(static_cast<std::size_t>(labels_.size()), 0.0);
    for (const auto& member : members_) {
      const nn::Matrix<float> member_probabilities = member->predict({&ids}, max_length_);
      for (int c = 0; c < labels_.size(); ++c) probabilities[c] += member_probabilities(c, 0);
    }
    for (double& p : probabilities) p /= static_cast<double>(members_.size());
    return nn::rank_joint_classes(labels_, probabilities, k);
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace strata::single_rnn

STRATA_PLUGIN(strata::single_rnn::SingleRnnGrounder, kGrounder, "single_rnn", "1.0.0",
              "Single-RNN (Arumugam et al. 2017): GRU classifier over level-tagged goals")
