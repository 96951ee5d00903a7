// The lifted grounder's reading of a command in a world: refusal, the network's lifted
// structure substituted with the world's rooms and blocks, and goal sequences.
#include <algorithm>
#include <map>
#include <optional>

#include "strata/goal_grammar.hpp"
#include "strata/text.hpp"
#include "strata_lifted/lifted_grounder.hpp"

namespace strata::lifted {

namespace {

// Grounding reads at most this many tokens before cutting to the model's max length.
constexpr std::size_t kMaxGroundTokens = 4096;
// A segment of a sequence counts when its best reading is at least this probable.
constexpr double kSegmentConfidence = 0.25;
constexpr int kMaxRepeats = 10;
// Longer commands, or moves told in more words, are routes narrated step by step.
constexpr std::size_t kMaxSegments = 3;
constexpr std::size_t kMaxMoveTokens = 5;

struct Scored {
  double probability = 0.0;
  int level = 0;
  int move = -1;          ///< 0..3 for a move, else -1
  int agent_region = -1;  ///< index into the level's grammar regions, -1 = no agent atom
  int block = -1;         ///< index into the world's blocks, -1 = no block atom
  int block_region = -1;
};

const char* const kMoves[4] = {"goNorth", "goSouth", "goEast", "goWest"};

bool is_connector(const std::vector<std::string>& tokens, std::size_t i, std::size_t* width) {
  const std::string& word = tokens[i];
  const auto next_is = [&](const char* text) {
    return i + 1 < tokens.size() && tokens[i + 1] == text;
  };
  *width = 1;
  if (word == "then" || word == "afterwards" || word == "finally" || word == "lastly") return true;
  if (word == "after" && next_is("that")) {
    *width = 2;
    return true;
  }
  if (word == "and" && next_is("then")) {
    *width = 2;
    return true;
  }
  return false;
}

std::vector<std::vector<std::string>> segments_of(const std::vector<std::string>& tokens) {
  std::vector<std::vector<std::string>> segments(1);
  for (std::size_t i = 0; i < tokens.size();) {
    std::size_t width = 1;
    if (is_connector(tokens, i, &width)) {
      if (!segments.back().empty()) segments.emplace_back();
      i += width;
      continue;
    }
    segments.back().push_back(tokens[i++]);
  }
  if (segments.back().empty()) segments.pop_back();
  return segments;
}

// "twice", "three times", "3 steps" (digits arrive as words): how often a move repeats.
int repeats_in(const std::vector<std::string>& tokens) {
  static const std::map<std::string, int> numbers = {
      {"one", 1}, {"two", 2},   {"three", 3}, {"four", 4}, {"five", 5},
      {"six", 6}, {"seven", 7}, {"eight", 8}, {"nine", 9}, {"ten", 10}};
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i] == "twice") return 2;
    if (tokens[i] == "thrice") return 3;
    const auto number = numbers.find(tokens[i]);
    if (number != numbers.end() && i + 1 < tokens.size()) {
      const std::string& unit = tokens[i + 1];
      if (unit == "times" || unit == "steps" || unit == "step" || unit == "squares" ||
          unit == "spaces" || unit == "cells") {
        return std::min(number->second, kMaxRepeats);
      }
    }
  }
  return 1;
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

