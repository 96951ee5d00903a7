// The paper's grounder evaluations: 10-fold CV with the exact folds (Fig. 5) and the
// train-on-level-X / evaluate-on-level-Y matrices (Fig. 4). Spec grounders-and-data.md §2.
#include "strata/evaluation/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>

#include "strata/parallel_for.hpp"

namespace strata {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Every level's order must be a permutation of that level's rows, or the folds mean nothing.
void check_order_matches(const Corpus& corpus,
                         const std::array<std::vector<std::size_t>, kNumLevels>& order,
                         const std::string& what) {
  for (int level = 0; level < kNumLevels; ++level) {
    const std::size_t rows = corpus.levels[level].examples.size();
    const std::string name = to_string(static_cast<Level>(level));
    if (order[level].size() != rows) {
      throw CorpusError(what + " " + name + " has " + std::to_string(order[level].size()) +
                        " entries but the corpus " + corpus.directory.string() + " has " +
                        std::to_string(rows) + " " + name + " rows");
    }
    std::vector<char> seen(rows, 0);
    for (const std::size_t row : order[level]) {
      if (row >= rows || seen[row] != 0) {
        throw CorpusError(what + " " + name + ": entry " + std::to_string(row) +
                          (row >= rows ? " is out of range" : " is repeated") + " (the level has " +
                          std::to_string(rows) + " rows)");
      }
      seen[row] = 1;
    }
  }
}

struct ValidationItem {
  const TrainingExample* example = nullptr;
  std::size_t row = 0;
  std::string gold_label;  ///< what counts as right (mapped, for cross-level)
};

// Grounds every item with top-1 and scores it (§2.5); `compare_level` is off for cross-level.
// A refusal counts as a miss: the command was not executed. A reading that is a sequence of
// goals is scored by the goal it ends in: the corpus labels a multi-step command ("go to the red
// room then push the chair into the blue room") with the goal its last step reaches.
void score_items(const Grounder& grounder, const GroundingWorld& world,
                 const std::vector<ValidationItem>& items, bool compare_level, bool keep,
                 FoldResult* fold) {
  const auto start = Clock::now();
  int level_hits = 0;
  int reward_hits = 0;
  for (const ValidationItem& item : items) {
    const GroundingResult result = grounder.ground(item.example->text, world, 1);
    const std::vector<GroundingHypothesis>& best = result.hypotheses;
    const GroundedGoal last =
        best.empty() ? GroundedGoal{} : goals_of(best.front()).back();
    const bool level_ok = !result.refused() && !best.empty() &&
                          (!compare_level || last.level == item.example->level);
    const bool reward_ok = level_ok && last.label == item.gold_label;
    level_hits += level_ok ? 1 : 0;
    reward_hits += reward_ok ? 1 : 0;
    fold->outcomes.push_back(
        ItemOutcome{result.refused() || best.empty() ? 0.0 : best.front().probability,
                    result.refused(), reward_ok});
    if (keep) {
      ItemPrediction prediction;
      prediction.gold_level = item.example->level;
      prediction.row = item.row;
      prediction.text = item.example->text;
      prediction.gold_label = item.gold_label;
      if (!best.empty()) {
        prediction.predicted_level = last.level;
        prediction.predicted_label = last.label;
        prediction.probability = best.front().probability;
      }
      prediction.refused = result.refused();
      prediction.level_correct = level_ok;
      prediction.reward_correct = reward_ok;
      fold->predictions.push_back(std::move(prediction));
    }
  }
  fold->items = static_cast<int>(items.size());
  fold->level_accuracy = items.empty() ? 0.0 : static_cast<double>(level_hits) / items.size();
  fold->reward_accuracy = items.empty() ? 0.0 : static_cast<double>(reward_hits) / items.size();
  fold->ground_s = seconds_since(start);
}

// One run of a protocol: a fresh grounder trained on `data` (seeded by the trial, one thread:
// the runs are the parallel unit), then scored on `items`.
void train_and_score(const GrounderFactory& make_grounder, const TrainingData& data,
                     const GroundingWorld& world, const std::vector<ValidationItem>& items,
                     const EvaluationOptions& options, const int trial, const bool compare_level,
                     FoldResult* fold) {
  PluginPtr<Grounder> grounder = make_grounder();
  if (!grounder) throw std::runtime_error("evaluation: the grounder factory returned nothing");
  TrainOptions train_options;
  train_options.seed = options.seed + static_cast<std::uint64_t>(trial);
  train_options.threads = 1;
  const auto train_start = Clock::now();
  grounder->train(data, train_options);
  fold->train_s = seconds_since(train_start);
  score_items(*grounder, world, items, compare_level, options.keep_predictions, fold);
}

void summarise_trials(EvaluationResult* result) {
  double level_sum = 0.0;
  double reward_sum = 0.0;
  for (TrialResult& trial : result->trials) {
    double trial_level = 0.0;
    double trial_reward = 0.0;
    for (const FoldResult& fold : trial.folds) {
      trial_level += fold.level_accuracy;
      trial_reward += fold.reward_accuracy;
    }
    const double folds = std::max<std::size_t>(1, trial.folds.size());
    trial.level_accuracy = trial_level / folds;
    trial.reward_accuracy = trial_reward / folds;
    level_sum += trial.level_accuracy;
    reward_sum += trial.reward_accuracy;
  }
  const double trials = std::max<std::size_t>(1, result->trials.size());
  result->level_accuracy = level_sum / trials;
  result->reward_accuracy = reward_sum / trials;
  std::vector<ItemOutcome> outcomes;
  for (const TrialResult& trial : result->trials) {
    for (const FoldResult& fold : trial.folds)
      outcomes.insert(outcomes.end(), fold.outcomes.begin(), fold.outcomes.end());
  }
  result->calibration = calibration_of(outcomes);
}

// Progress reporting from worker threads, serialised.
class ProgressCounter {
 public:
  ProgressCounter(const std::function<void(std::int64_t, std::int64_t)>& report, std::int64_t total)
      : report_(report), total_(total) {
    if (report_) report_(0, total_);
  }
  void step() {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (report_) report_(done_, total_);
  }

