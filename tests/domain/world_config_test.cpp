// World config files: the shipped worlds load; every kind of mistake is a ConfigError that
// names the file, the line and the key.
#include <gtest/gtest.h>

#include <sstream>

#include "domain_test_support.hpp"
#include "strata/grounder.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata {
namespace {

// Line numbers below refer to this text (line 1 = "name: test").
constexpr const char* kBase = R"(name: test
grid: {width: 9, height: 9, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: red,   top: 4, left: 0, bottom: 0, right: 8}
  - {name: room1, colour: green, top: 8, left: 0, bottom: 4, right: 4}
  - {name: room2, colour: blue,  top: 8, left: 4, bottom: 4, right: 8}
doors:
  - {name: door0, top: 4, left: 6, bottom: 4, right: 6}
  - {name: door1, top: 4, left: 2, bottom: 4, right: 2}
blocks:
  - {name: block0, shape: chair, colour: red, x: 2, y: 2}
agent: {name: agent0, x: 6, y: 6, facing: south}
planners:
  amdp: {plugin: amdp, heuristic: manhattan}
  base: {plugin: brtdp}
grounders:
  single_rnn: {plugin: single_rnn, model: ../models/x.model}
bodies:
  grid: {plugin: grid, slip: 0.1}
defaults: {planner: amdp, grounder: single_rnn, body: grid}
run: {max_steps: 255, max_replans: 20, min_confidence: 0.0}
)";

// kBase with line `line` (1-based) replaced by `text` ("" deletes it).
std::string with_line(int line, const std::string& text) {
  std::istringstream in(kBase);
  std::string out;
  int number = 0;
  for (std::string current; std::getline(in, current);) {
    ++number;
    if (number == line) {
      if (!text.empty()) out += text + "\n";
    } else {
      out += current + "\n";
    }
  }
  return out;
}

std::string error_of(const std::string& yaml, PluginLoader* loader = nullptr) {
  try {
    parse_world_config(yaml, "worlds/test.yaml", loader);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "no error";
}

#define EXPECT_STARTS_WITH(text, prefix) EXPECT_EQ((text).rfind(prefix, 0), 0u) << (text)
#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(WorldConfigTest, BaseTextParses) {
  const WorldConfig config = parse_world_config(kBase, "worlds/test.yaml", nullptr);
  EXPECT_EQ(config.map.name, "test");
  EXPECT_EQ(config.map.rooms.size(), 3u);
  EXPECT_EQ(config.map.rooms[2].colour, "blue");
  EXPECT_EQ(config.map.doors[1].bounds, (Rect{4, 2, 4, 2}));
  EXPECT_EQ(config.map.agent.facing, Facing::kSouth);
  EXPECT_DOUBLE_EQ(config.map.cell_size_m, 0.3048);
  EXPECT_EQ(config.default_planner, "amdp");
  EXPECT_EQ(config.planners.at("amdp").line, 14);
  EXPECT_EQ(std::get<std::string>(config.planners.at("amdp").parameters.at("heuristic")),
            "manhattan");
  EXPECT_DOUBLE_EQ(std::get<double>(config.bodies.at("grid").parameters.at("slip")), 0.1);
  EXPECT_FALSE(config.planners.at("amdp").validated);
  EXPECT_EQ(config.grounders.at("single_rnn").model_file, std::filesystem::path("models/x.model"));
  EXPECT_TRUE(config.grounders.at("single_rnn").parameters.empty());
  EXPECT_EQ(config.instance(PluginKind::kPlanner, "base").plugin, "brtdp");
  EXPECT_THROW(config.instance(PluginKind::kPlanner, "nh"), ConfigError);
}

