// The held-out grounding set: read it, run it end to end, check each run against its gold goals.
#include "strata/runtime/heldout.hpp"

#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

#include "strata/hierarchy.hpp"
#include "strata/domain/binder.hpp"
#include "strata/domain/cleanup_domain.hpp"
#include "strata/runtime/session.hpp"

namespace strata {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_on(const std::string& text, const std::string& separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + separator.size();
  }
}

}  // namespace

fs::path default_heldout_dir() {
  return fs::path(STRATA_SOURCE_DIR_DEFINE) / "tests" / "data" / "heldout";
}

std::vector<HeldoutCommand> read_heldout_set(const fs::path& dir) {
  const fs::path file = dir / "commands.tsv";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the held-out set " + file.string());
  std::vector<HeldoutCommand> commands;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    const std::vector<std::string> fields = split_on(line, "\t");
    if (fields.size() != 3) {
      throw std::runtime_error(where +
                               "expected 3 TAB-separated fields (world, command, gold), got " +
                               std::to_string(fields.size()));
    }
    HeldoutCommand command;
    command.world = fields[0];
    command.text = fields[1];
    command.line = number;
    if (!fs::exists(dir / (command.world + ".yaml"))) {
      throw std::runtime_error(where + "no world file " +
                               (dir / (command.world + ".yaml")).string());
    }
    if (fields[2] == "REFUSE") {
      command.refuse = true;
    } else {
      for (const std::string& goal : split_on(fields[2], " ; ")) {
        try {
          command.gold.push_back(parse_goal(goal));
        } catch (const std::exception& error) {
          throw std::runtime_error(where + "gold goal '" + goal + "': " + error.what());
        }
      }
    }
    commands.push_back(std::move(command));
  }
  return commands;
}

bool satisfies_in_order(const TaskHierarchy& hierarchy, const WorldMap& map,
                        const std::vector<WorldState>& states, const std::vector<Goal>& gold) {
  if (states.empty() || gold.empty()) return false;
  std::size_t at = 0;  // where the previous gold goal was met
  Goal last;
  for (const Goal& lifted : gold) {
    const Goal grounded = bind_goal(lifted, map, states[at]);
    std::size_t found = at;
    while (found < states.size() && !hierarchy.holds(grounded, states[found])) ++found;
    if (found == states.size()) return false;
    at = found;
    last = grounded;
  }
  return hierarchy.holds(last, states.back());
}

HeldoutScore run_heldout_set(const std::vector<HeldoutCommand>& commands,
                             const HeldoutOptions& options) {
  HeldoutScore score;
  score.grounder = options.grounder_id;
  std::map<std::string, std::unique_ptr<Session>> sessions;
  SessionOptions session_options;
  session_options.grounder_id = options.grounder_id;
  session_options.body_id = "grid";
  session_options.corpus_dir = options.corpus;
  for (const HeldoutCommand& command : commands) {
    std::unique_ptr<Session>& session = sessions[command.world];
    if (!session) session = Session::open(options.dir / (command.world + ".yaml"), session_options);
    session->reset();
    RunRequest request;
    request.command = command.text;
    request.min_confidence = options.min_confidence;
    const RunReport report = session->run(request);
    HeldoutOutcome outcome;
    outcome.command = &command;
    outcome.refused = report.rejected;
    if (report.rejected) {
      outcome.detail = report.reason;
    } else {
      for (const GoalRun& goal : report.goals) {
        outcome.detail += (outcome.detail.empty() ? "" : " ; ") + to_string(goal.lifted);
      }
      if (!report.reached()) outcome.detail += "  (not reached: " + report.failure() + ")";
    }
    if (command.refuse) {
      ++score.absent;
      outcome.right = report.rejected;
      score.refused += outcome.right ? 1 : 0;
    } else {
      ++score.executable;
      score.wrongly_refused += report.rejected ? 1 : 0;
      outcome.right =
          !report.rejected && satisfies_in_order(session->hierarchy(), session->config().map,
                                                 report.states(), command.gold);
      score.satisfied += outcome.right ? 1 : 0;
    }
    score.outcomes.push_back(std::move(outcome));
  }
  return score;
}

}  // namespace strata