 private:
  const std::function<void(std::int64_t, std::int64_t)>& report_;
  std::int64_t total_;
  std::int64_t done_ = 0;
  std::mutex mutex_;
};

void check_options(const EvaluationOptions& options) {
  if (options.trials < 1)
    throw std::invalid_argument("evaluation: trials must be >= 1, got " +
                                std::to_string(options.trials));
  if (options.folds < 1 || options.folds > 10) {
    throw std::invalid_argument("evaluation: folds must be in 1..10, got " +
                                std::to_string(options.folds));
  }
}

// --- cross-level helpers -------------------------------------------------------------------

bool is_step_label(const std::string& label) {
  return label.rfind("go", 0) == 0;
}

// The label with its predicates rewritten for `target` (agentInRoom <-> agentInRegion, ...);
// empty when it has no equivalent there (single steps, doors outside L1).
std::string map_label_to_level(const std::string& label, Level target) {
  if (is_step_label(label)) return target == Level::kL0 ? label : std::string();
  std::istringstream in(label);
  std::string token;
  std::string out;
  while (in >> token) {
    if (token.rfind("door", 0) == 0 && target != Level::kL1) return {};
    if (target == Level::kL0) {
      if (token == "agentInRegion") token = "agentInRoom";
      if (token == "blockInRegion") token = "blockInRoom";
    } else {
      if (token == "agentInRoom") token = "agentInRegion";
      if (token == "blockInRoom") token = "blockInRegion";
    }
    if (!out.empty()) out += ' ';
    out += token;
  }
  return out;
}

// The Single-RNN arrangement of Fig. 4 (spec §2.9): same level, a shuffled 90 / 10 split;
// across levels, all of X in file order and the last 10 % of Y. The test rows are shuffled and
// the last one skipped, as the paper's evaluation loop did.
void single_rnn_split(const std::vector<TrainingExample>& train_level_examples,
                      const std::vector<std::size_t>& train_level_rows,
                      const std::vector<std::size_t>& eval_level_rows, bool same_level,
                      std::mt19937_64* generator, std::vector<TrainingExample>* training,
                      std::vector<std::size_t>* eval_rows) {
  std::vector<std::size_t> train_rows;
  if (same_level) {
    std::vector<std::size_t> shuffled = train_level_rows;
    std::shuffle(shuffled.begin(), shuffled.end(), *generator);
    const std::size_t cut = shuffled.size() * 9 / 10;
    train_rows.assign(shuffled.begin(), shuffled.begin() + static_cast<std::ptrdiff_t>(cut));
    eval_rows->assign(shuffled.begin() + static_cast<std::ptrdiff_t>(cut), shuffled.end());
  } else {
    train_rows = train_level_rows;
    const std::size_t test_size = eval_level_rows.size() / 10;
    eval_rows->assign(eval_level_rows.end() - static_cast<std::ptrdiff_t>(test_size),
                      eval_level_rows.end());
  }
  for (const std::size_t row : train_rows) training->push_back(train_level_examples[row]);
  std::shuffle(eval_rows->begin(), eval_rows->end(), *generator);
  if (!eval_rows->empty()) eval_rows->pop_back();
}

// Per level: the rows in `level_order` usable across levels (single steps and doors dropped: no
// equivalent elsewhere), and the level's candidate inventory without single steps (L0 condensed
// to 15). A level with fewer than 10 usable rows is a CorpusError.
void cross_level_rows(const Corpus& corpus,
                      const std::array<std::vector<std::size_t>, kNumLevels>& level_order,
                      std::array<std::vector<std::size_t>, kNumLevels>* rows_in_order,
                      std::array<LabelInventory, kNumLevels>* inventories) {
  for (int level = 0; level < kNumLevels; ++level) {
    const CorpusLevel& data = corpus.levels[level];
    for (const std::size_t row : level_order[level]) {
      const std::string& label = data.examples[row].label;
      bool everywhere = true;
      for (int target = 0; target < kNumLevels; ++target) {
        everywhere = everywhere && !map_label_to_level(label, static_cast<Level>(target)).empty();
      }
      if (everywhere && !is_step_label(label)) (*rows_in_order)[level].push_back(row);
    }
    for (const std::string& command : data.commands) {
      if (!is_step_label(command))
        (*inventories)[level].classes.emplace_back(static_cast<Level>(level), command);
    }
    if ((*rows_in_order)[level].size() < 10) {
      throw CorpusError(
          "corpus " + corpus.directory.string() + ": level " +
          to_string(static_cast<Level>(level)) + " has " +
          std::to_string((*rows_in_order)[level].size()) +
          " rows usable across levels; the cross-level protocol needs at least 10 per level");
    }
  }
}

// Colour words of the corpus, each with a colour no corpus command uses (checked by a test).
const std::map<std::string, std::string>& recolouring() {
  static const std::map<std::string, std::string> colours = {
      {"red", "magenta"},   {"pink", "lilac"},  {"green", "teal"},   {"blue", "turquoise"},
      {"purple", "indigo"}, {"yellow", "gold"}, {"orange", "amber"}, {"white", "ivory"},
      {"violet", "mauve"},  {"peach", "coral"}, {"black", "navy"}};
  return colours;
}

std::string capitalised(std::string word) {
  if (!word.empty()) word[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(word[0])));
  return word;
}