TEST(WorldConfigTest, ShippedWorldsLoad) {
  for (const std::string name : {"cleanup", "cleanup_large", "cleanup_recoloured", "four_rooms"}) {
    const WorldConfig config = load_world_config(testing::world_file(name), nullptr);
    EXPECT_EQ(config.map.name, name);
    for (const std::string id : {"amdp", "nh", "base"}) {
      ASSERT_EQ(config.planners.count(id), 1u) << name << " lacks planner " << id;
    }
    EXPECT_EQ(config.planners.at("amdp").plugin, "amdp");
    EXPECT_EQ(std::get<std::string>(config.planners.at("amdp").parameters.at("heuristic")),
              "manhattan");
    EXPECT_EQ(config.planners.at("nh").plugin, "amdp");
    EXPECT_EQ(std::get<std::string>(config.planners.at("nh").parameters.at("heuristic")), "none");
    EXPECT_EQ(config.planners.at("base").plugin, "brtdp");
    EXPECT_EQ(config.default_planner, "amdp");
    EXPECT_EQ(config.default_body, "grid");
    // The map is a valid Cleanup World.
    EXPECT_NO_THROW(CleanupHierarchy(config.map, ActionSet::kCardinal)) << name;
  }
  const WorldMap classic = testing::load_map("cleanup");
  EXPECT_EQ(classic.agent.x, 6);
  EXPECT_EQ(classic.agent.y, 6);
  EXPECT_EQ(classic.agent.facing, Facing::kSouth);
  EXPECT_EQ(classic.blocks.at(0).shape, "chair");
  EXPECT_EQ(classic.blocks.at(0).colour, "red");
  EXPECT_EQ(classic.blocks.at(0).x, 2);
  const WorldMap large = testing::load_map("cleanup_large");
  EXPECT_EQ(large.width, 17);
  EXPECT_EQ(large.agent.x, 12);
  EXPECT_EQ(large.blocks.at(0).x, 4);
  EXPECT_GE(testing::load_map("four_rooms").rooms.size(), 4u);
}

// Grounders ground the paper's commands in paper_grounding_world(); it must be the corpus's map.
TEST(WorldConfigTest, PaperGroundingWorldIsTheCleanupWorld) {
  const WorldConfig config = load_world_config(testing::world_file("cleanup"), nullptr);
  const GroundingWorld paper = paper_grounding_world();
  EXPECT_EQ(paper.map.width, config.map.width);
  EXPECT_EQ(paper.map.height, config.map.height);
  ASSERT_EQ(paper.map.rooms.size(), config.map.rooms.size());
  for (std::size_t i = 0; i < paper.map.rooms.size(); ++i) {
    EXPECT_EQ(paper.map.rooms[i].name, config.map.rooms[i].name);
    EXPECT_EQ(paper.map.rooms[i].colour, config.map.rooms[i].colour);
    EXPECT_EQ(paper.map.rooms[i].bounds, config.map.rooms[i].bounds);
    EXPECT_EQ(paper.map.rooms[i].also_called, config.map.rooms[i].also_called);
  }
  ASSERT_EQ(paper.map.doors.size(), config.map.doors.size());
  for (std::size_t i = 0; i < paper.map.doors.size(); ++i) {
    EXPECT_EQ(paper.map.doors[i].name, config.map.doors[i].name);
    EXPECT_EQ(paper.map.doors[i].bounds, config.map.doors[i].bounds);
  }
  ASSERT_EQ(paper.map.blocks.size(), config.map.blocks.size());
  EXPECT_EQ(paper.map.blocks[0].shape, config.map.blocks[0].shape);
  EXPECT_EQ(paper.map.blocks[0].colour, config.map.blocks[0].colour);
  EXPECT_EQ(paper.state, initial_state(config.map));
}

TEST(WorldConfigTest, EveryWorldInTheTreeDefinesThePapersPlannerIds) {
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_dir() / "worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    const WorldConfig config = load_world_config(entry.path(), nullptr);
    const std::string name = entry.path().filename().string();
    ASSERT_EQ(config.planners.count("amdp"), 1u) << name;
    ASSERT_EQ(config.planners.count("nh"), 1u) << name;
    ASSERT_EQ(config.planners.count("base"), 1u) << name;
    EXPECT_EQ(config.planners.at("amdp").plugin, "amdp") << name;
    EXPECT_EQ(config.planners.at("nh").plugin, "amdp") << name;
    EXPECT_EQ(config.planners.at("base").plugin, "brtdp") << name;
    EXPECT_EQ(config.default_planner, "amdp") << name;
    ++worlds;
  }
  EXPECT_GE(worlds, 4);
}

