// Grounding values to and from plain Python objects, and the check of a user's hypotheses.
#include "strata_python/python_values.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "strata/goal_grammar.hpp"

namespace strata::python_grounder {

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

py::dict rect_to_python(const Rect& rect) {
  return py::dict("top"_a = rect.top, "left"_a = rect.left, "bottom"_a = rect.bottom,
                  "right"_a = rect.right);
}

py::dict state_to_python(const WorldMap& map, const WorldState& state) {
  py::list blocks;
  for (std::size_t index = 0; index < state.blocks.size(); ++index) {
    const std::string name = index < map.blocks.size() ? map.blocks[index].name : "";
    blocks.append(
        py::dict("name"_a = name, "x"_a = state.blocks[index].x, "y"_a = state.blocks[index].y));
  }
  return py::dict("agent"_a = py::dict("x"_a = state.agent.x, "y"_a = state.agent.y,
                                       "facing"_a = to_string(state.agent.facing)),
                  "blocks"_a = blocks);
}

[[noreturn]] void refuse(const std::string& who, std::size_t index, const std::string& what) {
  throw std::runtime_error(who + ": ground() returned a malformed hypothesis " +
                           std::to_string(index) + ": " + what);
}

std::string repr_of(const py::handle& value) {
  return py::repr(value).cast<std::string>();
}

/// A field of a hypothesis: a dict's key, a tuple's position or an object's attribute.
std::optional<py::object> field(const py::handle& item, const char* name, std::size_t position) {
  if (py::isinstance<py::dict>(item)) {
    const py::dict dict = py::reinterpret_borrow<py::dict>(item);
    if (dict.contains(name)) return py::reinterpret_borrow<py::object>(dict[name]);
    return std::nullopt;
  }
  if (py::isinstance<py::tuple>(item) || py::isinstance<py::list>(item)) {
    const py::sequence sequence = py::reinterpret_borrow<py::sequence>(item);
    if (position < sequence.size()) return sequence[position];
    return std::nullopt;
  }
  if (py::hasattr(item, name)) return item.attr(name);
  return std::nullopt;
}

Level level_from(const py::handle& value, const std::string& who, std::size_t index) {
  std::optional<Level> level;
  if (py::isinstance<py::str>(value)) {
    level = parse_level(value.cast<std::string>());
  } else if (py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value)) {
    const long number = value.cast<long>();
    if (number >= 0 && number < kNumLevels) level = static_cast<Level>(number);
  }
  if (!level) refuse(who, index, "level " + repr_of(value) + " is not one of 'L0', 'L1', 'L2'");
  return *level;
}

/// The label, checked against the world's goal grammar at its level.
std::string label_from(const py::handle& value, Level level, const GroundingWorld& world,
                       const std::string& who, std::size_t index) {
  if (!py::isinstance<py::str>(value))
    refuse(who, index, "label " + repr_of(value) + " is not a str");
  const std::string label = value.cast<std::string>();
  const std::string why_not = why_not_expressible(world.map, level, label);
  if (!why_not.empty())
    refuse(who, index,
           "label '" + label + "' is not a goal of this world at " + to_string(level) + ": " +
               why_not);
  return label;
}

GroundingHypothesis hypothesis_from(const py::handle& item, const GroundingWorld& world,
                                    const std::string& who, std::size_t index) {
  const auto level = field(item, "level", 0);
  const auto label = field(item, "label", 1);
  const auto probability = field(item, "probability", 2);
  if (!level || !label || !probability)
    refuse(who, index,
           repr_of(item) +
               " lacks a level, label or probability (expected a dict with those "
               "keys, a (level, label, probability) tuple or an object with those "
               "attributes)");
  GroundingHypothesis hypothesis;
  hypothesis.level = level_from(*level, who, index);
  hypothesis.label = label_from(*label, hypothesis.level, world, who, index);
  const bool is_number =
      (py::isinstance<py::float_>(*probability) || py::isinstance<py::int_>(*probability)) &&
      !py::isinstance<py::bool_>(*probability);
  if (!is_number) refuse(who, index, "probability " + repr_of(*probability) + " is not a number");
  hypothesis.probability = probability->cast<double>();
  if (!std::isfinite(hypothesis.probability) || hypothesis.probability < 0.0 ||
      hypothesis.probability > 1.0)
    refuse(who, index, "probability " + repr_of(*probability) + " is outside [0, 1]");
  const auto then = field(item, "then", 3);
  if (then && !then->is_none()) {
    if (!py::isinstance<py::list>(*then) && !py::isinstance<py::tuple>(*then))
      refuse(who, index, "'then' " + repr_of(*then) + " is not a list of (level, label) goals");
    for (const py::handle goal : py::reinterpret_borrow<py::sequence>(*then)) {
      const auto goal_level = field(goal, "level", 0);
      const auto goal_label = field(goal, "label", 1);
      if (!goal_level || !goal_label)
        refuse(who, index, "'then' goal " + repr_of(goal) + " is not a (level, label) pair");
      const Level parsed = level_from(*goal_level, who, index);
      hypothesis.then.push_back({parsed, label_from(*goal_label, parsed, world, who, index)});
    }
  }
  return hypothesis;
}

}  // namespace

