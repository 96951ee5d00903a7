// The grounder model cache: a relative `model:` path is resolved once, against the world file's
// folder (issue 11 item 2); a cache that cannot be written (read-only or full folder) only warns
// and the run goes on with the freshly trained model (item 14); `strata train --out DIR` is
// refused without leaving a temporary file behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "strata/runtime/session.hpp"

namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  return std::getenv("STRATA_SOURCE_DIR");
}

struct Result {
  int status = -1;
  std::string out;  ///< stdout and stderr together
};

Result shell(const std::string& command) {
  Result result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

// For `sh -c "..."` around a command that itself single-quotes its paths.
std::string double_quoted(const std::string& command) {
  return "\"" + command + "\"";
}

// A fresh scratch folder per test.
class ModelCache : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("strata_model_cache_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // The paper's map with the cheap IBM2 grounder and the given `model:` value.
  fs::path write_world(const fs::path& relative_file, const std::string& model) const {
    std::ifstream in(source_dir() / "worlds" / "cleanup.yaml");
    std::stringstream text;
    text << in.rdbuf();
    // Every grounder instance replaced by one IBM2 instance, the default.
    std::string yaml =
        std::regex_replace(text.str(), std::regex("grounders:[^\\n]*\\n(  [^\\n]*\\n)*"),
                           "grounders:\n  ibm2: {plugin: ibm2, model: " + model + "}\n");
    yaml = std::regex_replace(yaml, std::regex("grounder: [a-z_0-9]+"), "grounder: ibm2");
    const fs::path file = root_ / relative_file;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << yaml;
    return file;
  }

  std::string run_command(const fs::path& cwd, const fs::path& world_argument) const {
    return "cd " + quoted(cwd) + " && " + std::getenv("STRATA_CLI") + " run " +
           quoted(world_argument) + " --command 'go to the green room' --corpus " +
           quoted(source_dir() / "corpus");
  }

  fs::path root_;
};

TEST_F(ModelCache, RelativeModelPathIsResolvedOnceAgainstTheWorldFolder) {
  write_world("a/b/w.yaml", "../models/x.model");
  // Run from the scratch root with a relative world path, as `strata run a/b/w.yaml` would.
  const Result result = shell(run_command(root_, "a/b/w.yaml"));
  ASSERT_EQ(result.status, 0) << result.out;
  EXPECT_TRUE(fs::exists(root_ / "a" / "models" / "x.model")) << result.out;
  EXPECT_FALSE(fs::exists(root_ / "a" / "b" / "a")) << "resolved twice:\n" << result.out;
  // The second run reads the cached model instead of training again.
  const Result again = shell(run_command(root_, "a/b/w.yaml"));
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(again.out.find("training"), std::string::npos) << again.out;
}

TEST_F(ModelCache, SessionFindsTheModelBesideTheWorldFolder) {
  const fs::path world = write_world("worlds/w.yaml", "../models/x.model");
  const fs::path previous = fs::current_path();
  fs::current_path(root_);
  strata::SessionOptions options;
  options.corpus_dir = source_dir() / "corpus";
  {
    const auto session = strata::Session::open(fs::path("worlds") / "w.yaml", options);
    ASSERT_NE(session->grounder(), nullptr);
  }
  fs::current_path(previous);
  EXPECT_TRUE(fs::exists(root_ / "models" / "x.model"));
  EXPECT_FALSE(fs::exists(root_ / "worlds" / "models"));
}

// Whether the test may make its own user + mount namespace (for a read-only or tiny mount).
bool in_own_mount_namespace_available(std::string* why) {
  const Result probe = shell("unshare -rm true");
  if (probe.status == 0) return true;
  *why = "cannot create a user+mount namespace with `unshare -rm` here: " + probe.out;
  return false;
}

void expect_warned_and_ran(const Result& result, const fs::path& models) {
  EXPECT_EQ(result.status, 0) << result.out;
  EXPECT_NE(result.out.find("warning: could not cache the model"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("reached   yes"), std::string::npos) << result.out;
  EXPECT_FALSE(fs::exists(models / "x.model"));
  for (const fs::directory_entry& entry : fs::directory_iterator(models)) {
    ADD_FAILURE() << "left behind: " << entry.path();
  }
}

TEST_F(ModelCache, ReadOnlyModelFolderWarnsAndRunsWithTheTrainedModel) {
  std::string why;
  if (!in_own_mount_namespace_available(&why)) GTEST_SKIP() << why;
  const fs::path world = write_world("w/w.yaml", "../models/x.model");
  const fs::path models = root_ / "models";
  fs::create_directories(models);
  const Result result = shell("unshare -rm sh -c " +
                              double_quoted("mount --bind " + models.string() + " " +
                                            models.string() + " && mount -o remount,bind,ro " +
                                            models.string() + " && " + run_command(root_, world)));
  expect_warned_and_ran(result, models);
}

TEST_F(ModelCache, FullModelFolderWarnsAndRunsWithTheTrainedModel) {
  std::string why;
  if (!in_own_mount_namespace_available(&why)) GTEST_SKIP() << why;
  const fs::path world = write_world("w/w.yaml", "../models/x.model");
  const fs::path models = root_ / "models";
  fs::create_directories(models);
  // A 4 KiB tmpfs: far smaller than an IBM2 model, so the write fails with ENOSPC.
  const Result result =
      shell("unshare -rm sh -c " +
            double_quoted("mount -t tmpfs -o size=4k tmpfs " + models.string() + " && " +
                          run_command(root_, world) + " && ls -A " + models.string() + " | wc -l"));
  EXPECT_EQ(result.status, 0) << result.out;
  EXPECT_NE(result.out.find("warning: could not cache the model"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("reached   yes"), std::string::npos) << result.out;
  // The last line counts what the full folder holds afterwards: no temporary file left.
  EXPECT_NE(result.out.rfind("\n0\n"), std::string::npos) << result.out;
}

TEST_F(ModelCache, TrainOutExistingDirectoryIsRefusedWithoutATemporaryFile) {
  const fs::path out = root_ / "models";
  fs::create_directories(out);
  const Result result =
      shell(std::string(std::getenv("STRATA_CLI")) + " train --grounder ibm2 --quiet --corpus " +
            quoted(source_dir() / "corpus") + " --out " + quoted(out));
  EXPECT_EQ(result.status, 2) << result.out;
  EXPECT_NE(result.out.find("is a directory"), std::string::npos) << result.out;
  EXPECT_TRUE(fs::is_empty(out)) << "left a file in " << out;
}

}  // namespace