TEST(WorldConfigTest, ShippedWorldsValidateAgainstThePluginsThatAreBuilt) {
  PluginLoader loader;
  std::vector<PluginInfo> found = loader.discover();
  for (const std::string name : {"cleanup", "cleanup_large", "cleanup_recoloured", "four_rooms"}) {
    const WorldConfig config = load_world_config(testing::world_file(name), &loader);
    for (const auto* section :
         {&config.planners, &config.grounders, &config.bodies, &config.bridges}) {
      for (const auto& [id, instance] : *section) {
        bool built = false;
        for (const PluginInfo& info : found)
          built = built || (info.kind == instance.kind && info.name == instance.plugin);
        EXPECT_EQ(instance.validated, built) << name << ": " << id;
        if (built) {
          EXPECT_NO_THROW(require_validated(config, instance, loader)) << name << ": " << id;
        }
      }
    }
    EXPECT_TRUE(config.bodies.at("grid").validated) << "the grid body is built with this test";
  }
}

TEST(WorldConfigTest, UnfoundPluginIsReportedWhenRequired) {
  PluginLoader loader;
  const WorldConfig config = parse_world_config(with_line(15, "  base: {plugin: no_such_planner}"),
                                                "worlds/test.yaml", &loader);
  const PluginInstanceConfig& base = config.planners.at("base");
  EXPECT_FALSE(base.validated);
  try {
    require_validated(config, base, loader);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    EXPECT_STARTS_WITH(message,
                       "worlds/test.yaml:15: planners.base: plugin 'no_such_planner' not found: ");
  }
}

TEST(WorldConfigTest, PluginParametersAreCheckedAgainstTheSchema) {
  PluginLoader loader;
  const std::string unknown =
      error_of(with_line(19, "  grid: {plugin: grid, slipp: 0.1}"), &loader);
  EXPECT_STARTS_WITH(unknown, "worlds/test.yaml:19: bodies.grid.slipp: unknown parameter");
  EXPECT_CONTAINS(unknown, "slip, seed");
  const std::string range = error_of(with_line(19, "  grid: {plugin: grid, slip: 1.5}"), &loader);
  EXPECT_STARTS_WITH(range, "worlds/test.yaml:19: bodies.grid.slip: ");
  EXPECT_CONTAINS(range, "1.5");
  const std::string type = error_of(with_line(19, "  grid: {plugin: grid, seed: seven}"), &loader);
  EXPECT_STARTS_WITH(type, "worlds/test.yaml:19: bodies.grid.seed: ");
  EXPECT_CONTAINS(type, "int");
  const WorldConfig config = parse_world_config(with_line(19, "  grid: {plugin: grid, seed: 3}"),
                                                "worlds/test.yaml", &loader);
  EXPECT_TRUE(config.bodies.at("grid").validated);
  EXPECT_EQ(std::get<std::int64_t>(config.bodies.at("grid").parameters.at("seed")), 3);
}

struct BadCase {
  int line;
  std::string replacement;
  std::string expected_prefix;
  std::string expected_part;
};

class WorldConfigErrorTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(WorldConfigErrorTest, NamesFileLineAndKey) {
  const BadCase& bad = GetParam();
  const std::string message = error_of(with_line(bad.line, bad.replacement));
  EXPECT_STARTS_WITH(message, bad.expected_prefix);
  EXPECT_CONTAINS(message, bad.expected_part);
}

