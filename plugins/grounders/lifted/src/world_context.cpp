// A world's layout as the lifted grounder reads it, computed once (see world_context.hpp).
#include "strata_lifted/world_context.hpp"

#include "strata_lifted/mentions.hpp"

namespace strata::lifted {

WorldLayoutKey WorldLayoutKey::of(const GroundingWorld& world) {
  WorldLayoutKey key;
  for (const RoomSpec& room : world.map.rooms)
    key.rooms_.push_back({room.name, room.colour, room.bounds});
  for (const DoorSpec& door : world.map.doors) key.doors_.push_back({door.name, door.bounds});
  for (const BlockSpec& block : world.map.blocks) key.blocks_.push_back(block.name);
  key.agent_ = world.map.agent.name;
  key.agent_x_ = world.state.agent.x;
  key.agent_y_ = world.state.agent.y;
  return key;
}

bool WorldLayoutKey::matches(const GroundingWorld& world) const {
  const WorldMap& map = world.map;
  if (map.rooms.size() != rooms_.size() || map.doors.size() != doors_.size() ||
      map.blocks.size() != blocks_.size() || map.agent.name != agent_ ||
      world.state.agent.x != agent_x_ || world.state.agent.y != agent_y_)
    return false;
  for (std::size_t r = 0; r < rooms_.size(); ++r) {
    const RoomSpec& room = map.rooms[r];
    if (room.name != rooms_[r].name || room.colour != rooms_[r].colour ||
        !(room.bounds == rooms_[r].bounds))
      return false;
  }
  for (std::size_t d = 0; d < doors_.size(); ++d)
    if (map.doors[d].name != doors_[d].name || !(map.doors[d].bounds == doors_[d].bounds))
      return false;
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    if (map.blocks[b].name != blocks_[b]) return false;
  return true;
}

GroundingWorld WorldLayoutKey::skeleton() const {
  GroundingWorld world;
  for (const Room& room : rooms_) {
    RoomSpec spec;
    spec.name = room.name;
    spec.colour = room.colour;
    spec.bounds = room.bounds;
    world.map.rooms.push_back(spec);
  }
  for (const Door& door : doors_) {
    DoorSpec spec;
    spec.name = door.name;
    spec.bounds = door.bounds;
    world.map.doors.push_back(spec);
  }
  for (const std::string& name : blocks_) {
    BlockSpec spec;
    spec.name = name;
    world.map.blocks.push_back(spec);
  }
  world.map.agent.name = agent_;
  world.state.agent.x = agent_x_;
  world.state.agent.y = agent_y_;
  return world;
}

WorldContext make_world_context(const GroundingWorld& world, const RegionClasses& regions,
                                const std::string& training_layout) {
  WorldContext context;
  context.key = WorldLayoutKey::of(world);
  const GroundingWorld skeleton = context.key.skeleton();
  const WorldMap& map = skeleton.map;
  context.literals = layout_signature(skeleton) == training_layout;
  context.agent_room = room_at(map, skeleton.state.agent.x, skeleton.state.agent.y);
  context.door_rooms = door_rooms(map);
  for (const RoomSpec& room : map.rooms)
    context.room_class.push_back(regions.literal_class(room.name).value_or(-1));
  for (const DoorSpec& door : map.doors)
    context.door_class.push_back(regions.literal_class(door.name).value_or(-1));
  const int rooms = static_cast<int>(map.rooms.size());
  for (const std::string& name : regions.literals()) {
    LiteralMeaning meaning;
    meaning.door = name.rfind("door", 0) == 0;
    if (meaning.door) context.door_literal_classes.push_back(*regions.literal_class(name));
    for (int r = 0; r < rooms; ++r)
      if (map.rooms[r].name == name) meaning.regions.push_back(r);
    for (int d = 0; d < static_cast<int>(map.doors.size()); ++d)
      if (map.doors[d].name == name) meaning.regions.push_back(rooms + d);
    context.literal_meanings.push_back(std::move(meaning));
  }
  for (std::size_t r = 0; r < map.rooms.size(); ++r)
    context.region_names.push_back(lifted_room_name(map, r));
  for (const DoorSpec& door : map.doors) context.region_names.push_back(door.name);
  for (const RoomSpec& room : map.rooms) context.place_tokens.push_back(place_token(room));
  for (int level = 0; level < kNumLevels; ++level) {
    GoalGrammar& grammar = context.grammars[level];
    grammar.level = static_cast<Level>(level);
    grammar.agent = map.agent.name;
    for (const BlockSpec& block : map.blocks) grammar.blocks.push_back(block.name);
  }
  return context;
}

}  // namespace strata::lifted
