// The lifted grounder in worlds other than the corpus's: rooms and objects it never saw in
// training, refusals that say what exists, sequences with moves, and its model file.
#include "strata_lifted/lifted_grounder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "strata/evaluation/corpus.hpp"
#include "strata/model_file.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata::lifted {
namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  const char* dir = std::getenv("STRATA_SOURCE_DIR");
  return dir != nullptr ? fs::path(dir) : fs::path(STRATA_LIFTED_TEST_SOURCE_DIR);
}

// Where the trained model is kept between this binary's test processes (ctest runs each test
// in its own; training takes minutes under the sanitizers). Named by the corpus and by this
// binary's build time, so a rebuilt test never reads a model of older code.
fs::path cached_model_file(const bool with_paper_corpus) {
  std::error_code error;
  const auto built = fs::last_write_time(fs::read_symlink("/proc/self/exe", error), error);
  const long long stamp = error ? 0 : static_cast<long long>(built.time_since_epoch().count());
  return fs::path(STRATA_LIFTED_TEST_BINARY_DIR) /
         ("lifted_test_" + std::string(with_paper_corpus ? "paper" : "project") + "_" +
          std::to_string(stamp) + ".model");
}

// Whether the model is trained on the paper's corpus too: where STRATA_CORPUS is set, except in
// the sanitizer build (ten minutes of training there; the normal build checks what the paper's
// commands teach, the sanitizer build the memory of the same code on the project's corpus).
bool trained_with_paper_corpus() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#else
  const char* paper = std::getenv("STRATA_CORPUS");
  return paper != nullptr && *paper != '\0';
#endif
}

// Trained once: on the paper's corpus and the project's (trained_with_paper_corpus), else on the
// project's corpus alone; later test processes load the saved model.
const LiftedGrounder& grounder() {
  static const std::unique_ptr<LiftedGrounder> trained = [] {
    TrainingData data;
    std::vector<fs::path> corpora = {source_dir() / "corpus"};
    const bool with_paper = trained_with_paper_corpus();
    if (with_paper) corpora.push_back(std::getenv("STRATA_CORPUS"));
    auto made = std::make_unique<LiftedGrounder>();
    made->configure(PluginContext{},
                    ParameterValues::validate(LiftedGrounder::parameter_schema(), {}));
    const fs::path cache = cached_model_file(with_paper);
    if (fs::exists(cache)) {
      try {
        made->load(cache);
        return made;
      } catch (const std::exception&) {
        // unreadable: train again below
      }
    }
    for (const fs::path& dir : corpora) {
      const Corpus corpus = read_corpus(dir);
      for (const TrainingExample& example : corpus.all_examples()) data.examples.push_back(example);
      data.inventory = corpus.inventory();
    }
    made->train(data, TrainOptions{});
    // Written whole, then renamed: a process reading it never sees half a model.
    const fs::path partial = cache.string() + "." + std::to_string(::getpid()) + ".partial";
    made->save(partial);
    fs::rename(partial, cache);
    return made;
  }();
  return *trained;
}

GroundingWorld world(const std::string& name) {
  return grounding_world(
      load_world_config(source_dir() / "worlds" / (name + ".yaml"), nullptr).map);
}

GroundingHypothesis best(const std::string& text, const GroundingWorld& in) {
  const GroundingResult result = grounder().ground(text, in, 3);
  EXPECT_FALSE(result.refused()) << text << ": " << result.refusal;
  EXPECT_FALSE(result.hypotheses.empty()) << text;
  return result.hypotheses.empty() ? GroundingHypothesis{} : result.hypotheses.front();
}

TEST(LiftedGrounder, NamesARoomColourNeverSeenInTraining) {
  const GroundingWorld four_rooms = world("four_rooms");
  EXPECT_EQ(best("go to the yellow room", four_rooms).label, "agentInRegion agent0 roomIsYellow");
  EXPECT_EQ(best("Walk into the green room.", four_rooms).label,
            "agentInRegion agent0 roomIsGreen");
}

TEST(LiftedGrounder, PicksTheBlockByShapeAndColour) {
  const GroundingWorld four_rooms = world("four_rooms");
  EXPECT_EQ(best("take the yellow basket to the green room", four_rooms).label,
            "blockInRegion block1 roomIsGreen");
  EXPECT_EQ(best("push the chair into the blue room", four_rooms).label,
            "blockInRegion block0 roomIsBlue");
  EXPECT_EQ(best("bring the basket to the red room", four_rooms).label,
            "blockInRegion block1 roomIsRed");
}

