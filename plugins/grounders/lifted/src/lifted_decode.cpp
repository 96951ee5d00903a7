// The lifted grounder's reading of a command in a world: refusal, the network's lifted
// structure substituted with the world's rooms and blocks, and goal sequences.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "strata/goal_grammar.hpp"
#include "strata/text.hpp"
#include "strata_lifted/destinations.hpp"
#include "strata_lifted/discourse.hpp"
#include "strata_lifted/lifted_grounder.hpp"
#include "strata_lifted/unknown_nouns.hpp"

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

// Drops the readings `drop` says are not meant and reads the rest given that: each divided by
// the probability they have together; none left when that probability is ~0.
template <class Drop>
void read_given_none_of(std::vector<LiftedReading>* scored, const Drop& drop) {
  double dropped = 0.0;
  for (const LiftedReading& reading : *scored)
    if (drop(reading)) dropped += reading.probability;
  scored->erase(std::remove_if(scored->begin(), scored->end(), drop), scored->end());
  const double allowed = 1.0 - dropped;
  if (allowed <= 1e-6) scored->clear();
  for (LiftedReading& reading : *scored) reading.probability /= allowed;
}

// The readings that move no block, given that none moves.
void read_given_no_block_moves(std::vector<LiftedReading>* scored) {
  read_given_none_of(scored, [](const LiftedReading& r) { return r.block >= 0; });
}

// The move readings, given that the goal is a move.
void read_given_a_move(std::vector<LiftedReading>* scored) {
  read_given_none_of(scored, [](const LiftedReading& r) { return r.move < 0; });
}

// The readings whose robot or block ends in a room the text only passes through, given that
// none does; unchanged when every reading does.
void read_given_not_left_where_passed(const LiftedText& lifted,
                                      std::vector<LiftedReading>* scored) {
  const std::vector<int> passed = rooms_passed_through(lifted);
  if (passed.empty()) return;
  const auto ends_passed = [&](const LiftedReading& r) {
    const auto in = [&](int region) {
      return region >= 0 && std::find(passed.begin(), passed.end(), region) != passed.end();
    };
    return in(r.agent_region) || in(r.block_region);
  };
  if (std::all_of(scored->begin(), scored->end(), ends_passed)) return;
  read_given_none_of(scored, ends_passed);
}

// Whether two readings are one goal for two different blocks, equally probable: a command that
// says "it" or "the object" in a world of several blocks, with nothing to tell them apart.
bool ties_between_blocks(const LiftedReading& a, const LiftedReading& b) {
  return a.block >= 0 && b.block >= 0 && a.block != b.block && a.level == b.level &&
         a.agent_region == b.agent_region && a.block_region == b.block_region &&
         std::abs(a.probability - b.probability) <= 1e-9 + 1e-6 * a.probability;
}

// Whether some mention fits exactly one block of the world (then a tie is not the command's).
bool names_one_block(const LiftedText& lifted, const WorldMap& map) {
  return std::any_of(lifted.blocks.begin(), lifted.blocks.end(), [&](const BlockMention& mention) {
    return blocks_fitting(mention, map).size() == 1;
  });
}

