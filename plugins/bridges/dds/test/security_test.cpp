// DDS Security on: certificates, governance and permissions made with openssl at test time.
// Only the permitted client gets a command through.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "child_process.hpp"

namespace strata::dds::test {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 158;  // a domain of its own: bridge_process_test serves on 153

class SecurityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ =
        std::filesystem::path(binary_dir()) / "dds_security_test" / std::to_string(::getpid());
    std::filesystem::remove_all(folder_);
    const std::string script =
        std::string(STRATA_DDS_TEST_SCRIPT_DIR) + "/make_security_documents.sh";
    const std::string command = "sh '" + script + "' '" + folder_.string() + "' " +
                                std::to_string(kDomain) + " >/dev/null 2>&1";
    made_ = std::system(command.c_str()) == 0;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(folder_); }

  void SetUp() override {
    ASSERT_TRUE(made_) << "openssl could not make the test certificates in " << folder_;
  }

  static std::string file(const std::string& name) { return (folder_ / name).string(); }

  /// The six security flags of `strata send` for an identity, trusting `identity_ca`.
  static std::vector<std::string> credentials(const std::string& who,
                                              const std::string& identity_ca = "ca") {
    return {"--identity-ca",          file(identity_ca + ".pem"),
            "--identity-certificate", file(who + ".pem"),
            "--private-key",          file(who + ".key"),
            "--permissions-ca",       file("ca.pem"),
            "--governance",           file("governance.p7s"),
            "--permissions",          file("permissions.p7s")};
  }

  ChildProcess send(const std::string& goal, std::vector<std::string> extra) {
    std::vector<std::string> argv{
        strata_cli(),  "send", goal, "--goal", "--wait", "--domain", std::to_string(kDomain),
        "--discovery", "4"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return ChildProcess(argv);
  }

  static inline std::filesystem::path folder_;
  static inline bool made_ = false;
};

TEST_F(SecurityTest, OnlyPermittedParticipantsGetCommandsThrough) {
  const std::string settings =
      "security=true,identity_ca=" + file("ca.pem") +
      ",identity_certificate=" + file("server.pem") + ",private_key=" + file("server.key") +
      ",permissions_ca=" + file("ca.pem") + ",governance=" + file("governance.p7s") +
      ",permissions=" + file("permissions.p7s");
  ChildProcess server({strata_cli(), "serve", test_world("bridge_goals.yaml"), "--domain",
                       std::to_string(kDomain), "--set", settings});
  ASSERT_TRUE(server.wait_for_stdout("ready", 60s)) << server.stderr_text();

  // No credentials at all: the secure server is invisible.
  ChildProcess plain = send("L2 agentInRegion agent0 roomIsRed", {});
  EXPECT_EQ(plain.wait_for_exit(60s).value_or(-1), 3) << plain.stdout_text() << plain.stderr_text();
  // An identity from a CA the server does not trust: authentication fails, nothing is found.
  ChildProcess rogue = send("L2 agentInRegion agent0 roomIsRed", credentials("rogue", "rogue_ca"));
  EXPECT_EQ(rogue.wait_for_exit(60s).value_or(-1), 3) << rogue.stdout_text() << rogue.stderr_text();
  // A valid identity whose permissions only allow listening: publishing commands is refused.
  ChildProcess reader = send("L2 agentInRegion agent0 roomIsRed", credentials("reader"));
  EXPECT_EQ(reader.wait_for_exit(60s).value_or(-1), 1)
      << reader.stdout_text() << reader.stderr_text();
  EXPECT_NE(reader.stderr_text().find("Not Allowed By Security"), std::string::npos)
      << reader.stderr_text();

  // The permitted client works.
  ChildProcess client = send("L2 blockInRegion block0 roomIsGreen", credentials("client"));
  EXPECT_EQ(client.wait_for_exit(90s).value_or(-1), 0)
      << client.stdout_text() << client.stderr_text();
  EXPECT_NE(client.stdout_text().find("succeeded"), std::string::npos) << client.stdout_text();

  // And the server heard exactly that one command.
  EXPECT_EQ(server.terminate(20s).value_or(-1), 0);
  EXPECT_NE(server.stderr_text().find("stopping: 1 received"), std::string::npos)
      << server.stderr_text();
}

}  // namespace
}  // namespace strata::dds::test
