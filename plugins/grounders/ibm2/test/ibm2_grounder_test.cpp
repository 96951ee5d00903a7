// The ibm2 plugin as the runtime uses it: loaded by name, configured, trained, saved, loaded.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "strata/grounder.hpp"
#include "strata/model_file.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;

TrainingData room_data() {
  TrainingData data;
  data.inventory.classes = {{Level::kL0, "goNorth"},
                            {Level::kL0, "goSouth"},
                            {Level::kL2, "agentInRegion agent0 roomIsRed"},
                            {Level::kL2, "agentInRegion agent0 roomIsBlue"}};
  for (int repeat = 0; repeat < 3; ++repeat) {
    data.examples.push_back({"go north", Level::kL0, "goNorth"});
    data.examples.push_back({"move up one step", Level::kL0, "goNorth"});
    data.examples.push_back({"go south", Level::kL0, "goSouth"});
    data.examples.push_back({"move down one step", Level::kL0, "goSouth"});
    data.examples.push_back({"go to the red room", Level::kL2, "agentInRegion agent0 roomIsRed"});
    data.examples.push_back({"walk to the red room", Level::kL2, "agentInRegion agent0 roomIsRed"});
    data.examples.push_back({"go to the blue room", Level::kL2, "agentInRegion agent0 roomIsBlue"});
    data.examples.push_back(
        {"walk to the blue room", Level::kL2, "agentInRegion agent0 roomIsBlue"});
  }
  return data;
}

PluginPtr<Grounder> make_ibm2(PluginLoader* loader,
                              std::map<std::string, ParameterValue> parameters = {}) {
  return loader->instantiate_as<Grounder>(PluginKind::kGrounder, "ibm2", parameters,
                                          PluginContext{});
}

TEST(Ibm2Plugin, TrainsAndGroundsWithLevels) {
  PluginLoader loader;
  PluginPtr<Grounder> grounder = make_ibm2(&loader);
  EXPECT_FALSE(grounder->trained());
  EXPECT_THROW(grounder->ground("go north", strata::paper_grounding_world(), 1).hypotheses,
               std::logic_error);
  grounder->train(room_data(), TrainOptions{});
  ASSERT_TRUE(grounder->trained());
  const std::vector<GroundingHypothesis> north =
      grounder->ground("Go NORTH!", strata::paper_grounding_world(), 3).hypotheses;
  ASSERT_EQ(north.size(), 3U);
  EXPECT_EQ(north[0].level, Level::kL0);
  EXPECT_EQ(north[0].label, "goNorth");
  EXPECT_GE(north[0].probability, north[1].probability);
  const std::vector<GroundingHypothesis> blue =
      grounder->ground("walk to the blue room", strata::paper_grounding_world(), 1).hypotheses;
  ASSERT_EQ(blue.size(), 1U);
  EXPECT_EQ(blue[0].level, Level::kL2);
  EXPECT_EQ(blue[0].label, "agentInRegion agent0 roomIsBlue");
  EXPECT_GT(blue[0].probability, 0.5);
  EXPECT_LE(blue[0].probability, 1.0);
  EXPECT_TRUE(grounder->ground("go north", strata::paper_grounding_world(), 0).hypotheses.empty());
}

TEST(Ibm2Plugin, RejectsBadParameters) {
  PluginLoader loader;
  EXPECT_THROW(make_ibm2(&loader, {{"scorer", std::string("best")}}), PluginLoadError);
  EXPECT_THROW(make_ibm2(&loader, {{"ibm1_iterations", std::int64_t{-1}}}), PluginLoadError);
  EXPECT_THROW(make_ibm2(&loader, {{"no_such_key", true}}), PluginLoadError);
}

TEST(Ibm2Plugin, SavedModelGroundsTheSame) {
  PluginLoader loader;
  PluginPtr<Grounder> trained = make_ibm2(&loader, {{"scorer", std::string("additive")}});
  trained->train(room_data(), TrainOptions{});
  const fs::path file =
      fs::temp_directory_path() / ("ibm2_plugin_test_" + std::to_string(::getpid()) + ".model");
  trained->save(file);
  PluginPtr<Grounder> loaded = make_ibm2(&loader, {{"scorer", std::string("additive")}});
  loaded->load(file);
  for (const char* text :
       {"go south", "walk to the red room", "move up one step", "unknown words only"}) {
    const auto a = trained->ground(text, strata::paper_grounding_world(), 4).hypotheses;
    const auto b = loaded->ground(text, strata::paper_grounding_world(), 4).hypotheses;
    ASSERT_EQ(a.size(), b.size()) << text;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].label, b[i].label) << text;
      EXPECT_EQ(a[i].level, b[i].level) << text;
      EXPECT_DOUBLE_EQ(a[i].probability, b[i].probability) << text;
    }
  }
  fs::remove(file);
}

}  // namespace
}  // namespace strata
