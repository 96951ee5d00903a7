// Model files of every installed grounder: a damaged, truncated, wrong-version or
// wrong-plugin file gives a clear ModelFileError, and a failed write leaves the old file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "grounding_test_support.hpp"
#include "strata/model_file.hpp"
#include "strata/runtime/grounder_models.hpp"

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

    const std::string missing = load_error(reader.get(), dir.path() / "missing.model");
    EXPECT_NE(missing.find((dir.path() / "missing.model").string() +
                           ": cannot read the model file: no such file"),
              std::string::npos)
        << missing;
    // Issue 11 item 16: a folder given as the model path is named, with what it is.
    const std::string folder = load_error(reader.get(), dir.path());
    EXPECT_NE(folder.find(dir.path().string() + ": cannot read the model file: it is a directory"),
              std::string::npos)
        << folder;
    // After all the failures the reader still holds the good model it loaded first.
    EXPECT_TRUE(reader->trained());
  }
}

// Caps the process's address space at 3 GiB, so a regression fails with bad_alloc instead of
// taking the machine's memory. Not under ASan: its shadow memory alone is larger.
void bound_address_space() {
#if !defined(__SANITIZE_ADDRESS__)
  struct rlimit limit {};
  limit.rlim_cur = limit.rlim_max = rlim_t{3} << 30;
  setrlimit(RLIMIT_AS, &limit);
#endif
}

// The container's plugin name and format version, to rewrite a payload with a valid checksum.
std::pair<std::string, std::uint32_t> container_of(const std::string& bytes) {
  const std::string header = bytes.substr(8);  // BinaryReader keeps a reference
  BinaryReader reader(header);
  reader.u32();
  std::string plugin = reader.str();
  return {plugin, reader.u32()};
}

// A trained `name` model with its third layer size (u32 tokenizer, u32 max_length, then
// vocabulary, embedding, and gru for Single-RNN / Multi-RNN or hidden1 for Multi-NN) set to 2^24,
// rewritten with a valid checksum. 2^24 passes the plausibility bound and made the network
// allocate gigabytes before the parameters were read.
fs::path write_huge_layer_model(PluginLoader* loader, const std::string& name,
                                const fs::path& directory) {
  const fs::path good = directory / (name + ".model");
  PluginPtr<Grounder> trained = make_grounder(loader, name);
  trained->train(small_data(), TrainOptions{});
  trained->save(good);
  const auto [plugin, version] = container_of(read_bytes(good));
  std::string payload = read_model_file(good, plugin, version);
  const std::size_t third_size = 16;
  const std::uint32_t huge = 1u << 24;
  for (int i = 0; i < 4; ++i) payload[third_size + i] = static_cast<char>((huge >> (8 * i)) & 0xff);
  const fs::path bad = directory / (name + "_huge.model");
  write_model_file(bad, plugin, version, payload);
  return bad;
}

TEST(ModelFileErrors, Issue11Item8HugeLayerSizeWithAValidChecksumIsRefusedBeforeAllocating) {
  PluginLoader loader;
  const TempDir dir;
  for (const std::string& name : installed_grounders(&loader)) {
    if (name == "ibm2" || name == "keyword") continue;  // no layer sizes in their payloads
    SCOPED_TRACE("grounder " + name);
    const fs::path bad = write_huge_layer_model(&loader, name, dir.path());
    // The third size of the payload: Multi-NN's hidden1, lifted's hidden (after max_length,
    // vocabulary, embedding, gru), the RNNs' gru.
    const std::string field = name == "multi_nn" ? "hidden1" : name == "lifted" ? "hidden" : "gru";
    // In a child with a bounded address space, so a regression fails with bad_alloc instead of
    // taking the machine's memory.
    EXPECT_EXIT(
        {
          bound_address_space();
          PluginPtr<Grounder> reader = make_grounder(&loader, name);
          const std::string message = load_error(reader.get(), bad);
          std::fprintf(stderr, "%s\n", message.c_str());
          std::_Exit(message.rfind(bad.string() + ": ", 0) == 0 ? 0 : 1);
        },
        ::testing::ExitedWithCode(0),
        field +
            " = 16777216 need [0-9]+ bytes of float32 weights .*, but only [0-9]+ bytes follow "
            "in the file");
  }
}

