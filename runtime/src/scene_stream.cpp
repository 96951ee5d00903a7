// The scene channels: JSON Schemas of the Foxglove well-known types used here and of Strata's
// own messages, and the encoders from run events to messages.
#include "strata/runtime/scene_stream.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "strata/failure.hpp"
#include "strata/runtime/map_renderer.hpp"

namespace strata {

namespace {

using nlohmann::json;

json object_schema(const std::string& title, json properties) {
  return {{"$schema", "http://json-schema.org/draft-07/schema#"},
          {"title", title},
          {"type", "object"},
          {"properties", std::move(properties)}};
}
json number() {
  return {{"type", "number"}};
}
json integer() {
  return {{"type", "integer"}};
}
json text() {
  return {{"type", "string"}};
}
json array_of(json items) {
  return {{"type", "array"}, {"items", std::move(items)}};
}
json time_schema() {
  return {{"type", "object"}, {"properties", {{"sec", integer()}, {"nsec", integer()}}}};
}
json vector3_schema() {
  return {{"type", "object"}, {"properties", {{"x", number()}, {"y", number()}, {"z", number()}}}};
}
json quaternion_schema() {
  return {{"type", "object"},
          {"properties", {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}}}};
}
json pose_schema() {
  return {{"type", "object"},
          {"properties", {{"position", vector3_schema()}, {"orientation", quaternion_schema()}}}};
}
json color_schema() {
  return {{"type", "object"},
          {"properties", {{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}}}};
}
json primitive_schema(json extra) {
  json properties = {{"pose", pose_schema()}, {"color", color_schema()}};
  properties.update(extra);
  return {{"type", "object"}, {"properties", properties}};
}

json scene_update_schema() {
  const json entity = {
      {"type", "object"},
      {"properties",
       {{"timestamp", time_schema()},
        {"frame_id", text()},
        {"id", text()},
        {"lifetime", time_schema()},
        {"frame_locked", {{"type", "boolean"}}},
        {"metadata", array_of({{"type", "object"}})},
        {"arrows", array_of({{"type", "object"}})},
        {"cubes", array_of(primitive_schema({{"size", vector3_schema()}}))},
        {"spheres", array_of(primitive_schema({{"size", vector3_schema()}}))},
        {"cylinders",
         array_of(primitive_schema(
             {{"size", vector3_schema()}, {"bottom_scale", number()}, {"top_scale", number()}}))},
        {"lines", array_of(primitive_schema({{"type", integer()},
                                             {"thickness", number()},
                                             {"scale_invariant", {{"type", "boolean"}}},
                                             {"points", array_of(vector3_schema())},
                                             {"colors", array_of(color_schema())},
                                             {"indices", array_of(integer())}}))},
        {"triangles", array_of(primitive_schema({{"points", array_of(vector3_schema())},
                                                 {"colors", array_of(color_schema())},
                                                 {"indices", array_of(integer())}}))},
        {"texts", array_of(primitive_schema({{"billboard", {{"type", "boolean"}}},
                                             {"font_size", number()},
                                             {"scale_invariant", {{"type", "boolean"}}},
                                             {"text", text()}}))},
        {"models", array_of({{"type", "object"}})}}}};
  return object_schema(
      "foxglove.SceneUpdate",
      {{"deletions",
        array_of(
            {{"type", "object"},
             {"properties", {{"timestamp", time_schema()}, {"type", integer()}, {"id", text()}}}})},
       {"entities", array_of(entity)}});
}

MessageChannel channel(SceneChannel id, std::string topic, std::string schema_name,
                       const json& schema) {
  MessageChannel out;
  out.id = static_cast<std::uint16_t>(id);
  out.topic = std::move(topic);
  out.schema_name = std::move(schema_name);
  out.schema = schema.dump();
  // The body's samples: a live view may thin them; everything else is an event, never thinned.
  out.stream =
      id == SceneChannel::kPose || id == SceneChannel::kTransform || id == SceneChannel::kVelocity;
  return out;
}

/// Rounded to 0.1 mm / 0.1 mrad: JSON digits are most of a recording's size.
double rounded(double value) {
  return std::round(value * 1e4) / 1e4;
}

/// A JSON number rounded like rounded() ("null" when not finite, as JSON has no NaN).
std::string number_text(double value) {
  if (!std::isfinite(value)) return "null";
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", rounded(value));
  return text;
}

json stamp(std::uint64_t time_ns) {
  return {{"sec", time_ns / 1000000000ull}, {"nsec", time_ns % 1000000000ull}};
}
json point(double x, double y, double z) {
  return {{"x", rounded(x)}, {"y", rounded(y)}, {"z", rounded(z)}};
}
json yaw_quaternion(double yaw) {
  return {
      {"x", 0.0}, {"y", 0.0}, {"z", rounded(std::sin(yaw / 2))}, {"w", rounded(std::cos(yaw / 2))}};
}
json pose_at(double x, double y, double z, double yaw = 0.0) {
  return {{"position", point(x, y, z)}, {"orientation", yaw_quaternion(yaw)}};
}
json colour(const std::string& name, double alpha) {
  int red = 0, green = 0, blue = 0;
  colour_of(name, &red, &green, &blue);
  return {{"r", red / 255.0}, {"g", green / 255.0}, {"b", blue / 255.0}, {"a", alpha}};
}
json rgba(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}
json label(const std::string& words, double x, double y, double z) {
  return {{"pose", pose_at(x, y, z)},
          {"billboard", true},
          {"font_size", 14.0},
          {"scale_invariant", true},
          {"color", rgba(0.1, 0.1, 0.1, 1.0)},
          {"text", words}};
}
/// A cell rectangle as a flat box (metres), `height` tall, standing on z = 0.
json box(const Rect& rect, double cell, double height, json color) {
  const double width = (rect.right - rect.left + 1) * cell;
  const double depth = (rect.top - rect.bottom + 1) * cell;
  return {
      {"pose", pose_at(rect.left * cell + width / 2, rect.bottom * cell + depth / 2, height / 2)},
      {"size", point(width, depth, height)},
      {"color", std::move(color)}};
}
json entity(const std::string& id, const std::string& frame, std::uint64_t time_ns) {
  return {{"timestamp", stamp(time_ns)}, {"frame_id", frame},     {"id", id},
          {"lifetime", stamp(0)},        {"frame_locked", false}, {"metadata", json::array()}};
}

/// The spec's walls: cells on a room's boundary that no door covers.
bool is_wall(const WorldMap& map, int x, int y) {
  for (const DoorSpec& door : map.doors) {
    if (door.bounds.contains(x, y)) return false;
  }
  for (const RoomSpec& room : map.rooms) {
    if (room.bounds.contains(x, y) && !room.bounds.strictly_contains(x, y)) return true;
  }
  return false;
}

json map_entity(const WorldMap& map, const WorldState& state, std::uint64_t time_ns) {
  const double cell = map.cell_size_m;
  json cubes = json::array(), spheres = json::array(), cylinders = json::array();
  json texts = json::array();
  for (const RoomSpec& room : map.rooms) {
    cubes.push_back(box(room.bounds, cell, 0.02, colour(room.colour, 0.35)));
    texts.push_back(label(room.name + " (" + room.colour + ")",
                          (room.bounds.left + room.bounds.right + 1) * cell / 2,
                          (room.bounds.bottom + room.bounds.top + 1) * cell / 2, 0.05));
  }
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (is_wall(map, x, y))
        cubes.push_back(box(Rect{y, x, y, x}, cell, 0.5 * cell, rgba(0.25, 0.25, 0.28, 1.0)));
    }
  }
  for (const DoorSpec& door : map.doors) {
    cubes.push_back(box(door.bounds, cell, 0.03,
                        door.locked ? rgba(0.55, 0.1, 0.1, 0.8) : rgba(0.6, 0.45, 0.25, 0.6)));
  }
  for (std::size_t i = 0; i < map.blocks.size() && i < state.blocks.size(); ++i) {
    const BlockSpec& block = map.blocks[i];
    const double x = (state.blocks[i].x + 0.5) * cell, y = (state.blocks[i].y + 0.5) * cell;
    const double size = 0.6 * cell;
    const json shape = {{"pose", pose_at(x, y, size / 2)},
                        {"size", point(size, size, size)},
                        {"color", colour(block.colour, 1.0)}};
    // The shape picks the primitive, so a basket and a chair look different in the 3D panel.
    if (block.shape == "basket" || block.shape == "bin" || block.shape == "bucket") {
      cylinders.push_back(shape);
    } else if (block.shape == "ball" || block.shape == "bag" || block.shape == "backpack") {
      spheres.push_back(shape);
    } else {
      cubes.push_back(shape);
    }
    texts.push_back(label(block.name + " " + block.colour + " " + block.shape, x, y, size + 0.15));
  }
  json out = entity("map", "map", time_ns);
  out["cubes"] = cubes;
  out["spheres"] = spheres;
  out["cylinders"] = cylinders;
  out["texts"] = texts;
  for (const char* empty : {"arrows", "lines", "triangles", "models"}) out[empty] = json::array();
  return out;
}