std::string lowered(std::string word) {
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word;
}

// The command with every colour word replaced, and its label's rooms renamed alike.
TrainingExample recoloured_example(const TrainingExample& example) {
  TrainingExample out = example;
  std::istringstream words(example.text);
  std::string word;
  out.text.clear();
  while (words >> word) out.text += (out.text.empty() ? "" : " ") + recoloured_word(word);
  std::istringstream tokens(example.label);
  out.label.clear();
  while (tokens >> word) {
    if (word.rfind("roomIs", 0) == 0) {
      word = "roomIs" + capitalised(recoloured_word(lowered(word.substr(6))));
    }
    out.label += (out.label.empty() ? "" : " ") + word;
  }
  return out;
}

}  // namespace

std::string recoloured_word(const std::string& word) {
  const auto found = recolouring().find(lowered(word));
  return found == recolouring().end() ? word : found->second;
}

GroundingWorld recoloured_world(const GroundingWorld& world) {
  GroundingWorld out = world;
  out.map.name = world.map.name + "_recoloured";
  for (RoomSpec& room : out.map.rooms) {
    room.colour = recoloured_word(room.colour);
    for (std::string& other : room.also_called) other = recoloured_word(other);
  }
  for (BlockSpec& block : out.map.blocks) block.colour = recoloured_word(block.colour);
  return out;
}

