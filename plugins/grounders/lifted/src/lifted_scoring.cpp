// The lifted grounder's scoring of one network output in a world: the mass of each world region,
// the single-goal readings of the factored heads, and the joint head's readings mixed in.
#include <algorithm>
#include <cstdint>

#include "strata_lifted/lifted_grounder.hpp"
#include "strata_lifted/reading_index.hpp"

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
std::vector<int> doors_meant(const LiftedText& lifted, const WorldContext& context) {
  const std::vector<std::vector<int>>& joined = context.door_rooms;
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
  for (std::size_t d = 0; d < joined.size(); ++d) {
    const bool meant = most > 0 ? touching[d] == most
                                : std::find(joined[d].begin(), joined[d].end(),
                                            context.agent_room) != joined[d].end();
    if (meant) doors.push_back(static_cast<int>(d));
  }
  return doors;
}

// The world regions one region class means at a level (each `offset` + regions[i]), all with
// the same share of the class's mass.
struct ClassRegions {
  const int* regions = nullptr;
  std::size_t count = 0;
  int offset = 0;
  double share = 1.0;
};

ClassRegions class_regions(const int region_class, const int level, const LiftedText& lifted,
                           const WorldContext& context, const RegionMasses& masses,
                           const int rooms) {
  ClassRegions meant;
  if (region_class < 0) return meant;
  if (region_class < kMaxSlots) {
    if (region_class < static_cast<int>(lifted.slot_rooms.size()) &&
        lifted.slot_rooms[region_class] >= 0) {
      meant.regions = &lifted.slot_rooms[region_class];
      meant.count = 1;
    }
    return meant;
  }
  const LiteralMeaning& literal = context.literal_meanings[region_class - kMaxSlots];
  if (literal.door && level != 1) return meant;
  if (!context.literals) {
    if (literal.door && !masses.meant_doors.empty()) {
      meant.regions = masses.meant_doors.data();
      meant.count = masses.meant_doors.size();
      meant.offset = rooms;
      meant.share = 1.0 / static_cast<double>(masses.meant_doors.size());
    }
    return meant;
  }
  meant.regions = literal.regions.data();
  meant.count = literal.regions.size();
  return meant;
}

// What mix_joint needs on every call, kept by each thread between calls so that mixing
// allocates nothing once they have grown.
struct MixScratch {
  std::vector<LiftedReading> joint;  // the joint head's readings, merged by key
  ReadingIndex joint_index;          // key -> position in `joint`
  ReadingIndex scored_index;         // key -> position in the factored readings
  std::vector<char> mixed;           // per factored reading: the joint head's share is in
};

MixScratch& mix_scratch() {
  thread_local MixScratch scratch;
  return scratch;
}

}  // namespace

