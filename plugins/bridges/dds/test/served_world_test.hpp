#pragma once
// A gtest fixture for tests against a real `strata serve` process: the server on a DDS domain
// of the test's own, and clients of the library that find it.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "strata_dds/bridge_client.hpp"

namespace strata::dds::test {

class ServedWorldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (strata_cli().empty()) GTEST_SKIP() << "STRATA_CLI is not set (run through ctest)";
  }

  /// Starts `strata serve WORLD` on `domain` and waits for it to listen.
  void serve(const std::string& world, const int domain, std::vector<std::string> extra = {}) {
    server_ = start_serve(world, domain, extra);
    ASSERT_TRUE(server_->wait_for_stdout("ready", std::chrono::seconds(60)))
        << server_->stderr_text();
  }

  /// A client on `domain` that has found the server (a test failure if it does not in 20 s).
  static std::unique_ptr<BridgeClient> client(
      const int domain,
      const std::int64_t max_sample_bytes = ClientOptions{}.network.max_sample_bytes) {
    ClientOptions options;
    options.network.domain_id = domain;
    options.network.max_sample_bytes = max_sample_bytes;
    options.name = "gtest";
    auto made = std::make_unique<BridgeClient>(options);
    EXPECT_TRUE(made->wait_for_server(std::chrono::seconds(20)))
        << "no server on domain " << domain;
    return made;
  }

  std::unique_ptr<ChildProcess> server_;
};

}  // namespace strata::dds::test
