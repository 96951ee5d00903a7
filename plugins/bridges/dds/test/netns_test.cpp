// Two hosts: network namespaces joined by a veth pair (made here, inside this sandbox, with
// addresses only in 10.200.x.0/24). `strata serve` on one, `strata send` on the other.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <utility>

#include "child_process.hpp"

namespace strata::dds::test {
namespace {

using namespace std::chrono_literals;

int run(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str());
}

/// Runs `command`; its exit status and its first line of output (for a skip's reason).
std::pair<int, std::string> run_capturing(const std::string& command) {
  std::string output;
  FILE* const pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "cannot start a shell"};
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
    if (output.empty()) output = buffer;
  }
  const int status = ::pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  return {status, output};
}

class TwoHostsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string tag = std::to_string(::getpid() % 100000);
    host_a_ = "strata-dds-a-" + tag;
    host_b_ = "strata-dds-b-" + tag;
    link_a_ = "sdsa" + tag;
    link_b_ = "sdsb" + tag;
    subnet_ = "10.200." + std::to_string(::getpid() % 250) + ".";
    // Issue 11 item 18: where namespaces cannot be configured (no CAP_SYS_ADMIN, a chroot
    // without /run/netns or sysfs, no veth support) the environment is the problem, not the
    // bridge: skip naming the step and what `ip` said, instead of failing.
    if (const auto [status, said] = run_capturing("ip netns add " + host_a_); status != 0) {
      GTEST_SKIP() << "network namespaces cannot be made here (`ip netns add` said: " << said
                   << "; needs CAP_SYS_ADMIN and a writable /run/netns); skipping the two-host "
                      "test";
    }
    made_ = true;
    const std::vector<std::string> steps{
        "ip netns add " + host_b_,
        "ip link add " + link_a_ + " type veth peer name " + link_b_,
        "ip link set " + link_a_ + " netns " + host_a_,
        "ip link set " + link_b_ + " netns " + host_b_,
        "ip -n " + host_a_ + " addr add " + subnet_ + "1/24 dev " + link_a_,
        "ip -n " + host_b_ + " addr add " + subnet_ + "2/24 dev " + link_b_,
        "ip -n " + host_a_ + " link set " + link_a_ + " up",
        "ip -n " + host_b_ + " link set " + link_b_ + " up",
        "ip -n " + host_a_ + " link set lo up",
        "ip -n " + host_b_ + " link set lo up",
    };
    for (const std::string& step : steps) {
      if (const auto [status, said] = run_capturing(step); status != 0) {
        GTEST_SKIP() << "network namespaces cannot be configured here (`" << step
                     << "` said: " << said << "); skipping the two-host test";
      }
    }
    if (const auto [status, said] = run_capturing("ip netns exec " + host_a_ + " true");
        status != 0) {
      GTEST_SKIP() << "`ip netns exec` does not work here (" << said
                   << "; it needs to mount sysfs); skipping the two-host test";
    }
  }

  void TearDown() override {
    server_.reset();
    if (made_) {
      run("ip netns del " + host_a_);  // takes its end of the veth pair with it
      run("ip netns del " + host_b_);
    }
  }

  std::vector<std::string> in_host(const std::string& host, std::vector<std::string> argv) {
    argv.insert(argv.begin(), {"/usr/sbin/ip", "netns", "exec", host});
    return argv;
  }

  std::string host_a_, host_b_, link_a_, link_b_, subnet_;
  bool made_ = false;
  std::unique_ptr<ChildProcess> server_;
};

TEST_F(TwoHostsTest, ClientOnOneHostDrivesTheServerOnTheOther) {
  server_ = std::make_unique<ChildProcess>(
      in_host(host_a_, {strata_cli(), "serve", test_world("bridge_goals.yaml"), "--domain", "152",
                        "--interfaces", link_a_, "--peers", subnet_ + "2"}));
  ASSERT_TRUE(server_->wait_for_stdout("ready", 60s)) << server_->stderr_text();
  ChildProcess client(in_host(host_b_, {strata_cli(), "send", "L2 blockInRegion block0 roomIsGreen",
                                        "--goal", "--wait", "--domain", "152", "--interfaces",
                                        link_b_, "--peers", subnet_ + "1", "--discovery", "30"}));
  const std::optional<int> exit_status = client.wait_for_exit(90s);
  ASSERT_TRUE(exit_status.has_value());
  EXPECT_EQ(*exit_status, 0) << client.stdout_text() << client.stderr_text()
                             << server_->stderr_text();
  EXPECT_NE(client.stdout_text().find("succeeded"), std::string::npos) << client.stdout_text();
  // The server listens on its veth only: a loopback client on host B finds nothing.
  ChildProcess local(in_host(host_b_, {strata_cli(), "send", "L2 agentInRegion agent0 roomIsRed",
                                       "--goal", "--domain", "152", "--discovery", "2"}));
  EXPECT_EQ(local.wait_for_exit(60s).value_or(-1), 3) << local.stdout_text();
}

}  // namespace
}  // namespace strata::dds::test
