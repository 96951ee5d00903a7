// A grounder's model: load it, or train it and cache it (a failed cache write only warns).
#include "strata/runtime/grounder_models.hpp"

#include <stdexcept>

#include "strata/evaluation/corpus.hpp"
#include "strata/executable_dir.hpp"
#include "strata/model_file.hpp"

namespace strata {

namespace fs = std::filesystem;

namespace {

fs::path training_corpus_dir(const GrounderModelRequest& request) {
  if (!request.corpus_override.empty()) return request.corpus_override;
  if (!request.train_corpus.empty()) return request.train_corpus;
  const fs::path paper = locate_paper_corpus();
  if (!paper.empty()) return paper;
  return project_corpus_dir();
}

}  // namespace

fs::path project_corpus_dir() {
  const fs::path candidates[] = {fs::path(STRATA_SOURCE_DIR_DEFINE) / "corpus",
                                 executable_dir() / ".." / "share" / "strata" / "corpus"};
  for (const fs::path& candidate : candidates) {
    if (fs::exists(candidate / "L0.en")) return candidate.lexically_normal();
  }
  return {};
}

void load_or_train_grounder_model(Grounder& grounder, const GrounderModelRequest& request,
                                  std::ostream& log) {
  const fs::path& model = request.model_file;
  if (!model.empty() && fs::exists(model)) {
    try {
      grounder.load(model);
      return;
    } catch (const ModelFormatVersionError& error) {
      // A cache an older build wrote: retrain it, keeping the old file beside the new one.
      // Anything else wrong with the file (corrupt, another plugin's, newer) is the caller's.
      if (!request.train_missing_model || error.found() > error.expected()) throw;
      const fs::path kept = model.string() + ".format" + std::to_string(error.found());
      std::error_code moved;
      fs::rename(model, kept, moved);
      if (moved) throw;
      log << "strata: " << model.string() << " is a format " << error.found()
          << " model and this build reads format " << error.expected()
          << ": retraining it (the old file is now " << kept.string() << ")\n";
    }
  }
  if (!request.train_missing_model) {
    throw std::runtime_error("grounder '" + request.instance_id + "': model file " +
                             model.string() + " does not exist (train one with `strata train`)");
  }
  const fs::path corpus_dir = training_corpus_dir(request);
  if (corpus_dir.empty()) {
    throw std::runtime_error("grounder '" + request.instance_id +
                             "' has no model file and no corpus to train one from "
                             "(set STRATA_CORPUS or pass --corpus)");
  }
  const Corpus corpus = read_corpus(corpus_dir);
  log << "strata: no model file for grounder '" << request.instance_id << "'; training "
      << request.plugin << " on " << corpus.size() << " commands from " << corpus_dir.string()
      << "\n";
  TrainingData data;
  data.examples = corpus.all_examples();
  data.inventory = corpus.inventory();
  TrainOptions train_options;
  train_options.progress = request.training_progress;
  grounder.train(data, train_options);
  if (model.empty()) return;
  try {
    grounder.save(model);
    log << "strata: cached the model in " << model.string() << "\n";
  } catch (const std::exception& error) {
    // The model is trained and in memory; only the cache is lost.
    log << "strata: warning: could not cache the model (" << error.what()
        << "); going on with the model in memory\n";
  }
}

}  // namespace strata
