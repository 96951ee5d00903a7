// `strata bench foxglove [WORLD]`: what the live view and recordings cost. The attested goals on
// the TurtleBot with and without a Foxglove live view that one loopback client reads everything
// from (wall time overhead), the latency from a pose sample to that client, and the size of a
// recording of M simulated minutes.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <unordered_map>

#include "attested_goals.hpp"
#include "bench_planning_scale.hpp"  // load_average
#include "cli_command.hpp"
#include "loopback_ws_client.hpp"
#include "scene_outputs.hpp"
#include "strata/evaluation/statistics.hpp"

namespace strata::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* kBenchFoxgloveUsage =
    "usage: strata bench foxglove [WORLD] [--goals N] [--repeats R] [--record-minutes M]\n"
    "                             [--foxglove-rate HZ] [--json]\n"
    "  WORLD              world file (default worlds/cleanup_turtlebot.yaml)\n"
    "  --goals N          the first N of the attested goals per pass (default 22: all)\n"
    "  --repeats R        passes of each kind, the fastest counts (default 2)\n"
    "  --record-minutes M simulated minutes to record for the size figure (default 10)\n"
    "  --foxglove-rate HZ the live view's pose rate per wall second (default: the plugin's, 30;\n"
    "                     0: every sample)\n"
    "Floors: live view with one client <= 5 % wall overhead, pose latency p99 <= 5 ms,\n"
    "10 simulated minutes <= 20 MB.";

const std::vector<std::string>& kGoals = attested_goals();

/// Forwards to the live view and notes when each pose left the robot's thread.
class TimingSink : public PublishesChannels {
 public:
  explicit TimingSink(PublishesChannels& next) : next_(next) {}
  void advertise_channels(const std::vector<MessageChannel>& channels) override {
    next_.advertise_channels(channels);
  }
  void publish_message(std::uint16_t channel, std::uint64_t time_ns,
                       const std::string& payload) override {
    if (channel == static_cast<std::uint16_t>(SceneChannel::kPose)) {
      const std::lock_guard<std::mutex> lock(mutex_);
      produced_[time_ns] = Clock::now();
      ++poses_produced_;
    }
    next_.publish_message(channel, time_ns, payload);
  }
  void flush_streams() override { next_.flush_streams(); }
  void received_pose(std::uint64_t time_ns) {
    const auto now = Clock::now();
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = produced_.find(time_ns);
    if (it == produced_.end()) return;
    latencies_ms_.push_back(std::chrono::duration<double, std::milli>(now - it->second).count());
    produced_.erase(it);
  }
  std::vector<double> latencies_ms() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return latencies_ms_;
  }
  std::uint64_t poses_produced() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return poses_produced_;
  }

 private:
  PublishesChannels& next_;
  std::mutex mutex_;
  std::unordered_map<std::uint64_t, Clock::time_point> produced_;
  std::vector<double> latencies_ms_;
  std::uint64_t poses_produced_ = 0;
};

int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof(address);
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0)
    throw std::runtime_error("bench foxglove: no free loopback port");
  ::close(fd);
  return ntohs(address.sin_port);
}

std::unique_ptr<Session> open_session(const std::string& world) {
  SessionOptions options;
  options.train_missing_model = false;  // goals only
  return Session::open(world, options);
}

double cpu_seconds(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return static_cast<double>(now.tv_sec) + now.tv_nsec / 1e9;
}

struct PassTimes {
  double wall_s = 1e300;
  double robot_cpu_s = 1e300;    ///< the thread running the goals
  double process_cpu_s = 1e300;  ///< every thread: the robot, the server, the bench's client
  void keep_best(const PassTimes& other) {
    wall_s = std::min(wall_s, other.wall_s);
    robot_cpu_s = std::min(robot_cpu_s, other.robot_cpu_s);
    process_cpu_s = std::min(process_cpu_s, other.process_cpu_s);
  }
};

/// Wall seconds of the goals, each from the world's start; `scene` (may be null) shows them.
double run_goals(Session& session, std::size_t goals, SceneStream* scene, double* sim_s) {
  const auto start = Clock::now();
  for (std::size_t i = 0; i < goals && i < kGoals.size(); ++i) {
    session.reset();
    RunRequest request;
    request.goal = kGoals[i];
    if (scene) {
      scene->state(session.body().observe());
      show_run(&request, scene, "bench-" + std::to_string(i));
    }
    const RunReport report = session.run(request);
    if (scene) scene->flush();  // as the command server does: the view ends where the run did
    if (sim_s) *sim_s += report.telemetry.count("sim_s") ? report.telemetry.at("sim_s") : 0.0;
  }
  return std::chrono::duration<double>(Clock::now() - start).count();
}