INSTANTIATE_TEST_SUITE_P(
    Mistakes, WorldConfigErrorTest,
    ::testing::Values(
        BadCase{2, "grid: {width: 9, height: 9, cell_size: 0.3}",
                "worlds/test.yaml:2: grid.cell_size: unknown key", "width, height, cell_size_m"},
        BadCase{2, "grid: {width: nine, height: 9}",
                "worlds/test.yaml:2: grid.width: 'nine' is not an integer", "[1, 1024]"},
        BadCase{2, "grid: {width: 9}", "worlds/test.yaml:2: grid: missing key 'height'",
                "cells along y"},
        BadCase{2, "grid: {width: 9, height: 9, cell_size_m: -1}",
                "worlds/test.yaml:2: grid.cell_size_m: ", "is not a number in (0"},
        BadCase{1, "nam: test", "worlds/test.yaml:1: nam: unknown key", "name, grid, rooms"},
        BadCase{1, "", "worlds/test.yaml:1: missing key 'name'", "the world's name"},
        BadCase{
            5,
            "  - {name: room1, colour: green, top: 8, left: 0, bottom: 4, right: 4, locked: true}",
            "worlds/test.yaml:5: rooms[1].locked: unknown key", "colour"},
        BadCase{5, "  - {name: room1, colour: green, top: 8, left: 0, bottom: 4, right: 9}",
                "worlds/test.yaml:5: rooms[1] (room1): ", "outside the 9x9 grid"},
        BadCase{5, "  - {name: room0, colour: green, top: 8, left: 0, bottom: 4, right: 4}",
                "worlds/test.yaml:5: rooms[1] (room0): duplicate name", "room0"},
        BadCase{5, "  - {name: room1, colour: green, top: 8, left: 0, bottom: 2, right: 4}",
                "worlds/test.yaml:4: rooms[0] (room0): interior overlaps", "room1"},
        BadCase{5, "  - {name: room1, top: 8, left: 0, bottom: 4, right: 4}",
                "worlds/test.yaml:5: rooms[1]: missing key 'colour'", "colour word"},
        BadCase{8, "  - {name: door0, top: 3, left: 6, bottom: 3, right: 6}",
                "worlds/test.yaml:8: doors[0] (door0): cell (6,3) is inside a room",
                "room boundary"},
        BadCase{8, "  - {name: door0, top: 4, left: 6, bottom: 4, right: 6, locked: maybe}",
                "worlds/test.yaml:8: doors[0].locked: 'maybe' is not true or false", "maybe"},
        BadCase{11, "  - {name: block0, shape: chair, colour: red, x: 0, y: 2}",
                "worlds/test.yaml:11: blocks[0] (block0): cell (0,2) is a wall",
                "inside a room or a door"},
        BadCase{11, "  - {name: block0, shape: chair, colour: red, x: 6, y: 6}",
                "worlds/test.yaml:11: blocks[0] (block0): cell (6,6) is the agent's cell", "agent"},
        BadCase{11,
                "  - {name: block0, shape: chair, colour: red, x: 2, y: 2}\n  - {name: block1, "
                "shape: basket, colour: red, x: 2, y: 2}",
                "worlds/test.yaml:12: blocks[1] (block1): cell (2,2) already holds block 'block0'",
                "overlap"},
        BadCase{
            11, "  - {name: block0, shape: chair, colour: red, x: 2, y: 20}",
            "worlds/test.yaml:11: blocks[0] (block0): cell (2,20) is a wall or outside the grid",
            "inside a room"},
        BadCase{11, "  - {name: block0, shape: chair, colour: red, x: 2, y: -1}",
                "worlds/test.yaml:11: blocks[0].y: '-1' is not an integer", "[0, 1023]"},
        BadCase{12, "agent: {name: agent0, x: 4, y: 6, facing: south}",
                "worlds/test.yaml:12: agent: cell (4,6) is a wall", "inside a room"},
        BadCase{12, "agent: {name: agent0, x: 6, y: 6, facing: up}",
                "worlds/test.yaml:12: agent.facing: 'up'", "north, south, east or west"},
        BadCase{14, "  amdp: {heuristic: manhattan}",
                "worlds/test.yaml:14: planners.amdp: missing key 'plugin'", "plugin's name"},
        BadCase{14, "  amdp: {plugin: amdp, heuristic: [a, b]}",
                "worlds/test.yaml:14: planners.amdp.heuristic: ", "expected a single value"},
        BadCase{14, "  amdp: {plugin: amdp, plugin: brtdp}",
                "worlds/test.yaml:14: planners.amdp.plugin: duplicate key", "duplicate"},
        BadCase{20, "defaults: {planner: nh, grounder: single_rnn, body: grid}",
                "worlds/test.yaml:20: defaults.planner: 'nh' is not defined in planners",
                "amdp, base"},
        BadCase{20, "defaults: {planner: amdp, grounder: single_rnn}",
                "worlds/test.yaml:20: defaults: missing key 'body'", "bodies"},
        BadCase{21, "run: {max_steps: 0}",
                "worlds/test.yaml:21: run.max_steps: '0' is not an integer", "[1, 1000000]"},
        BadCase{21, "run: {min_confidence: 1.5}", "worlds/test.yaml:21: run.min_confidence: '1.5'",
                "[0, 1]"},
        BadCase{21, "run: {max_steps: 10", "worlds/test.yaml:", "YAML syntax error"}));

