// Model files of every installed grounder: a damaged, truncated, wrong-version or
// wrong-plugin file gives a clear ModelFileError, and a failed write leaves the old file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <fstream>
#include <iterator>

#include "grounding_test_support.hpp"
#include "strata/model_file.hpp"

namespace strata {
namespace {

namespace fs = std::filesystem;
using testing::installed_grounders;
using testing::make_grounder;
using testing::TempDir;

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// A small corpus keeps the NN grounders quick here; the point is the file, not accuracy.
TrainingData small_data() {
  TrainingData data;
  data.inventory.classes = {{Level::kL0, "goNorth"},
                            {Level::kL0, "goSouth"},
                            {Level::kL2, "agentInRegion agent0 roomIsRed"},
                            {Level::kL2, "agentInRegion agent0 roomIsBlue"}};
  for (int repeat = 0; repeat < 8; ++repeat) {
    data.examples.push_back({"go north", Level::kL0, "goNorth"});
    data.examples.push_back({"go south", Level::kL0, "goSouth"});
    data.examples.push_back({"go to the red room", Level::kL2, "agentInRegion agent0 roomIsRed"});
    data.examples.push_back({"go to the blue room", Level::kL2, "agentInRegion agent0 roomIsBlue"});
  }
  return data;
}

std::string load_error(Grounder* grounder, const fs::path& file) {
  try {
    grounder->load(file);
  } catch (const ModelFileError& error) {
    return error.what();
  } catch (const std::exception& error) {
    return std::string("WRONG EXCEPTION TYPE: ") + error.what();
  }
  return "NO ERROR";
}

TEST(ModelFileErrors, EveryGrounderRefusesBadFiles) {
  PluginLoader loader;
  const std::vector<std::string> names = installed_grounders(&loader);
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names) {
    SCOPED_TRACE("grounder " + name);
    const TempDir dir;
    const fs::path good = dir.path() / (name + ".model");
    PluginPtr<Grounder> trained = make_grounder(&loader, name);
    trained->train(small_data(), TrainOptions{});
    trained->save(good);
    const std::string bytes = read_bytes(good);
    ASSERT_GT(bytes.size(), 64U);
    PluginPtr<Grounder> reader = make_grounder(&loader, name);
    ASSERT_NO_THROW(reader->load(good));
    EXPECT_EQ(reader->ground("go to the blue room", strata::paper_grounding_world(), 1)
                  .hypotheses.at(0)
                  .label,
              trained->ground("go to the blue room", strata::paper_grounding_world(), 1)
                  .hypotheses.at(0)
                  .label);

    const fs::path bad = dir.path() / "bad.model";
    std::string corrupt = bytes;
    corrupt[bytes.size() / 2] = static_cast<char>(corrupt[bytes.size() / 2] ^ 0x5a);
    write_bytes(bad, corrupt);
    EXPECT_NE(load_error(reader.get(), bad).find("checksum"), std::string::npos)
        << load_error(reader.get(), bad);

    write_bytes(bad, bytes.substr(0, bytes.size() * 2 / 3));
    const std::string truncated = load_error(reader.get(), bad);
    EXPECT_NE(truncated.find(bad.string()), std::string::npos) << truncated;
    EXPECT_EQ(truncated.find("NO ERROR"), std::string::npos);
    EXPECT_EQ(truncated.find("WRONG EXCEPTION"), std::string::npos) << truncated;

    write_bytes(bad, "");
    EXPECT_NE(load_error(reader.get(), bad).find("not a Strata model file"), std::string::npos);

    write_model_file(bad, name, 999, "payload");
    const std::string version = load_error(reader.get(), bad);
    EXPECT_NE(version.find("version"), std::string::npos) << version;
    EXPECT_NE(version.find("999"), std::string::npos) << version;

    write_model_file(bad, name == "ibm2" ? "single_rnn" : "ibm2", 1, "payload");
    const std::string plugin = load_error(reader.get(), bad);
    EXPECT_NE(plugin.find("was written by grounder"), std::string::npos) << plugin;

    EXPECT_NE(load_error(reader.get(), dir.path() / "missing.model").find("cannot open"),
              std::string::npos);
    // After all the failures the reader still holds the good model it loaded first.
    EXPECT_TRUE(reader->trained());
  }
}

TEST(ModelFileErrors, FailedWriteLeavesTheOldFile) {
  PluginLoader loader;
  const TempDir dir;
  const fs::path file = dir.path() / "ibm2.model";
  PluginPtr<Grounder> grounder = make_grounder(&loader, "ibm2");
  grounder->train(small_data(), TrainOptions{});
  grounder->save(file);
  const std::string old_bytes = read_bytes(file);

  // Retrain on more data (a bigger file), then make writes fail past 64 bytes.
  TrainingData bigger = small_data();
  bigger.examples.push_back(
      {"walk all the way to the big red room now", Level::kL2, "agentInRegion agent0 roomIsRed"});
  grounder->train(bigger, TrainOptions{});
  struct rlimit saved {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);
  struct rlimit tiny = saved;
  tiny.rlim_cur = 64;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &tiny), 0);
  bool threw = false;
  try {
    grounder->save(file);
  } catch (const ModelFileError&) {
    threw = true;
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw) << "the write past the file-size limit should have failed";
  EXPECT_EQ(read_bytes(file), old_bytes) << "the old model file was damaged";
  int leftovers = 0;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    leftovers += entry.path() != file ? 1 : 0;
  EXPECT_EQ(leftovers, 0) << "a temporary file was left behind";
  PluginPtr<Grounder> reader = make_grounder(&loader, "ibm2");
  EXPECT_NO_THROW(reader->load(file));
}

}  // namespace
}  // namespace strata