RegionMasses LiftedGrounder::region_masses(const LiftedText& lifted,
                                           const nn::Matrix<float>& agent_head,
                                           const nn::Matrix<float>& block_head, const int column,
                                           const GroundingWorld& world, const WorldContext& context,
                                           const int preferred_block) const {
  const WorldMap& map = world.map;
  const bool literals = context.literals;
  RegionMasses masses;
  if (!literals) masses.meant_doors = doors_meant(lifted, context);
  // Mass of each world region (rooms in map order, then doors) from slots and literals, and
  // whether more of it came from a literal than from a room the command names.
  const auto region_mass = [&](const nn::Matrix<float>& head, std::vector<double>* mass,
                               std::vector<char>* literal) {
    mass->reserve(map.rooms.size() + map.doors.size());
    literal->reserve(map.rooms.size() + map.doors.size());
    for (std::size_t r = 0; r < map.rooms.size(); ++r) {
      double named = 0.0;
      for (std::size_t s = 0; s < lifted.slot_rooms.size() && s < kMaxSlots; ++s)
        if (lifted.slot_rooms[s] == static_cast<int>(r)) named += head(static_cast<int>(s), column);
      double literal_mass = 0.0;
      if (literals && context.room_class[r] >= 0)
        literal_mass = head(context.room_class[r], column);
      mass->push_back(named + literal_mass);
      literal->push_back(literal_mass > named ? 1 : 0);
    }
    double door_total = 0.0;  // the network's mass on any door, for doors that do not transfer
    for (const int c : context.door_literal_classes) door_total += head(c, column);
    for (std::size_t d = 0; d < map.doors.size(); ++d) {
      double door_mass = 0.0;
      if (literals) {
        if (context.door_class[d] >= 0) door_mass = head(context.door_class[d], column);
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
                                                 const WorldContext& context,
                                                 const int preferred_block, const int limit) const {
  const WorldMap& map = world.map;
  const bool literals = context.literals;
  const RegionMasses masses = region_masses(lifted, p[kAgentRegionHead], p[kBlockRegionHead],
                                            column, world, context, preferred_block);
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
    // The moves' mass as their sum: 1 minus the other templates' loses every digit when the
    // moves are nearly all that transfers (a route told step by step in another building).
    double moves = 0.0;
    if (level == 0)
      for (int move = 0; move < 4; ++move) moves += p[kTemplateHead](move, column);
    total += p_level * moves + p_agent * agents +
             static_cast<double>(masses.candidates.size()) *
                 (p_block * blocks + p_both * agents * blocks);
  }
  // Where literal places do not transfer their mass is gone; the rest is the distribution.
  if (!literals && total > 0.0)
    for (LiftedReading& reading : scored) reading.probability /= total;
  if (options_.joint_weight > 0.0 && joint_.size() > 0)
    mix_joint(lifted, p, column, world, context, masses, literals ? 1.0 : total, &scored);
  return scored;
}

void LiftedGrounder::mix_joint(const LiftedText& lifted,
                               const std::array<nn::Matrix<float>, kHeads>& p, const int column,
                               const GroundingWorld& world, const WorldContext& context,
                               const RegionMasses& masses, const double total,
                               std::vector<LiftedReading>* scored) const {
  const int rooms = static_cast<int>(world.map.rooms.size());
  MixScratch& scratch = mix_scratch();
  std::vector<LiftedReading>& joint = scratch.joint;
  joint.clear();
  scratch.joint_index.clear(scored->size());
  double joint_total = 0.0;
  const auto add = [&](const LiftedReading& reading) {
    joint_total += reading.probability;
    const std::size_t at = scratch.joint_index.find_or_insert(reading_key(reading), joint.size());
    if (at == joint.size()) {
      joint.push_back(reading);
    } else {
      joint[at].probability += reading.probability;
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
    // A block-only structure has one agent "region": none.
    const int no_agent = -1;
    const ClassRegions agents =
        shape == kBlockOnly ? ClassRegions{&no_agent, 1, 0, 1.0}
                            : class_regions(agent_class, level, lifted, context, masses, rooms);
    const ClassRegions blocks =
        shape == kAgentOnly ? ClassRegions{}
                            : class_regions(block_class, level, lifted, context, masses, rooms);
    for (std::size_t i = 0; i < agents.count; ++i) {
      const int agent = agents.regions[i] + agents.offset;
      if (shape == kAgentOnly) {
        add({p_class * agents.share, level, -1, agent});
        continue;
      }
      for (const int b : masses.candidates)
        for (std::size_t j = 0; j < blocks.count; ++j)
          add({p_class * agents.share * blocks.share * masses.block_share, level, -1, agent, b,
               blocks.regions[j] + blocks.offset});
    }
  }
  // Where literal places do not transfer, the joint head's lost mass goes as the factored's.
  const double joint_scale = !context.literals && joint_total > 0.0 ? 1.0 / joint_total : 1.0;
  const double w = options_.joint_weight;
  scratch.scored_index.clear(scored->size());
  for (std::size_t i = 0; i < scored->size(); ++i)
    scratch.scored_index.find_or_insert(reading_key((*scored)[i]), i);
  std::vector<char>& mixed = scratch.mixed;
  mixed.assign(scored->size(), 0);
  for (const LiftedReading& reading : joint) {
    const double joint_p = reading.probability * joint_scale;
    if (const std::size_t known = scratch.scored_index.find(reading_key(reading));
        known != ReadingIndex::kAbsent) {
      LiftedReading& same = (*scored)[known];
      same.probability = (1.0 - w) * same.probability + w * joint_p;
      mixed[known] = 1;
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