// Whether a text refers to no object at all: no object mentioned, no pronoun.
bool names_no_object(const LiftedText& lifted, const std::vector<std::string>& words) {
  return lifted.blocks.empty() && !refers_by_pronoun(words);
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
                                  const WorldMap& map, const WorldContext& context) {
  std::vector<GroundedGoal> grounded;
  for (const LiftedReading& goal : goals) {
    GroundedGoal out{static_cast<Level>(goal.level), {}};
    if (goal.move >= 0) {
      out.label = kMoves[goal.move];
    } else {
      // Only the regions this goal names: a whole grammar costs rooms^2 in a big building.
      const GoalGrammar& grammar = context.grammars[goal.level];
      const auto region = [&context](int index) -> const std::string& {
        return context.region_names.at(static_cast<std::size_t>(index));
      };
      std::vector<std::string> block_regions(map.blocks.size());
      for (const auto& [block, block_region] : goal.kept) {
        // Rooms are regions at every level, doors at L1 only.
        if (block_region < static_cast<int>(map.rooms.size()) || goal.level == 1)
          block_regions[block] = region(block_region);
      }
      if (goal.block >= 0) block_regions[goal.block] = region(goal.block_region);
      static const std::string kNoAtom;
      out.label = conjunction_label(
          grammar, goal.agent_region >= 0 ? region(goal.agent_region) : kNoAtom, block_regions);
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

}  // namespace

std::string LiftedGrounder::refusal(const LiftedText& lifted, const WorldMap& map) const {
  if (!lifted.absent.empty())
    return "no " + joined_with_or(lifted.absent) + " room here; rooms: " + describe_rooms(map);
  if (!lifted.unclear_place.empty()) {
    std::vector<std::string> colours;
    for (const int room : lifted.unclear_place_rooms)
      colours.push_back(map.rooms[static_cast<std::size_t>(room)].colour);
    return "which room? '" + lifted.unclear_place + "' fits " + std::to_string(colours.size()) +
           " rooms: the " + joined_with_or(colours) + " room";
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

std::vector<LiftedReading> LiftedGrounder::sequence(
    const std::vector<LiftedText>& clauses, const std::vector<std::vector<std::string>>& words,
    const std::array<nn::Matrix<float>, kHeads>& p, const LiftedReading& whole,
    const GroundingWorld& world, const WorldContext& context) const {
  std::vector<LiftedReading> goals;
  bool moves = false;
  double probability = 1.0;
  int last_block = -1;
  bool delivered = false;  // an earlier clause put a block somewhere
  for (std::size_t c = 0; c < clauses.size(); ++c) {
    std::vector<LiftedReading> scored =
        score(clauses[c], p, static_cast<int>(c) + 1, world, context, last_block, 1);
    // A block an earlier clause delivered moves again only when a later clause refers to an
    // object ("then take it to ..."): "... and then come back to the green room" is about the
    // robot, though in the corpus "come back" is mostly said of bringing the chair back. The
    // clause's reading is then the most probable one given that it moves no block.
    if ((delivered || !context.literals) && names_no_object(clauses[c], words[c]))
      read_given_no_block_moves(&scored);
    else if (!context.literals && names_objects_only_as_landmarks(clauses[c], words[c]))
      read_given_no_block_moves(&scored);
    // In the corpus's layout a clause naming no room or object reads as where the corpus's
    // routes led from its start (south alone: the red room); a later clause starts elsewhere, so
    // it is the move it says.
    if (c > 0 && context.literals && clauses[c].slot_rooms.empty() &&
        names_no_object(clauses[c], words[c]))
      read_given_a_move(&scored);
    if (!context.literals)
      read_destinations(clauses[c], words[c], door_destination(clauses[c], context, world),
                        world.map, &scored);
    read_given_not_left_where_passed(clauses[c], &scored);
    const auto best = std::max_element(scored.begin(), scored.end(),
                                       [](const LiftedReading& x, const LiftedReading& y) {
                                         return x.probability < y.probability;
                                       });
    if (best == scored.end() || best->probability < kClauseConfidence) return {};
    probability *= best->probability;
    delivered = delivered || best->block >= 0;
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

void LiftedGrounder::prepare_word_ids() {
  word_ids_ = WordTable{};
  for (int id = 0; id < vocabulary_.size(); ++id) word_ids_.set(vocabulary_.word(id), id);
}

std::vector<int> LiftedGrounder::word_ids(const LiftedText& lifted,
                                          const WorldContext* placed) const {
  std::vector<int> ids;
  ids.reserve(lifted.tokens.size() + (placed ? lifted.slot_rooms.size() : 0));
  const auto id_of = [this](const std::string& token) {
    return static_cast<int>(word_ids_.get(token, nn::Vocabulary::kUnknown));
  };
  for (const std::string& token : lifted.tokens) {
    ids.push_back(id_of(token));
    if (!placed) continue;
    const int room = slot_room_of(token, lifted);
    if (room >= 0) ids.push_back(id_of(placed->place_tokens[static_cast<std::size_t>(room)]));
  }
  return ids;
}

GroundingResult LiftedGrounder::ground(std::string_view text, const GroundingWorld& world,
                                       int k) const {
  GroundingResult result;
  if (!trained() || k <= 0) return result;
  try {
    const auto known = [this](const std::string& word) {
      return word_ids_.get(word, nn::Vocabulary::kUnknown) != nn::Vocabulary::kUnknown;
    };
    const std::vector<std::string> raw =
        tokenize(text, TokenizerMode::kNormalized, kMaxGroundTokens);
    const std::vector<std::string> tokens = corrected(raw, world.map, lexicon_, known);
    if (tokens.empty()) return result;
    const std::shared_ptr<const WorldContext> context = world_context(world);
    const bool literals = context->literals;
    // The corpus's "N times" are routes to its own rooms; elsewhere the grounder repeats the
    // move itself, and the network reads the move alone.
    const auto readable = [literals](const std::vector<std::string>& words) {
      return literals ? words : without_repetitions(words);
    };
    const std::vector<int> block_rooms = rooms_of_blocks(world.map, world.state.blocks);
    // A room may be told by where it is ("the top right room"), in the corpus's layout too: its
    // commands hardly do, and "the bottom of the room" is then no object.
    const LiftedText lifted = lift(readable(tokens), world.map, lexicon_, block_rooms, true);
    result.refusal = refusal(lifted, world.map);
    if (!result.refused()) {
      const auto near_known = [this](const std::string& word) {
        for (int id = 0; id < vocabulary_.size(); ++id)
          if (vocabulary_.word(id).size() > 3 && one_edit_apart(word, vocabulary_.word(id)))
            return true;
        return false;
      };
      const std::vector<UnknownNoun> unknown =
          unknown_nouns(tokens, world.map, lexicon_, known, near_known);
      if (!unknown.empty()) result.refusal = refuse_unknown_nouns(unknown, world.map);
    }
    if (!result.refused()) result.refusal = speaker_destination_refusal(tokens, world.map);
    const int door = literals ? -1 : door_destination(lifted, *context, world);
    if (!result.refused() && door == kNoSuchDoor)
      result.refusal = describe_missing_door(lifted, *context, world.map);
    if (result.refused()) return result;
    // The whole command and, when it has several clauses, each clause: one batch (column 0 is
    // the whole command, column c + 1 clause c).
    std::vector<std::vector<std::string>> clauses;
    // Whether the clauses still need correcting. Correction is word by word, so the clauses of
    // one sentence are the corrected tokens at the places of the raw clauses.
    bool clauses_corrected = false;
    if (tokens.size() <= kMaxSequenceTokens && may_have_clauses(text, tokens)) {
      if (is_one_sentence(text)) {
        for (const auto& [first, last] : clause_spans(raw))
          clauses.emplace_back(tokens.begin() + static_cast<std::ptrdiff_t>(first),
                               tokens.begin() + static_cast<std::ptrdiff_t>(last));
        clauses_corrected = true;
      } else {
        clauses = clauses_of(text, kMaxGroundTokens);
      }
    }
    bool coordinated = false;  // "the box to the red room and the bin to the blue room"
    if (clauses.size() < 2 && tokens.size() <= kMaxSequenceTokens &&
        names_several_blocks(lifted, world.map)) {
      clauses = coordinated_parts(tokens);
      coordinated = true;
      clauses_corrected = false;
    }
    if (clauses.size() < 2 || clauses.size() > kMaxClauses) clauses.clear();
    std::vector<LiftedText> clause_lifted;
    // In the layout the model was trained in, a model with place tokens reads which room each
    // slot is.
    const bool placed = place_tokens_ && literals;
    const auto ids_of = [&](const LiftedText& text) {
      return word_ids(text, placed ? context.get() : nullptr);
    };
    std::vector<std::vector<int>> ids = {ids_of(lifted)};
    for (std::vector<std::string>& clause : clauses) {
      if (!clauses_corrected) clause = corrected(clause, world.map, lexicon_, known);
      // A later clause starts where the one before it ended, not where the corpus's routes
      // started: its repetitions are the grounder's to repeat, as outside that layout.
      const bool later = !clause_lifted.empty();
      clause_lifted.push_back(lift(later ? without_repetitions(clause) : readable(clause),
                                   world.map, lexicon_, block_rooms, true));
      ids.push_back(ids_of(clause_lifted.back()));
      // Nothing left to read ("the red robot"), or a coordinated part that names no room ("put
      // the box and the bin in the red room"): no sequence.
      if (ids.back().empty() || (coordinated && clause_lifted.back().slot_rooms.empty())) {
        clauses.clear();
        clause_lifted.clear();
        ids.resize(1);
        break;
      }
    }
    std::vector<const std::vector<int>*> batch;
    for (const std::vector<int>& sentence : ids) batch.push_back(&sentence);
    const std::array<nn::Matrix<float>, kHeads> p = predict(batch);
    std::vector<LiftedReading> scored = score(lifted, p, 0, world, *context, -1, k);
    // Outside the layout the corpus was told in, a command that refers to no object is not about
    // a block. (In that layout its narrated routes push the chair without naming it, and the
    // network has learned those routes.) What is left is read given that no block moves.
    if (!literals &&
        (names_no_object(lifted, tokens) || names_objects_only_as_landmarks(lifted, tokens)))
      read_given_no_block_moves(&scored);
    if (!literals) {
      read_destinations(lifted, tokens, door, world.map, &scored);
      read_object_and_here_destinations(lifted, tokens, block_rooms, context->agent_room, world.map,
                                        &scored);
    }
    read_given_not_left_where_passed(lifted, &scored);
    const std::size_t count = std::min(scored.size(), static_cast<std::size_t>(k));
    // Two at least, to see whether the best reading ties with the same goal for another block.
    const std::size_t sorted = std::min(scored.size(), std::max<std::size_t>(count, 2));
    std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(sorted),
                      scored.end(), [](const LiftedReading& x, const LiftedReading& y) {
                        return x.probability > y.probability;
                      });
    if (sorted >= 2 && ties_between_blocks(scored[0], scored[1]) &&
        !names_one_block(lifted, world.map)) {
      result.refusal =
          "which object? the command does not say; objects: " + describe_blocks(world.map);
      return result;
    }
    for (std::size_t i = 0; i < count; ++i)
      result.hypotheses.push_back(
          hypothesis_of({scored[i]}, scored[i].probability, world.map, *context));
    if (result.hypotheses.empty()) return result;

    std::vector<LiftedReading> goals;
    if (!clauses.empty())
      goals = sequence(clause_lifted, clauses, p, scored.front(), world, *context);
    if (goals.empty() && scored.front().move >= 0) {
      const int repeats = repeats_in(tokens, kMaxRepeats);
      if (repeats > 1) goals.assign(static_cast<std::size_t>(repeats), scored.front());
    }
    if (!goals.empty()) {
      result.hypotheses.insert(
          result.hypotheses.begin(),
          hypothesis_of(goals, goals.front().probability, world.map, *context));
      if (static_cast<int>(result.hypotheses.size()) > k)
        result.hypotheses.resize(static_cast<std::size_t>(k));
    }
  } catch (const std::exception&) {
    return GroundingResult{};
  }
  return result;
}

}  // namespace strata::lifted