py::dict world_to_python(const GroundingWorld& world) {
  const WorldMap& map = world.map;
  py::list rooms;
  for (const RoomSpec& room : map.rooms) {
    rooms.append(py::dict("name"_a = room.name, "colour"_a = room.colour,
                          "also_called"_a = room.also_called,
                          "bounds"_a = rect_to_python(room.bounds)));
  }
  py::list doors;
  for (const DoorSpec& door : map.doors) {
    doors.append(py::dict("name"_a = door.name, "locked"_a = door.locked,
                          "bounds"_a = rect_to_python(door.bounds)));
  }
  py::list blocks;
  for (const BlockSpec& block : map.blocks) {
    blocks.append(py::dict("name"_a = block.name, "shape"_a = block.shape,
                           "colour"_a = block.colour, "x"_a = block.x, "y"_a = block.y));
  }
  return py::dict(
      "name"_a = map.name, "width"_a = map.width, "height"_a = map.height, "rooms"_a = rooms,
      "doors"_a = doors, "blocks"_a = blocks,
      "agent"_a = py::dict("name"_a = map.agent.name, "x"_a = map.agent.x, "y"_a = map.agent.y,
                           "facing"_a = to_string(map.agent.facing)),
      "state"_a = state_to_python(map, world.state));
}

py::list examples_to_python(const TrainingData& data) {
  py::list examples;
  for (const TrainingExample& example : data.examples) {
    examples.append(py::dict("text"_a = example.text, "level"_a = to_string(example.level),
                             "label"_a = example.label));
  }
  return examples;
}

py::dict train_options_to_python(const TrainingData& data, const TrainOptions& options) {
  py::list labels;
  for (const auto& [level, label] : data.inventory.classes)
    labels.append(py::make_tuple(to_string(level), label));
  return py::dict("seed"_a = options.seed, "threads"_a = options.threads, "labels"_a = labels,
                  "world"_a = world_to_python(data.world));
}

GroundingResult grounding_from_python(const py::handle& returned, const GroundingWorld& world,
                                      int k, const std::string& who) {
  GroundingResult result;
  py::object items = py::reinterpret_borrow<py::object>(returned);
  if (py::isinstance<py::dict>(returned)) {
    const py::dict dict = py::reinterpret_borrow<py::dict>(returned);
    if (dict.contains("refusal")) {
      if (!py::isinstance<py::str>(dict["refusal"]))
        throw std::runtime_error(
            who + ": ground() returned a refusal that is not a str: " + repr_of(dict["refusal"]));
      result.refusal = dict["refusal"].cast<std::string>();
      if (!result.refusal.empty()) return result;
    }
    items = dict.contains("hypotheses") ? py::reinterpret_borrow<py::object>(dict["hypotheses"])
                                        : py::list();
  }
  if (!py::isinstance<py::list>(items) && !py::isinstance<py::tuple>(items))
    throw std::runtime_error(who + ": ground() returned " + repr_of(items) +
                             "; expected a list of hypotheses or {'refusal': why}");
  std::size_t index = 0;
  for (const py::handle item : py::reinterpret_borrow<py::sequence>(items))
    result.hypotheses.push_back(hypothesis_from(item, world, who, index++));
  std::stable_sort(result.hypotheses.begin(), result.hypotheses.end(),
                   [](const GroundingHypothesis& a, const GroundingHypothesis& b) {
                     return a.probability > b.probability;
                   });
  if (result.hypotheses.size() > static_cast<std::size_t>(std::max(k, 0)))
    result.hypotheses.resize(static_cast<std::size_t>(std::max(k, 0)));
  return result;
}

}  // namespace strata::python_grounder
