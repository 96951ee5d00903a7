// The lifted grounder's scoring of one network output in a world: the mass of each world region,
// the single-goal readings of the factored heads, and the joint head's readings mixed in.
#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "strata_lifted/lifted_grounder.hpp"

namespace strata::lifted {

namespace {

// One number per reading (level, move, agent region, block, block region), for lookups.
std::uint64_t reading_key(const LiftedReading& reading) {
  const auto field = [](int value) { return static_cast<std::uint64_t>(value + 1); };
  return field(reading.level) | field(reading.move) << 2 | field(reading.block) << 5 |
         field(reading.agent_region) << 16 | field(reading.block_region) << 40;
}

// The doors a door reading means in a world whose door names do not transfer: those joining
// the most rooms the command names, else those of the robot's room.
std::vector<int> doors_meant(const LiftedText& lifted, const GroundingWorld& world) {
  const std::vector<std::vector<int>> joined = door_rooms(world.map);
  std::vector<int> touching(joined.size(), 0);
  int most = 0;
  for (std::size_t d = 0; d < joined.size(); ++d) {
    for (const int room : joined[d]) {
      if (std::find(lifted.slot_rooms.begin(), lifted.slot_rooms.end(), room) !=
          lifted.slot_rooms.end())
        ++touching[d];
    }
    most = std::max(most, touching[d]);
  }
  std::vector<int> doors;
  const int here = room_at(world.map, world.state.agent.x, world.state.agent.y);
  for (std::size_t d = 0; d < joined.size(); ++d) {
    const bool meant = most > 0
                           ? touching[d] == most
                           : std::find(joined[d].begin(), joined[d].end(), here) != joined[d].end();
    if (meant) doors.push_back(static_cast<int>(d));
  }
  return doors;
}

}  // namespace

RegionMasses LiftedGrounder::region_masses(const LiftedText& lifted,
                                           const nn::Matrix<float>& agent_head,
                                           const nn::Matrix<float>& block_head, const int column,
                                           const GroundingWorld& world, const bool literals,
                                           const int preferred_block) const {
  const WorldMap& map = world.map;
  RegionMasses masses;
  if (!literals) masses.meant_doors = doors_meant(lifted, world);
  // Mass of each world region (rooms in map order, then doors) from slots and literals, and
  // whether more of it came from a literal than from a room the command names.
  const auto region_mass = [&](const nn::Matrix<float>& head, std::vector<double>* mass,
                               std::vector<char>* literal) {
    for (std::size_t r = 0; r < map.rooms.size(); ++r) {
      double named = 0.0;
      for (std::size_t s = 0; s < lifted.slot_rooms.size() && s < kMaxSlots; ++s)
        if (lifted.slot_rooms[s] == static_cast<int>(r)) named += head(static_cast<int>(s), column);
      double literal_mass = 0.0;
      if (literals)
        if (const auto c = regions_.literal_class(map.rooms[r].name))
          literal_mass = head(*c, column);
      mass->push_back(named + literal_mass);
      literal->push_back(literal_mass > named ? 1 : 0);
    }
    double door_total = 0.0;  // the network's mass on any door, for doors that do not transfer
    for (const std::string& name : regions_.literals())
      if (name.rfind("door", 0) == 0) door_total += head(*regions_.literal_class(name), column);
    for (std::size_t d = 0; d < map.doors.size(); ++d) {
      double door_mass = 0.0;
      if (literals) {
        if (const auto c = regions_.literal_class(map.doors[d].name)) door_mass = head(*c, column);
      } else if (std::find(masses.meant_doors.begin(), masses.meant_doors.end(),
                           static_cast<int>(d)) != masses.meant_doors.end()) {
        door_mass = door_total / static_cast<double>(masses.meant_doors.size());
      }
      mass->push_back(door_mass);
      literal->push_back(literals ? 1 : 0);
    }
  };
  region_mass(agent_head, &masses.agent, &masses.agent_literal);
  region_mass(block_head, &masses.block, &masses.block_literal);
  for (const BlockMention& mention : lifted.blocks) {
    masses.candidates = blocks_fitting(mention, map);
    if (!masses.candidates.empty()) break;
  }
  if (masses.candidates.empty() && lifted.blocks.empty() && preferred_block >= 0)
    masses.candidates.push_back(preferred_block);
  if (masses.candidates.empty())
    for (int b = 0; b < static_cast<int>(map.blocks.size()); ++b) masses.candidates.push_back(b);
  masses.block_share =
      masses.candidates.empty() ? 0.0 : 1.0 / static_cast<double>(masses.candidates.size());
  return masses;
}

std::vector<LiftedReading> LiftedGrounder::score(const LiftedText& lifted,
                                                 const std::array<nn::Matrix<float>, kHeads>& p,
                                                 const int column, const GroundingWorld& world,
                                                 const bool literals, const int preferred_block,
                                                 const int limit) const {
  const WorldMap& map = world.map;
  const RegionMasses masses = region_masses(lifted, p[kAgentRegionHead], p[kBlockRegionHead],
                                            column, world, literals, preferred_block);
  const std::vector<double>& agent_mass = masses.agent;
  const std::vector<double>& block_mass = masses.block;

  // The `limit` most probable regions of a mass over the first `regions`: a conjunction among
  // the top `limit` readings has each of its two regions among these (the factors are >= 0).
  const auto top_regions = [limit](const std::vector<double>& mass, int regions) {
    std::vector<int> order(static_cast<std::size_t>(regions));
    for (int r = 0; r < regions; ++r) order[static_cast<std::size_t>(r)] = r;
    const std::size_t keep = std::min(order.size(), static_cast<std::size_t>(std::max(1, limit)));
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                      [&](int x, int y) { return mass[x] > mass[y]; });
    order.resize(keep);
    return order;
  };
  const auto sum = [](const std::vector<double>& mass, int regions) {
    double total = 0.0;
    for (int r = 0; r < regions; ++r) total += mass[static_cast<std::size_t>(r)];
    return total;
  };
  double total = 0.0;  // of every reading, the conjunctions not enumerated included
  std::vector<LiftedReading> scored;
  const auto add = [&](double probability, int level, int agent, int block, int block_region) {
    const bool literal = (agent >= 0 && masses.agent_literal[agent] != 0) ||
                         (block >= 0 && masses.block_literal[block_region] != 0);
    scored.push_back({probability, level, -1, agent, block, block_region, literal});
  };
  for (int level = 0; level < kNumLevels; ++level) {
    const double p_level = p[kLevelHead](level, column);
    if (level == 0) {
      for (int move = 0; move < 4; ++move)
        scored.push_back({p_level * p[kTemplateHead](move, column), 0, move});
    }
    const int regions = static_cast<int>(map.rooms.size() + (level == 1 ? map.doors.size() : 0));
    const double p_agent = p_level * p[kTemplateHead](kAgentOnly, column);
    const double p_block = p_level * p[kTemplateHead](kBlockOnly, column) * masses.block_share;
    const double p_both = p_level * p[kTemplateHead](kAgentAndBlock, column) * masses.block_share;
    for (int a = 0; a < regions; ++a) add(p_agent * agent_mass[a], level, a, -1, -1);
    const std::vector<int> top_agent = top_regions(agent_mass, regions);
    const std::vector<int> top_block = top_regions(block_mass, regions);
    for (const int b : masses.candidates) {
      for (int r = 0; r < regions; ++r) add(p_block * block_mass[r], level, -1, b, r);
      for (const int r : top_block)
        for (const int a : top_agent) add(p_both * agent_mass[a] * block_mass[r], level, a, b, r);
    }
    const double agents = sum(agent_mass, regions);
    const double blocks = sum(block_mass, regions);
    total += (level == 0 ? p_level * (1.0 - p[kTemplateHead](kAgentOnly, column) -
                                      p[kTemplateHead](kBlockOnly, column) -
                                      p[kTemplateHead](kAgentAndBlock, column))
                         : 0.0) +
             p_agent * agents +
             static_cast<double>(masses.candidates.size()) *
                 (p_block * blocks + p_both * agents * blocks);
  }
  // Where literal places do not transfer their mass is gone; the rest is the distribution.
  if (!literals && total > 0.0)
    for (LiftedReading& reading : scored) reading.probability /= total;
  if (options_.joint_weight > 0.0 && joint_.size() > 0)
    mix_joint(lifted, p, column, world, literals, masses, literals ? 1.0 : total, &scored);
  return scored;
}

