// Shared parameters of the neural grounders and their schema.
#include "strata/nn/grounder_options.hpp"

namespace strata::nn {

std::string tokenizer_name(TokenizerMode mode) {
  return mode == TokenizerMode::kWhitespace ? "whitespace" : "normalized";
}

ParameterSchema GrounderOptions::schema(NeuralModel model) {
  const GrounderOptions defaults;
  const bool recurrent = model != NeuralModel::kMultiNn;
  const bool multi = model != NeuralModel::kSingleRnn;
  ParameterSchema schema;
  schema.push_back(ParameterSpec::integer("embedding_size", "word embedding width",
                                          defaults.embedding_size, 1, 4096));
  if (recurrent) {
    schema.push_back(
        ParameterSpec::integer("gru_size", "GRU state width", defaults.gru_size, 1, 4096));
  }
  schema.push_back(ParameterSpec::integer("hidden1_size",
                                          "first hidden layer (shared in the Multi models)",
                                          defaults.hidden1_size, 1, 4096));
  schema.push_back(ParameterSpec::integer("hidden2_size",
                                          "second hidden layer (per level in the Multi models)",
                                          defaults.hidden2_size, 1, 4096));
  if (multi) {
    schema.push_back(ParameterSpec::integer("level_hidden_size", "hidden layer of the level head",
                                            defaults.level_hidden_size, 1, 4096));
  }
  schema.push_back(ParameterSpec::real("keep_probability", "dropout keep probability in training",
                                       defaults.keep_probability, 0.01, 1.0));
  schema.push_back(
      ParameterSpec::integer("batch_size", "minibatch size", defaults.batch_size, 1, 65536));
  schema.push_back(ParameterSpec::integer("epochs", "training epochs (the paper: 5 x 10)",
                                          defaults.epochs, 0, 100000));
  schema.push_back(ParameterSpec::real("learning_rate", "Adam learning rate",
                                       defaults.learning_rate, 1e-9, 10.0));
  schema.push_back(ParameterSpec::real("init_stddev",
                                       "truncated-normal stddev of embeddings and dense "
                                       "layers",
                                       defaults.init_stddev, 1e-6, 100.0));
  schema.push_back(ParameterSpec::integer("seed", "seed of initialisation and dropout (0 = 1)",
                                          static_cast<std::int64_t>(defaults.seed), 0,
                                          4294967295.0));
  if (model == NeuralModel::kSingleRnn) {
    schema.push_back(ParameterSpec::integer("shuffle_seed",
                                            "seed of the one Python-2 shuffle of the training "
                                            "list (the paper: 21)",
                                            defaults.shuffle_seed, 0, 4294967295.0));
  }
  schema.push_back(ParameterSpec::text("tokenizer",
                                       "whitespace (the paper's protocol) or normalized (raw user "
                                       "text: case, punctuation, digits)",
                                       tokenizer_name(defaults.tokenizer),
                                       {"whitespace", "normalized"}));
  schema.push_back(ParameterSpec::integer("ensemble",
                                          "members averaged at grounding, trained in parallel "
                                          "(1 = the paper)",
                                          defaults.ensemble, 1, 64));
  return schema;
}

GrounderOptions GrounderOptions::from(const ParameterValues& values, NeuralModel model) {
  GrounderOptions options;
  const auto read_int = [&](const std::string& name, int* target) {
    if (values.has(name)) *target = static_cast<int>(values.get_int(name));
  };
  read_int("embedding_size", &options.embedding_size);
  if (model != NeuralModel::kMultiNn) read_int("gru_size", &options.gru_size);
  read_int("hidden1_size", &options.hidden1_size);
  read_int("hidden2_size", &options.hidden2_size);
  if (model != NeuralModel::kSingleRnn) read_int("level_hidden_size", &options.level_hidden_size);
  read_int("batch_size", &options.batch_size);
  read_int("epochs", &options.epochs);
  read_int("ensemble", &options.ensemble);
  if (values.has("keep_probability"))
    options.keep_probability = values.get_double("keep_probability");
  if (values.has("learning_rate")) options.learning_rate = values.get_double("learning_rate");
  if (values.has("init_stddev")) options.init_stddev = values.get_double("init_stddev");
  if (values.has("seed")) {
    const std::int64_t seed = values.get_int("seed");
    options.seed = seed == 0 ? 1 : static_cast<std::uint64_t>(seed);
  }
  if (model == NeuralModel::kSingleRnn && values.has("shuffle_seed")) {
    options.shuffle_seed = static_cast<std::uint32_t>(values.get_int("shuffle_seed"));
  }
  if (values.has("tokenizer")) {
    options.tokenizer = values.get_string("tokenizer") == "whitespace" ? TokenizerMode::kWhitespace
                                                                       : TokenizerMode::kNormalized;
  }
  return options;
}

}  // namespace strata::nn