Calibration calibration_of(const std::vector<ItemOutcome>& outcomes) {
  Calibration calibration;
  if (outcomes.empty()) return calibration;
  const double n = static_cast<double>(outcomes.size());
  constexpr int kBins = 10;
  std::array<double, kBins> confidence{}, correct{}, count{};
  for (const ItemOutcome& outcome : outcomes) {
    if (outcome.refused) {
      calibration.refused_by_grounder += 1.0 / n;
      continue;
    }
    const int bin = std::min(kBins - 1, static_cast<int>(outcome.probability * kBins));
    confidence[bin] += outcome.probability;
    correct[bin] += outcome.reward_correct ? 1.0 : 0.0;
    count[bin] += 1.0;
  }
  for (int bin = 0; bin < kBins; ++bin)
    calibration.expected_calibration_error += std::abs(correct[bin] - confidence[bin]) / n;
  for (int step = 0; step < 100; ++step) {
    CalibrationPoint point;
    point.threshold = step / 100.0;
    double accepted = 0.0;
    double accepted_correct = 0.0;
    for (const ItemOutcome& outcome : outcomes) {
      const bool below = !outcome.refused && outcome.probability < point.threshold;
      if (outcome.refused || below) {
        point.refused += 1.0 / n;
        if (below && outcome.reward_correct) point.correct_refused += 1.0 / n;
      } else {
        accepted += 1.0;
        accepted_correct += outcome.reward_correct ? 1.0 : 0.0;
      }
    }
    point.accepted_accuracy = accepted > 0.0 ? accepted_correct / accepted : 0.0;
    if (point.refused <= kMaxDefaultRefusals)
      calibration.suggested_min_confidence = point.threshold;
    calibration.curve.push_back(point);
  }
  return calibration;
}

std::string to_string(CrossLevelArrangement arrangement) {
  return arrangement == CrossLevelArrangement::kSingleRnn ? "single-rnn" : "ibm2";
}

CvOrder make_shuffled_cv_order(const Corpus& corpus, std::uint64_t seed) {
  CvOrder order;
  std::mt19937_64 generator(seed);
  for (int level = 0; level < kNumLevels; ++level) {
    std::vector<std::size_t> rows(corpus.levels[level].examples.size());
    std::iota(rows.begin(), rows.end(), 0);
    std::shuffle(rows.begin(), rows.end(), generator);
    order.fig5[level] = rows;
  }
  return order;
}

