// The lifted grounder's reading of a command in a world: refusal, the network's lifted
// structure substituted with the world's rooms and blocks, and goal sequences.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <unordered_map>

#include "strata/goal_grammar.hpp"
#include "strata/text.hpp"
#include "strata_lifted/discourse.hpp"
#include "strata_lifted/lifted_grounder.hpp"

namespace strata::lifted {

namespace {

// Grounding reads at most this many tokens before cutting to the model's max length.
constexpr std::size_t kMaxGroundTokens = 4096;
// A clause of a sequence counts when its best reading is at least this probable.
constexpr double kClauseConfidence = 0.25;
constexpr int kMaxRepeats = 10;
// More clauses than this, or more words, are routes narrated step by step, read as one goal
// (and reading every clause of a long narration again would double its grounding time).
constexpr std::size_t kMaxClauses = 4;
constexpr std::size_t kMaxSequenceTokens = 30;

const char* const kMoves[4] = {"goNorth", "goSouth", "goEast", "goWest"};

// One number per reading (level, move, agent region, block, block region), for lookups.
std::uint64_t reading_key(const LiftedReading& reading) {
  const auto field = [](int value) { return static_cast<std::uint64_t>(value + 1); };
  return field(reading.level) | field(reading.move) << 2 | field(reading.block) << 5 |
         field(reading.agent_region) << 16 | field(reading.block_region) << 40;
}

bool same_goal(const LiftedReading& a, const LiftedReading& b) {
  return a.move == b.move && a.agent_region == b.agent_region && a.block == b.block &&
         (a.block < 0 || a.block_region == b.block_region);
}

// The one goal a sequence ends in, as the corpus labels its multi-step commands: a block goal
// replaces the agent goals before it (the agent moves on to do it) and an agent goal after a
// block goal keeps the block where it was put. Nothing when it ends with a move or moves two
// blocks (one block slot).
std::optional<LiftedReading> end_goal(const std::vector<LiftedReading>& goals) {
  LiftedReading end;
  for (const LiftedReading& goal : goals) {
    if (goal.move >= 0) {
      end = goal;
      continue;
    }
    if (end.move >= 0) end = LiftedReading{};
    if (goal.block >= 0) {
      if (end.block >= 0 && end.block != goal.block) return std::nullopt;
      end.block = goal.block;
      end.block_region = goal.block_region;
      end.agent_region = goal.agent_region;
    } else {
      end.agent_region = goal.agent_region;
    }
  }
  if (end.move >= 0) return std::nullopt;
  return end;
}

// Each goal after a block goal keeps the blocks earlier goals put somewhere (their last
// places), unless it moves that block itself.
void keep_earlier_blocks(std::vector<LiftedReading>* goals) {
  std::vector<std::pair<int, int>> placed;
  for (LiftedReading& goal : *goals) {
    goal.kept.clear();
    for (const auto& entry : placed)
      if (entry.first != goal.block) goal.kept.push_back(entry);
    if (goal.block < 0) continue;
    const auto same_block = [&](const auto& entry) { return entry.first == goal.block; };
    placed.erase(std::remove_if(placed.begin(), placed.end(), same_block), placed.end());
    placed.emplace_back(goal.block, goal.block_region);
  }
}

// Whether the mentions name two different blocks, each unambiguously.
bool names_several_blocks(const LiftedText& lifted, const WorldMap& map) {
  int first = -1;
  for (const BlockMention& mention : lifted.blocks) {
    const std::vector<int> fitting = blocks_fitting(mention, map);
    if (fitting.size() != 1) continue;
    if (first >= 0 && fitting.front() != first) return true;
    first = fitting.front();
  }
  return false;
}

// The distinct blocks the goals move.
std::size_t blocks_moved(const std::vector<LiftedReading>& goals) {
  std::vector<int> blocks;
  for (const LiftedReading& goal : goals)
    if (goal.block >= 0 && std::find(blocks.begin(), blocks.end(), goal.block) == blocks.end())
      blocks.push_back(goal.block);
  return blocks.size();
}

GroundingHypothesis hypothesis_of(const std::vector<LiftedReading>& goals, double probability,
                                  const WorldMap& map) {
  std::vector<GroundedGoal> grounded;
  for (const LiftedReading& goal : goals) {
    GroundedGoal out{static_cast<Level>(goal.level), {}};
    if (goal.move >= 0) {
      out.label = kMoves[goal.move];
    } else {
      // Only the regions this goal names: a whole grammar costs rooms^2 in a big building.
      GoalGrammar grammar;
      grammar.level = out.level;
      grammar.agent = map.agent.name;
      for (const BlockSpec& block : map.blocks) grammar.blocks.push_back(block.name);
      const auto region = [&map](int index) {
        const std::size_t rooms = map.rooms.size();
        const std::size_t at = static_cast<std::size_t>(index);
        return at < rooms ? lifted_room_name(map, at) : map.doors.at(at - rooms).name;
      };
      std::vector<std::string> block_regions(map.blocks.size());
      for (const auto& [block, block_region] : goal.kept) {
        // Rooms are regions at every level, doors at L1 only.
        if (block_region < static_cast<int>(map.rooms.size()) || goal.level == 1)
          block_regions[block] = region(block_region);
      }
      if (goal.block >= 0) block_regions[goal.block] = region(goal.block_region);
      out.label = conjunction_label(
          grammar, goal.agent_region >= 0 ? region(goal.agent_region) : "", block_regions);
    }
    grounded.push_back(std::move(out));
  }
  GroundingHypothesis hypothesis;
  hypothesis.level = grounded.front().level;
  hypothesis.label = grounded.front().label;
  hypothesis.then.assign(grounded.begin() + 1, grounded.end());
  hypothesis.probability = std::clamp(probability, 0.0, 1.0);
  return hypothesis;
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

std::string LiftedGrounder::refusal(const LiftedText& lifted, const WorldMap& map) const {
  if (!lifted.absent.empty()) {
    std::string named;
    for (std::size_t i = 0; i < lifted.absent.size(); ++i)
      named += (i == 0 ? "" : i + 1 == lifted.absent.size() ? " or " : ", ") + lifted.absent[i];
    return "no " + named + " room here; rooms: " + describe_rooms(map);
  }
  for (const BlockMention& mention : lifted.blocks) {
    if (!blocks_fitting(mention, map).empty()) continue;
    std::string named = mention.colour;
    for (const std::string& shape : mention.shapes) named += (named.empty() ? "" : " ") + shape;
    if (mention.shapes.empty()) named += " object";
    return "no " + named + " here; objects: " + describe_blocks(map);
  }
  return {};
}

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

std::vector<LiftedReading> LiftedGrounder::sequence(
    const std::vector<LiftedText>& clauses, const std::vector<std::vector<std::string>>& words,
    const std::array<nn::Matrix<float>, kHeads>& p, const LiftedReading& whole,
    const GroundingWorld& world, const bool literals) const {
  std::vector<LiftedReading> goals;
  bool moves = false;
  double probability = 1.0;
  int last_block = -1;
  for (std::size_t c = 0; c < clauses.size(); ++c) {
    const std::vector<LiftedReading> scored =
        score(clauses[c], p, static_cast<int>(c) + 1, world, literals, last_block, 1);
    const auto best = std::max_element(scored.begin(), scored.end(),
                                       [](const LiftedReading& x, const LiftedReading& y) {
                                         return x.probability < y.probability;
                                       });
    if (best == scored.end() || best->probability < kClauseConfidence) return {};
    probability *= best->probability;
    const int repeats = best->move >= 0 ? repeats_in(words[c], kMaxRepeats) : 1;
    moves = moves || best->move >= 0;
    if (best->block >= 0) last_block = best->block;
    for (int r = 0; r < repeats; ++r) goals.push_back(*best);
  }
  const std::optional<LiftedReading> end = end_goal(goals);
  if (end && same_goal(*end, whole)) {
    goals.back() = whole;  // the whole command's reading, at its level
    goals.back().probability = whole.probability;
    // A goal the sequence already ended in does not repeat.
    while (goals.size() > 1 && same_goal(goals[goals.size() - 2], goals.back()) &&
           goals[goals.size() - 2].level == goals.back().level)
      goals.erase(goals.end() - 2);
    if (goals.size() < 2) return {};
    goals.front().probability = whole.probability;
    keep_earlier_blocks(&goals);
    return goals;
  }
  // A relative move, or goals for two blocks (a reading has one block slot), cannot be folded
  // into one goal; unless the whole command reads as a route told without naming its room,
  // which the corpus grounds to where such routes led.
  if (!(moves || blocks_moved(goals) > 1) || (whole.literal && whole.move < 0)) return {};
  goals.front().probability = probability;
  keep_earlier_blocks(&goals);
  return goals;
}

GroundingResult LiftedGrounder::ground(std::string_view text, const GroundingWorld& world,
                                       int k) const {
  GroundingResult result;
  if (!trained() || k <= 0) return result;
  try {
    const auto known = [this](const std::string& word) {
      return vocabulary_.id(word) != nn::Vocabulary::kUnknown;
    };
    const std::vector<std::string> tokens = corrected(
        tokenize(text, TokenizerMode::kNormalized, kMaxGroundTokens), world.map, lexicon_, known);
    if (tokens.empty()) return result;
    const bool literals = layout_signature(world) == training_layout_;
    // The corpus's "N times" are routes to its own rooms; elsewhere the grounder repeats the
    // move itself, and the network reads the move alone.
    const auto readable = [literals](const std::vector<std::string>& words) {
      return literals ? words : without_repetitions(words);
    };
    const LiftedText lifted = lift(readable(tokens), world.map, lexicon_);
    result.refusal = refusal(lifted, world.map);
    if (result.refused()) return result;
    // The whole command and, when it has several clauses, each clause: one batch (column 0 is
    // the whole command, column c + 1 clause c).
    std::vector<std::vector<std::string>> clauses;
    if (tokens.size() <= kMaxSequenceTokens && may_have_clauses(text, tokens))
      clauses = clauses_of(text, kMaxGroundTokens);
    if (clauses.size() < 2 && tokens.size() <= kMaxSequenceTokens &&
        names_several_blocks(lifted, world.map))
      clauses = coordinated_parts(tokens);  // "the box to the red room and the bin to the blue"
    if (clauses.size() < 2 || clauses.size() > kMaxClauses) clauses.clear();
    std::vector<LiftedText> clause_lifted;
    std::vector<std::vector<int>> ids = {vocabulary_.ids(lifted.tokens)};
    for (std::vector<std::string>& clause : clauses) {
      clause = corrected(clause, world.map, lexicon_, known);
      clause_lifted.push_back(lift(readable(clause), world.map, lexicon_));
      ids.push_back(vocabulary_.ids(clause_lifted.back().tokens));
      if (ids.back().empty()) {  // nothing left to read ("the red robot"): no sequence
        clauses.clear();
        clause_lifted.clear();
        ids.resize(1);
        break;
      }
    }
    std::vector<const std::vector<int>*> batch;
    for (const std::vector<int>& sentence : ids) batch.push_back(&sentence);
    const std::array<nn::Matrix<float>, kHeads> p = network_->predict(batch, max_length_);
    std::vector<LiftedReading> scored = score(lifted, p, 0, world, literals, -1, k);
    const std::size_t count = std::min(scored.size(), static_cast<std::size_t>(k));
    std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(count),
                      scored.end(), [](const LiftedReading& x, const LiftedReading& y) {
                        return x.probability > y.probability;
                      });
    for (std::size_t i = 0; i < count; ++i)
      result.hypotheses.push_back(hypothesis_of({scored[i]}, scored[i].probability, world.map));
    if (result.hypotheses.empty()) return result;

    std::vector<LiftedReading> goals;
    if (!clauses.empty())
      goals = sequence(clause_lifted, clauses, p, scored.front(), world, literals);
    if (goals.empty() && scored.front().move >= 0) {
      const int repeats = repeats_in(tokens, kMaxRepeats);
      if (repeats > 1) goals.assign(static_cast<std::size_t>(repeats), scored.front());
    }
    if (!goals.empty()) {
      result.hypotheses.insert(result.hypotheses.begin(),
                               hypothesis_of(goals, goals.front().probability, world.map));
      if (static_cast<int>(result.hypotheses.size()) > k)
        result.hypotheses.resize(static_cast<std::size_t>(k));
    }
  } catch (const std::exception&) {
    return GroundingResult{};
  }
  return result;
}

}  // namespace strata::lifted
