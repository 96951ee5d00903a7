// The paper's corpus format: line-aligned .en / .ml files per level, .commands inventories.
#include "strata/evaluation/corpus.hpp"

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "strata/goal.hpp"
#include "strata/input_file.hpp"

namespace strata {

namespace fs = std::filesystem;

namespace {

const char* const kPaperRooms[][2] = {
    {"room0", "roomIsRed"}, {"room1", "roomIsGreen"}, {"room2", "roomIsBlue"}};

std::string map_tokens(const std::string& label, bool to_lifted) {
  std::istringstream in(label);
  std::string token;
  std::string out;
  while (in >> token) {
    for (const auto& pair : kPaperRooms) {
      if (token == pair[to_lifted ? 0 : 1]) {
        token = pair[to_lifted ? 1 : 0];
        break;
      }
    }
    if (!out.empty()) out += ' ';
    out += token;
  }
  return out;
}

std::string read_corpus_file(const fs::path& file) {
  try {
    return read_bounded_file(file, kMaxCorpusFileBytes, "corpus file");
  } catch (const InputFileError& error) {
    throw CorpusError(error.what());
  }
}

std::vector<std::string> read_lines(const fs::path& file) {
  std::istringstream in(read_corpus_file(file));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  // A final empty line is just the last newline.
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

std::string normalise_label(const std::string& label) {
  return map_tokens(label, true);
}

}  // namespace

std::string lift_paper_label(const std::string& grounded_label) {
  return map_tokens(grounded_label, true);
}
std::string ground_paper_label(const std::string& lifted_label) {
  return map_tokens(lifted_label, false);
}

LabelInventory Corpus::inventory() const {
  LabelInventory inventory;
  for (int level = 0; level < kNumLevels; ++level) {
    for (const std::string& command : levels[level].commands) {
      inventory.classes.emplace_back(static_cast<Level>(level), command);
    }
  }
  return inventory;
}

std::vector<TrainingExample> Corpus::all_examples() const {
  std::vector<TrainingExample> all;
  for (const CorpusLevel& level : levels)
    all.insert(all.end(), level.examples.begin(), level.examples.end());
  return all;
}

std::size_t Corpus::size() const {
  std::size_t total = 0;
  for (const CorpusLevel& level : levels) total += level.examples.size();
  return total;
}

Corpus read_corpus(const fs::path& directory) {
  Corpus corpus;
  corpus.directory = directory;
  if (!fs::is_directory(directory))
    throw CorpusError("corpus directory " + directory.string() + " does not exist");
  bool any = false;
  for (int index = 0; index < kNumLevels; ++index) {
    const Level level = static_cast<Level>(index);
    const std::string stem = to_string(level);
    const fs::path en = directory / (stem + ".en");
    const fs::path ml = directory / (stem + ".ml");
    const fs::path commands = directory / (stem + ".commands");
    if (!fs::exists(en) && !fs::exists(ml)) continue;
    if (!fs::exists(en) || !fs::exists(ml)) {
      throw CorpusError("corpus " + directory.string() + ": " + stem + ".en and " + stem +
                        ".ml must both exist (found only one)");
    }
    any = true;
    const std::vector<std::string> texts = read_lines(en);
    const std::vector<std::string> labels = read_lines(ml);
    if (texts.size() != labels.size()) {
      throw CorpusError(en.string() + " has " + std::to_string(texts.size()) + " lines but " +
                        ml.string() + " has " + std::to_string(labels.size()) +
                        "; they must be line-aligned");
    }
    CorpusLevel& data = corpus.levels[index];
    for (std::size_t line = 0; line < labels.size(); ++line) {
      const std::string label = normalise_label(labels[line]);
      try {
        (void)parse_goal_label(level, label);
      } catch (const GoalSyntaxError& error) {
        throw CorpusError(ml.string() + ":" + std::to_string(line + 1) + ": bad label '" +
                          labels[line] + "': " + error.what());
      }
      data.examples.push_back(TrainingExample{texts[line], level, label});
    }
    if (fs::exists(commands)) {
      const std::vector<std::string> inventory = read_lines(commands);
      for (std::size_t line = 0; line < inventory.size(); ++line) {
        if (inventory[line].empty()) continue;
        const std::string label = normalise_label(inventory[line]);
        try {
          (void)parse_goal_label(level, label);
        } catch (const GoalSyntaxError& error) {
          throw CorpusError(commands.string() + ":" + std::to_string(line + 1) + ": bad label '" +
                            inventory[line] + "': " + error.what());
        }
        data.commands.push_back(label);
      }
    } else {
      // No inventory: the distinct labels in order of first use.
      for (const TrainingExample& example : data.examples) {
        bool seen = false;
        for (const std::string& command : data.commands) seen = seen || command == example.label;
        if (!seen) data.commands.push_back(example.label);
      }
    }
    for (std::size_t line = 0; line < data.examples.size(); ++line) {
      bool listed = false;
      for (const std::string& command : data.commands)
        listed = listed || command == data.examples[line].label;
      if (!listed) {
        throw CorpusError(ml.string() + ":" + std::to_string(line + 1) + ": label '" +
                          data.examples[line].label + "' is not in " + commands.string());
      }
    }
  }
  if (!any)
    throw CorpusError("corpus directory " + directory.string() + " has no L0/L1/L2 .en/.ml files");
  return corpus;
}

std::optional<CvOrder> read_cv_order(const fs::path& directory) {
  const fs::path file = directory / "cv_order.json";
  if (!fs::exists(file)) return std::nullopt;
  const std::string text = read_corpus_file(file);
  CvOrder order;
  try {
    const nlohmann::json json = nlohmann::json::parse(text);
    for (int level = 0; level < kNumLevels; ++level) {
      const std::string key = "L" + std::to_string(level);
      for (const auto& value : json.at("fig5_cross_val").at(key))
        order.fig5[level].push_back(value.get<std::size_t>());
      if (json.contains("fig4_ibm2_mix")) {
        for (const auto& value : json.at("fig4_ibm2_mix").at(key)) {
          order.fig4_ibm2[level].push_back(value.get<std::size_t>());
        }
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw CorpusError(file.string() + ": malformed: " + error.what());
  }
  return order;
}

fs::path locate_paper_corpus(const fs::path& explicit_dir) {
  if (!explicit_dir.empty()) return explicit_dir;
  if (const char* env = std::getenv("STRATA_CORPUS"); env != nullptr && *env != '\0') return env;
  const fs::path candidates[] = {fs::path("../shared/data/glamdp"),
                                 fs::path(STRATA_SOURCE_DIR_DEFINE) / "../shared/data/glamdp"};
  for (const fs::path& candidate : candidates) {
    if (fs::exists(candidate / "L0.en")) return fs::weakly_canonical(candidate);
  }
  return {};
}

}  // namespace strata
