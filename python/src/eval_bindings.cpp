// strata.eval(): the grounder evaluations of `strata eval`, returning its --json object.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "strata/evaluation/corpus.hpp"
#include "strata/runtime/grounder_factory.hpp"
#include "strata/runtime/grounder_models.hpp"
#include "strata/runtime/report_json.hpp"

namespace strata::python {

namespace py = pybind11;
using namespace pybind11::literals;
namespace fs = std::filesystem;

namespace {

/// `params` values (str, bool, int, float) read as the plugin's schema declares them.
std::map<std::string, ParameterValue> parameters_from(const PluginInfo& info,
                                                      const py::dict& params) {
  std::map<std::string, ParameterValue> parameters;
  for (const auto& [key_object, value] : params) {
    const std::string key = py::str(key_object).cast<std::string>();
    const ParameterSpec* spec = nullptr;
    std::string known;
    for (const ParameterSpec& candidate : info.schema) {
      if (candidate.name == key) spec = &candidate;
      known += (known.empty() ? "" : ", ") + candidate.name;
    }
    if (spec == nullptr)
      throw ParameterError("params: grounder '" + info.name + "' has no parameter '" + key +
                           "' (it has: " + known + ")");
    const std::string text = py::isinstance<py::bool_>(value)
                                 ? std::string(value.cast<bool>() ? "true" : "false")
                                 : py::str(value).cast<std::string>();
    parameters[key] = ParameterValues::parse_text(*spec, text);
  }
  return parameters;
}

fs::path corpus_from(const std::string& given) {
  if (!given.empty()) return given;
  const fs::path paper = locate_paper_corpus();
  if (!paper.empty() && fs::is_directory(paper)) return paper;
  const fs::path project = project_corpus_dir();
  if (project.empty()) throw CorpusError("no corpus found: pass corpus= (or set STRATA_CORPUS)");
  return project;
}

py::object evaluate(const std::string& grounder, const std::string& corpus,
                    const std::string& protocol, int trials, int folds, std::uint64_t seed,
                    int threads, const py::dict& params) {
  if (protocol != "paper" && protocol != "cross-level" && protocol != "unseen-goal" &&
      protocol != "recoloured")
    throw py::value_error("protocol must be paper, cross-level, unseen-goal or recoloured, got '" +
                          protocol + "'");
  if (trials < 1 || trials > 100) throw py::value_error("trials must be in 1..100");
  if (folds < 1 || folds > 10) throw py::value_error("folds must be in 1..10");
  const bool paper_folds = protocol == "paper" || protocol == "recoloured";
  std::vector<fs::path> search_path = PluginLoader::default_search_path();
  if (const fs::path dir = module_plugin_dir(); !dir.empty())
    search_path.insert(search_path.begin(), dir);
  PluginLoader loader(search_path);
  const PluginInfo info = loader.find(PluginKind::kGrounder, grounder);
  std::map<std::string, ParameterValue> parameters =
      protocol_parameters(info, paper_folds || protocol == "unseen-goal" ? "paper" : protocol);
  for (const auto& [key, value] : parameters_from(info, params)) parameters[key] = value;
  EvaluationOptions options;
  options.trials = trials;
  options.folds = folds;
  options.seed = seed;
  options.threads = threads;
  options.recoloured = protocol == "recoloured";
  options.cross_level_arrangement =
      grounder == "single_rnn" ? CrossLevelArrangement::kSingleRnn : CrossLevelArrangement::kIbm2;
  nlohmann::json json;
  {
    const py::gil_scoped_release release;
    const fs::path corpus_dir = corpus_from(corpus);
    const Corpus read = read_corpus(corpus_dir);
    std::optional<CvOrder> order = read_cv_order(corpus_dir);
    std::string folds_from = "cv_order.json";
    if (!order) {
      order = make_shuffled_cv_order(read, options.seed);
      folds_from = "seeded shuffle (seed " + std::to_string(options.seed) + ")";
    }
    const GrounderFactory factory = make_grounder_factory(&loader, grounder, parameters);
    const EvaluationResult result =
        paper_folds ? evaluate_paper_protocol(read, *order, grounder, factory, options)
        : protocol == "unseen-goal"
            ? evaluate_unseen_goal(read, grounder, factory, options)
            : evaluate_cross_level(read, *order, grounder, factory, options);
    json = evaluation_json(result, parameters, corpus_dir, folds_from);
  }
  return to_python(json);
}

}  // namespace

void bind_eval(py::module_& module) {
  module.def("eval", &evaluate, "grounder"_a, py::kw_only(), "corpus"_a = "",
             "protocol"_a = "paper", "trials"_a = 3, "folds"_a = 10, "seed"_a = 1, "threads"_a = 0,
             "params"_a = py::dict(),
             "Evaluates a grounder plugin as `strata eval --json` does (accuracies in percent). "
             "corpus: default the paper's, else the project's; params: the plugin's parameters, "
             "e.g. {'module': 'bow_grounder', 'class': 'BagOfWordsGrounder', 'path': '...'}.");
}

}  // namespace strata::python