EvaluationResult evaluate_paper_protocol(const Corpus& corpus, const CvOrder& order,
                                         const std::string& grounder_name,
                                         const GrounderFactory& make_grounder,
                                         const EvaluationOptions& options) {
  check_options(options);
  check_order_matches(corpus, order.fig5, "cv_order fig5_cross_val");
  constexpr int kFolds = 10;  // the fold size is always n / 10, even when fewer folds are run
  std::array<std::size_t, kNumLevels> fold_size{};
  std::size_t validated = 0;
  for (int level = 0; level < kNumLevels; ++level) {
    fold_size[level] = corpus.levels[level].examples.size() / kFolds;
    validated += fold_size[level];
  }
  if (validated == 0) {
    throw CorpusError("corpus " + corpus.directory.string() +
                      " is too small for 10-fold cross-validation (" +
                      std::to_string(corpus.size()) + " rows; each level needs at least 10)");
  }
  const LabelInventory inventory = corpus.inventory();
  const auto start = Clock::now();
  EvaluationResult result;
  result.grounder = grounder_name;
  result.protocol = options.recoloured ? "recoloured" : "paper";
  const GroundingWorld evaluation_world =
      options.recoloured ? recoloured_world(options.world) : options.world;
  result.trials.resize(options.trials);
  for (int trial = 0; trial < options.trials; ++trial) {
    result.trials[trial].trial = trial;
    result.trials[trial].folds.resize(options.folds);
  }
  ProgressCounter progress(options.progress,
                           static_cast<std::int64_t>(options.trials) * options.folds);
  parallel_for(options.trials * options.folds, options.threads, [&](int job) {
    const int trial = job / options.folds;
    const int fold_index = job % options.folds;
    TrainingData data;
    data.inventory = inventory;
    data.world = options.world;
    std::vector<ValidationItem> items;
    std::deque<TrainingExample> recoloured_examples;  // stable addresses for the items
    std::vector<std::size_t> recoloured_rows;
    for (int level = 0; level < kNumLevels; ++level) {
      const std::vector<TrainingExample>& rows = corpus.levels[level].examples;
      const std::size_t begin = fold_index * fold_size[level];
      const std::size_t end = begin + fold_size[level];
      for (std::size_t position = 0; position < order.fig5[level].size(); ++position) {
        const std::size_t row = order.fig5[level][position];
        if (position >= begin && position < end) {
          if (options.recoloured) {
            recoloured_examples.push_back(recoloured_example(rows[row]));
          } else {
            items.push_back(ValidationItem{&rows[row], row, rows[row].label});
          }
          recoloured_rows.push_back(row);
        } else {
          data.examples.push_back(rows[row]);
        }
      }
    }
    if (options.recoloured) {
      for (std::size_t i = 0; i < recoloured_examples.size(); ++i) {
        items.push_back(ValidationItem{&recoloured_examples[i], recoloured_rows[i],
                                       recoloured_examples[i].label});
      }
    }
    FoldResult& fold = result.trials[trial].folds[fold_index];
    fold.fold = fold_index;
    train_and_score(make_grounder, data, options.recoloured ? evaluation_world : options.world,
                    items, options, trial, true, &fold);
    progress.step();
  });
  summarise_trials(&result);
  result.wall_s = seconds_since(start);
  return result;
}

