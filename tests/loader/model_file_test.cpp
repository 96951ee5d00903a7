// Model files: round trip, and every way a file can be wrong gives a clear error.
#include "strata/model_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

namespace strata {
namespace {

namespace fs = std::filesystem;

class ModelFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        fs::temp_directory_path() / ("strata_model_file_test_" + std::to_string(::getpid()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string error_reading(const fs::path& file, const std::string& plugin,
                            std::uint32_t version) {
    try {
      (void)read_model_file(file, plugin, version);
    } catch (const ModelFileError& error) {
      return error.what();
    }
    return "";
  }
  fs::path directory_;
};

TEST_F(ModelFileTest, Issue11Item8ArrayCountsThatWrapAroundAreTruncationNotAllocation) {
  // count * 4 (or * 8) wrapped to a small number, passed the size check and allocated 2^62
  // values (std::length_error / bad_alloc with no file).
  for (const std::uint64_t count :
       {std::uint64_t{1} << 62, std::uint64_t{1} << 61, ~std::uint64_t{0}}) {
    BinaryWriter writer;
    writer.u64(count);
    writer.u64(0);
    BinaryReader floats(writer.bytes());
    EXPECT_THROW(floats.f32s(), ModelFileError) << count;
    BinaryReader doubles(writer.bytes());
    EXPECT_THROW(doubles.f64s(), ModelFileError) << count;
  }
}

TEST_F(ModelFileTest, RoundTripsPayloadAndValues) {
  BinaryWriter writer;
  writer.u32(7);
  writer.str("hello");
  writer.f32s({1.5f, -2.25f});
  writer.f64(3.125);
  const fs::path file = directory_ / "m.model";
  write_model_file(file, "ibm2", 3, writer.bytes());
  const std::string payload = read_model_file(file, "ibm2", 3);
  BinaryReader reader(payload);
  EXPECT_EQ(reader.u32(), 7u);
  EXPECT_EQ(reader.str(), "hello");
  EXPECT_EQ(reader.f32s(), (std::vector<float>{1.5f, -2.25f}));
  EXPECT_EQ(reader.f64(), 3.125);
  EXPECT_TRUE(reader.at_end());
  EXPECT_THROW((void)reader.u32(), ModelFileError);
}

TEST_F(ModelFileTest, WrongPluginWrongVersionCorruptAndTruncatedAreRefused) {
  const fs::path file = directory_ / "m.model";
  write_model_file(file, "single_rnn", 2, std::string(1000, 'x'));
  EXPECT_NE(error_reading(file, "ibm2", 2).find("written by grounder 'single_rnn', not 'ibm2'"),
            std::string::npos);
  EXPECT_NE(error_reading(file, "single_rnn", 3).find("format version 2"), std::string::npos);

  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const fs::path corrupt = directory_ / "corrupt.model";
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5a;
  std::ofstream(corrupt, std::ios::binary) << flipped;
  EXPECT_NE(error_reading(corrupt, "single_rnn", 2).find("checksum mismatch"), std::string::npos);

  const fs::path truncated = directory_ / "truncated.model";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() - 300);
  const std::string message = error_reading(truncated, "single_rnn", 2);
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  EXPECT_NE(message.find(truncated.string()), std::string::npos) << message;

  const fs::path text = directory_ / "text.model";
  std::ofstream(text) << "not a model at all";
  EXPECT_NE(error_reading(text, "single_rnn", 2).find("bad magic"), std::string::npos);
  EXPECT_EQ(error_reading(directory_ / "missing.model", "x", 1),
            (directory_ / "missing.model").string() + ": cannot read the model file: no such file");
}

TEST_F(ModelFileTest, FailedWriteLeavesTheOldFileAndNoTemporaries) {
  const fs::path file = directory_ / "keep.model";
  write_model_file(file, "ibm2", 1, "old payload");
  // Writing into a directory that cannot hold a file fails before the rename.
  fs::create_directories(directory_ / "blocked.model");
  EXPECT_THROW(
      write_model_file(directory_ / "blocked.model" / "sub" / "x" / "..", "ibm2", 1, "new"),
      std::exception);
  EXPECT_EQ(read_model_file(file, "ibm2", 1), "old payload");
  for (const auto& entry : fs::directory_iterator(directory_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(ModelFileTest, KilledMidWriteLeavesTheOldFileReadable) {
  const fs::path file = directory_ / "model.bin";
  write_model_file(file, "single_rnn", 1, "the old, good model");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // A big payload so the write is still going when the parent kills us.
    write_model_file(file, "single_rnn", 1, std::string(std::size_t{1} << 27, 'n'));
    ::_exit(0);
  }
  bool temporary_seen = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!temporary_seen && std::chrono::steady_clock::now() < deadline) {
    for (const auto& entry : fs::directory_iterator(directory_)) {
      if (entry.path().filename().string().find(".tmp") != std::string::npos) {
        temporary_seen = true;
      }
    }
    if (!temporary_seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(temporary_seen) << "the writer never started writing";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer finished before it could be killed";
  EXPECT_EQ(read_model_file(file, "single_rnn", 1), "the old, good model");
}

}  // namespace
}  // namespace strata
