// The plugin loader refuses broken plugins with messages that name the file, and keeps
// libraries loaded while their objects live.
#include "strata/runtime/plugin_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <latch>
#include <thread>
#include <vector>

#include "strata/planner.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;

const fs::path kBrokenDir = STRATA_BROKEN_PLUGIN_DIR;

fs::path broken(const std::string& name) {
  return kBrokenDir / ("strata_plugin_" + name + ".so");
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const PluginLoadError& error) {
    return error.what();
  }
  return "";
}

TEST(PluginLoader, RefusesWrongAbiBeforeReadingAnythingElse) {
  PluginLoader loader({kBrokenDir});
  const std::string message = error_of([&] { loader.inspect(broken("wrong_abi")); });
  EXPECT_NE(message.find(broken("wrong_abi").string()), std::string::npos) << message;
  EXPECT_NE(message.find("ABI 999"), std::string::npos) << message;
  EXPECT_NE(message.find("ABI " + std::to_string(kAbiVersion)), std::string::npos) << message;
}

TEST(PluginLoader, RefusesLibraryWithoutEntrySymbol) {
  PluginLoader loader({kBrokenDir});
  const std::string message = error_of([&] { loader.inspect(broken("no_entry")); });
  EXPECT_NE(message.find(broken("no_entry").string()), std::string::npos) << message;
  EXPECT_NE(message.find("strata_plugin_entry"), std::string::npos) << message;
}

TEST(PluginLoader, ReportsUndefinedSymbolsAtLoad) {
  PluginLoader loader({kBrokenDir});
  const std::string message = error_of([&] { loader.inspect(broken("undefined_symbol")); });
  EXPECT_NE(message.find("cannot load"), std::string::npos) << message;
  EXPECT_NE(message.find("helper_that_is_not_linked"), std::string::npos) << message;
}

TEST(PluginLoader, ReportsThrowingFactoryWithFileAndReason) {
  PluginLoader loader({kBrokenDir});
  const PluginInfo info = loader.inspect(broken("throwing_factory"));
  EXPECT_EQ(info.name, "throwing_factory");
  const std::string message = error_of([&] { (void)loader.create(info); });
  EXPECT_NE(message.find("factory threw"), std::string::npos) << message;
  EXPECT_NE(message.find("imaginary GPU"), std::string::npos) << message;
  EXPECT_NE(message.find(info.path.string()), std::string::npos) << message;
}

TEST(PluginLoader, UnknownNameListsSearchPathAndEveryPluginFound) {
  PluginLoader loader({kBrokenDir, "/nonexistent/strata/plugins"});
  const std::string message =
      error_of([&] { (void)loader.find(PluginKind::kPlanner, "nonesuch"); });
  EXPECT_NE(message.find("no planner plugin named 'nonesuch'"), std::string::npos) << message;
  EXPECT_NE(message.find(kBrokenDir.string()), std::string::npos) << message;
  EXPECT_NE(message.find("/nonexistent/strata/plugins"), std::string::npos) << message;
  EXPECT_NE(message.find("test_configurable 1.2.3"), std::string::npos) << message;
  EXPECT_NE(message.find("throwing_factory"), std::string::npos) << message;
  // The refused libraries are listed with their reasons too.
  EXPECT_NE(message.find("ABI 999"), std::string::npos) << message;
}

TEST(PluginLoader, DiscoverListsGoodPluginsAndCollectsProblems) {
  PluginLoader loader({kBrokenDir});
  std::vector<std::string> problems;
  const std::vector<PluginInfo> found = loader.discover(&problems);
  std::vector<std::string> names;
  for (const PluginInfo& info : found) names.push_back(info.name);
  EXPECT_NE(std::find(names.begin(), names.end(), "test_configurable"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "unresolved"), names.end());
  EXPECT_EQ(problems.size(), 3u);  // wrong ABI, no entry, undefined symbol
}

TEST(PluginLoader, ValidatesParametersAgainstTheSchema) {
  PluginLoader loader({kBrokenDir});
  PluginContext context;
  context.instance_id = "mine";
  std::string message = error_of([&] {
    (void)loader.instantiate(PluginKind::kPlanner, "test_configurable",
                             {{"depht", std::int64_t{2}}}, context);
  });
  EXPECT_NE(message.find("unknown parameter 'depht'"), std::string::npos) << message;
  EXPECT_NE(message.find("depth"), std::string::npos) << message;
  message = error_of([&] {
    (void)loader.instantiate(PluginKind::kPlanner, "test_configurable",
                             {{"depth", std::int64_t{20}}}, context);
  });
  EXPECT_NE(message.find("'20'"), std::string::npos) << message;
  EXPECT_NE(message.find("int in [1"), std::string::npos) << message;
  message = error_of([&] {
    (void)loader.instantiate(PluginKind::kPlanner, "test_configurable",
                             {{"depth", std::int64_t{7}}}, context);
  });
  EXPECT_NE(message.find("configure failed: depth 7 is unlucky"), std::string::npos) << message;
}

TEST(PluginLoader, LibraryOutlivesTheLoaderWhileObjectsLive) {
  PluginPtr<Planner> planner;
  {
    PluginLoader loader({kBrokenDir});
    PluginContext context;
    context.instance_id = "survivor";
    planner =
        loader.instantiate_as<Planner>(PluginKind::kPlanner, "test_configurable", {}, context);
  }
  // The loader is gone; the object's code must still be mapped.
  const Plan plan = planner->plan(PlanningProblem{});
  EXPECT_FALSE(plan.solved);
  EXPECT_EQ(plan.failure.kind, FailureKind::kGoalUnreachable);
  EXPECT_EQ(plan.failure.detail, "this planner plans nothing");
}

TEST(PluginLoader, ThreadsMayInstantiateThroughOneLoaderAtOnce) {
  // Evaluation folds create their grounders in parallel through one loader; the first search
  // of the plugin path (every built plugin, then the broken ones) must happen once, whichever
  // thread gets there first.
  std::vector<std::filesystem::path> search_path = PluginLoader::default_search_path();
  search_path.push_back(kBrokenDir);
  const std::size_t plugins_found = PluginLoader(search_path).discover().size();
  ASSERT_GE(plugins_found, 1u);
  for (int round = 0; round < 5; ++round) {
    PluginLoader loader(search_path);
    std::vector<std::string> failures(4);
    std::latch start(static_cast<std::ptrdiff_t>(failures.size()));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < failures.size(); ++t) {
      threads.emplace_back([&loader, &failures, &start, t] {
        start.arrive_and_wait();
        try {
          PluginContext context;
          context.instance_id = "thread" + std::to_string(t);
          const auto planner = loader.instantiate_as<Planner>(PluginKind::kPlanner,
                                                              "test_configurable", {}, context);
          if (!planner) failures[t] = "no planner";
        } catch (const std::exception& error) {
          failures[t] = error.what();
        }
      });
    }
    for (std::thread& thread : threads) thread.join();
    for (const std::string& failure : failures) EXPECT_EQ(failure, "") << "round " << round;
    EXPECT_EQ(loader.discover().size(), plugins_found);
  }
}

TEST(PluginLoader, KindMismatchIsRefused) {
  PluginLoader loader({kBrokenDir});
  const std::string message = error_of([&] {
    (void)loader.instantiate(PluginKind::kGrounder, "test_configurable", {}, PluginContext{});
  });
  EXPECT_NE(message.find("no grounder plugin named 'test_configurable'"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace strata