EvaluationResult evaluate_cross_level(const Corpus& corpus, const CvOrder& order,
                                      const std::string& grounder_name,
                                      const GrounderFactory& make_grounder,
                                      const EvaluationOptions& options) {
  check_options(options);
  const bool single_rnn = options.cross_level_arrangement == CrossLevelArrangement::kSingleRnn;
  // Fig. 4 order where it fits the corpus; it lists condensed L0 rows only, so check it loosely.
  bool use_fig4 = true;
  for (int level = 0; level < kNumLevels; ++level) {
    const std::size_t rows = corpus.levels[level].examples.size();
    use_fig4 = use_fig4 && !order.fig4_ibm2[level].empty() && order.fig4_ibm2[level].size() <= rows;
    for (const std::size_t row : order.fig4_ibm2[level]) use_fig4 = use_fig4 && row < rows;
  }
  if (!use_fig4 && !single_rnn) check_order_matches(corpus, order.fig5, "cv_order fig5_cross_val");
  std::array<std::vector<std::size_t>, kNumLevels> file_order;
  for (int level = 0; level < kNumLevels; ++level) {
    file_order[level].resize(corpus.levels[level].examples.size());
    std::iota(file_order[level].begin(), file_order[level].end(), 0);
  }
  const auto& level_order = single_rnn ? file_order : use_fig4 ? order.fig4_ibm2 : order.fig5;

  std::array<std::vector<std::size_t>, kNumLevels> rows_in_order;
  std::array<LabelInventory, kNumLevels> inventories;
  cross_level_rows(corpus, level_order, &rows_in_order, &inventories);

  const auto start = Clock::now();
  EvaluationResult result;
  result.grounder = grounder_name;
  result.protocol = "cross-level";
  result.arrangement = to_string(options.cross_level_arrangement);
  result.trials.resize(options.trials);
  constexpr int kCells = kNumLevels * kNumLevels;
  for (int trial = 0; trial < options.trials; ++trial) {
    result.trials[trial].trial = trial;
    result.trials[trial].folds.resize(kCells);
  }
  ProgressCounter progress(options.progress, static_cast<std::int64_t>(options.trials) * kCells);
  parallel_for(options.trials * kCells, options.threads, [&](int job) {
    const int trial = job / kCells;
    const int train_level = (job % kCells) / kNumLevels;
    const int eval_level = job % kNumLevels;
    TrainingData data;
    data.inventory = inventories[train_level];
    std::vector<std::size_t> eval_rows;
    // The paper reshuffled before every run; runs differ by training order (online EM).
    std::mt19937_64 generator(options.seed + static_cast<std::uint64_t>(trial) * 7919U +
                              static_cast<std::uint64_t>(job % kCells));
    if (single_rnn) {
      single_rnn_split(corpus.levels[train_level].examples, rows_in_order[train_level],
                       rows_in_order[eval_level], train_level == eval_level, &generator,
                       &data.examples, &eval_rows);
    } else {
      const std::vector<std::size_t>& train_rows_all = rows_in_order[train_level];
      const std::size_t train_count =
          train_level == eval_level ? train_rows_all.size() * 9 / 10 : train_rows_all.size();
      for (std::size_t position = 0; position < train_count; ++position) {
        data.examples.push_back(corpus.levels[train_level].examples[train_rows_all[position]]);
      }
      std::shuffle(data.examples.begin(), data.examples.end(), generator);
      const std::vector<std::size_t>& all_eval_rows = rows_in_order[eval_level];
      const std::size_t eval_begin = train_level == eval_level ? train_count : 0;
      eval_rows.assign(all_eval_rows.begin() + static_cast<std::ptrdiff_t>(eval_begin),
                       all_eval_rows.end());
    }
    std::vector<ValidationItem> items;
    for (const std::size_t row : eval_rows) {
      const TrainingExample& example = corpus.levels[eval_level].examples[row];
      items.push_back(ValidationItem{
          &example, row, map_label_to_level(example.label, static_cast<Level>(train_level))});
    }
    FoldResult& fold = result.trials[trial].folds[job % kCells];
    fold.fold = job % kCells;
    fold.train_level = train_level;
    fold.eval_level = eval_level;
    train_and_score(make_grounder, data, options.world, items, options, trial, false, &fold);
    progress.step();
  });
  summarise_trials(&result);
  result.level_accuracy = 0.0;  // one level per run: not meaningful here
  result.cross_level.assign(kNumLevels, std::vector<double>(kNumLevels, 0.0));
  for (TrialResult& trial : result.trials) {
    trial.level_accuracy = 0.0;
    for (const FoldResult& fold : trial.folds) {
      result.cross_level[fold.train_level][fold.eval_level] +=
          fold.reward_accuracy / options.trials;
    }
  }
  result.wall_s = seconds_since(start);
  return result;
}

}  // namespace strata

