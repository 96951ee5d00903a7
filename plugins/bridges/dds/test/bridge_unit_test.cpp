// The bridge's pure parts: command text checks, the Cyclone configuration, domain ids, flags.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "strata/runtime/command_server.hpp"
#include "strata_dds/accepted_ids.hpp"
#include "strata_dds/bridge_params.hpp"
#include "strata_dds/client_flags.hpp"
#include "strata_dds/cyclone_config.hpp"
#include "strata_dds/messages.hpp"
#include "strata_dds/participant.hpp"
#include "strata_dds/robot_discovery.hpp"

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
  const std::vector<std::string> host_interfaces{"lo", "eth0"};
  EXPECT_THROW(check_network_options(options, host_interfaces), std::invalid_argument);
  options.peers = {"10.200.0.2"};
  EXPECT_NO_THROW(check_network_options(options, host_interfaces));
  const std::string xml = cyclone_config_xml(options);
  EXPECT_NE(xml.find("<NetworkInterface name=\"eth0\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<Peer address=\"10.200.0.2\"/>"), std::string::npos);
  EXPECT_EQ(xml.find("127.0.0.1"), std::string::npos);
}

std::string network_problem(const NetworkOptions& options,
                            const std::vector<std::string>& host_interfaces) {
  try {
    check_network_options(options, host_interfaces);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

// Issue 11 item 15: "1.2.3" was accepted and read as 1.2.0.3.
TEST(CycloneConfig, Item15PeersMustBeStrictDottedQuads) {
  NetworkOptions options;
  options.interfaces = {"eth0"};
  for (const std::string bad :
       {"1.2.3", "1.2.3.4.5", "256.1.1.1", "010.0.0.1x", "host name", "0x7f.1"}) {
    options.peers = {bad};
    const std::string problem = network_problem(options, {"lo", "eth0"});
    EXPECT_NE(problem.find("peer '" + bad + "' is not an IPv4 address"), std::string::npos)
        << bad << ": " << problem;
  }
  options.peers = {"10.0.0.2", "192.168.1.255"};
  EXPECT_EQ(network_problem(options, {"lo", "eth0"}), "");
}

// Issue 11 items 15 and 16: "--interfaces nosuch0" talked about multicast.
TEST(CycloneConfig, Item16AMissingInterfaceIsNamedWithTheOnesThatExist) {
  NetworkOptions options;
  options.interfaces = {"nosuch0"};
  EXPECT_EQ(network_problem(options, {"lo", "eth0"}),
            "dds: network interface 'nosuch0' does not exist on this host (it has: lo, eth0)");
  options.interfaces = {"lo"};
  EXPECT_EQ(network_problem(options, {"lo", "eth0"}), "");
  // The real host's list always has loopback.
  const std::vector<std::string> real = local_interface_names();
  EXPECT_NE(std::find(real.begin(), real.end(), "lo"), real.end());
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

TEST(Namespaces, PutEveryTopicUnderTheRobotsNamespace) {
  const TopicNames root = topic_names("");
  EXPECT_EQ(root.command, "rt/strata/command");
  EXPECT_EQ(root.cmd_vel, "rt/cmd_vel");
  const TopicNames robot = topic_names("/fleet/robot1/");
  EXPECT_EQ(robot.command, "rt/fleet/robot1/strata/command");
  EXPECT_EQ(robot.request, "rt/fleet/robot1/strata/request");
  EXPECT_EQ(robot.result, "rt/fleet/robot1/strata/result");
  EXPECT_EQ(robot.status, "rt/fleet/robot1/strata/status");
  EXPECT_EQ(robot.pose, "rt/fleet/robot1/strata/pose");
  EXPECT_EQ(robot.cmd_vel, "rt/fleet/robot1/cmd_vel");
  EXPECT_EQ(namespace_problem("robot_2"), "");
  EXPECT_NE(namespace_problem("2robot").find("starting with a digit"), std::string::npos);
  EXPECT_NE(namespace_problem("a//b").find("empty part"), std::string::npos);
  EXPECT_NE(namespace_problem("robot-1").find("'-' at byte 5"), std::string::npos);
  EXPECT_THROW(topic_names("robot 1"), std::invalid_argument);
  EXPECT_THROW(robot_namespace_from_flags({{"--robot", "r.1"}}), std::invalid_argument);
  EXPECT_EQ(robot_namespace_from_flags({{"--robot", "/robot1"}}), "robot1");
}

TEST(Namespaces, TheRobotOfAServersStatusTopicIsItsNamespace) {
  EXPECT_EQ(robot_of_status_topic(topic_names("").status), "");
  EXPECT_EQ(robot_of_status_topic(topic_names("/fleet/robot1/").status), "fleet/robot1");
  EXPECT_EQ(robot_of_status_topic("rt/strata/result"), std::nullopt);
  EXPECT_EQ(robot_of_status_topic("rt/xstrata/status"), std::nullopt);
  EXPECT_EQ(robot_of_status_topic("rt/2bad/strata/status"), std::nullopt);
  EXPECT_EQ(robot_of_status_topic("strata/status"), std::nullopt);
  EXPECT_EQ(robot_of_status_topic("rt//strata/status"), std::nullopt);
}

TEST(BridgeParams, DefaultsComeFromTheSchemaAndTheNamespaceIsChecked) {
  const ParameterSchema schema = bridge_parameter_schema();
  PluginContext context;
  context.config_dir = "/worlds";
  ::setenv("XDG_STATE_HOME", "/state", 1);
  const BridgeParams defaults = read_bridge_params(context, ParameterValues::validate(schema, {}));
  EXPECT_EQ(defaults.robot_namespace, "");
  EXPECT_EQ(defaults.queue_depth, 16u);
  EXPECT_EQ(defaults.network.interfaces, std::vector<std::string>{"lo"});
  const BridgeParams robot = read_bridge_params(
      context, ParameterValues::validate(schema, {{"namespace", std::string("/robot1")},
                                                  {"domain_id", std::int64_t{7}},
                                                  {"accepted_ids_file", std::string("ids.log")}}));
  EXPECT_EQ(robot.robot_namespace, "robot1");
  EXPECT_EQ(robot.accepted_ids_file, std::filesystem::path("/worlds/ids.log"));
  EXPECT_EQ(default_accepted_ids_file(7, "fleet/robot1"),
            std::filesystem::path("/state/strata/dds-accepted-7-fleet.robot1.ids"));
  ::unsetenv("XDG_STATE_HOME");
  try {
    read_bridge_params(context,
                       ParameterValues::validate(schema, {{"namespace", std::string("a b")}}));
    FAIL() << "a bad namespace was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'namespace'"), std::string::npos) << error.what();
  }
}

TEST(AcceptedIds, SurviveAReopenAndStayBounded) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("strata-accepted-ids-" + std::to_string(::getpid()) + "/ids");
  std::filesystem::remove_all(file.parent_path());
  const CommandRequest north{"a", "go north", false, "", ""};
  const CommandRequest goal{"b", "go north", true, "", ""};
  EXPECT_NE(request_fingerprint(north), request_fingerprint(goal));
  {
    AcceptedIds ids(file, 4);
    ids.add("a", request_fingerprint(north));
    ids.add("b", request_fingerprint(goal));
  }
  {
    AcceptedIds reopened(file, 4);
    EXPECT_EQ(reopened.find("a"), request_fingerprint(north));
    EXPECT_EQ(reopened.find("b"), request_fingerprint(goal));
    EXPECT_FALSE(reopened.find("c"));
    for (int i = 0; i < 20; ++i) reopened.add("id" + std::to_string(i), 1);
  }
  { std::ofstream(file, std::ios::app) << "cut sh"; }  // a line cut short
  AcceptedIds bounded(file, 4);
  EXPECT_EQ(bounded.size(), 4u);
  EXPECT_TRUE(bounded.find("id19"));
  EXPECT_FALSE(bounded.find("a"));
  EXPECT_EQ(bounded.skipped_lines(), 1u);
  std::filesystem::remove_all(file.parent_path());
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