json world_json(const WorldMap& map, const WorldState& state) {
  json rooms = json::array(), doors = json::array(), blocks = json::array(), cells = json::array();
  const auto rect = [](const Rect& r) { return json{r.top, r.left, r.bottom, r.right}; };
  for (const RoomSpec& room : map.rooms)
    rooms.push_back({{"name", room.name}, {"colour", room.colour}, {"bounds", rect(room.bounds)}});
  for (const DoorSpec& door : map.doors)
    doors.push_back({{"name", door.name}, {"bounds", rect(door.bounds)}, {"locked", door.locked}});
  for (const BlockSpec& block : map.blocks)
    blocks.push_back({{"name", block.name},
                      {"shape", block.shape},
                      {"colour", block.colour},
                      {"x", block.x},
                      {"y", block.y}});
  for (const BlockState& block : state.blocks) cells.push_back({block.x, block.y});
  return {{"map",
           {{"name", map.name},
            {"width", map.width},
            {"height", map.height},
            {"cell_size_m", map.cell_size_m},
            {"rooms", rooms},
            {"doors", doors},
            {"blocks", blocks},
            {"agent",
             {{"x", map.agent.x}, {"y", map.agent.y}, {"facing", to_string(map.agent.facing)}}}}},
          {"state",
           {{"agent", {state.agent.x, state.agent.y, to_string(state.agent.facing)}},
            {"blocks", cells}}}};
}

}  // namespace