TEST(LiftedGrounder, ARoomToldByTheObjectInItIsWhereThatObjectIsNow) {
  GroundingWorld four_rooms = world("four_rooms");
  // The basket starts in the blue room, the chair in the red one.
  EXPECT_EQ(best("head over to the room with the basket", four_rooms).label,
            "agentInRegion agent0 roomIsBlue");
  EXPECT_EQ(best("take the basket to the room where the chair is", four_rooms).label,
            "blockInRegion block1 roomIsRed");
  // Once the chair is in the yellow room, that is the room with the chair.
  four_rooms.state.blocks[0] = {7, 3};
  EXPECT_EQ(best("take the basket to the room where the chair is", four_rooms).label,
            "blockInRegion block1 roomIsYellow");
}

TEST(LiftedGrounder, ADoorAsTheDestinationIsThatDoorAtL1) {
  const GroundingWorld four_rooms = world("four_rooms");
  // door0 joins red and green, door2 blue and yellow, door3 red and yellow.
  const auto door_goal = [&](const std::string& text) {
    const GroundingHypothesis hypothesis = best(text, four_rooms);
    return to_string(hypothesis.level) + " " + hypothesis.label;
  };
  EXPECT_EQ(door_goal("go to the door between the red and the yellow room"),
            "L1 agentInRegion agent0 door3");
  EXPECT_EQ(door_goal("Walk to the doorway connecting the blue and yellow rooms and wait there."),
            "L1 agentInRegion agent0 door2");
  EXPECT_EQ(door_goal("stand in the door of the green room that leads to the red room"),
            "L1 agentInRegion agent0 door0");
  EXPECT_EQ(door_goal("push the chair to the door of the green room"),
            "L1 blockInRegion block0 door0");
  // Through a door is into the room beyond it.
  EXPECT_EQ(door_goal("go through the door into the green room"),
            "L1 agentInRegion agent0 roomIsGreen");
  // No door joins the red and the blue room: refused, with the doors there are.
  const GroundingResult none =
      grounder().ground("go to the door between the red and the blue room", four_rooms, 3);
  EXPECT_TRUE(none.refused());
  EXPECT_NE(none.refusal.find("no door between the red and blue rooms"), std::string::npos)
      << none.refusal;
  EXPECT_NE(none.refusal.find("door3 (red-yellow)"), std::string::npos) << none.refusal;
  // In the paper corpus's own layout a door destination means what its commands meant: a room.
  if (trained_with_paper_corpus()) {
    EXPECT_EQ(best("walk over to the door", paper_grounding_world()).label.find("door"),
              std::string::npos);
  }
}

TEST(LiftedGrounder, StayingWithADeliveredBlockPutsTheRobotThereToo) {
  const GroundingWorld four_rooms = world("four_rooms");
  EXPECT_EQ(best("move the basket to the red room and wait there", four_rooms).label,
            "agentInRegion agent0 roomIsRed blockInRegion block1 roomIsRed");
  EXPECT_EQ(best("bring the chair into the green room and stay with it", four_rooms).label,
            "agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsGreen");
  // Without it the robot may end anywhere.
  EXPECT_EQ(best("take the chair to the blue room", four_rooms).label,
            "blockInRegion block0 roomIsBlue");
}

TEST(LiftedGrounder, ARoomOnlyPassedThroughIsNotWhereTheCommandEnds) {
  // The corpus tells routes in the order they are driven, so the network read the last room
  // named as the goal: "go to the red room via the green room" drove to the green room.
  const GroundingWorld four_rooms = world("four_rooms");
  EXPECT_EQ(best("go to the red room via the green room", four_rooms).label,
            "agentInRegion agent0 roomIsRed");
  EXPECT_EQ(best("go to the red room past the green room", four_rooms).label,
            "agentInRegion agent0 roomIsRed");
  // (A model of the project's corpus alone also sends the robot along: the check is the rooms.)
  const std::string basket =
      best("take the basket to the green room by way of the blue room", four_rooms).label;
  EXPECT_NE(basket.find("blockInRegion block1 roomIsGreen"), std::string::npos) << basket;
  EXPECT_EQ(basket.find("roomIsBlue"), std::string::npos) << basket;
  // Told in the order driven, and a room passed with nowhere else to go, as before.
  EXPECT_EQ(best("go through the green room into the red room", four_rooms).label,
            "agentInRegion agent0 roomIsRed");
  EXPECT_EQ(best("go through the green room", four_rooms).label,
            "agentInRegion agent0 roomIsGreen");
}