PassTimes time_goals(Session& session, std::size_t goals, SceneStream* scene) {
  const double robot_start = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
  const double process_start = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
  PassTimes times;
  times.wall_s = run_goals(session, goals, scene, nullptr);
  times.robot_cpu_s = cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - robot_start;
  times.process_cpu_s = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - process_start;
  return times;
}

struct LiveViewFigures {
  PassTimes plain, live;
  double plain_slowest_wall_s = 0.0;  ///< the spread of the plain passes: the machine's noise
  std::vector<double> latencies_ms;
  std::uint64_t frames = 0;
  std::uint64_t poses_produced = 0;
  double pose_rate_hz = 0.0;  ///< poses the client got per wall second (the highest pass)
};

LiveViewFigures measure_live_view(const std::string& world, std::size_t goals, long long repeats,
                                  std::optional<double> rate_hz) {
  LiveViewFigures figures;
  for (long long repeat = 0; repeat < repeats; ++repeat) {
    {
      const std::unique_ptr<Session> session = open_session(world);
      const PassTimes plain = time_goals(*session, goals, nullptr);
      figures.plain.keep_best(plain);
      figures.plain_slowest_wall_s = std::max(figures.plain_slowest_wall_s, plain.wall_s);
    }
    const std::unique_ptr<Session> session = open_session(world);
    const int port = free_loopback_port();
    PluginPtr<Bridge> live_view = open_live_view(
        session->loader(), "127.0.0.1:" + std::to_string(port), nullptr, true, rate_hz);
    TimingSink timing(channels_of(*live_view));
    SceneStream scene(session->config().map, {&timing});
    scene.start(session->body().observe());
    LoopbackWsClient client(port,
                            [&timing](std::uint16_t channel, std::uint64_t time_ns, std::size_t) {
                              if (channel == static_cast<std::uint16_t>(SceneChannel::kPose))
                                timing.received_pose(time_ns);
                            });
    const PassTimes pass = time_goals(*session, goals, &scene);
    figures.live.keep_best(pass);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last frames arrive
    const std::vector<double> latencies = timing.latencies_ms();
    figures.poses_produced += timing.poses_produced();
    figures.pose_rate_hz =
        std::max(figures.pose_rate_hz, static_cast<double>(latencies.size()) / pass.wall_s);
    figures.latencies_ms.insert(figures.latencies_ms.end(), latencies.begin(), latencies.end());
    figures.frames += client.frames();
  }
  return figures;
}

/// Bytes of a recording of at least `minutes` simulated minutes, and the minutes recorded.
std::pair<std::uintmax_t, double> measure_recording(const std::string& world, double minutes) {
  const fs::path file =
      fs::temp_directory_path() / ("strata-bench-" + std::to_string(::getpid()) + ".mcap");
  const std::unique_ptr<Session> session = open_session(world);
  double sim_s = 0.0;
  {
    McapWriter writer(file);
    SceneStream scene(session->config().map, {&writer});
    scene.start(session->body().observe());
    while (sim_s < minutes * 60.0) {
      const double before = sim_s;
      run_goals(*session, kGoals.size(), &scene, &sim_s);
      if (sim_s <= before) throw std::runtime_error("bench foxglove: the body reports no sim_s");
    }
    writer.close();
  }
  const std::uintmax_t bytes = fs::file_size(file);
  fs::remove(file);
  return {bytes, sim_s / 60.0};
}