TEST(ModelFileErrors, Issue11Item8AnErrorAPluginThrewOutlivesThePlugin) {
  // `strata run` printed the huge-layer error, then crashed (SIGSEGV) destroying it: the
  // plugin whose code constructed it was unloaded by then, and with it the error's destructor.
  {
    PluginLoader probe;
    if (!testing::grounder_is_built(&probe, "single_rnn")) GTEST_SKIP() << "no single_rnn";
  }
  const TempDir dir;
  EXPECT_EXIT(
      {
        std::exception_ptr error;
        {
          PluginLoader loader;
          const fs::path bad = write_huge_layer_model(&loader, "single_rnn", dir.path());
          PluginPtr<Grounder> reader = make_grounder(&loader, "single_rnn");
          try {
            reader->load(bad);
          } catch (...) {
            error = std::current_exception();
          }
        }  // the grounder and the loader (and its libraries) are gone
        try {
          std::rethrow_exception(error);
        } catch (const ModelFileError& caught) {
          std::fprintf(stderr, "%s\n", caught.what());
        }
        error = nullptr;  // destroys the error
        std::_Exit(0);
      },
      ::testing::ExitedWithCode(0), "layer sizes embedding = 30 and gru = 16777216");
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

TEST(ModelFileErrors, AnOlderFormatCacheIsRetrainedAndKeptAsideANewerOneIsRefused) {
  PluginLoader loader;
  const TempDir dir;
  const fs::path file = dir.path() / "ibm2.model";
  GrounderModelRequest request;
  request.instance_id = "g";
  request.plugin = "ibm2";
  request.model_file = file;
  request.train_corpus = testing::source_dir() / "corpus";

  write_model_file(file, "ibm2", 0, "a model an older build wrote");
  const std::string old_bytes = read_bytes(file);
  PluginPtr<Grounder> grounder = make_grounder(&loader, "ibm2");
  std::ostringstream log;
  ASSERT_NO_THROW(load_or_train_grounder_model(*grounder, request, log));
  EXPECT_TRUE(grounder->trained());
  EXPECT_NE(log.str().find("retraining"), std::string::npos) << log.str();
  EXPECT_EQ(read_bytes(dir.path() / "ibm2.model.format0"), old_bytes) << "the old file was lost";
  PluginPtr<Grounder> reader = make_grounder(&loader, "ibm2");
  EXPECT_NO_THROW(reader->load(file)) << "the retrained model was not cached";

  // A newer build's file is not this build's to replace.
  write_model_file(file, "ibm2", 999, "a model a newer build wrote");
  const std::string newer_bytes = read_bytes(file);
  PluginPtr<Grounder> other = make_grounder(&loader, "ibm2");
  std::ostringstream quiet;
  EXPECT_THROW(load_or_train_grounder_model(*other, request, quiet), ModelFormatVersionError);
  EXPECT_EQ(read_bytes(file), newer_bytes);
}

// A cache the runtime trained records its parameters; a world that sets others gets a model
// trained with them (the old one kept aside), not the old model silently.
TEST(ModelFileErrors, ACacheTrainedWithOtherParametersIsRetrainedOrRefusedNamingThem) {
  PluginLoader loader;
  const TempDir dir;
  const fs::path file = dir.path() / "ibm2.model";
  const auto validated = [&loader](std::int64_t iterations) {
    return ParameterValues::validate(loader.find(PluginKind::kGrounder, "ibm2").schema,
                                     {{"ibm2_iterations", iterations}})
        .all();
  };
  GrounderModelRequest request;
  request.instance_id = "g";
  request.plugin = "ibm2";
  request.model_file = file;
  request.train_corpus = testing::source_dir() / "corpus";
  request.parameters = validated(3);
  const auto load = [&](std::ostringstream* log) {
    PluginPtr<Grounder> grounder = make_grounder(&loader, "ibm2", *request.parameters);
    load_or_train_grounder_model(*grounder, request, *log);
    return grounder->trained();
  };
  std::ostringstream first;
  ASSERT_TRUE(load(&first));
  ASSERT_TRUE(fs::exists(dir.path() / "ibm2.model.params")) << first.str();
  const std::string trained_with_3 = read_bytes(file);

  std::ostringstream same;
  ASSERT_TRUE(load(&same));
  EXPECT_EQ(same.str(), "") << "the same parameters retrained the model";

  request.parameters = validated(5);
  request.train_missing_model = false;
  std::ostringstream refused;
  try {
    load(&refused);
    ADD_FAILURE() << "a model trained with other parameters loaded";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("ibm2_iterations=3 (now 5)"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(read_bytes(file), trained_with_3);

  request.train_missing_model = true;
  std::ostringstream retrained;
  ASSERT_TRUE(load(&retrained));
  EXPECT_NE(retrained.str().find("ibm2_iterations=3 (now 5): retraining"), std::string::npos)
      << retrained.str();
  EXPECT_EQ(read_bytes(dir.path() / "ibm2.model.previous"), trained_with_3);
  std::ostringstream again;
  ASSERT_TRUE(load(&again));
  EXPECT_EQ(again.str(), "") << "the retrained model's record was not written";

  // A model written by other means than this cache (strata train, a copy) is not judged by the
  // record of the one before it.
  PluginPtr<Grounder> other = make_grounder(&loader, "ibm2", validated(3));
  std::ostringstream quiet;
  GrounderModelRequest untracked = request;
  untracked.parameters.reset();
  untracked.model_file = dir.path() / "other.model";
  load_or_train_grounder_model(*other, untracked, quiet);
  EXPECT_FALSE(fs::exists(dir.path() / "other.model.params"));
  fs::copy_file(untracked.model_file, file, fs::copy_options::overwrite_existing);
  request.parameters = validated(7);
  std::ostringstream copied;
  ASSERT_TRUE(load(&copied));
  EXPECT_EQ(copied.str(), "") << "a copied-in model was judged by the old record";
}

}  // namespace
}  // namespace strata