TEST(LiftedGrounder, AnObjectOrHereAsTheDestinationIsTheNearestGoalTheGrammarHas) {
  // These drove south (p 0.78-0.95): the grammar has no goal "next to the basket".
  // The basket is in the blue room, the robot in the yellow one.
  GroundingWorld four_rooms = world("four_rooms");
  EXPECT_EQ(best("go to the basket", four_rooms).label, "agentInRegion agent0 roomIsBlue");
  EXPECT_EQ(best("head towards the red chair please", four_rooms).label,
            "agentInRegion agent0 roomIsRed");
  EXPECT_EQ(best("bring the chair next to the basket", four_rooms).label,
            "blockInRegion block0 roomIsBlue");
  EXPECT_EQ(best("bring the basket back here", four_rooms).label,
            "blockInRegion block1 roomIsYellow");
  // The object's room now, wherever it is.
  four_rooms.state.blocks[1] = {2, 8};  // the basket into the green room
  EXPECT_EQ(best("go to the basket", four_rooms).label, "agentInRegion agent0 roomIsGreen");
  // Not when the text carries the object or names a room.
  EXPECT_EQ(best("go to the chair and push it into the blue room", four_rooms).label,
            "blockInRegion block0 roomIsBlue");
}

TEST(LiftedGrounder, AnObjectNamedOnlyAsALandmarkIsNotMoved) {
  // These moved the object into the room (p 0.95-0.98): the corpus names objects to move them.
  if (!trained_with_paper_corpus())
    GTEST_SKIP() << "needs a model of the paper's corpus (STRATA_CORPUS, normal build): one of "
                    "the project's corpus alone has no reading of these that moves no block";
  const GroundingWorld four_rooms = world("four_rooms");
  EXPECT_EQ(best("go past the chair into the green room", four_rooms).label,
            "agentInRegion agent0 roomIsGreen");
  EXPECT_EQ(best("avoid the chair and go to the green room", four_rooms).label,
            "agentInRegion agent0 roomIsGreen");
  EXPECT_EQ(best("walk around the yellow basket to the blue room", four_rooms).label,
            "agentInRegion agent0 roomIsBlue");
  // A verb that carries it still moves it.
  EXPECT_EQ(best("push the chair past the basket into the green room", four_rooms).label,
            "blockInRegion block0 roomIsGreen");
}

TEST(LiftedGrounder, WhereTheSpeakerIsIsRefusedAsNotKnown) {
  const GroundingWorld four_rooms = world("four_rooms");
  for (const std::string text : {"bring the yellow basket to me", "come here", "follow me"}) {
    const GroundingResult result = grounder().ground(text, four_rooms, 3);
    EXPECT_TRUE(result.refused()) << text;
    EXPECT_NE(result.refusal.find("the robot does not know: name a room (red, green, blue, "
                                  "yellow) or an object (red chair, yellow basket)"),
              std::string::npos)
        << text << ": " << result.refusal;
  }
}

TEST(LiftedGrounder, ARoomToldByWhereItIsOnTheMapIsThatRoom) {
  const GroundingWorld four_rooms = world("four_rooms");  // red and yellow below green and blue
  EXPECT_EQ(best("go to the top right room", four_rooms).label, "agentInRegion agent0 roomIsBlue");
  EXPECT_EQ(best("take the basket to the room in the lower left corner", four_rooms).label,
            "blockInRegion block1 roomIsRed");
  EXPECT_EQ(best("Drive into the north-west room.", four_rooms).label,
            "agentInRegion agent0 roomIsGreen");
  // In the corpus's own layout too (the paper's world: red below, green and blue above).
  EXPECT_EQ(best("go to the top right room", world("cleanup")).label,
            "agentInRegion agent0 roomIsBlue");
  // A place two rooms fit is asked about, naming them.
  const GroundingResult top = grounder().ground("go to the top room", four_rooms, 3);
  EXPECT_TRUE(top.refused());
  EXPECT_EQ(top.refusal, "which room? 'top' fits 2 rooms: the green or blue room");
}

