// `strata heldout`: the held-out grounding set run end to end, per grounder (issue 10).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_command.hpp"
#include "strata/runtime/heldout.hpp"

namespace strata::cli {

namespace {

const char* const kHeldoutUsage =
    "usage: strata heldout [--heldout DIR] [--grounder ID[,ID...]] [--min-confidence P]\n"
    "                      [--corpus DIR] [--json] [--mistakes]\n"
    "\n"
    "Runs every command of the held-out set (default tests/data/heldout: commands.tsv and its\n"
    "worlds) end to end on the grid body of its world, from the world's start state, and prints\n"
    "per grounder: the % of commands whose run passes through their gold goals in order and ends\n"
    "satisfying the last (\"satisfied\"), the % of commands naming an absent room or object that\n"
    "were refused (\"absent refused\"), and how many executable commands were wrongly refused.\n"
    "--grounder: grounder IDs every world of the set declares (default: lifted,single_rnn).\n"
    "A missing model is trained (from --corpus, default the usual corpus) and cached.\n"
    "--mistakes lists every command the grounder got wrong.";

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : text + ",") {
    if (c != ',') {
      part += c;
    } else if (!part.empty()) {
      parts.push_back(part);
      part.clear();
    }
  }
  return parts;
}

int run_heldout(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--heldout", "--grounder", "--min-confidence", "--corpus"},
                            {"--json", "--mistakes"});
  if (!arguments.positionals().empty()) {
    throw UsageError{"unexpected argument '" + arguments.positionals()[0] + "'"};
  }
  HeldoutOptions options;
  options.dir = arguments.value("--heldout", default_heldout_dir().string());
  options.corpus = arguments.value("--corpus");
  if (arguments.has("--min-confidence")) {
    const double floor = arguments.number("--min-confidence", 0.0);
    if (!(floor >= 0.0 && floor <= 1.0)) throw UsageError{"--min-confidence must be in [0, 1]"};
    options.min_confidence = floor;
  }
  const std::vector<HeldoutCommand> commands = read_heldout_set(options.dir);
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& grounder :
       split_commas(arguments.value("--grounder", "lifted,single_rnn"))) {
    options.grounder_id = grounder;
    const HeldoutScore score = run_heldout_set(commands, options);
    nlohmann::json mistakes = nlohmann::json::array();
    for (const HeldoutOutcome& outcome : score.outcomes) {
      if (outcome.right) continue;
      mistakes.push_back({{"world", outcome.command->world},
                          {"command", outcome.command->text},
                          {"line", outcome.command->line},
                          {"refused", outcome.refused},
                          {"got", outcome.detail}});
    }
    if (arguments.has("--json")) {
      all.push_back({{"grounder", grounder},
                     {"commands", commands.size()},
                     {"executable", score.executable},
                     {"satisfied", score.satisfied},
                     {"satisfied_percent", score.satisfied_percent()},
                     {"wrongly_refused", score.wrongly_refused},
                     {"absent", score.absent},
                     {"absent_refused", score.refused},
                     {"absent_refused_percent", score.refused_percent()},
                     {"mistakes", mistakes}});
      continue;
    }
    std::printf(
        "%-12s satisfied %5.1f %% (%d/%d)   absent refused %5.1f %% (%d/%d)   wrongly refused %d\n",
        grounder.c_str(), score.satisfied_percent(), score.satisfied, score.executable,
        score.refused_percent(), score.refused, score.absent, score.wrongly_refused);
    if (arguments.has("--mistakes")) {
      for (const nlohmann::json& mistake : mistakes) {
        std::printf("  %s:%d  %s  ->  %s\n", mistake["world"].get<std::string>().c_str(),
                    mistake["line"].get<int>(), mistake["command"].get<std::string>().c_str(),
                    mistake["got"].get<std::string>().c_str());
      }
    }
  }
  if (arguments.has("--json")) std::cout << all.dump(2) << "\n";
  return 0;
}

const Registration heldout_registration(
    "heldout",
    Command{"run the held-out grounding set end to end, per grounder", kHeldoutUsage, run_heldout});

}  // namespace

}  // namespace strata::cli