std::vector<GroundingHypothesis> LiftedGrounder::readings(
    const std::vector<std::string>& /*tokens*/, const LiftedText& lifted,
    const GroundingWorld& world, int k) const {
  const WorldMap& map = world.map;
  const std::vector<int> ids = vocabulary_.ids(lifted.tokens);
  const std::array<nn::Matrix<float>, kHeads> p = network_->predict({&ids}, max_length_);
  // Mass of each world region (rooms in map order, then doors) from slots and literals.
  const auto region_mass = [&](int head) {
    std::vector<double> mass;
    for (std::size_t r = 0; r < map.rooms.size(); ++r) {
      double total = 0.0;
      for (std::size_t s = 0; s < lifted.slot_rooms.size() && s < kMaxSlots; ++s)
        if (lifted.slot_rooms[s] == static_cast<int>(r)) total += p[head](static_cast<int>(s), 0);
      if (const auto literal = regions_.literal_class(map.rooms[r].name))
        total += p[head](*literal, 0);
      mass.push_back(total);
    }
    for (const DoorSpec& door : map.doors) {
      const auto literal = regions_.literal_class(door.name);
      mass.push_back(literal ? p[head](*literal, 0) : 0.0);
    }
    return mass;
  };
  const std::vector<double> agent_mass = region_mass(kAgentRegionHead);
  const std::vector<double> block_mass = region_mass(kBlockRegionHead);
  std::vector<int> candidates;
  for (const BlockMention& mention : lifted.blocks) {
    candidates = blocks_fitting(mention, map);
    if (!candidates.empty()) break;
  }
  if (candidates.empty())
    for (int b = 0; b < static_cast<int>(map.blocks.size()); ++b) candidates.push_back(b);
  const double block_share =
      candidates.empty() ? 0.0 : 1.0 / static_cast<double>(candidates.size());

  std::vector<Scored> scored;
  for (int level = 0; level < kNumLevels; ++level) {
    const double p_level = p[kLevelHead](level, 0);
    if (level == 0) {
      for (int move = 0; move < 4; ++move)
        scored.push_back({p_level * p[kTemplateHead](move, 0), 0, move});
    }
    const int regions = static_cast<int>(map.rooms.size() + (level == 1 ? map.doors.size() : 0));
    const double p_agent = p_level * p[kTemplateHead](kAgentOnly, 0);
    const double p_block = p_level * p[kTemplateHead](kBlockOnly, 0) * block_share;
    const double p_both = p_level * p[kTemplateHead](kAgentAndBlock, 0) * block_share;
    for (int a = 0; a < regions; ++a) scored.push_back({p_agent * agent_mass[a], level, -1, a});
    for (const int b : candidates) {
      for (int r = 0; r < regions; ++r) {
        scored.push_back({p_block * block_mass[r], level, -1, -1, b, r});
        for (int a = 0; a < regions; ++a)
          scored.push_back({p_both * agent_mass[a] * block_mass[r], level, -1, a, b, r});
      }
    }
  }
  const std::size_t count = std::min(scored.size(), static_cast<std::size_t>(k));
  std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(count),
                    scored.end(),
                    [](const Scored& x, const Scored& y) { return x.probability > y.probability; });
  std::vector<GroundingHypothesis> hypotheses;
  for (std::size_t i = 0; i < count; ++i) {
    const Scored& best = scored[i];
    GroundingHypothesis hypothesis;
    hypothesis.level = static_cast<Level>(best.level);
    hypothesis.probability = std::clamp(best.probability, 0.0, 1.0);
    if (best.move >= 0) {
      hypothesis.label = kMoves[best.move];
    } else {
      const GoalGrammar grammar = goal_grammar(map, hypothesis.level);
      std::vector<std::string> block_regions(map.blocks.size());
      if (best.block >= 0) block_regions[best.block] = grammar.regions[best.block_region];
      hypothesis.label = conjunction_label(
          grammar, best.agent_region >= 0 ? grammar.regions[best.agent_region] : "", block_regions);
    }
    hypotheses.push_back(std::move(hypothesis));
  }
  return hypotheses;
}

GroundingResult LiftedGrounder::ground(std::string_view text, const GroundingWorld& world,
                                       int k) const {
  GroundingResult result;
  if (!trained() || k <= 0) return result;
  try {
    const std::vector<std::string> tokens =
        tokenize(text, TokenizerMode::kNormalized, kMaxGroundTokens);
    if (tokens.empty()) return result;
    const LiftedText lifted = lift(tokens, world.map, lexicon_);
    result.refusal = refusal(lifted, world.map);
    if (result.refused()) return result;
    result.hypotheses = readings(tokens, lifted, world, k);
    // A sequence: confident segments, at least one a move and one a room goal (a move after
    // reaching a room cannot be folded into one goal; the corpus's multi-step commands can).
    const std::vector<std::vector<std::string>> segments = segments_of(tokens);
    if (segments.size() < 2 || segments.size() > kMaxSegments) return result;
    GroundingHypothesis sequence;
    std::vector<GroundedGoal> goals;
    double probability = 1.0;
    bool moves = false;
    bool rooms = false;
    for (const std::vector<std::string>& segment : segments) {
      const LiftedText segment_lifted = lift(segment, world.map, lexicon_);
      const std::vector<GroundingHypothesis> best = readings(segment, segment_lifted, world, 1);
      if (best.empty() || best[0].probability < kSegmentConfidence) return result;
      const bool move = best[0].label.rfind("go", 0) == 0;
      // A move is a short step of its own ("go north twice"); a goal names its room. Anything
      // else is a route narrated in steps, which the corpus labels with one goal.
      const bool mentions = !segment_lifted.slot_rooms.empty() || !segment_lifted.blocks.empty();
      if (move ? (segment.size() > kMaxMoveTokens || mentions) : segment_lifted.slot_rooms.empty())
        return result;
      (move ? moves : rooms) = true;
      probability *= best[0].probability;
      const int repeats = move ? repeats_in(segment) : 1;
      for (int r = 0; r < repeats; ++r) goals.push_back(GroundedGoal{best[0].level, best[0].label});
    }
    if (!moves || !rooms) return result;
    sequence.level = goals.front().level;
    sequence.label = goals.front().label;
    sequence.then.assign(goals.begin() + 1, goals.end());
    sequence.probability = probability;
    result.hypotheses.insert(result.hypotheses.begin(), sequence);
    if (static_cast<int>(result.hypotheses.size()) > k)
      result.hypotheses.resize(static_cast<std::size_t>(k));
  } catch (const std::exception&) {
    return GroundingResult{};
  }
  return result;
}

}  // namespace strata::lifted