TEST(LiftedGrounder, RefusesWhatTheWorldLacksAndSaysWhatExists) {
  const GroundingWorld four_rooms = world("four_rooms");
  const GroundingResult purple = grounder().ground("go to the purple room", four_rooms, 3);
  ASSERT_TRUE(purple.refused());
  EXPECT_EQ(purple.refusal, "no purple room here; rooms: red, green, blue, yellow");
  const GroundingResult basket =
      grounder().ground("take the blue basket to the red room", four_rooms, 3);
  ASSERT_TRUE(basket.refused());
  EXPECT_EQ(basket.refusal, "no blue basket here; objects: red chair, yellow basket");
  // In the paper's world pink and purple are what its users called the red and blue rooms.
  EXPECT_FALSE(grounder().ground("go to the pink room", paper_grounding_world(), 3).refused());
  // A colour no room has, before a thing, is an object's: here no object is a purple dog...
  const GroundingResult dog =
      grounder().ground("take the purple dog to the red room", four_rooms, 3);
  ASSERT_TRUE(dog.refused());
  EXPECT_EQ(dog.refusal, "no purple dog here; objects: red chair, yellow basket");
  // ...but in the paper's world its users called its one object a "yellow dog" too, and a
  // violet room is its purple one.
  EXPECT_EQ(best("push the yellow dog into the green room", paper_grounding_world()).label,
            "blockInRegion block0 roomIsGreen");
  EXPECT_EQ(best("go to the violet room", paper_grounding_world()).label,
            "agentInRegion agent0 roomIsBlue");
}

TEST(LiftedGrounder, AThingNoWordOfTrainingNamesIsRefusedNotReadAsTheRestOfTheCommand) {
  const GroundingWorld four_rooms = world("four_rooms");
  // Without the refusal "bring the lamp to the red room" sent the robot to the red room.
  const GroundingResult lamp = grounder().ground("Bring the lamp to the red room.", four_rooms, 3);
  ASSERT_TRUE(lamp.refused()) << lamp.hypotheses.front().label;
  EXPECT_EQ(lamp.refusal, "no lamp here; objects: red chair, yellow basket");
  const GroundingResult kitchen = grounder().ground("go to the kitchen", four_rooms, 3);
  ASSERT_TRUE(kitchen.refused());
  EXPECT_EQ(kitchen.refusal,
            "no kitchen here; rooms: red, green, blue, yellow; objects: red chair, yellow basket");
  // Idioms, places and typos of known words are read as before.
  EXPECT_EQ(best("go to the green room in a hurry", four_rooms).label,
            "agentInRegion agent0 roomIsGreen");
  EXPECT_EQ(best("take the chiar to the blue room", four_rooms).label,
            "blockInRegion block0 roomIsBlue");
  // With one object, a thing to carry is that object, however it is called.
  EXPECT_EQ(best("push the lamp into the green room", world("cleanup")).label,
            "blockInRegion block0 roomIsGreen");
}

TEST(LiftedGrounder, AnObjectTheCommandDoesNotTellApartIsAskedFor) {
  const GroundingWorld four_rooms = world("four_rooms");
  for (const char* text :
       {"bring it back to the red room", "push the object into the green room"}) {
    const GroundingResult result = grounder().ground(text, four_rooms, 1);
    ASSERT_TRUE(result.refused()) << text << " read as " << result.hypotheses.front().label;
    EXPECT_EQ(result.refusal,
              "which object? the command does not say; objects: red chair, yellow basket");
  }
  // One object: nothing to ask.
  EXPECT_EQ(best("bring it back to the red room", paper_grounding_world()).label,
            "blockInRegion block0 roomIsRed");
}

TEST(LiftedGrounder, OutsideTheCorpusLayoutACommandNamingNoObjectMovesNoBlock) {
  if (!trained_with_paper_corpus())
    GTEST_SKIP() << "needs a model of the paper's corpus (STRATA_CORPUS, normal build): its \"come "
                    "back\" commands are "
                    "what reads as the chair's goal";
  // In the corpus "come back" and "head back" are mostly said of bringing the chair back.
  const GroundingWorld four_rooms = world("four_rooms");
  // The robot's goal, at whichever level (agentInRoom at L0, agentInRegion above).
  for (const auto& [text, room] : {std::pair{"head back to the red room", "roomIsRed"},
                                   std::pair{"come back to the green room", "roomIsGreen"}}) {
    const std::string label = best(text, four_rooms).label;
    EXPECT_EQ(label.find("block"), std::string::npos) << text << ": " << label;
    EXPECT_NE(label.find(std::string("agent0 ") + room), std::string::npos)
        << text << ": " << label;
  }
}