// Issue 11 item 17: maps that loaded before and failed later (or never worked) are refused at
// load, naming the line of the room or door.
INSTANTIATE_TEST_SUITE_P(
    Issue11Item17UnjoinedRooms, WorldConfigErrorTest,
    ::testing::Values(
        // A door in room0's bottom wall, the outside of the map.
        BadCase{8, "  - {name: door0, top: 0, left: 6, bottom: 0, right: 6}",
                "worlds/test.yaml:8: doors[0] (door0): top 0, left 6, bottom 0, right 6 does not "
                "join two rooms",
                "outer wall"},
        // A door in room0's right wall: a room's interior on one side only.
        BadCase{8, "  - {name: door0, top: 2, left: 8, bottom: 2, right: 8}",
                "worlds/test.yaml:8: doors[0] (door0): ", "does not join two rooms"},
        BadCase{8, "  - {name: door0, top: 4, left: 4, bottom: 4, right: 4}",
                "worlds/test.yaml:8: doors[0] (door0): cell (4,4) is a corner of room 'room1'",
                "not on a corner"},
        BadCase{6, "  - {name: room2, colour: red,  top: 8, left: 4, bottom: 4, right: 8}",
                "worlds/test.yaml:6: rooms[2] (room2): colour 'red' is also room 'room0''s",
                "its own colour"},
        BadCase{8, "", "worlds/test.yaml:6: rooms[2] (room2): no door joins this room",
                "every room needs a door"}));

TEST(WorldConfigTest, Issue11Item17OneRoomNeedsNoDoorAndWideDoorsJoinRooms) {
  // A single room has nothing to join; a two-cell door in a shared wall joins both rooms.
  const std::string single = R"(name: one
grid: {width: 5, height: 5}
rooms:
  - {name: room0, colour: red, top: 4, left: 0, bottom: 0, right: 4}
agent: {name: agent0, x: 2, y: 2}
planners: {amdp: {plugin: amdp}}
bodies: {grid: {plugin: grid}}
defaults: {planner: amdp, body: grid}
)";
  EXPECT_EQ(error_of(single), "no error");
  EXPECT_EQ(error_of(with_line(8, "  - {name: door0, top: 4, left: 5, bottom: 4, right: 6}")),
            "no error");
}

TEST(WorldConfigTest, Issue11Item16DeeplyNestedYamlSaysNestingNotBadFile) {
  for (const std::string& deep : {std::string(5000, '['), "name: " + std::string(5000, '{')}) {
    const std::string message = error_of(deep);
    EXPECT_STARTS_WITH(message, "worlds/test.yaml:1: YAML nesting deeper than");
    EXPECT_EQ(message.find("bad file"), std::string::npos) << message;
  }
}

TEST(WorldConfigTest, Issue11Item9DevZeroIsRefusedAsNotARegularFile) {
  try {
    load_world_config("/dev/zero", nullptr);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              "/dev/zero: cannot read the world file: it is a character device, expected a "
              "regular file");
  }
}

TEST(WorldConfigTest, NonMappingDocumentsAreErrors) {
  EXPECT_STARTS_WITH(error_of(""), "worlds/test.yaml:1: expected a YAML mapping");
  EXPECT_STARTS_WITH(error_of("- a\n- b\n"), "worlds/test.yaml:1: expected a YAML mapping");
}

TEST(WorldConfigTest, MissingFileIsAnError) {
  try {
    load_world_config("/nonexistent/world.yaml", nullptr);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_CONTAINS(std::string(error.what()), "/nonexistent/world.yaml: cannot read");
  }
}

}  // namespace
}  // namespace strata
