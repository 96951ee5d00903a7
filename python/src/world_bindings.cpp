// strata.World: a Session (world file + its plugins) driven from Python. Planning, training,
// grounding and simulation run with the GIL released, so other Python threads go on.
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "strata/runtime/plugin_loader.hpp"
#include "strata/runtime/report_json.hpp"
#include "strata/runtime/session.hpp"

namespace strata::python {

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

/// One world and its plugins. `ground` may run on several threads at once; runs, steps and
/// resets take turns (they move the one body).
class World {
 public:
  World(const std::string& path, const std::string& grounder, const std::string& body,
        const std::string& corpus, bool train_missing_model) {
    SessionOptions options;
    options.grounder_id = grounder;
    options.body_id = body;
    options.corpus_dir = corpus;
    options.train_missing_model = train_missing_model;
    options.plugin_dir = module_plugin_dir();
    const py::gil_scoped_release release;
    session_ = Session::open(path, options);
  }

  py::list plugins() {
    std::vector<PluginInfo> found;
    {
      const py::gil_scoped_release release;
      found = session_->loader().discover();
    }
    py::list list;
    for (const PluginInfo& info : found) {
      list.append(py::dict("kind"_a = to_string(info.kind), "name"_a = info.name,
                           "version"_a = info.version, "description"_a = info.description,
                           "path"_a = info.path.string()));
    }
    return list;
  }

  std::vector<GroundingHypothesis> ground(const std::string& text, int k) {
    if (k < 1) throw py::value_error("k must be >= 1, got " + std::to_string(k));
    const py::gil_scoped_release release;
    return session_->ground(text, k).hypotheses;
  }

  py::object grounding(const std::string& text, int k) {
    if (k < 1) throw py::value_error("k must be >= 1, got " + std::to_string(k));
    nlohmann::json json;
    {
      const py::gil_scoped_release release;
      const GroundingReport report = session_->ground(text, k);
      json = grounding_report_json(report);
      json["refused"] = report.refused;
      json["ground_ms"] = report.ground_ms;
    }
    return to_python(json);
  }

  py::object run(const std::optional<std::string>& command, const std::optional<std::string>& goal,
                 const std::string& planner, std::optional<double> min_confidence) {
    if (command.has_value() == goal.has_value())
      throw py::value_error("give exactly one of command= or goal=");
    RunRequest request;
    request.command = command.value_or("");
    request.goal = goal.value_or("");
    request.planner_id = planner;
    request.min_confidence = min_confidence;
    nlohmann::json json;
    {
      const py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(body_mutex_);
      if (command) session_->grounder();  // load (or train) it before the run is timed
      const auto start = std::chrono::steady_clock::now();
      const RunReport report = session_->run(request);
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      json = run_report_json(report, command ? *command : *goal, wall_s);
    }
    return to_python(json);
  }

  py::dict state() {
    WorldState state;
    {
      const py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(body_mutex_);
      state = session_->body().observe();
    }
    return state_to_python(session_->config().map, state);
  }

  void reset() {
    const py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(body_mutex_);
    session_->reset();
  }

  py::dict step(const std::string& action_name) {
    const std::optional<PrimitiveAction> action = parse_primitive_action(action_name);
    const std::vector<PrimitiveAction> actions = primitive_actions(session_->body().action_set());
    if (!action || std::find(actions.begin(), actions.end(), *action) == actions.end()) {
      std::string known;
      for (const PrimitiveAction candidate : actions)
        known += (known.empty() ? "" : ", ") + to_string(candidate);
      throw py::value_error("step('" + action_name + "'): this body executes " + known);
    }
    BodyStepResult result;
    {
      const py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(body_mutex_);
      result = session_->step(*action);
    }
    const py::object failure = result.ok()
                                   ? py::object(py::none())
                                   : py::object(py::dict("kind"_a = to_string(result.failure.kind),
                                                         "detail"_a = result.failure.detail));
    return py::dict("ok"_a = result.ok(), "failure"_a = failure,
                    "state"_a = state_to_python(session_->config().map, result.observed));
  }

  std::vector<std::tuple<double, double, double>> trajectory() {
    std::vector<std::tuple<double, double, double>> poses;
    const py::gil_scoped_release release;  // a run holding the body may need the GIL
    const std::lock_guard<std::mutex> lock(body_mutex_);
    for (const BodyPose& pose : session_->body().trajectory())
      poses.emplace_back(pose.x_m, pose.y_m, pose.yaw_rad);
    return poses;
  }