std::vector<MessageChannel> scene_channels() {
  const json pose_in_frame =
      object_schema("foxglove.PoseInFrame",
                    {{"timestamp", time_schema()}, {"frame_id", text()}, {"pose", pose_schema()}});
  const json frame_transform =
      object_schema("foxglove.FrameTransform", {{"timestamp", time_schema()},
                                                {"parent_frame_id", text()},
                                                {"child_frame_id", text()},
                                                {"translation", vector3_schema()},
                                                {"rotation", quaternion_schema()}});
  const json velocity = object_schema(
      "strata.Velocity",
      {{"timestamp", time_schema()}, {"linear_mps", number()}, {"angular_radps", number()}});
  const json primitive = object_schema("strata.Primitive", {{"timestamp", time_schema()},
                                                            {"command_id", text()},
                                                            {"index", integer()},
                                                            {"action", text()},
                                                            {"plan_steps", integer()}});
  const json hypothesis = {
      {"type", "object"},
      {"properties", {{"level", text()}, {"lifted", text()}, {"probability", number()}}}};
  const json goal = {{"type", "object"},
                     {"properties",
                      {{"level", text()},
                       {"lifted", text()},
                       {"grounded", text()},
                       {"reached", {{"type", "boolean"}}},
                       {"failure_kind", text()},
                       {"failure_detail", text()},
                       {"steps", integer()}}}};
  const json command_log = object_schema("strata.CommandLog", {{"timestamp", time_schema()},
                                                               {"kind", text()},
                                                               {"id", text()},
                                                               {"text", text()},
                                                               {"status", text()},
                                                               {"message", text()},
                                                               {"hypotheses", array_of(hypothesis)},
                                                               {"goals", array_of(goal)},
                                                               {"failure_kind", text()}});
  const json world = object_schema(
      "strata.World", {{"map", {{"type", "object"}}}, {"state", {{"type", "object"}}}});
  return {
      channel(SceneChannel::kMap, "/strata/map", "foxglove.SceneUpdate", scene_update_schema()),
      channel(SceneChannel::kPose, "/strata/pose", "foxglove.PoseInFrame", pose_in_frame),
      channel(SceneChannel::kTransform, "/tf", "foxglove.FrameTransform", frame_transform),
      channel(SceneChannel::kVelocity, "/strata/velocity", "strata.Velocity", velocity),
      channel(SceneChannel::kPlan, "/strata/plan", "foxglove.SceneUpdate", scene_update_schema()),
      channel(SceneChannel::kPrimitive, "/strata/primitive", "strata.Primitive", primitive),
      channel(SceneChannel::kCommandLog, "/strata/command_log", "strata.CommandLog", command_log),
      channel(SceneChannel::kWorld, "/strata/world", "strata.World", world)};
}