TEST(LiftedGrounder, AMoveAfterAGoalIsASequence) {
  const GroundingWorld four_rooms = world("four_rooms");
  const GroundingHypothesis sequence =
      best("go to the red room and then go north twice", four_rooms);
  const std::vector<GroundedGoal> goals = goals_of(sequence);
  ASSERT_EQ(goals.size(), 3u);
  EXPECT_EQ(goals[0].label, "agentInRegion agent0 roomIsRed");
  EXPECT_EQ(goals[1], (GroundedGoal{Level::kL0, "goNorth"}));
  EXPECT_EQ(goals[2], (GroundedGoal{Level::kL0, "goNorth"}));
  // Two room goals: a sequence when each clause reads confidently alone, else the one goal
  // the whole command reads as; either way it ends in the chair's goal. (The project's corpus
  // alone is too small to read the whole command right.)
  if (!trained_with_paper_corpus()) return;
  const std::vector<GroundedGoal> fetch =
      goals_of(best("go to the red room then push the chair to the blue room", four_rooms));
  ASSERT_LE(fetch.size(), 2u);
  if (fetch.size() == 2) {
    EXPECT_EQ(fetch[0].label, "agentInRegion agent0 roomIsRed");
  }
  EXPECT_EQ(fetch.back().label, "blockInRegion block0 roomIsBlue");
}

TEST(LiftedGrounder, InTheCorpusLayoutALaterClauseIsTheMoveItSays) {
  // In the paper's world a move south alone reads as the corpus's route from its start (the red
  // room); after another goal the robot is elsewhere, so the clause is the move, repeated.
  if (!trained_with_paper_corpus())
    GTEST_SKIP() << "needs a model of the paper's corpus (STRATA_CORPUS, normal build): its "
                    "\"go south\" commands are what reads as a route";
  for (const auto& [text, room, move] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"go to the green room, then go south twice", "roomIsGreen", "goSouth"},
           {"go to the red room and then go north twice", "roomIsRed", "goNorth"}}) {
    const std::vector<GroundedGoal> goals = goals_of(best(text, paper_grounding_world()));
    ASSERT_EQ(goals.size(), 3u) << text;
    EXPECT_EQ(goals[0].label, "agentInRegion agent0 " + room) << text;
    EXPECT_EQ(goals[1], (GroundedGoal{Level::kL0, move})) << text;
    EXPECT_EQ(goals[2], (GroundedGoal{Level::kL0, move})) << text;
  }
}

TEST(LiftedGrounder, AGoalThenAnotherKeepsTheBlockWhereItWasPut) {
  const std::vector<GroundedGoal> goals = goals_of(
      best("First take the yellow basket to the red room. After that, go to the blue room.",
           world("four_rooms")));
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals[0].label, "blockInRegion block1 roomIsRed");
  EXPECT_EQ(goals[1].label, "agentInRegion agent0 roomIsBlue blockInRegion block1 roomIsRed");
}

TEST(LiftedGrounder, ALaterClauseNamingNoObjectDoesNotMoveTheDeliveredBlockAgain) {
  if (!trained_with_paper_corpus())
    GTEST_SKIP() << "needs a model of the paper's corpus (STRATA_CORPUS, normal build): its \"come "
                    "back\" commands are "
                    "what makes the clause read as the chair's goal";
  const GroundingWorld four_rooms = world("four_rooms");
  // The issue's own example: the chair to the blue room, then the robot to the green room.
  const std::vector<GroundedGoal> goals = goals_of(best(
      "first bring the chair to the blue room and then come back to the green room", four_rooms));
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals[0].label, "blockInRegion block0 roomIsBlue");
  EXPECT_EQ(goals[1].label, "agentInRegion agent0 roomIsGreen blockInRegion block0 roomIsBlue");
}

TEST(LiftedGrounder, TwoBlocksAreTwoGoalsAndTheLaterKeepsTheEarlier) {
  const GroundingWorld four_rooms = world("four_rooms");
  // Coordinated in one sentence, and told one after the other: either way the run ends with
  // both blocks in their rooms (one reading of the network has one block slot).
  for (const char* text : {"bring the chair to the green room and the basket to the yellow room",
                           "take the chair to the green room, then take the basket to the "
                           "yellow room"}) {
    const std::vector<GroundedGoal> goals = goals_of(best(text, four_rooms));
    ASSERT_EQ(goals.size(), 2u) << text;
    EXPECT_EQ(goals[0].label, "blockInRegion block0 roomIsGreen") << text;
    EXPECT_EQ(goals[1].label, "blockInRegion block0 roomIsGreen blockInRegion block1 roomIsYellow")
        << text;
  }
}

TEST(LiftedGrounder, ARepeatedMoveIsOneGoalPerRepetition) {
  const std::vector<GroundedGoal> goals = goals_of(best("go east twice", world("four_rooms")));
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals[0], (GroundedGoal{Level::kL0, "goEast"}));
  EXPECT_EQ(goals[1], (GroundedGoal{Level::kL0, "goEast"}));
  EXPECT_EQ(goals_of(best("go west", world("four_rooms"))).size(), 1u);
}