  py::dict map() const {
    const WorldMap& map = session_->config().map;
    py::list rooms;
    for (const RoomSpec& room : map.rooms) {
      rooms.append(py::dict("name"_a = room.name, "colour"_a = room.colour,
                            "bounds"_a = py::make_tuple(room.bounds.top, room.bounds.left,
                                                        room.bounds.bottom, room.bounds.right)));
    }
    return py::dict("name"_a = map.name, "width"_a = map.width, "height"_a = map.height,
                    "cell_size_m"_a = map.cell_size_m, "rooms"_a = rooms);
  }

 private:
  std::unique_ptr<Session> session_;
  std::mutex body_mutex_;
};

void bind_hypothesis(py::module_& module) {
  py::class_<GroundingHypothesis>(module, "Hypothesis",
                                  "One reading of a command: a level, a lifted goal label and "
                                  "its probability, and for a sequence the goals after it.")
      .def_property_readonly(
          "level", [](const GroundingHypothesis& h) { return to_string(h.level); },
          "'L0', 'L1' or 'L2'.")
      .def_readonly("label", &GroundingHypothesis::label,
                    "The lifted goal, e.g. 'blockInRegion block0 roomIsBlue'.")
      .def_readonly("probability", &GroundingHypothesis::probability, "In [0, 1].")
      .def_property_readonly(
          "then",
          [](const GroundingHypothesis& h) {
            std::vector<std::pair<std::string, std::string>> goals;
            for (const GroundedGoal& goal : h.then)
              goals.emplace_back(to_string(goal.level), goal.label);
            return goals;
          },
          "Further goals of a sequence, as (level, label) pairs; empty for one goal.")
      .def_property_readonly(
          "goal", [](const GroundingHypothesis& h) { return to_string(h.level) + " " + h.label; },
          "The first goal as `strata run --goal` takes it: 'L2 blockInRegion ...'.")
      .def("__repr__", [](const GroundingHypothesis& h) {
        std::string goals = to_string(h.level) + " " + h.label;
        for (const GroundedGoal& goal : h.then)
          goals += " ; " + to_string(goal.level) + " " + goal.label;
        return "Hypothesis(" + goals + ", p=" + std::to_string(h.probability) + ")";
      });
}

}  // namespace

void bind_world(py::module_& module) {
  bind_hypothesis(module);
  py::class_<World>(module, "World",
                    "A world file with its plugins instantiated (body, planners, grounder).")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::string&,
                    bool>(),
           "path"_a, py::kw_only(), "grounder"_a = "", "body"_a = "", "corpus"_a = "",
           "train_missing_model"_a = true,
           "Loads a world file; grounder/body pick IDs of the world (default: its defaults). "
           "Raises ConfigError (file:line) or PluginLoadError.")
      .def("plugins", &World::plugins,
           "Every plugin found: dicts with kind, name, version, description, path.")
      .def("ground", &World::ground, "text"_a, "k"_a = 5,
           "The grounder's top k readings of text in this world's current state, best first.")
      .def("grounding", &World::grounding, "text"_a, "k"_a = 5,
           "The whole reading as `strata run --json` reports it ('grounding'): the chosen goal "
           "bound to this world, goals (every goal of the chosen reading in order), its "
           "probability, accepted, refused, message, alternatives (a sequence's later goals "
           "in 'then'), and ground_ms (the C++ grounder call).")
      .def("run", &World::run, py::kw_only(), "command"_a = py::none(), "goal"_a = py::none(),
           "planner"_a = "", "min_confidence"_a = py::none(),
           "Grounds (a command) or parses (a goal), plans and executes it on the body; returns "
           "the report `strata run --json` prints, as a dict.")
      .def("state", &World::state, "The body's observed state: agent, blocks and their text.")
      .def("reset", &World::reset, "Puts the body back at the world's start state.")
      .def("step", &World::step, "action"_a,
           "Executes one primitive ('north', 'pull', 'forward', ...) on the body; returns "
           "{'ok', 'failure', 'state'}.")
      .def("trajectory", &World::trajectory,
           "The body's poses so far, as (x_m, y_m, yaw_rad), oldest first.")
      .def("map", &World::map,
           "The map's name, size, cell size and rooms (bounds as "
           "(top, left, bottom, right) cells).");
}

}  // namespace strata::python
