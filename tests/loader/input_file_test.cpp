// Issue 11 item 9: every file a user hands us is read through read_bounded_file, which refuses
// devices, FIFOs, directories and oversized files with a message naming the file.
#include "strata/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace strata {
namespace {

namespace fs = std::filesystem;

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        fs::temp_directory_path() / ("strata_input_file_test_" + std::to_string(::getpid()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  static std::string error_of(const fs::path& file, std::size_t limit) {
    try {
      (void)read_bounded_file(file, limit, "world file");
    } catch (const InputFileError& error) {
      return error.what();
    }
    return "no error";
  }
  fs::path directory_;
};

TEST_F(InputFileTest, ReadsARegularFileWhole) {
  const fs::path file = directory_ / "w.yaml";
  std::ofstream(file, std::ios::binary) << std::string("name: w\n\0tail", 14);
  EXPECT_EQ(read_bounded_file(file, 100, "world file"), std::string("name: w\n\0tail", 14));
  EXPECT_EQ(read_bounded_file(file, 14, "world file").size(), 14u);  // the limit is inclusive
}

TEST_F(InputFileTest, Issue11Item9DevZeroIsRefusedAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of("/dev/zero", kMaxConfigFileBytes);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_EQ(message,
            "/dev/zero: cannot read the world file: it is a character device, expected a "
            "regular file");
}

TEST_F(InputFileTest, Issue11Item9DirectoryAndFifoAreRefusedWithoutBlocking) {
  EXPECT_CONTAINS(error_of(directory_, 1000),
                  directory_.string() + ": cannot read the world file: it is a directory");
  const fs::path fifo = directory_ / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer: a blocking open would hang here.
  EXPECT_CONTAINS(error_of(fifo, 1000), "pipe.yaml: cannot read the world file: it is a FIFO");
}

TEST_F(InputFileTest, Issue11Item9OversizedFileIsRefusedNamingTheLimit) {
  const fs::path file = directory_ / "big.yaml";
  std::ofstream(file, std::ios::binary) << std::string(2u << 20, 'x');
  EXPECT_EQ(error_of(file, 1u << 20),
            file.string() +
                ": cannot read the world file: it is 2 MiB, larger than the 1 MiB "
                "limit for a world file");
}

TEST_F(InputFileTest, MissingFileAndEmptyPathAreNamed) {
  EXPECT_EQ(error_of(directory_ / "none.yaml", 10),
            (directory_ / "none.yaml").string() + ": cannot read the world file: no such file");
  EXPECT_CONTAINS(error_of("", 10), "empty path");
}

TEST_F(InputFileTest, ProcFilesThatReportSizeZeroAreReadToTheirEnd) {
  // /proc files say st_size 0 and still have content: the reader must not trust the size.
  const std::string status = read_bounded_file("/proc/self/status", 1u << 20, "status file");
  EXPECT_CONTAINS(status, "Name:");
  EXPECT_CONTAINS(error_of("/proc/self/status", 16), "larger than the 16 bytes limit");
}

}  // namespace
}  // namespace strata