TEST(LiftedGrounder, ProbabilitiesAreRankedAndBounded) {
  // A command that names no object has no reading that moves a block outside the corpus's
  // layout: its 20 readings (the moves, and the agent in each room, or door at L1).
  const GroundingResult robot = grounder().ground("go to the blue room", world("four_rooms"), 50);
  ASSERT_EQ(robot.hypotheses.size(), 20u);
  for (const GroundingHypothesis& hypothesis : robot.hypotheses)
    EXPECT_EQ(hypothesis.label.find("block"), std::string::npos) << hypothesis.label;
  const GroundingResult result =
      grounder().ground("take the chair to the blue room", world("four_rooms"), 50);
  ASSERT_EQ(result.hypotheses.size(), 50u);
  double total = 0.0;
  for (std::size_t i = 0; i < result.hypotheses.size(); ++i) {
    EXPECT_GE(result.hypotheses[i].probability, 0.0);
    if (i > 0) {
      EXPECT_LE(result.hypotheses[i].probability, result.hypotheses[i - 1].probability);
    }
    total += result.hypotheses[i].probability;
  }
  EXPECT_LE(total, 1.0 + 1e-6);
}

TEST(LiftedGrounder, ModelFileRoundTripsAndCorruptionIsAClearError) {
  const fs::path file =
      fs::temp_directory_path() / ("lifted_test_" + std::to_string(::getpid()) + ".model");
  grounder().save(file);
  LiftedGrounder loaded;
  loaded.load(file);
  const GroundingWorld four_rooms = world("four_rooms");
  for (const std::string text : {"go to the yellow room", "move the basket to the blue room"}) {
    const auto a = grounder().ground(text, four_rooms, 4).hypotheses;
    const auto b = loaded.ground(text, four_rooms, 4).hypotheses;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].label, b[i].label);
      EXPECT_NEAR(a[i].probability, b[i].probability, 1e-6);
    }
  }
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5A);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  LiftedGrounder broken;
  try {
    broken.load(file);
    ADD_FAILURE() << "a corrupted model file loaded";
  } catch (const ModelFileError& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
  EXPECT_FALSE(broken.trained());
  fs::remove(file);
}

// The readings of `text` in `in`, one line each: labels (and the goals after them) and
// probabilities.
std::string readings(const LiftedGrounder& by, const std::string& text, const GroundingWorld& in) {
  const GroundingResult result = by.ground(text, in, 5);
  std::ostringstream out;
  out.precision(12);
  out << "refusal [" << result.refusal << "]";
  for (const GroundingHypothesis& hypothesis : result.hypotheses) {
    out << "\n" << static_cast<int>(hypothesis.level) << " " << hypothesis.label;
    for (const GroundedGoal& goal : hypothesis.then) out << " ; " << goal.label;
    out << " p=" << hypothesis.probability;
  }
  return out.str();
}

const std::vector<std::string>& layout_sensitive_commands() {
  static const std::vector<std::string> texts = {
      "head to the red room now",
      "go to the door of the blue room",
      "move the chair to the green room",
      "step down three left four up once",
      "go south then go west then go north into the room",
      "take the chair to the blue room then go to the green room"};
  return texts;
}

fs::path saved_model(const std::string& name) {
  const fs::path file = fs::temp_directory_path() /
                        ("lifted_test_" + name + "_" + std::to_string(::getpid()) + ".model");
  grounder().save(file);
  return file;
}