void parse_world_message(const std::string& payload, WorldMap* map, WorldState* state) {
  try {
    const json message = json::parse(payload);
    const json& in = message.at("map");
    const auto rect = [](const json& r) {
      return Rect{r.at(0).get<int>(), r.at(1).get<int>(), r.at(2).get<int>(), r.at(3).get<int>()};
    };
    *map = WorldMap{};
    map->name = in.at("name").get<std::string>();
    map->width = in.at("width").get<int>();
    map->height = in.at("height").get<int>();
    map->cell_size_m = in.at("cell_size_m").get<double>();
    for (const json& room : in.at("rooms"))
      map->rooms.push_back({room.at("name"), room.at("colour"), rect(room.at("bounds")), {}});
    for (const json& door : in.at("doors"))
      map->doors.push_back({door.at("name"), rect(door.at("bounds")), door.at("locked")});
    for (const json& block : in.at("blocks"))
      map->blocks.push_back(
          {block.at("name"), block.at("shape"), block.at("colour"), block.at("x"), block.at("y")});
    map->agent.x = in.at("agent").at("x");
    map->agent.y = in.at("agent").at("y");
    map->agent.facing = parse_facing(in.at("agent").at("facing")).value_or(Facing::kSouth);
    const json& now = message.at("state");
    *state = WorldState{};
    state->agent = {now.at("agent").at(0), now.at("agent").at(1),
                    parse_facing(now.at("agent").at(2)).value_or(Facing::kSouth)};
    for (const json& cell : now.at("blocks")) state->blocks.push_back({cell.at(0), cell.at(1)});
  } catch (const json::exception& error) {
    throw std::invalid_argument(std::string("not a strata.World message: ") + error.what());
  }
}

SceneStream::SceneStream(WorldMap map, std::vector<PublishesChannels*> sinks)
    : map_(std::move(map)), sinks_(std::move(sinks)), sink_failed_(sinks_.size(), false) {}

SceneStream::~SceneStream() = default;

void SceneStream::publish(SceneChannel channel, const std::string& payload) {
  for (std::size_t i = 0; i < sinks_.size(); ++i) {
    if (sink_failed_[i]) continue;
    try {
      sinks_[i]->publish_message(static_cast<std::uint16_t>(channel), now_ns_, payload);
    } catch (const std::exception& error) {
      // A full disk must not stop the robot: say so once and stop feeding that sink.
      sink_failed_[i] = true;
      std::cerr << "[scene] a sink failed and gets no more messages: " << error.what() << "\n";
    }
  }
}

