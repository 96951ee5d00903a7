// The JSON forms of run reports and evaluations, shared by the CLI and the Python module.
#include "strata/runtime/report_json.hpp"

#include "strata/evaluation/paper_figures.hpp"
#include "strata/level.hpp"

namespace strata {
namespace {

nlohmann::json goal_json(const Goal& lifted, const Goal& grounded) {
  return {{"level", to_string(lifted.level)},
          {"lifted", label_of(lifted)},
          {"grounded", label_of(grounded)}};
}

nlohmann::json goal_run_json(const GoalRun& goal) {
  nlohmann::json json = goal_json(goal.lifted, goal.grounded);
  const Failure failure = failure_of(goal);
  json["reached"] = goal.execution.reached;
  json["failure"] =
      failure ? nlohmann::json{{"kind", to_string(failure.kind)}, {"detail", failure.detail}}
              : nlohmann::json();
  json["steps"] = goal.execution.steps;
  json["replans"] = goal.execution.replans;
  json["plan_ms"] = goal.execution.plan_ms;
  json["execute_ms"] = goal.execution.execute_ms;
  return json;
}

// A goal as a reading names it: its level and lifted label.
nlohmann::json reading_goal_json(const Level level, const std::string& label) {
  return {{"level", to_string(level)}, {"lifted", label}};
}

double percent(double fraction) {
  return fraction * 100.0;
}

}  // namespace

nlohmann::json grounding_report_json(const GroundingReport& grounding) {
  nlohmann::json alternatives = nlohmann::json::array();
  for (const GroundingHypothesis& hypothesis : grounding.hypotheses) {
    nlohmann::json alternative = reading_goal_json(hypothesis.level, hypothesis.label);
    alternative["probability"] = hypothesis.probability;
    // A sequence's later goals, so a reader sees the whole reading, not its first goal alone.
    if (!hypothesis.then.empty()) {
      nlohmann::json then = nlohmann::json::array();
      for (const GroundedGoal& goal : hypothesis.then)
        then.push_back(reading_goal_json(goal.level, goal.label));
      alternative["then"] = then;
    }
    alternatives.push_back(alternative);
  }
  nlohmann::json goals = nlohmann::json::array();
  for (const Goal& goal : grounding.goals)
    goals.push_back(reading_goal_json(goal.level, label_of(goal)));
  nlohmann::json json = {{"level", to_string(grounding.lifted.level)},
                         {"lifted", label_of(grounding.lifted)},
                         {"grounded", label_of(grounding.grounded)},
                         {"goals", goals},
                         {"probability", grounding.probability},
                         {"accepted", grounding.accepted},
                         {"alternatives", alternatives}};
  if (!grounding.message.empty()) json["message"] = grounding.message;
  return json;
}

nlohmann::json run_report_json(const RunReport& report, const std::string& text, double wall_s) {
  nlohmann::json json;
  json["input"] = text;
  json["goal"] = report.goals.empty()
                     ? nlohmann::json()
                     : goal_json(report.goals.front().lifted, report.goals.front().grounded);
  nlohmann::json goals = nlohmann::json::array();
  for (const GoalRun& goal : report.goals) goals.push_back(goal_run_json(goal));
  json["goals"] = goals;
  json["rejected"] = report.rejected;
  if (report.rejected) json["reason"] = report.reason;
  json["planner"] = report.planner_id;
  json["body"] = report.body_id;
  json["plan_ms"] = report.plan_ms();
  json["execute_ms"] = report.execute_ms();
  json["steps"] = report.steps();
  json["replans"] = report.replans();
  json["reached"] = report.reached();
  json["preempted"] = report.preempted();
  json["wall_s"] = wall_s;
  if (const Failure failure = failure_of(report)) {
    json["failure"] = {{"kind", to_string(failure.kind)}, {"detail", failure.detail}};
  }
  nlohmann::json actions = nlohmann::json::array();
  for (const PlanStep& step : report.executed()) actions.push_back(to_string(step.action));
  json["actions"] = actions;
  nlohmann::json trace = nlohmann::json::array();
  for (const GoalRun& goal : report.goals) {
    for (const std::string& line : goal.execution.trace) trace.push_back(line);
  }
  json["plan_trace"] = trace;
  for (const auto& [key, value] : report.telemetry) {
    if (!json.contains(key)) json[key] = value;  // the run's own figures win over the body's
  }
  json["final_pose"] = {{"x_m", report.final_pose.x_m},
                        {"y_m", report.final_pose.y_m},
                        {"yaw_rad", report.final_pose.yaw_rad}};
  json["final_state"] = to_string(report.states().back());
  if (report.grounding) {
    json["grounding"] = grounding_report_json(*report.grounding);
    json["ground_ms"] = report.grounding->ground_ms;
  }
  return json;
}

nlohmann::json evaluation_json(const EvaluationResult& result,
                               const std::map<std::string, ParameterValue>& parameters,
                               const std::filesystem::path& corpus_dir,
                               const std::string& folds_from) {
  nlohmann::json json;
  json["grounder"] = result.grounder;
  json["protocol"] = result.protocol;
  json["corpus"] = corpus_dir.string();
  json["folds_from"] = folds_from;
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [key, value] : parameters) params[key] = to_string(value);
  json["parameters"] = params;
  json["unit"] = "percent";
  json["level_accuracy"] = percent(result.level_accuracy);
  json["reward_accuracy"] = percent(result.reward_accuracy);
  json["wall_s"] = result.wall_s;
  nlohmann::json trials = nlohmann::json::array();
  for (const TrialResult& trial : result.trials) {
    nlohmann::json folds = nlohmann::json::array();
    for (const FoldResult& fold : trial.folds) {
      nlohmann::json entry = {{"fold", fold.fold},
                              {"items", fold.items},
                              {"level_accuracy", percent(fold.level_accuracy)},
                              {"reward_accuracy", percent(fold.reward_accuracy)},
                              {"train_s", fold.train_s},
                              {"ground_s", fold.ground_s}};
      if (!fold.goal.empty()) entry["goal"] = fold.goal;
      if (fold.train_level >= 0) {
        entry["train_level"] = "L" + std::to_string(fold.train_level);
        entry["eval_level"] = "L" + std::to_string(fold.eval_level);
      }
      folds.push_back(entry);
    }
    trials.push_back({{"trial", trial.trial},
                      {"level_accuracy", percent(trial.level_accuracy)},
                      {"reward_accuracy", percent(trial.reward_accuracy)},
                      {"folds", folds}});
  }
  json["trials"] = trials;
  const Calibration& calibration = result.calibration;
  nlohmann::json curve = nlohmann::json::array();
  for (const CalibrationPoint& point : calibration.curve) {
    curve.push_back({{"threshold", point.threshold},
                     {"refused", percent(point.refused)},
                     {"correct_refused", percent(point.correct_refused)},
                     {"accepted_accuracy", percent(point.accepted_accuracy)}});
  }
  json["calibration"] = {
      {"expected_calibration_error", percent(calibration.expected_calibration_error)},
      {"refused_by_grounder", percent(calibration.refused_by_grounder)},
      {"suggested_min_confidence", calibration.suggested_min_confidence},
      {"curve", curve}};
  if (result.protocol == "unseen-goal") {
    json["unseen_goal_accuracy"] = {{"L0", percent(result.unseen_goal_accuracy[0])},
                                    {"L1", percent(result.unseen_goal_accuracy[1])},
                                    {"L2", percent(result.unseen_goal_accuracy[2])}};
  }
  if (result.protocol == "cross-level") {
    json["arrangement"] = result.arrangement;
    nlohmann::json matrix = nlohmann::json::array();
    for (const std::vector<double>& row : result.cross_level) {
      nlohmann::json values = nlohmann::json::array();
      for (const double value : row) values.push_back(percent(value));
      matrix.push_back(values);
    }
    json["cross_level"] = matrix;
    if (const auto paper = paper_fig4(result.grounder)) json["paper_cross_level"] = *paper;
  } else if (const auto paper = paper_fig5(result.grounder); paper && result.protocol == "paper") {
    json["paper"] = {{"level_accuracy", paper->level}, {"reward_accuracy", paper->reward}};
  }
  return json;
}

}  // namespace strata