// The grounder keeps the context of the last world it grounded in (the layout's literal
// classes, region names, the doors' rooms): a world that differs in any part of it must get
// its own, i.e. read as a grounder that never saw the first world reads it.
TEST(LiftedGrounder, AChangedWorldDoesNotReuseTheLastWorldsContext) {
  const fs::path file = saved_model("context");
  LiftedGrounder used;
  used.load(file);
  const GroundingWorld base = world("cleanup");
  std::vector<std::pair<std::string, GroundingWorld>> variants = {
      {"recoloured rooms", world("cleanup_recoloured")}};
  GroundingWorld moved = base;
  moved.state.agent.x = 2;  // from the blue room into the red one
  moved.state.agent.y = 2;
  variants.emplace_back("agent in another room", moved);
  GroundingWorld door_renamed = base;
  door_renamed.map.doors[0].name = "door7";
  variants.emplace_back("a door renamed", door_renamed);
  GroundingWorld doors_swapped = base;
  std::swap(doors_swapped.map.doors[0].bounds, doors_swapped.map.doors[1].bounds);
  variants.emplace_back("doors joining other rooms", doors_swapped);
  GroundingWorld block_renamed = base;
  block_renamed.map.blocks[0].name = "block9";
  variants.emplace_back("a block renamed", block_renamed);
  GroundingWorld agent_renamed = base;
  agent_renamed.map.agent.name = "agent3";
  variants.emplace_back("the agent renamed", agent_renamed);
  for (const auto& [what, variant] : variants) {
    LiftedGrounder fresh;
    fresh.load(file);
    bool any_differs = false;
    for (const std::string& text : layout_sensitive_commands()) {
      const std::string in_base = readings(used, text, base);  // the base world's context
      const std::string in_variant = readings(used, text, variant);
      EXPECT_EQ(in_variant, readings(fresh, text, variant)) << what << ": " << text;
      any_differs = any_differs || in_variant != in_base;
    }
    EXPECT_TRUE(any_differs) << what << " changes no reading: the test would not notice reuse";
  }
  fs::remove(file);
}

// A few epochs of a small network on the project's corpus, with `extra` parameters.
std::unique_ptr<LiftedGrounder> small_grounder(const std::map<std::string, ParameterValue>& extra,
                                               const TrainOptions& options) {
  std::map<std::string, ParameterValue> values = {{"epochs", std::int64_t{3}},
                                                  {"min_steps", std::int64_t{0}},
                                                  {"gru_size", std::int64_t{9}},
                                                  {"embedding_size", std::int64_t{5}},
                                                  {"hidden_size", std::int64_t{11}}};
  for (const auto& [name, value] : extra) values[name] = value;
  auto small = std::make_unique<LiftedGrounder>();
  small->configure(PluginContext{},
                   ParameterValues::validate(LiftedGrounder::parameter_schema(), values));
  TrainingData data;
  const Corpus corpus = read_corpus(source_dir() / "corpus");
  data.examples = corpus.all_examples();
  data.inventory = corpus.inventory();
  small->train(data, options);
  return small;
}

// A grounder that loads another model grounds with that model's weights and worlds, not with
// the inference table or world context it made for the one before.
TEST(LiftedGrounder, LoadingAnotherModelReplacesItsInferenceTableAndWorldContext) {
  const fs::path big = saved_model("big");
  const std::unique_ptr<LiftedGrounder> trained_small = small_grounder({}, TrainOptions{});
  const LiftedGrounder& small = *trained_small;
  const fs::path small_file = big.string() + ".small";
  small.save(small_file);

  LiftedGrounder used;
  used.load(big);
  const GroundingWorld base = world("cleanup");
  bool any_differs = false;
  for (const std::string& text : layout_sensitive_commands()) {
    const std::string with_big = readings(used, text, base);
    EXPECT_EQ(readings(small, text, base), readings(small, text, base)) << "deterministic";
    any_differs = any_differs || with_big != readings(small, text, base);
  }
  ASSERT_TRUE(any_differs) << "the two models read every command alike";
  used.load(small_file);
  for (const std::string& text : layout_sensitive_commands())
    EXPECT_EQ(readings(used, text, base), readings(small, text, base)) << text;
  fs::remove(big);
  fs::remove(small_file);
}

