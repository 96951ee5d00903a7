// `strata train`: trains a grounder on a corpus and writes its model file.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli_command.hpp"
#include "grounder_cli.hpp"
#include "strata/runtime/progress_bar.hpp"

namespace strata::cli {

namespace {

const char* const kTrainUsage =
    "usage: strata train --grounder NAME --out FILE [--corpus DIR] [--params k=v,...] [--seed N]\n"
    "                    [--threads N] [--quiet]\n"
    "\n"
    "Trains grounder NAME on every command of the corpus (L0, then L1, then L2, in file order)\n"
    "and writes its model file atomically. The corpus defaults to $STRATA_CORPUS, then the\n"
    "paper's corpus beside the tree, then the project's corpus/. --params sets plugin\n"
    "parameters (e.g. --params scorer=additive,tokenizer=whitespace). Progress goes to stderr.";

int run_train(const std::vector<std::string>& args) {
  const Arguments arguments(
      args, {"--grounder", "--corpus", "--out", "--params", "--seed", "--threads"}, {"--quiet"});
  if (!arguments.positionals().empty())
    throw UsageError{"unexpected argument '" + arguments.positionals()[0] + "'"};
  const std::string name = arguments.value("--grounder");
  const std::string out = arguments.value("--out");
  if (name.empty()) throw UsageError{"--grounder is required"};
  if (name == "all") throw UsageError{"--grounder all: train one grounder at a time"};
  if (out.empty()) throw UsageError{"--out FILE is required"};
  if (std::filesystem::is_directory(out)) {
    throw UsageError{"--out " + out + " is a directory; give the model file's path, e.g. " +
                     (std::filesystem::path(out) / (name + ".model")).string()};
  }
  const long long seed = arguments.integer("--seed", 0);
  if (seed < 0) throw UsageError{"--seed must be >= 0"};
  const std::filesystem::path corpus_dir = resolve_corpus_dir(arguments.value("--corpus"));
  const Corpus corpus = read_corpus(corpus_dir);

  PluginLoader loader;
  const PluginInfo info = loader.find(PluginKind::kGrounder, name);
  const std::map<std::string, ParameterValue> parameters =
      parse_parameter_list(info, arguments.value("--params"));
  PluginPtr<Grounder> grounder =
      loader.instantiate_as<Grounder>(PluginKind::kGrounder, name, parameters, PluginContext{});

  TrainingData data;
  data.examples = corpus.all_examples();
  data.inventory = corpus.inventory();
  ProgressBar bar("training " + name, !arguments.has("--quiet"));
  TrainOptions options;
  options.seed = static_cast<std::uint64_t>(seed);
  options.threads = static_cast<int>(arguments.integer("--threads", 0));
  options.progress = bar.callback();
  const auto start = std::chrono::steady_clock::now();
  grounder->train(data, options);
  bar.finish();
  const double train_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  grounder->save(out);
  std::cout << "trained " << name << " (" << describe_parameters(parameters) << ") on "
            << corpus.size() << " commands (L0 " << corpus.levels[0].examples.size() << ", L1 "
            << corpus.levels[1].examples.size() << ", L2 " << corpus.levels[2].examples.size()
            << ") from " << corpus_dir.string() << " in " << train_s << " s\nwrote " << out << "\n";
  return 0;
}

const Registration train_registration("train",
                                      Command{"train a grounder on a corpus and save its model",
                                              kTrainUsage, run_train});

}  // namespace

}  // namespace strata::cli
