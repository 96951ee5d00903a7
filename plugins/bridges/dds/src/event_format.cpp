#include "strata_dds/event_format.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "strata_dds/messages.hpp"

namespace strata::dds {

namespace {

std::string padded(std::string text, const std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

std::string fixed(const double value, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

std::string event_line(const ClientEvent& event) {
  if (!event.robot.empty()) {
    ClientEvent unnamed = event;
    unnamed.robot.clear();
    return padded("[" + event.robot + "]", 10) + " " + event_line(unnamed);
  }
  switch (event.kind) {
    case ClientEvent::Kind::kPose:
      return "pose       x " + fixed(event.pose.x_m, "%.3f") + " m  y " +
             fixed(event.pose.y_m, "%.3f") + " m  yaw " + fixed(event.pose.yaw_rad, "%.3f") +
             " rad";
    case ClientEvent::Kind::kStatus:
      return padded(status_name(event.status), 11) + event.id +
             (event.message.empty() ? "" : "  " + event.message);
    case ClientEvent::Kind::kResult: {
      const CommandResult& result = event.result;
      std::string line = "result     " + result.id + "  " + status_name(result.status);
      if (!result.level.empty()) {
        line += "  " + result.level + " " + result.lifted;
        if (!result.grounded.empty()) line += " -> " + result.grounded;
        line += "  (p " + fixed(result.probability, "%.3f") + ", ground " +
                fixed(result.ground_ms, "%.2f") + " ms";
        if (result.steps > 0 || result.plan_ms > 0.0) {
          line += ", plan " + fixed(result.plan_ms, "%.1f") + " ms, " +
                  std::to_string(result.steps) + " steps";
        }
        line += ")";
      }
      if (!result.message.empty()) line += "  " + result.message;
      return line;
    }
  }
  return "";
}

std::string event_json(const ClientEvent& event) {
  nlohmann::json json;
  json["stamp"] = event.stamp_s;
  if (!event.robot.empty()) json["robot"] = event.robot;
  switch (event.kind) {
    case ClientEvent::Kind::kPose:
      json["type"] = "pose";
      json["x_m"] = event.pose.x_m;
      json["y_m"] = event.pose.y_m;
      json["yaw_rad"] = event.pose.yaw_rad;
      break;
    case ClientEvent::Kind::kStatus:
      json["type"] = "status";
      json["id"] = event.id;
      json["status"] = status_name(event.status);
      json["message"] = event.message;
      json["sequence"] = event.sequence;
      break;
    case ClientEvent::Kind::kResult: {
      const CommandResult& result = event.result;
      json["type"] = "result";
      json["id"] = result.id;
      json["text"] = result.text;
      json["status"] = status_name(result.status);
      json["message"] = result.message;
      json["level"] = result.level;
      json["lifted"] = result.lifted;
      json["grounded"] = result.grounded;
      json["probability"] = result.probability;
      nlohmann::json alternatives = nlohmann::json::array();
      for (const CommandAlternative& alternative : result.alternatives) {
        nlohmann::json entry = {{"level", alternative.level},
                                {"lifted", alternative.lifted},
                                {"probability", alternative.probability}};
        if (!alternative.then.empty()) {
          entry["then"] = nlohmann::json::array();
          for (const CommandAlternativeGoal& goal : alternative.then)
            entry["then"].push_back({{"level", goal.level}, {"lifted", goal.lifted}});
        }
        alternatives.push_back(std::move(entry));
      }
      json["alternatives"] = alternatives;
      json["ground_ms"] = result.ground_ms;
      json["plan_ms"] = result.plan_ms;
      json["execute_ms"] = result.execute_ms;
      json["steps"] = result.steps;
      json["rejected"] = result.status == CommandStatus::kRejected;
      nlohmann::json goals = nlohmann::json::array();
      for (const CommandGoalResult& goal : result.goals) {
        nlohmann::json entry = {{"level", goal.level},       {"lifted", goal.lifted},
                                {"grounded", goal.grounded}, {"reached", goal.reached},
                                {"steps", goal.steps},       {"plan_ms", goal.plan_ms}};
        entry["failure"] =
            goal.failure_kind.empty() || goal.failure_kind == "none"
                ? nlohmann::json()
                : nlohmann::json{{"kind", goal.failure_kind}, {"detail", goal.failure_detail}};
        goals.push_back(entry);
      }
      json["goals"] = goals;
      break;
    }
  }
  // Replace rather than throw on odd bytes: what a server sent is printed, not trusted.
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace strata::dds