namespace strata {

namespace {

// A goal's task across levels: its predicates in region form (agentInRoom -> agentInRegion).
std::string task_of(const std::string& label) {
  std::istringstream in(label);
  std::string token;
  std::string out;
  while (in >> token) {
    if (token == "agentInRoom") token = "agentInRegion";
    if (token == "blockInRoom") token = "blockInRegion";
    out += (out.empty() ? "" : " ") + token;
  }
  return out;
}

}  // namespace

EvaluationResult evaluate_unseen_goal(const Corpus& corpus, const std::string& grounder_name,
                                      const GrounderFactory& make_grounder,
                                      const EvaluationOptions& options) {
  check_options(options);
  std::vector<std::string> tasks;
  for (int level = 0; level < kNumLevels; ++level) {
    for (const TrainingExample& example : corpus.levels[level].examples) {
      const std::string task = task_of(example.label);
      if (is_step_label(task) || std::find(tasks.begin(), tasks.end(), task) != tasks.end())
        continue;
      tasks.push_back(task);
    }
  }
  if (tasks.size() < 2) {
    throw CorpusError("corpus " + corpus.directory.string() +
                      " has fewer than two goals; the unseen-goal protocol needs at least two");
  }
  const LabelInventory inventory = corpus.inventory();
  const auto start = Clock::now();
  EvaluationResult result;
  result.grounder = grounder_name;
  result.protocol = "unseen-goal";
  result.trials.resize(options.trials);
  const int cells = static_cast<int>(tasks.size()) * kNumLevels;
  for (int trial = 0; trial < options.trials; ++trial) {
    result.trials[trial].trial = trial;
    result.trials[trial].folds.resize(cells);
  }
  const int jobs = options.trials * static_cast<int>(tasks.size());
  ProgressCounter progress(options.progress, jobs);
  parallel_for(jobs, options.threads, [&](int job) {
    const int trial = job / static_cast<int>(tasks.size());
    const int task = job % static_cast<int>(tasks.size());
    TrainingData data;
    data.inventory = inventory;
    data.world = options.world;
    std::array<std::vector<ValidationItem>, kNumLevels> items;
    for (int level = 0; level < kNumLevels; ++level) {
      const std::vector<TrainingExample>& rows = corpus.levels[level].examples;
      for (std::size_t row = 0; row < rows.size(); ++row) {
        if (task_of(rows[row].label) == tasks[task]) {
          items[level].push_back(ValidationItem{&rows[row], row, rows[row].label});
        } else {
          data.examples.push_back(rows[row]);
        }
      }
    }
    PluginPtr<Grounder> grounder = make_grounder();
    if (!grounder) throw std::runtime_error("evaluation: the grounder factory returned nothing");
    TrainOptions train_options;
    train_options.seed = options.seed + static_cast<std::uint64_t>(trial);
    train_options.threads = 1;
    const auto train_start = Clock::now();
    grounder->train(data, train_options);
    const double train_s = seconds_since(train_start);
    for (int level = 0; level < kNumLevels; ++level) {
      FoldResult& fold = result.trials[trial].folds[task * kNumLevels + level];
      fold.fold = task * kNumLevels + level;
      fold.eval_level = level;
      fold.train_s = train_s;
      if (items[level].empty()) continue;
      fold.goal = to_string(static_cast<Level>(level)) + " " + items[level].front().gold_label;
      score_items(*grounder, options.world, items[level], true, options.keep_predictions, &fold);
    }
    progress.step();
  });
  // Only the (goal, level) cells with commands count.
  for (TrialResult& trial : result.trials) {
    std::vector<FoldResult> kept;
    for (FoldResult& fold : trial.folds)
      if (fold.items > 0) kept.push_back(std::move(fold));
    trial.folds = std::move(kept);
  }
  summarise_trials(&result);
  result.unseen_goal_accuracy.assign(kNumLevels, 0.0);
  std::array<int, kNumLevels> goals{};
  for (const TrialResult& trial : result.trials) {
    for (const FoldResult& fold : trial.folds) {
      result.unseen_goal_accuracy[fold.eval_level] += fold.reward_accuracy;
      ++goals[fold.eval_level];
    }
  }
  for (int level = 0; level < kNumLevels; ++level)
    if (goals[level] > 0) result.unseen_goal_accuracy[level] /= goals[level];
  result.wall_s = seconds_since(start);
  return result;
}

}  // namespace strata