void LiftedGrounder::mix_joint(const LiftedText& lifted,
                               const std::array<nn::Matrix<float>, kHeads>& p, const int column,
                               const GroundingWorld& world, const bool literals,
                               const RegionMasses& masses, const double total,
                               std::vector<LiftedReading>* scored) const {
  const WorldMap& map = world.map;
  const int rooms = static_cast<int>(map.rooms.size());
  // The world regions a region class means at `level`, each with its share of the class.
  const auto class_regions = [&](const int region_class, const int level) {
    std::vector<std::pair<int, double>> meant;
    if (region_class < 0) return meant;
    if (region_class < kMaxSlots) {
      if (region_class < static_cast<int>(lifted.slot_rooms.size()) &&
          lifted.slot_rooms[region_class] >= 0)
        meant.emplace_back(lifted.slot_rooms[region_class], 1.0);
      return meant;
    }
    const std::string& name = regions_.literals()[region_class - kMaxSlots];
    const bool door = name.rfind("door", 0) == 0;
    if (door && level != 1) return meant;
    if (!literals) {
      for (const int d : masses.meant_doors)
        if (door)
          meant.emplace_back(rooms + d, 1.0 / static_cast<double>(masses.meant_doors.size()));
      return meant;
    }
    for (int r = 0; r < rooms; ++r)
      if (map.rooms[r].name == name) meant.emplace_back(r, 1.0);
    for (int d = 0; d < static_cast<int>(map.doors.size()); ++d)
      if (map.doors[d].name == name) meant.emplace_back(rooms + d, 1.0);
    return meant;
  };
  std::vector<LiftedReading> joint;
  std::unordered_map<std::uint64_t, std::size_t> joint_index;
  double joint_total = 0.0;
  const auto add = [&](const LiftedReading& reading) {
    joint_total += reading.probability;
    const auto [at, inserted] = joint_index.try_emplace(reading_key(reading), joint.size());
    if (inserted) {
      joint.push_back(reading);
    } else {
      joint[at->second].probability += reading.probability;
    }
  };
  for (int c = 0; c < joint_.size(); ++c) {
    const double p_class = p[kJointHead](c, column);
    if (p_class < 1e-6) continue;  // below what can change a ranking or a threshold
    const auto& [level, shape, agent_class, block_class] = joint_.structures()[c];
    if (level < 0 || level >= kNumLevels || shape < 0) continue;  // load() refuses these
    if (shape < kAgentOnly) {
      if (level == 0) add({p_class, 0, shape});
      continue;
    }
    const std::vector<std::pair<int, double>> agents =
        shape == kBlockOnly ? std::vector<std::pair<int, double>>{{-1, 1.0}}
                            : class_regions(agent_class, level);
    const std::vector<std::pair<int, double>> blocks = shape == kAgentOnly
                                                           ? std::vector<std::pair<int, double>>{}
                                                           : class_regions(block_class, level);
    for (const auto& [agent, agent_share] : agents) {
      if (shape == kAgentOnly) {
        add({p_class * agent_share, level, -1, agent});
        continue;
      }
      for (const int b : masses.candidates)
        for (const auto& [region, block_share] : blocks)
          add({p_class * agent_share * block_share * masses.block_share, level, -1, agent, b,
               region});
    }
  }
  // Where literal places do not transfer, the joint head's lost mass goes as the factored's.
  const double joint_scale = !literals && joint_total > 0.0 ? 1.0 / joint_total : 1.0;
  const double w = options_.joint_weight;
  std::unordered_map<std::uint64_t, std::size_t> scored_index;
  for (std::size_t i = 0; i < scored->size(); ++i)
    scored_index.emplace(reading_key((*scored)[i]), i);
  std::vector<char> mixed(scored->size(), 0);
  for (const LiftedReading& reading : joint) {
    const double joint_p = reading.probability * joint_scale;
    if (const auto known = scored_index.find(reading_key(reading)); known != scored_index.end()) {
      LiftedReading& same = (*scored)[known->second];
      same.probability = (1.0 - w) * same.probability + w * joint_p;
      mixed[known->second] = 1;
      continue;
    }
    // A conjunction the factored enumeration left out: its factored probability here.
    const double p_level = p[kLevelHead](reading.level, column);
    const double factored = p_level * p[kTemplateHead](kAgentAndBlock, column) *
                            masses.block_share * masses.agent[reading.agent_region] *
                            masses.block[reading.block_region] / (total > 0.0 ? total : 1.0);
    LiftedReading added = reading;
    added.probability = (1.0 - w) * factored + w * joint_p;
    added.literal = masses.agent_literal[reading.agent_region] != 0 ||
                    masses.block_literal[reading.block_region] != 0;
    scored->push_back(added);
    mixed.push_back(1);
  }
  for (std::size_t i = 0; i < mixed.size(); ++i)
    if (!mixed[i]) (*scored)[i].probability *= 1.0 - w;
}

}  // namespace strata::lifted