void SceneStream::flush_sinks() {
  for (std::size_t i = 0; i < sinks_.size(); ++i) {
    if (sink_failed_[i]) continue;
    try {
      sinks_[i]->flush_streams();
    } catch (const std::exception& error) {
      sink_failed_[i] = true;
      std::cerr << "[scene] a sink failed and gets no more messages: " << error.what() << "\n";
    }
  }
}

void SceneStream::flush() {
  const std::lock_guard<std::mutex> lock(mutex_);
  flush_sinks();
}

void SceneStream::publish_map(const WorldState& state) {
  last_state_ = state;
  json update = {{"deletions", json::array()},
                 {"entities", json::array({map_entity(map_, state, now_ns_)})}};
  publish(SceneChannel::kMap, update.dump());
  publish(SceneChannel::kWorld, world_json(map_, state).dump());
}

void SceneStream::start(const WorldState& state) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::vector<MessageChannel> channels = scene_channels();
  for (PublishesChannels* sink : sinks_) sink->advertise_channels(channels);
  publish_map(state);
}

void SceneStream::sample(const BodySample& sample) {
  const std::lock_guard<std::mutex> lock(mutex_);
  // A body clock that went back (a reset) continues from where the recording was.
  if (sample.sim_time_s + 1e-9 < last_sample_s_) clock_offset_s_ += last_sample_s_;
  last_sample_s_ = sample.sim_time_s;
  const auto time_ns =
      static_cast<std::uint64_t>(std::llround((clock_offset_s_ + sample.sim_time_s) * 1e9));
  now_ns_ = std::max(now_ns_, time_ns);
  // The body's rate makes these the bulk of the messages: formatted directly, not via a DOM.
  const BodyPose& pose = sample.pose;
  const std::string time = "{\"timestamp\":{\"sec\":" + std::to_string(now_ns_ / 1000000000ull) +
                           ",\"nsec\":" + std::to_string(now_ns_ % 1000000000ull) + "},";
  const std::string x = number_text(pose.x_m), y = number_text(pose.y_m);
  const std::string rotation = "{\"x\":0,\"y\":0,\"z\":" + number_text(std::sin(pose.yaw_rad / 2)) +
                               ",\"w\":" + number_text(std::cos(pose.yaw_rad / 2)) + "}";
  publish(SceneChannel::kPose, time + "\"frame_id\":\"map\",\"pose\":{\"position\":{\"x\":" + x +
                                   ",\"y\":" + y + ",\"z\":0},\"orientation\":" + rotation + "}}");
  publish(
      SceneChannel::kTransform,
      time +
          "\"parent_frame_id\":\"map\",\"child_frame_id\":\"base_link\",\"translation\":{\"x\":" +
          x + ",\"y\":" + y + ",\"z\":0},\"rotation\":" + rotation + "}");
  publish(SceneChannel::kVelocity,
          time + "\"linear_mps\":" + number_text(sample.linear_velocity_mps) +
              ",\"angular_radps\":" + number_text(sample.angular_velocity_radps) + "}");
}

