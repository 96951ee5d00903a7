// The bridge's pure parts: command text checks, the Cyclone configuration, domain ids, flags.
#include <gtest/gtest.h>

#include <cstdlib>

#include "strata/runtime/command_server.hpp"
#include "strata_dds/client_flags.hpp"
#include "strata_dds/cyclone_config.hpp"
#include "strata_dds/messages.hpp"

namespace strata::dds {
namespace {

TEST(CommandTextProblem, AcceptsOrdinaryAndNonAsciiText) {
  EXPECT_FALSE(command_text_problem("take the chair to the blue room", 4096));
  EXPECT_FALSE(
      command_text_problem("geh nach Norden, bitte \xc3\xbc \xe2\x82\xac \xf0\x9f\xa4\x96", 4096));
}

TEST(CommandTextProblem, NamesWhatIsWrong) {
  EXPECT_EQ(command_text_problem("", 10).value_or(""), "command is empty");
  EXPECT_EQ(command_text_problem(" \t\n", 10).value_or(""), "command is empty");
  EXPECT_EQ(command_text_problem("go north", 4).value_or(""),
            "command is 8 bytes long (the limit is 4)");
  EXPECT_EQ(command_text_problem("ab\xff", 10).value_or(""),
            "command is not valid UTF-8 (at byte 2)");
  EXPECT_EQ(command_text_problem("\xe2\x82", 10).value_or(""),
            "command is not valid UTF-8 (at byte 0)");
  EXPECT_EQ(command_text_problem("\xf4\x90\x80\x80", 10).value_or(""),
            "command is not valid UTF-8 (at byte 0)");
  EXPECT_EQ(command_text_problem("a\x1b", 10).value_or(""),
            "command has a control character (code 27) at byte 1");
}

TEST(CycloneConfig, LoopbackOnlyByDefault) {
  const std::string xml = cyclone_config_xml(NetworkOptions{});
  EXPECT_NE(xml.find("<NetworkInterface name=\"lo\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<MaxSampleSize>2097152B</MaxSampleSize>"), std::string::npos);
  EXPECT_EQ(xml.find("<Security>"), std::string::npos);
}

TEST(CycloneConfig, NetworkInterfacesNeedMulticastOrPeers) {
  NetworkOptions options;
  options.interfaces = {"eth0"};
  EXPECT_THROW(check_network_options(options), std::invalid_argument);
  options.peers = {"10.200.0.2"};
  EXPECT_NO_THROW(check_network_options(options));
  const std::string xml = cyclone_config_xml(options);
  EXPECT_NE(xml.find("<NetworkInterface name=\"eth0\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<Peer address=\"10.200.0.2\"/>"), std::string::npos);
  EXPECT_EQ(xml.find("127.0.0.1"), std::string::npos);
}

TEST(CycloneConfig, SecurityNamesTheUnreadableFile) {
  NetworkOptions options;
  options.security = SecurityFiles{};
  try {
    check_network_options(options);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "dds security: identity_ca is not set");
  }
  options.security->identity_ca = "/nonexistent/ca.pem";
  EXPECT_THROW(check_network_options(options), std::invalid_argument);
  const std::string xml = cyclone_config_xml(options);
  EXPECT_NE(xml.find("<IdentityCA>file:/nonexistent/ca.pem</IdentityCA>"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("libdds_security_auth.so\" initFunction=\"init_authentication\""),
            std::string::npos);
}

TEST(DomainId, FromConfigThenRosDomainIdThenZero) {
  ::unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(resolve_domain_id(-1), 0);
  ::setenv("ROS_DOMAIN_ID", "42", 1);
  EXPECT_EQ(resolve_domain_id(-1), 42);
  EXPECT_EQ(resolve_domain_id(7), 7);
  ::setenv("ROS_DOMAIN_ID", "forty", 1);
  EXPECT_THROW(resolve_domain_id(-1), std::invalid_argument);
  ::setenv("ROS_DOMAIN_ID", "300", 1);
  EXPECT_THROW(resolve_domain_id(-1), std::invalid_argument);
  ::unsetenv("ROS_DOMAIN_ID");
}

TEST(ClientFlags, BuildNetworkOptionsAndRefuseHalfSecurity) {
  const NetworkOptions options = network_options_from_flags(
      {{"--domain", "12"}, {"--interfaces", "lo,veth0"}, {"--multicast", "true"}});
  EXPECT_EQ(options.domain_id, 12);
  EXPECT_EQ(options.interfaces, (std::vector<std::string>{"lo", "veth0"}));
  EXPECT_TRUE(options.allow_multicast);
  EXPECT_THROW(network_options_from_flags({{"--domain", "x"}}), std::invalid_argument);
  EXPECT_THROW(network_options_from_flags({{"--domain", "999"}}), std::invalid_argument);
  EXPECT_THROW(network_options_from_flags({{"--identity-ca", "ca.pem"}}), std::invalid_argument);
}

TEST(StopText, OnlyStopAndCancelPreempt) {
  EXPECT_TRUE(CommandServer::is_stop_text("stop"));
  EXPECT_TRUE(CommandServer::is_stop_text("  Stop! "));
  EXPECT_TRUE(CommandServer::is_stop_text("CANCEL."));
  EXPECT_FALSE(CommandServer::is_stop_text("stop at the door"));
  EXPECT_FALSE(CommandServer::is_stop_text("stopp"));
  EXPECT_FALSE(CommandServer::is_stop_text(""));
}

}  // namespace
}  // namespace strata::dds
