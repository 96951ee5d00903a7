// A grounder's model: load it, or train it and cache it (a failed cache write only warns).
#include "strata/runtime/grounder_models.hpp"

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>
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

// The record of the parameters a cached model was trained with, beside it. It names the model's
// checksum (the container's last 8 bytes), so a model written later by other means (`strata
// train`, a copy) is not judged by an older record.
fs::path parameters_record(const fs::path& model) {
  return model.string() + ".params";
}

std::string model_checksum(const fs::path& model) {
  std::ifstream in(model, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() < 8) return {};
  in.seekg(-8, std::ios::end);
  std::uint64_t checksum = 0;  // as stored; only compared, never decoded
  in.read(reinterpret_cast<char*>(&checksum), sizeof checksum);
  if (!in) return {};
  std::ostringstream hex;
  hex << std::hex << std::setfill('0') << std::setw(16) << checksum;
  return hex.str();
}

constexpr const char* kChecksumKey = "model_checksum";

// The parameters the record lists for `model`, or none when there is no record of this model.
std::optional<std::map<std::string, std::string>> recorded_parameters(const fs::path& model) {
  std::ifstream in(parameters_record(model));
  if (!in) return std::nullopt;
  std::map<std::string, std::string> recorded;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) return std::nullopt;  // not a record this build wrote
    recorded[line.substr(0, colon)] = line.substr(colon + 2);
  }
  const auto checksum = recorded.find(kChecksumKey);
  if (checksum == recorded.end() || checksum->second != model_checksum(model)) return std::nullopt;
  recorded.erase(checksum);
  return recorded;
}

std::map<std::string, std::string> as_text(const std::map<std::string, ParameterValue>& values) {
  std::map<std::string, std::string> text;
  for (const auto& [name, value] : values) text[name] = to_string(value);
  return text;
}

// "ensemble=1 (now 3), gru_size=50 (now 40)": each parameter whose value differs.
std::string parameter_differences(const std::map<std::string, std::string>& trained,
                                  const std::map<std::string, std::string>& wanted) {
  std::string out;
  const auto add = [&out](const std::string& name, const std::string& was, const std::string& is) {
    out += (out.empty() ? "" : ", ") + name + "=" + was + " (now " + is + ")";
  };
  for (const auto& [name, value] : trained) {
    const auto now = wanted.find(name);
    if (now == wanted.end())
      add(name, value, "not set");
    else if (now->second != value)
      add(name, value, now->second);
  }
  for (const auto& [name, value] : wanted)
    if (trained.count(name) == 0) add(name, "not set", value);
  return out;
}

// Written whole beside the model, then renamed into place; a failure only warns.
void write_parameters_record(const fs::path& model,
                             const std::map<std::string, ParameterValue>& values,
                             std::ostream& log) {
  const fs::path record = parameters_record(model);
  // Named by the process: two runs caching the same model at once write files of their own.
  const fs::path partial = record.string() + "." + std::to_string(::getpid()) + ".partial";
  {
    std::ofstream out(partial, std::ios::trunc);
    out << "# The parameters " << model.filename().string()
        << " was trained with (strata trains it again when they change).\n";
    out << kChecksumKey << ": " << model_checksum(model) << "\n";
    for (const auto& [name, value] : as_text(values)) out << name << ": " << value << "\n";
    out.flush();
    if (!out) {
      log << "strata: warning: could not write " << record.string()
          << "; a change of the grounder's parameters will not retrain this model\n";
      std::error_code ignored;
      fs::remove(partial, ignored);
      return;
    }
  }
  std::error_code renamed;
  fs::rename(partial, record, renamed);
  if (renamed) {
    log << "strata: warning: could not write " << record.string() << " (" << renamed.message()
        << ")\n";
    fs::remove(partial, renamed);
  }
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
  bool cache = !model.empty();
  bool outdated_format = false;
  const bool cached = !model.empty() && fs::exists(model);
  std::string differences;
  if (cached && request.parameters) {
    const auto trained_with = recorded_parameters(model);
    if (trained_with)
      differences = parameter_differences(*trained_with, as_text(*request.parameters));
  }
  if (!differences.empty()) {
    if (!request.train_missing_model) {
      throw std::runtime_error("grounder '" + request.instance_id + "': model file " +
                               model.string() + " was trained with other parameters: " +
                               differences + " (train it again, or set them back)");
    }
    const fs::path kept = model.string() + ".previous";
    std::error_code moved;
    fs::rename(model, kept, moved);
    if (moved) {
      // A read-only folder: the model is trained for this run and the cache left as it is.
      log << "strata: " << model.string() << " was trained with other parameters: " << differences
          << ": training one in memory (it cannot be set aside: " << moved.message() << ")\n";
      cache = false;
    } else {
      log << "strata: " << model.string() << " was trained with other parameters: " << differences
          << ": retraining it (the old file is now " << kept.string() << ")\n";
    }
  } else if (cached) {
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
      outdated_format = true;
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
  // After a message saying why the model is trained again, "no model file" would mislead.
  if (differences.empty() && !outdated_format)
    log << "strata: no model file for grounder '" << request.instance_id << "'; ";
  else
    log << "strata: grounder '" << request.instance_id << "': ";
  log << "training " << request.plugin << " on " << corpus.size() << " commands from "
      << corpus_dir.string() << "\n";
  TrainingData data;
  data.examples = corpus.all_examples();
  data.inventory = corpus.inventory();
  TrainOptions train_options;
  train_options.progress = request.training_progress;
  grounder.train(data, train_options);
  if (!cache) return;
  try {
    grounder.save(model);
    log << "strata: cached the model in " << model.string() << "\n";
    if (request.parameters) write_parameters_record(model, *request.parameters, log);
  } catch (const std::exception& error) {
    // The model is trained and in memory; only the cache is lost.
    log << "strata: warning: could not cache the model (" << error.what()
        << "); going on with the model in memory\n";
  }
}

}  // namespace strata
