// External commands as a third party ships them: a `strata-<name>` program on PATH becomes
// `strata <name>` (and `strata-bench-<name>` becomes `strata bench <name>`), listed by `strata
// help`.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "strata_testing/run_cli.hpp"

namespace {

namespace fs = std::filesystem;

using strata::testing::CliResult;

class ExternalCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("strata_external_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    // Prints how it was called, and the `strata` it was told to call back; exits with 7.
    write_program("strata-hello",
                  "#!/bin/sh\necho \"hello args: $*\"\necho \"cli: $STRATA_CLI\"\nexit 7\n");
    write_program("strata-bench-echo", "#!/bin/sh\necho \"bench echo args: $*\"\n");
  }
  void TearDown() override { fs::remove_all(folder_); }

  void write_program(const std::string& name, const std::string& text) const {
    const fs::path file = folder_ / name;
    std::ofstream(file) << text;
    fs::permissions(file, fs::perms::owner_all);
  }

  /// `strata ARGUMENTS` with the test's folder first on PATH; stdout and stderr together.
  CliResult run(const std::string& arguments) const {
    return strata::testing::run_command_line("PATH='" + folder_.string() + "':\"$PATH\" " +
                                             std::getenv("STRATA_CLI") + " " + arguments + " 2>&1");
  }

  fs::path folder_;
};

TEST_F(ExternalCommand, UnknownSubcommandRunsTheStrataNameProgramWithItsArguments) {
  const CliResult result = run("hello one 'two words' --flag");
  EXPECT_EQ(result.status, 7) << "the program's exit status comes back: " << result.out;
  EXPECT_NE(result.out.find("hello args: one two words --flag"), std::string::npos) << result.out;
  // The program is told which `strata` ran it, so it can run other subcommands.
  EXPECT_NE(result.out.find("cli: " + fs::canonical(std::getenv("STRATA_CLI")).string()),
            std::string::npos)
      << result.out;
}

TEST_F(ExternalCommand, BenchRunsTheStrataBenchNameProgram) {
  const CliResult result = run("bench echo --quick");
  EXPECT_EQ(result.status, 0) << result.out;
  EXPECT_NE(result.out.find("bench echo args: --quick"), std::string::npos) << result.out;
}

TEST_F(ExternalCommand, HelpListsExternalCommandsAndBenchListsExternalBenchmarks) {
  const CliResult help = run("help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("external commands"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find((folder_ / "strata-hello").string()), std::string::npos) << help.out;
  const CliResult bench = run("bench");
  EXPECT_EQ(bench.status, 0) << "`strata bench` alone lists the benchmarks";
  EXPECT_NE(bench.out.find((folder_ / "strata-bench-echo").string()), std::string::npos)
      << bench.out;
}

TEST_F(ExternalCommand, ACommandFoundNowhereIsStillAnUnknownCommand) {
  const CliResult result = run("no-such-command-anywhere");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.out.find("unknown command 'no-such-command-anywhere'"), std::string::npos)
      << result.out;
  const CliResult bench = run("bench no-such-benchmark");
  EXPECT_EQ(bench.status, 2);
  EXPECT_NE(bench.out.find("unknown benchmark 'no-such-benchmark'"), std::string::npos)
      << bench.out;
}

}  // namespace