// An ensemble reads with its members' mean logits, the same whether its members trained one after
// the other or each on a thread; its model file keeps every member, and a member count the file
// cannot hold is refused.
TEST(LiftedGrounder, AnEnsembleIsItsMembersMeanAndItsModelFileKeepsEveryMember) {
  // Progress runs over the whole ensemble, however its members train.
  std::vector<std::pair<std::int64_t, std::int64_t>> in_turn_progress, parallel_progress;
  TrainOptions one_thread;
  one_thread.threads = 1;
  const auto single = small_grounder({{"ensemble", std::int64_t{1}}}, one_thread);
  one_thread.progress = [&](std::int64_t done, std::int64_t total) {
    in_turn_progress.emplace_back(done, total);
  };
  const auto in_turn = small_grounder({{"ensemble", std::int64_t{2}}}, one_thread);
  TrainOptions threads;
  threads.progress = [&](std::int64_t done, std::int64_t total) {
    parallel_progress.emplace_back(done, total);
  };
  const auto in_parallel = small_grounder({{"ensemble", std::int64_t{2}}}, threads);
  for (const auto* progress : {&in_turn_progress, &parallel_progress}) {
    ASSERT_FALSE(progress->empty());
    EXPECT_EQ(progress->back().first, progress->back().second);
    for (std::size_t i = 1; i < progress->size(); ++i) {
      EXPECT_GT((*progress)[i].first, (*progress)[i - 1].first);
      EXPECT_EQ((*progress)[i].second, progress->front().second);
    }
  }
  EXPECT_EQ(in_turn_progress.size(), parallel_progress.size()) << "each member's epochs";
  EXPECT_EQ(in_turn_progress.size(), 2u * 3u) << "two members of three epochs";
  const GroundingWorld base = world("cleanup");
  bool any_differs = false;
  for (const std::string& text : layout_sensitive_commands()) {
    EXPECT_EQ(readings(*in_turn, text, base), readings(*in_parallel, text, base)) << text;
    any_differs = any_differs || readings(*in_turn, text, base) != readings(*single, text, base);
  }
  EXPECT_TRUE(any_differs) << "the second member changes no reading";

  const fs::path file =
      fs::temp_directory_path() / ("lifted_test_ensemble_" + std::to_string(::getpid()) + ".model");
  in_turn->save(file);
  LiftedGrounder loaded;
  loaded.load(file);
  for (const std::string& text : layout_sensitive_commands())
    EXPECT_EQ(readings(loaded, text, base), readings(*in_turn, text, base)) << text;

  // The one-member file is the two-member file's first member: where they first differ is the
  // member count.
  single->save(file);
  const std::string one = read_model_file(file, kPluginName, kModelFormatVersion);
  in_turn->save(file);
  const std::string two = read_model_file(file, kPluginName, kModelFormatVersion);
  const std::size_t count_at = static_cast<std::size_t>(
      std::mismatch(one.begin(), one.end(), two.begin()).first - one.begin());
  ASSERT_LT(count_at, one.size());
  ASSERT_EQ(two[count_at], 2);
  for (const auto& [count, expected] :
       {std::pair<char, std::string>{0, "ensemble of 0 networks (expected 1 to 16)"},
        {3, "bytes"}}) {
    std::string bad = two;
    bad[count_at] = count;
    write_model_file(file, kPluginName, kModelFormatVersion, bad);
    LiftedGrounder broken;
    try {
      broken.load(file);
      ADD_FAILURE() << "a model file claiming " << int{count} << " members loaded";
    } catch (const ModelFileError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(file.string()), std::string::npos) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
    EXPECT_FALSE(broken.trained());
  }
  fs::remove(file);
}

// Room and Region predicates name the same task at different levels.
std::string task_of(const std::string& label) {
  std::string out = label;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"agentInRoom", "agentInRegion"},
        {"blockInRoom", "blockInRegion"}}) {
    for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from))
      out.replace(at, from.size(), to);
  }
  return out;
}

TEST(LiftedGrounder, DevSetOfTheTeamsOwnCommands) {
  std::ifstream in(source_dir() / "plugins/grounders/lifted/test/data/dev_commands.tsv");
  ASSERT_TRUE(in) << "dev set missing";
  int total = 0;
  int right = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab1 = line.find('\t');
    const std::size_t tab2 = line.find('\t', tab1 + 1);
    const std::string world_name = line.substr(0, tab1);
    const std::string text = line.substr(tab1 + 1, tab2 - tab1 - 1);
    const std::string gold = line.substr(tab2 + 1);
    const GroundingResult result = grounder().ground(text, world(world_name), 1);
    std::string got = result.refused() ? "REFUSE" : "";
    if (!result.refused() && !result.hypotheses.empty()) {
      for (const GroundedGoal& goal : goals_of(result.hypotheses.front()))
        got += (got.empty() ? "" : " ; ") + task_of(goal.label);
    }
    std::string want;
    std::istringstream goals(gold);
    for (std::string part; std::getline(goals, part, ';');) {
      const std::size_t start = part.find_first_not_of(' ');
      std::string goal = part.substr(start, part.find_last_not_of(' ') - start + 1);
      if (goal != "REFUSE") goal = task_of(goal.substr(goal.find(' ') + 1));
      want += (want.empty() ? "" : " ; ") + goal;
    }
    ++total;
    right += got == want ? 1 : 0;
    if (got != want)
      std::printf("  dev miss [%s] %s\n      got  %s\n      want %s\n", world_name.c_str(),
                  text.c_str(), got.c_str(), want.c_str());
  }
  std::printf("dev set: %d of %d right\n", right, total);
  EXPECT_GE(right, static_cast<int>(0.8 * total));
}

}  // namespace
}  // namespace strata::lifted