void SceneStream::plan(const std::string& command_id, const WorldState& start,
                       const std::vector<PlanStep>& steps) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const double cell = map_.cell_size_m;
  json points =
      json::array({point((start.agent.x + 0.5) * cell, (start.agent.y + 0.5) * cell, 0.1)});
  for (const PlanStep& step : steps)
    points.push_back(
        point((step.expected.agent.x + 0.5) * cell, (step.expected.agent.y + 0.5) * cell, 0.1));
  json line = {{"type", 0},  // LINE_STRIP
               {"pose", pose_at(0, 0, 0)},
               {"thickness", 0.06 * cell},
               {"scale_invariant", false},
               {"points", points},
               {"color", rgba(0.1, 0.7, 0.2, 0.9)},
               {"colors", json::array()},
               {"indices", json::array()}};
  json plan_entity = entity("plan", "map", now_ns_);
  plan_entity["metadata"] =
      json::array({{{"key", "command_id"}, {"value", command_id}},
                   {{"key", "steps"}, {"value", std::to_string(steps.size())}}});
  plan_entity["lines"] = json::array({line});
  for (const char* empty :
       {"arrows", "cubes", "spheres", "cylinders", "triangles", "texts", "models"})
    plan_entity[empty] = json::array();
  publish(SceneChannel::kPlan,
          json{{"deletions", json::array()}, {"entities", json::array({plan_entity})}}.dump());
}

void SceneStream::primitive(const std::string& command_id, std::size_t index,
                            PrimitiveAction action) {
  const std::lock_guard<std::mutex> lock(mutex_);
  publish(SceneChannel::kPrimitive, json{{"timestamp", stamp(now_ns_)},
                                         {"command_id", command_id},
                                         {"index", index},
                                         {"action", to_string(action)}}
                                        .dump());
}

void SceneStream::state(const WorldState& observed) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (observed.blocks != last_state_.blocks) publish_map(observed);
  last_state_ = observed;
}

void SceneStream::status(const std::string& command_id, CommandStatus status,
                         const std::string& message) {
  const std::lock_guard<std::mutex> lock(mutex_);
  // The robot stops to plan: the pose it stopped at goes out now, not after the live view's
  // hold-back for a newer sample (a planning pause is longer than that hold-back).
  if (status == CommandStatus::kPlanning) flush_sinks();
  publish(SceneChannel::kCommandLog, json{{"timestamp", stamp(now_ns_)},
                                          {"kind", "status"},
                                          {"id", command_id},
                                          {"status", to_string(status)},
                                          {"message", message}}
                                         .dump(-1, ' ', false, json::error_handler_t::replace));
}

void SceneStream::result(const CommandResult& result) {
  const std::lock_guard<std::mutex> lock(mutex_);
  flush_sinks();  // the run's last pose reaches the view before its result
  json hypotheses = json::array();
  if (!result.lifted.empty())
    hypotheses.push_back(
        {{"level", result.level}, {"lifted", result.lifted}, {"probability", result.probability}});
  for (const CommandAlternative& alternative : result.alternatives) {
    json entry = {{"level", alternative.level},
                  {"lifted", alternative.lifted},
                  {"probability", alternative.probability}};
    if (!alternative.then.empty()) {
      entry["then"] = json::array();
      for (const CommandAlternativeGoal& goal : alternative.then)
        entry["then"].push_back({{"level", goal.level}, {"lifted", goal.lifted}});
    }
    hypotheses.push_back(std::move(entry));
  }
  json goals = json::array();
  std::string failure_kind = "none";
  for (const CommandGoalResult& goal : result.goals) {
    goals.push_back({{"level", goal.level},
                     {"lifted", goal.lifted},
                     {"grounded", goal.grounded},
                     {"reached", goal.reached},
                     {"failure_kind", goal.failure_kind},
                     {"failure_detail", goal.failure_detail},
                     {"steps", goal.steps}});
    if (!goal.reached && failure_kind == "none") failure_kind = goal.failure_kind;
  }
  if (result.status == CommandStatus::kRejected) failure_kind = to_string(FailureKind::kRejected);
  publish(SceneChannel::kCommandLog, json{{"timestamp", stamp(now_ns_)},
                                          {"kind", "result"},
                                          {"id", result.id},
                                          {"text", result.text},
                                          {"status", to_string(result.status)},
                                          {"message", result.message},
                                          {"hypotheses", hypotheses},
                                          {"goals", goals},
                                          {"failure_kind", failure_kind}}
                                         .dump(-1, ' ', false, json::error_handler_t::replace));
}

}  // namespace strata
