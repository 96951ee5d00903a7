// The lifted plugin: parameters, training (with synthetic sequences) and the model file.
#include "strata_lifted/lifted_grounder.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <mutex>
#include <numeric>

#include "strata/goal.hpp"
#include "strata/model_file.hpp"
#include "strata/nn/adam.hpp"
#include "strata/nn/allocator_tuning.hpp"
#include "strata/nn/parameter_average.hpp"
#include "strata/nn/parameter_io.hpp"
#include "strata/nn/random.hpp"
#include "strata/parallel_for.hpp"
#include "strata/text.hpp"

namespace strata::lifted {

namespace {

ParameterSpec number_spec(const std::string& name, ParameterType type,
                          const std::string& description, double value, double minimum,
                          double maximum) {
  ParameterSpec spec;
  spec.name = name;
  spec.type = type;
  spec.description = description;
  if (type == ParameterType::kInt) {
    spec.default_value = static_cast<std::int64_t>(value);
  } else {
    spec.default_value = value;
  }
  spec.minimum = minimum;
  spec.maximum = maximum;
  return spec;
}

bool about_block(const TrainingExample& example) {
  return example.label.find("blockIn") != std::string::npos;
}

bool agent_only(const TrainingExample& example) {
  return example.label.rfind("agentIn", 0) == 0 && !about_block(example);
}

bool block_only(const TrainingExample& example) {
  return example.label.rfind("blockIn", 0) == 0;
}

// Corpus commands joined by "then": the last destination wins for the agent, and a block
// goal then an agent goal is their conjunction, as the corpus's own multi-step commands are.
std::vector<TrainingExample> synthetic_sequences(const std::vector<TrainingExample>& examples,
                                                 double fraction, nn::Random* random) {
  std::vector<TrainingExample> made;
  std::vector<std::size_t> agents, blocks;
  for (std::size_t i = 0; i < examples.size(); ++i) {
    if (examples[i].level == Level::kL0) continue;
    if (agent_only(examples[i])) agents.push_back(i);
    if (block_only(examples[i])) blocks.push_back(i);
  }
  if (agents.empty()) return made;
  const auto pick = [&](const std::vector<std::size_t>& from) {
    return from[static_cast<std::size_t>(random->uniform() * from.size()) % from.size()];
  };
  const std::size_t count = static_cast<std::size_t>(fraction * examples.size());
  for (std::size_t n = 0; n < count; ++n) {
    const TrainingExample& second = examples[pick(agents)];
    const bool block_first = !blocks.empty() && random->uniform() < 0.5;
    const TrainingExample& first = examples[pick(block_first ? blocks : agents)];
    if (first.level != second.level) continue;
    TrainingExample joined;
    joined.level = second.level;
    joined.text = first.text + " then " + second.text;
    joined.label = block_first ? second.label + " " + first.label : second.label;
    made.push_back(joined);
  }
  return made;
}

// The lifted training commands as word ids, with and without place tokens, and their targets.
struct TrainingSet {
  const std::vector<std::vector<int>>& sentences;
  const std::vector<std::vector<int>>& placed_sentences;
  const std::vector<std::array<int, kHeads>>& targets;
  int max_length;
  bool place_tokens;
};

// One network trained on `set` with Adam, minibatches drawn afresh each epoch from `random`, and
// the moving average of its weights at the end.
std::unique_ptr<LiftedNetwork<float>> train_network(
    const LiftedSizes& sizes, const TrainingSet& set, const LiftedOptions& options,
    nn::Random* random, const std::function<void(std::int64_t, std::int64_t)>& progress) {
  auto network = std::make_unique<LiftedNetwork<float>>(sizes);
  network->initialize(options.init_stddev, options.init_stddev, random);
  nn::AdamOptions adam_options;
  adam_options.learning_rate = options.learning_rate;
  const nn::ParameterList<float> parameters = network->parameters();
  nn::Adam<float> adam(parameters, adam_options);

  std::vector<int> order(set.sentences.size());
  std::iota(order.begin(), order.end(), 0);
  const int batch = std::max(1, options.batch_size);
  const std::int64_t batches_per_epoch =
      (static_cast<std::int64_t>(order.size()) + batch - 1) / batch;
  std::vector<const std::vector<int>*> batch_sentences;
  std::array<std::vector<int>, kHeads> batch_targets;
  nn::ParameterAverage<float> average(parameters, options.average_decay);
  const std::int64_t epochs =
      options.epochs == 0
          ? 0
          : std::max<std::int64_t>(options.epochs,
                                   (options.min_steps + batches_per_epoch - 1) / batches_per_epoch);
  for (std::int64_t epoch = 0; epoch < epochs; ++epoch) {
    for (std::size_t i = order.size(); i > 1; --i) {  // seeded Fisher-Yates per epoch
      std::swap(order[i - 1], order[static_cast<std::size_t>(random->uniform() * i) % i]);
    }
    for (std::size_t begin = 0; begin < order.size(); begin += static_cast<std::size_t>(batch)) {
      const std::size_t end = std::min(order.size(), begin + static_cast<std::size_t>(batch));
      batch_sentences.clear();
      for (auto& head : batch_targets) head.clear();
      for (std::size_t i = begin; i < end; ++i) {
        const bool placed = set.place_tokens && random->uniform() < options.place_token_rate;
        batch_sentences.push_back(placed ? &set.placed_sentences[order[i]]
                                         : &set.sentences[order[i]]);
        for (int head = 0; head < kHeads; ++head)
          batch_targets[head].push_back(set.targets[order[i]][head]);
      }
      nn::zero_gradients(parameters);
      network->train_step(batch_sentences, batch_targets, set.max_length, random);
      adam.step();
      average.update();
    }
    if (progress) progress((epoch + 1) * batches_per_epoch, epochs * batches_per_epoch);
  }
  average.apply();
  return network;
}

}  // namespace

ParameterSchema LiftedGrounder::parameter_schema() {
  const LiftedOptions d;
  using T = ParameterType;
  return {number_spec("embedding_size", T::kInt, "word embedding width", d.embedding_size, 1, 4096),
          number_spec("gru_size", T::kInt, "GRU state width", d.gru_size, 1, 4096),
          number_spec("hidden_size", T::kInt, "hidden layer width", d.hidden_size, 1, 4096),
          number_spec("keep_probability", T::kDouble, "dropout keep probability in training",
                      d.keep_probability, 0.01, 1.0),
          number_spec("batch_size", T::kInt, "minibatch size", d.batch_size, 1, 65536),
          number_spec("epochs", T::kInt, "training epochs", d.epochs, 0, 100000),
          number_spec("min_steps", T::kInt,
                      "at least this many minibatch steps: more epochs over a small corpus",
                      d.min_steps, 0, 1e9),
          number_spec("learning_rate", T::kDouble, "Adam step size", d.learning_rate, 1e-7, 1.0),
          number_spec("init_stddev", T::kDouble, "truncated-normal initialiser stddev",
                      d.init_stddev, 1e-6, 10.0),
          number_spec("seed", T::kInt, "training seed", static_cast<double>(d.seed), 1, 1e15),
          number_spec("synthetic_fraction", T::kDouble,
                      "synthetic 'X then Y' commands added, as a fraction of the corpus",
                      d.synthetic_fraction, 0.0, 10.0),
          number_spec("joint_weight", T::kDouble,
                      "share of the joint head (structures seen in training) in a reading's "
                      "probability; the rest is the factored heads'",
                      d.joint_weight, 0.0, 1.0),
          number_spec("average_decay", T::kDouble,
                      "decay per step of the moving average of the weights the model keeps "
                      "(0 = the last step's weights)",
                      d.average_decay, 0.0, 0.999999),
          number_spec("place_token_rate", T::kDouble,
                      "share of training commands read with place tokens (which room of the "
                      "training layout each room slot is); 0 = never",
                      d.place_token_rate, 0.0, 1.0),
          number_spec("ensemble", T::kInt,
                      "networks trained on seeds of their own whose logits are averaged",
                      d.ensemble, 1, kMaxEnsemble)};
}

void LiftedGrounder::configure(const PluginContext& /*context*/,
                               const ParameterValues& parameters) {
  options_.embedding_size = static_cast<int>(parameters.get_int("embedding_size"));
  options_.gru_size = static_cast<int>(parameters.get_int("gru_size"));
  options_.hidden_size = static_cast<int>(parameters.get_int("hidden_size"));
  options_.keep_probability = parameters.get_double("keep_probability");
  options_.batch_size = static_cast<int>(parameters.get_int("batch_size"));
  options_.epochs = static_cast<int>(parameters.get_int("epochs"));
  options_.min_steps = static_cast<int>(parameters.get_int("min_steps"));
  options_.learning_rate = parameters.get_double("learning_rate");
  options_.init_stddev = parameters.get_double("init_stddev");
  options_.seed = static_cast<std::uint64_t>(parameters.get_int("seed"));
  options_.synthetic_fraction = parameters.get_double("synthetic_fraction");
  options_.joint_weight = parameters.get_double("joint_weight");
  options_.average_decay = parameters.get_double("average_decay");
  options_.place_token_rate = parameters.get_double("place_token_rate");
  options_.ensemble = static_cast<int>(parameters.get_int("ensemble"));
}

void LiftedGrounder::train(const TrainingData& data, const TrainOptions& train_options) {
  if (data.examples.empty()) throw std::invalid_argument("lifted: no training examples");
  nn::tune_allocator_for_training();
  const std::uint64_t seed = train_options.seed != 0 ? train_options.seed : options_.seed;
  nn::Random random(seed);
  std::vector<TrainingExample> examples = data.examples;
  const std::vector<TrainingExample> synthetic =
      synthetic_sequences(examples, options_.synthetic_fraction, &random);
  examples.insert(examples.end(), synthetic.begin(), synthetic.end());

  const auto tokens_of = [](const std::string& text) {
    return tokenize(text, TokenizerMode::kNormalized, std::numeric_limits<std::size_t>::max());
  };
  std::vector<std::vector<std::string>> raw;
  std::vector<bool> blocky;
  for (const TrainingExample& example : data.examples) {
    raw.push_back(tokens_of(example.text));
    blocky.push_back(about_block(example));
  }
  Lexicon lexicon;
  lexicon.learn(raw, blocky);
  RegionClasses regions;
  for (const RoomSpec& room : data.world.map.rooms) regions.add_literal(room.name);
  for (const DoorSpec& door : data.world.map.doors) regions.add_literal(door.name);
  const std::string training_layout = layout_signature(data.world);

  std::vector<std::vector<std::string>> lifted_tokens;
  std::vector<std::vector<std::string>> placed_tokens;  // the same with place tokens
  std::vector<std::array<int, kHeads>> targets;
  JointClasses joint;
  const bool place_tokens = options_.place_token_rate > 0.0;
  // Training lifts without the blocks' rooms: a room told by what it holds is read as "the <r1>
  // room", which the corpus says often enough in those words.
  for (const TrainingExample& example : examples) {
    const LiftedText lifted = lift(tokens_of(example.text), data.world.map, lexicon);
    auto example_targets = targets_of(example, lifted, data.world, regions);
    if (!example_targets || lifted.tokens.empty()) continue;
    (*example_targets)[kJointHead] = joint.add(*example_targets);
    lifted_tokens.push_back(lifted.tokens);
    if (place_tokens) placed_tokens.push_back(with_place_tokens(lifted, data.world.map));
    targets.push_back(*example_targets);
  }
  if (targets.empty()) throw std::invalid_argument("lifted: no example has a lifted structure");
  std::vector<std::vector<std::string>> all_tokens = lifted_tokens;
  all_tokens.insert(all_tokens.end(), placed_tokens.begin(), placed_tokens.end());
  nn::Vocabulary vocabulary = nn::Vocabulary::build(all_tokens);
  std::vector<std::vector<int>> sentences, placed_sentences;
  int max_length = 1;
  for (const auto& tokens : lifted_tokens) {
    sentences.push_back(vocabulary.ids(tokens));
    max_length = std::max(max_length, static_cast<int>(tokens.size()));
  }
  for (const auto& tokens : placed_tokens) {
    placed_sentences.push_back(vocabulary.ids(tokens));
    max_length = std::max(max_length, static_cast<int>(tokens.size()));
  }

  LiftedSizes sizes;
  sizes.vocabulary = vocabulary.size();
  sizes.embedding = options_.embedding_size;
  sizes.gru = options_.gru_size;
  sizes.hidden = options_.hidden_size;
  sizes.classes = {kNumLevels, kTemplates, regions.size(), regions.size(), joint.size()};
  sizes.keep_probability = options_.keep_probability;
  const TrainingSet set{sentences, placed_sentences, targets, max_length, place_tokens};
  // Member 0 goes on with the generator that drew the synthetic commands (one member is the
  // single network as it always was); the others train on seeds of their own, on up to
  // train_options.threads threads (cross-validation asks for one: it trains folds in parallel).
  const int members = std::max(1, options_.ensemble);
  std::vector<std::unique_ptr<LiftedNetwork<float>>> networks(static_cast<std::size_t>(members));
  // Progress over the whole ensemble: each member adds the steps it has done since it last told.
  std::int64_t steps_done = 0;
  std::mutex progress_mutex;  // guards steps_done and serialises the callback
  parallel_for(members, train_options.threads, [&](int member) {
    std::function<void(std::int64_t, std::int64_t)> progress;
    if (train_options.progress) {
      progress = [&, told = std::int64_t{0}](std::int64_t done, std::int64_t total) mutable {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        steps_done += done - told;
        told = done;
        train_options.progress(steps_done, total * members);
      };
    }
    if (member == 0) {
      networks[0] = train_network(sizes, set, options_, &random, progress);
      return;
    }
    nn::Random member_random(seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(member));
    networks[member] = train_network(sizes, set, options_, &member_random, progress);
  });
  lexicon_ = std::move(lexicon);
  regions_ = std::move(regions);
  joint_ = std::move(joint);
  vocabulary_ = std::move(vocabulary);
  max_length_ = max_length;
  training_layout_ = training_layout;
  networks_ = std::move(networks);
  prepare_inference();
}

void LiftedGrounder::prepare_inference() {
  place_tokens_ = false;
  for (int id = 0; id < vocabulary_.size(); ++id)
    place_tokens_ = place_tokens_ || vocabulary_.word(id).rfind("<@", 0) == 0;
  inferences_.clear();
  for (const auto& network : networks_) inferences_.push_back(network->inference());
  prepare_word_ids();
  const std::lock_guard<std::mutex> lock(world_context_mutex_);
  world_context_.reset();
}

std::array<nn::Matrix<float>, kHeads> LiftedGrounder::predict(
    const std::vector<const std::vector<int>*>& sentences) const {
  nn::Matrix<float> logits = inferences_.front().logits(sentences, max_length_);
  if (inferences_.size() == 1 || sentences.empty())
    return inferences_.front().probabilities(logits);
  // The whole command: the members' logits averaged (a geometric mean of their probabilities).
  // Its clauses, which decide only whether it is a sequence, are the first member's: they are
  // most of the words of a long command, and reading them with every member cost a third of the
  // p99 for 0.03 points of the paper's reward.
  const std::vector<const std::vector<int>*> whole = {sentences.front()};
  for (std::size_t member = 1; member < inferences_.size(); ++member)
    logits.col(0) += inferences_[member].logits(whole, max_length_).col(0);
  logits.col(0) *= 1.0f / static_cast<float>(inferences_.size());
  return inferences_.front().probabilities(logits);
}

std::shared_ptr<const WorldContext> LiftedGrounder::world_context(
    const GroundingWorld& world) const {
  std::shared_ptr<const WorldContext> last;
  {
    const std::lock_guard<std::mutex> lock(world_context_mutex_);
    last = world_context_;
  }
  if (last && last->key.matches(world)) return last;
  auto made =
      std::make_shared<const WorldContext>(make_world_context(world, regions_, training_layout_));
  const std::lock_guard<std::mutex> lock(world_context_mutex_);
  world_context_ = made;
  return made;
}

void LiftedGrounder::save(const std::filesystem::path& file) const {
  if (!trained()) throw std::logic_error("lifted: save() before train() or load()");
  BinaryWriter writer;
  const LiftedSizes& sizes = networks_.front()->sizes();
  writer.u32(static_cast<std::uint32_t>(max_length_));
  for (const int size : {sizes.vocabulary, sizes.embedding, sizes.gru, sizes.hidden})
    writer.u32(static_cast<std::uint32_t>(size));
  for (const int classes : sizes.classes) writer.u32(static_cast<std::uint32_t>(classes));
  writer.f64(sizes.keep_probability);
  vocabulary_.write(&writer);
  lexicon_.write(&writer);
  writer.u64(regions_.literals().size());
  for (const std::string& name : regions_.literals()) writer.str(name);
  writer.str(training_layout_);
  writer.u64(joint_.structures().size());
  for (const JointClasses::Structure& structure : joint_.structures())
    for (const int target : structure) writer.u32(static_cast<std::uint32_t>(target + 1));
  writer.u32(static_cast<std::uint32_t>(networks_.size()));
  for (const auto& network : networks_) nn::write_parameters(&writer, network->parameters());
  write_model_file(file, kPluginName, kModelFormatVersion, writer.bytes());
}

void LiftedGrounder::load(const std::filesystem::path& file) {
  const std::string payload = read_model_file(file, kPluginName, kModelFormatVersion);
  const auto fail = [&file](const std::string& what) {
    throw ModelFileError(file.string() + ": " + what);
  };
  try {
    BinaryReader reader(payload);
    const int max_length = static_cast<int>(reader.u32());
    LiftedSizes sizes;
    for (int* size :
         {&sizes.vocabulary, &sizes.embedding, &sizes.gru, &sizes.hidden, &sizes.classes[0],
          &sizes.classes[1], &sizes.classes[2], &sizes.classes[3], &sizes.classes[4]}) {
      const std::uint32_t value = reader.u32();
      if (value == 0 || value > (1u << 24)) fail("implausible layer size " + std::to_string(value));
      *size = static_cast<int>(value);
    }
    sizes.keep_probability = reader.f64();
    if (!(sizes.keep_probability > 0.0 && sizes.keep_probability <= 1.0)) {
      fail("dropout keep probability " + std::to_string(sizes.keep_probability) +
           " is not in (0, 1]");
    }
    nn::Vocabulary vocabulary = nn::Vocabulary::read(&reader);
    if (vocabulary.size() != sizes.vocabulary) fail("vocabulary size disagrees with the network");
    Lexicon lexicon;
    lexicon.read(&reader);
    const std::uint64_t literals = reader.u64();
    if (literals > 4096) fail("implausible region count " + std::to_string(literals));
    RegionClasses regions;
    for (std::uint64_t i = 0; i < literals; ++i) regions.add_literal(reader.str());
    std::string training_layout = reader.str();
    const std::uint64_t structures = reader.u64();
    if (structures > 4096) fail("implausible joint structure count " + std::to_string(structures));
    if (structures != static_cast<std::uint64_t>(sizes.classes[kJointHead]))
      fail("joint structure count " + std::to_string(structures) + " disagrees with the network");
    // Each target is stored + 1 (kNoTarget = 0) and must name a class of its own head.
    const std::array<int, kFactoredHeads> head_classes = {kNumLevels, kTemplates, regions.size(),
                                                          regions.size()};
    JointClasses joint;
    for (std::uint64_t i = 0; i < structures; ++i) {
      std::array<int, kHeads> targets{};
      for (int head = 0; head < kFactoredHeads; ++head) {
        const std::uint32_t stored = reader.u32();
        if (stored > static_cast<std::uint32_t>(head_classes[head]))
          fail("joint structure " + std::to_string(i) + " names class " +
               std::to_string(stored - 1) + " of a head with " +
               std::to_string(head_classes[head]));
        targets[head] = static_cast<int>(stored) - 1;
      }
      // Every structure has a level and a template; its regions follow from the template.
      const int shape = targets[kTemplateHead];
      const bool agent = shape == kAgentOnly || shape == kAgentAndBlock;
      const bool block = shape == kBlockOnly || shape == kAgentAndBlock;
      if (targets[kLevelHead] < 0 || shape < 0 || (agent && targets[kAgentRegionHead] < 0) ||
          (block && targets[kBlockRegionHead] < 0))
        fail("joint structure " + std::to_string(i) + " lacks its level, template or a region");
      if (joint.add(targets) != static_cast<int>(i))
        fail("joint structure " + std::to_string(i) + " is listed twice");
    }
    if (sizes.classes[0] != kNumLevels || sizes.classes[1] != kTemplates ||
        sizes.classes[2] != regions.size() || sizes.classes[3] != regions.size()) {
      fail("head sizes disagree with the levels, templates or regions");
    }
    // The file must hold at least these weights, for every member, before anything that size
    // is allocated.
    const auto u = [](int size) { return static_cast<std::uint64_t>(size); };
    const std::vector<nn::LayerPair> layer_pairs = {
        nn::LayerPair{"vocabulary", u(sizes.vocabulary), "embedding", u(sizes.embedding)},
        nn::LayerPair{"embedding", u(sizes.embedding), "gru", u(sizes.gru)},
        nn::LayerPair{"gru", u(sizes.gru), "gru", u(sizes.gru)},
        nn::LayerPair{"gru", u(sizes.gru), "hidden", u(sizes.hidden)},
        nn::LayerPair{"hidden", u(sizes.hidden), "classes",
                      u(sizes.classes[1] + sizes.classes[2])}};
    const std::uint32_t members = reader.u32();
    if (members == 0 || members > kMaxEnsemble)
      fail("ensemble of " + std::to_string(members) + " networks (expected 1 to " +
           std::to_string(kMaxEnsemble) + ")");
    std::vector<std::unique_ptr<LiftedNetwork<float>>> networks;
    nn::check_layer_sizes_fit(reader, members, layer_pairs);
    for (std::uint32_t member = 0; member < members; ++member) {
      networks.push_back(std::make_unique<LiftedNetwork<float>>(sizes));
      nn::read_parameters(&reader, networks.back()->parameters());
    }
    if (!reader.at_end()) fail("unexpected bytes after the parameters");
    lexicon_ = std::move(lexicon);
    regions_ = std::move(regions);
    joint_ = std::move(joint);
    vocabulary_ = std::move(vocabulary);
    max_length_ = max_length;
    training_layout_ = std::move(training_layout);
    networks_ = std::move(networks);
    prepare_inference();
  } catch (const ModelFileError& error) {
    const std::string message = error.what();
    if (message.rfind(file.string(), 0) == 0) throw;
    throw ModelFileError(file.string() + ": " + message);
  }
}

}  // namespace strata::lifted

STRATA_PLUGIN(strata::lifted::LiftedGrounder, kGrounder, "lifted", "1.0.0",
              "world-aware grounder: lifted mentions, any goal of the world's grammar, refusals")