int run_bench_foxglove(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--goals", "--repeats", "--record-minutes", "--foxglove-rate"},
                            {"--json"});
  if (arguments.positionals().size() > 1) throw UsageError{"at most one world file"};
  const std::string world = arguments.positionals().empty() ? "worlds/cleanup_turtlebot.yaml"
                                                            : arguments.positionals()[0];
  const long long goals = arguments.integer("--goals", static_cast<long long>(kGoals.size()));
  const long long repeats = arguments.integer("--repeats", 2);
  const double minutes = arguments.number("--record-minutes", 10.0);
  if (goals < 1 || repeats < 1 || !(minutes > 0.0))
    throw UsageError{"--goals and --repeats must be at least 1, --record-minutes above 0"};
  std::optional<double> rate_hz;
  if (arguments.has("--foxglove-rate")) rate_hz = arguments.number("--foxglove-rate", 0.0);
  const double load_before = load_average();
  const LiveViewFigures live =
      measure_live_view(world, static_cast<std::size_t>(goals), repeats, rate_hz);
  const double load_after = load_average();
  const double plain_spread = live.plain_slowest_wall_s / live.plain.wall_s - 1.0;
  const auto [bytes, recorded_minutes] = measure_recording(world, minutes);
  const double overhead = live.live.wall_s / live.plain.wall_s - 1.0;
  const double robot_overhead = live.live.robot_cpu_s / live.plain.robot_cpu_s - 1.0;
  const double process_overhead = live.live.process_cpu_s / live.plain.process_cpu_s - 1.0;
  const double p50 = live.latencies_ms.empty() ? 0.0 : percentile(live.latencies_ms, 50);
  const double p99 = live.latencies_ms.empty() ? 0.0 : percentile(live.latencies_ms, 99);
  const double mb_per_10_minutes = bytes / 1e6 / recorded_minutes * 10.0;
  const bool floors =
      overhead <= 0.05 && !live.latencies_ms.empty() && p99 <= 5.0 && mb_per_10_minutes <= 20.0;
  if (arguments.has("--json")) {
    std::cout << nlohmann::json{{"world", world},
                                {"goals", goals},
                                {"plain_wall_s", live.plain.wall_s},
                                {"live_view_wall_s", live.live.wall_s},
                                {"overhead", overhead},
                                {"plain_passes_spread", plain_spread},
                                {"load_average", {{"before", load_before}, {"after", load_after}}},
                                {"robot_cpu_overhead", robot_overhead},
                                {"process_cpu_overhead", process_overhead},
                                {"poses_produced", live.poses_produced},
                                {"poses_timed", live.latencies_ms.size()},
                                {"pose_rate_hz", live.pose_rate_hz},
                                {"frames", live.frames},
                                {"pose_latency_p50_ms", p50},
                                {"pose_latency_p99_ms", p99},
                                {"recording_bytes", bytes},
                                {"recorded_sim_minutes", recorded_minutes},
                                {"mb_per_10_sim_minutes", mb_per_10_minutes},
                                {"floors_met", floors}}
                     .dump(2)
              << "\n";
  } else {
    std::printf(
        "live view   %lld goals: %.3f s without, %.3f s with one client: %+.1f %% (floor <= 5 "
        "%%)\n",
        goals, live.plain.wall_s, live.live.wall_s, 100.0 * overhead);
    std::printf(
        "            plain passes within %.1f %% of each other (the machine's noise); load average "
        "%.2f before, %.2f after\n",
        100.0 * plain_spread, load_before, load_after);
    std::printf(
        "            CPU: robot thread %.3f -> %.3f s (%+.1f %%), whole process with the client "
        "%.3f -> %.3f s (%+.1f %%)\n",
        live.plain.robot_cpu_s, live.live.robot_cpu_s, 100.0 * robot_overhead,
        live.plain.process_cpu_s, live.live.process_cpu_s, 100.0 * process_overhead);
    std::printf(
        "pose        %zu of %llu poses sent (%.1f a wall second; %llu frames): latency p50 %.3f "
        "ms, p99 %.3f ms (floor <= 5 ms)\n",
        live.latencies_ms.size(), static_cast<unsigned long long>(live.poses_produced),
        live.pose_rate_hz, static_cast<unsigned long long>(live.frames), p50, p99);
    std::printf(
        "recording   %.1f simulated minutes: %.2f MB, %.2f MB per 10 minutes (floor <= 20 MB)\n",
        recorded_minutes, bytes / 1e6, mb_per_10_minutes);
    std::printf("floors      %s\n", floors ? "met" : "NOT met");
  }
  return floors ? 0 : 1;
}

const BenchRegistration bench_foxglove_registration(
    "foxglove", Command{"live view overhead, pose latency, recording size", kBenchFoxgloveUsage,
                        run_bench_foxglove});

}  // namespace
}  // namespace strata::cli
