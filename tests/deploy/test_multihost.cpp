// Multi-host with the real processes on the field profile: three network
// namespaces stand for the scheduler's host, the head (sim_head and
// vergence_component, CAN over UDP on the namespace's own 127.0.0.1) and an
// anytime task's host, each joined by a veth pair to a bridge in a fourth
// namespace (created and removed here; addresses 10.231.N.1-3 inside them
// only, no multicast). tests/deploy/multihost.yaml runs the processes under
// verge_launch. Two variants of the field profile (make_qos_dir.sh):
//   DiscoveryServer  every participant a client of `fastdds discovery` (the
//                    fast-discovery-server it runs) in the scheduler's namespace;
//   InitialPeers     SIMPLE discovery by unicast to the three addresses.
// Each: the scheduler serves both tasks (its frame CSV: cycles granted and
// outcomes realised for `vergence` and `watch`); the task host's link is cut
// and the scheduler notices within the field lease while the head is still
// served; the link comes back and the task is rediscovered and served
// again (see step 3); the component's
// "grant timing" lines give grant received -> first set-point (p50, p99;
// docs/BENCHMARKS.md, "Field profile across namespaces").
// Without `ip netns` (not root, no iproute2, no bridge) the test skips with
// the reason; under CI=true, as full root, a skip is a failure (a root
// without CAP_SYS_ADMIN, as in a container, skips with that reason). The namespaces go in the
// destructor, and namespaces left by a killed run of this test are removed
// at the start of the next.
// VERGE_MULTIHOST_GRANTS=N (default 30) collects N vergence grants for the
// figures (the benchmark command uses 300).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "launch_test_util.h"
#include "support/test_domain.h"
#include "scheduler/frame_log.h"
#include "support/frame_plans.h"

namespace verge::deploy_testing {
namespace {

constexpr double kFieldLeaseS = 3.0;  // deploy/qos/field.xml leaseDuration
constexpr int kHorizon = 6;           // slots of 0.7 s (clock) per frame
constexpr const char* kPrefix = "vgmh";

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int Sh(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

// The standard output of `command`.
std::string ShOut(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen((command + " 2>/dev/null").c_str(), "r")) {
    char buf[512];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

bool CiRun() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// The effective capability `cap` (CAP_NET_ADMIN 12, CAP_SYS_ADMIN 21) of
// this process, from /proc/self/status.
bool HasCapability(int cap) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("CapEff:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> cap) & 1ULL;
  }
  return false;
}

// Under CI=true a missing environment is a failure where it could have been
// made: root with the capabilities that `ip netns add` needs (CI runs as full
// root). A root with a container's default capabilities cannot make network
// namespaces at all: the test says so and skips.
bool MustRun() { return CiRun() && ::geteuid() == 0 && HasCapability(12) && HasCapability(21); }

// Namespaces "vgmh_<pid>_<role>" whose pid is gone: left by a killed run.
void RemoveStaleNamespaces() {
  const std::filesystem::path run("/run/netns");
  std::error_code ec;
  if (!std::filesystem::is_directory(run, ec)) return;
  const std::regex re(std::string(kPrefix) + "_(\\d+)_[a-z]+");
  for (const auto& entry : std::filesystem::directory_iterator(run, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, re)) continue;
    if (!std::filesystem::exists("/proc/" + m[1].str())) Sh("ip netns del " + name);
  }
}

// The three hosts and the switch; removed in the destructor (the veth pairs
// and the bridge go with their namespaces).
class Network {
 public:
  static constexpr const char* kHosts[3] = {"sched", "robot", "task"};  // addresses .1, .2, .3

  explicit Network(int subnet) : subnet_("10.231." + std::to_string(subnet) + ".") {}
  ~Network() {
    for (const auto& ns : created_) Sh("ip netns del " + ns);
  }
  std::string ns(const std::string& role) const {
    return std::string(kPrefix) + "_" + std::to_string(::getpid()) + "_" + role;
  }
  std::string address(int host) const { return subnet_ + std::to_string(host + 1); }
  std::string addresses() const { return address(0) + "," + address(1) + "," + address(2); }

  // "" on success, else the command that failed.
  std::string Create() {
    for (const std::string role : {"sw", "sched", "robot", "task"}) {
      if (Sh("ip netns add " + ns(role)) != 0) return "ip netns add " + ns(role);
      created_.push_back(ns(role));
    }
    std::vector<std::string> steps = {"ip -n " + ns("sw") + " link add br0 type bridge",
                                      "ip -n " + ns("sw") + " link set br0 up"};
    for (int h = 0; h < 3; ++h) {
      const std::string host = ns(kHosts[h]), port = std::string("p") + kHosts[h];
      steps.push_back("ip -n " + ns("sw") + " link add " + port + " type veth peer name eth0 netns " + host);
      steps.push_back("ip -n " + ns("sw") + " link set " + port + " master br0");
      steps.push_back("ip -n " + ns("sw") + " link set " + port + " up");
      steps.push_back("ip -n " + host + " addr add " + address(h) + "/24 dev eth0");
      steps.push_back("ip -n " + host + " link set lo up");
      steps.push_back("ip -n " + host + " link set eth0 up");
    }
    for (const auto& step : steps) {
      if (Sh(step) != 0) return step;
    }
    return "";
  }
  // The task host's cable: its port on the switch.
  bool SetTaskLink(bool up) { return Sh("ip -n " + ns("sw") + " link set ptask " + (up ? "up" : "down")) == 0; }

 private:
  std::string subnet_;
  std::vector<std::string> created_;
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

// The component's per-grant figures, from its "grant timing" lines.
struct GrantTimings {
  std::vector<double> at_hand_us;  // grant received -> first set-point, first frame at hand
  std::vector<double> awaited_us;  // the same when the first frame had to be awaited
  size_t count() const { return at_hand_us.size() + awaited_us.size(); }
};
GrantTimings ParseGrantTimings(const std::string& output) {
  static const std::regex re(R"(recv_to_setpoint_us=(-?\d+) .* first_frame_wait_us=(\d+))");
  GrantTimings t;
  for (const auto& line : LinesWith(output, "msg=\"grant timing\" id=")) {
    std::smatch m;
    if (line.rfind("vergence ", 0) != 0 || !std::regex_search(line, m, re)) continue;
    (std::stod(m[2]) > 0 ? t.awaited_us : t.at_hand_us).push_back(std::stod(m[1]));
  }
  return t;
}

// The frame log so far (the scheduler writes it row by row); the frames in
// which `task` had cycles and its outcome came back, from frame `from` on.
std::vector<sched::FrameRecord> Frames(const std::string& csv) {
  try {
    return std::filesystem::exists(csv) ? sched::ReadFrameLog(csv) : std::vector<sched::FrameRecord>{};
  } catch (const std::exception&) {
    return {};  // a row being written
  }
}
int Served(const std::vector<sched::FrameRecord>& frames, const std::string& task, uint64_t from = 0) {
  int n = 0;
  for (const auto& f : frames) {
    const sched::TaskPlan* tp = PlanOf(f, task);
    n += f.frame >= from && tp && tp->cycles > 0 && tp->realised.has_value();
  }
  return n;
}
uint64_t LastFrame(const std::vector<sched::FrameRecord>& frames) { return frames.empty() ? 0 : frames.back().frame; }

std::string Tail(const std::string& text, size_t n = 6000) {
  return text.size() > n ? "...\n" + text.substr(text.size() - n) : text;
}

// Clock seconds per wall second of every process (VERGE_MULTIHOST_TIME_SCALE, default 5:
// a frame of 6 slots x 0.7 s lasts 0.84 s wall).
double TimeScale() {
  const char* v = std::getenv("VERGE_MULTIHOST_TIME_SCALE");
  const double s = v ? std::atof(v) : 5.0;
  return std::clamp(s, 0.5, 10.0);
}

int WantedGrants() {
  const char* v = std::getenv("VERGE_MULTIHOST_GRANTS");
  const int n = v ? std::atoi(v) : 30;
  return std::clamp(n, 5, 5000);
}

class Multihost : public ::testing::TestWithParam<bool> {  // true: with a discovery server
 protected:
  void SetUp() override {
    if (::geteuid() != 0 || Sh("command -v ip") != 0 || Sh("command -v fast-discovery-server") != 0) {
      if (MustRun()) FAIL() << "multi-host test needs root, iproute2 and fastdds-tools under CI";
      GTEST_SKIP() << "needs root (ip netns), iproute2 and fastdds-tools (fast-discovery-server)";
    }
    learned_ = std::string(VERGE_BINARY_DIR) + "/components_learned";
    ASSERT_TRUE(std::filesystem::exists(learned_ + "/qtable.yaml") && std::filesystem::exists(learned_ + "/profiles.yaml"))
        << "no Q-table and profiles in " << learned_ << ": run the ctest fixture first (ctest -R components_learn)";
    RemoveStaleNamespaces();
    net_ = std::make_unique<Network>(1 + ::getpid() % 250);
    if (!HasCapability(12) || !HasCapability(21)) {
      GTEST_SKIP() << "network namespaces cannot be made here: this root lacks CAP_NET_ADMIN/CAP_SYS_ADMIN "
                      "(a container's default capabilities)";
    }
    if (const std::string failed = net_->Create(); !failed.empty()) {
      if (MustRun()) FAIL() << "cannot set up network namespaces: '" << failed << "' failed";
      GTEST_SKIP() << "network namespaces are not available here: '" << failed << "' failed";
    }
    dir_ = std::make_unique<ScratchDir>(GetParam() ? "multihost_ds" : "multihost_peers");
    std::ofstream(dir_->path() + "/scheduler.yaml")
        << "scheduler: {horizon_slots: " << kHorizon << ", period_s: 0.7, policy: exact, max_k: 16}\n"
           "first_frame_s: 1.0\nrequest_grace_s: 1.0\n";
  }
  void TearDown() override {
    if (launch_) launch_->Kill();  // SIGKILL if still running: its children die with it
    launch_.reset();
    if ((HasFailure() || std::getenv("VERGE_MULTIHOST_KEEP_LOG")) && dir_) {  // keep the whole log (the scratch folder goes)
      const std::string keep = std::filesystem::temp_directory_path().string() + "/verge_multihost_" +
                               (GetParam() ? "ds_" : "peers_") + std::to_string(::getpid()) + ".log";
      std::error_code ec;
      std::filesystem::copy_file(dir_->path() + "/launch.log", keep, std::filesystem::copy_options::overwrite_existing, ec);
      if (!ec) std::printf("multihost: the launch log is kept in %s\n", keep.c_str());
    }
    if (discovery_) discovery_->Kill();
    discovery_.reset();
    net_.reset();        // the namespaces
  }

  // The QoS folder of each host (sched, robot, task).
  std::vector<std::string> MakeQosDirs() {
    std::vector<std::string> dirs;
    for (int h = 0; h < 3; ++h) {
      const std::string out = dir_->path() + "/qos_" + Network::kHosts[h];
      std::vector<std::string> argv = {"/bin/sh", std::string(VERGE_SOURCE_DIR) + "/deploy/launch/make_qos_dir.sh"};
      // --address: the host's own unicast discovery locator, so that no
      // participant gets Fast DDS's default multicast one (checked below).
      if (GetParam()) {
        argv.insert(argv.end(), {"--discovery-server", net_->address(0) + ":11811", "--address", net_->address(h)});
      } else {
        argv.insert(argv.end(), {"--initial-peers", net_->addresses(), "--address", net_->address(h)});
      }
      argv.push_back(out);
      const auto r = RunProcess(argv, dir_->path(), 10);
      EXPECT_EQ(r.exit_status, 0) << r.err;
      dirs.push_back(out);
    }
    return dirs;
  }

  void Start() {
    const auto qos = MakeQosDirs();
    ASSERT_FALSE(HasFailure());
    if (GetParam()) {
      // `fastdds discovery -i 0 -l <address> -p 11811` runs this program as a
      // child; run it directly so that it is the process killed at the end.
      discovery_ = std::make_unique<ChildProcess>(
          std::vector<std::string>{"ip", "netns", "exec", net_->ns("sched"), "fast-discovery-server", "-i", "0",
                                   "-l", net_->address(0), "-p", "11811"},
          dir_->path() + "/discovery.log");
      // Its banner may sit in a stdio buffer; the clients retry every 0.25 s anyway.
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      ASSERT_TRUE(discovery_->pid() > 0 && Alive(discovery_->pid())) << discovery_->Log();
    }
    launch_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{VERGE_LAUNCH_BIN, std::string(VERGE_SOURCE_DIR) + "/tests/deploy/multihost.yaml"},
        dir_->path() + "/launch.log",
        std::vector<std::string>{"VERGE_NETNS_SCHED=" + net_->ns("sched"), "VERGE_NETNS_ROBOT=" + net_->ns("robot"),
                                 "VERGE_NETNS_TASK=" + net_->ns("task"), "VERGE_QOS_DIR_SCHED=" + qos[0],
                                 "VERGE_QOS_DIR_ROBOT=" + qos[1], "VERGE_QOS_DIR_TASK=" + qos[2],
                                 "VERGE_DDS_DOMAIN=" + std::to_string(verge::testing::TestDomain()),
                                 "VERGE_MULTIHOST_OUT=" + dir_->path(), "VERGE_LEARNED=" + learned_,
                                 "VERGE_TIME_SCALE=" + std::to_string(TimeScale()), "SKIP_DEFAULT_XML_FILE=1"});
  }

  // Every process started on the field profile; none joined a multicast
  // group on a host's interface (the kernel's own 224.0.0.1 aside; Fast
  // DDS's default would be 239.255.0.1).
  void ExpectFieldProfileAndNoMulticast() {
    for (const std::string p : {"sim_head", "vergence", "watch", "scheduler"}) {
      bool field = false;  // launcher prefix: the name padded with spaces, then "| "
      const std::regex own("^" + p + " *\\| .*qos_profile=field profile_from=VERGE_QOS_PROFILE");
      for (const auto& line : LinesWith(launch_->Log(), "qos_profile=")) field |= std::regex_search(line, own);
      EXPECT_TRUE(field) << p << " did not start on the field profile\n" << Output();
    }
    for (const std::string host : Network::kHosts) {
      const std::string groups = ShOut("ip -n " + net_->ns(host) + " maddr show dev eth0");
      static const std::regex inet(R"(inet +([0-9.]+))");
      int all_hosts = 0;
      for (auto it = std::sregex_iterator(groups.begin(), groups.end(), inet); it != std::sregex_iterator(); ++it) {
        const std::string group = (*it)[1];
        all_hosts += group == "224.0.0.1";
        EXPECT_EQ(group, "224.0.0.1") << host << " joined a multicast group:\n" << groups;
      }
      EXPECT_GT(all_hosts, 0) << "could not read the groups of " << host << ":\n" << groups;
    }
  }

  std::string csv() const { return dir_->path() + "/frames.csv"; }
  std::string Output() const { return launch_ ? Tail(launch_->Log()) : ""; }

  std::string learned_;
  std::unique_ptr<Network> net_;
  std::unique_ptr<ScratchDir> dir_;
  std::unique_ptr<ChildProcess> discovery_, launch_;
};

TEST_P(Multihost, ServeBothTasksNoticeALinkCutAndRediscoverTheTask) {
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_NO_FATAL_FAILURE(Start());
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  // 1. Every process is on the field profile; the scheduler serves both tasks.
  ASSERT_TRUE(WaitUntil([&] { return Served(Frames(csv()), "vergence") >= 3 && Served(Frames(csv()), "watch") >= 3; },
                        45.0))
      << Output();
  const double served_s = elapsed();
  ExpectFieldProfileAndNoMulticast();

  // 2. Cut the task host's link: the scheduler notices within the lease (the
  // writers' liveliness or the participant lease), the head is still served.
  const std::string lost = "task=watch";
  const size_t before = launch_->Log().size();
  const double cut_at = UnixNow();
  ASSERT_TRUE(net_->SetTaskLink(false));
  auto noticed = [&] {
    const std::string out = launch_->Log().substr(before);
    return out.find("msg=\"liveliness lost\" " + lost) != std::string::npos ||
           out.find("msg=\"task left\" " + lost) != std::string::npos;
  };
  ASSERT_TRUE(WaitUntil(noticed, kFieldLeaseS + 5.0)) << Output();
  const double notice_s = UnixNow() - cut_at;
  EXPECT_LE(notice_s, kFieldLeaseS + 0.5) << "the link cut was noticed after " << notice_s << " s";
  const uint64_t cut_frame = LastFrame(Frames(csv()));
  ASSERT_TRUE(WaitUntil([&] { return Served(Frames(csv()), "vergence", cut_frame + 1) >= 2; }, 10.0)) << Output();
  EXPECT_EQ(Served(Frames(csv()), "watch", cut_frame + 2), 0) << "served while cut off\n" << Output();

  // 3. Restore it: the task is rediscovered (the scheduler's grant writer
  // matches its reader again) and served again, in both variants. With
  // initial peers both sides have dropped each other by then; the task writes
  // its profile and request again when a grant writer matches (a durable
  // sample already written is not delivered twice to the same reader).
  const uint64_t up_frame = LastFrame(Frames(csv()));
  const size_t up_log = launch_->Log().size();
  const auto up_at = std::chrono::steady_clock::now();
  ASSERT_TRUE(net_->SetTaskLink(true));
  ASSERT_TRUE(WaitUntil([&] {
    return launch_->Log().find("msg=\"grant reader matched\" task=watch", up_log) != std::string::npos;
  }, 10.0)) << Output();
  const double rejoin_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - up_at).count();
  ASSERT_TRUE(WaitUntil([&] { return Served(Frames(csv()), "watch", up_frame + 1) >= 2; }, 20.0)) << Output();
  const double resume_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - up_at).count();

  // 4. The grant timings of the vergence component.
  const int wanted = WantedGrants();
  ASSERT_TRUE(WaitUntil([&] { return ParseGrantTimings(launch_->Log()).count() >= static_cast<size_t>(wanted); },
                        15.0 + 1.5 * wanted * kHorizon * 0.7 / TimeScale()))
      << ParseGrantTimings(launch_->Log()).count() << " of " << wanted << " vergence grants\n" << Output();
  const auto frames = Frames(csv());
  launch_->Signal(SIGTERM);
  EXPECT_EQ(ExitCode(launch_->Wait(15)), 0) << Output();

  const GrantTimings t = ParseGrantTimings(launch_->Log());
  ASSERT_GE(t.at_hand_us.size(), static_cast<size_t>(wanted) / 2) << "too few grants with the frame at hand";
  int complete = 0;
  for (const auto& f : frames) complete += f.grants > 0 && f.complete();
  EXPECT_GE(complete, static_cast<int>(frames.size()) * 3 / 4) << complete << " of " << frames.size()
                                                              << " frames got every outcome";
  const double p50 = Quantile(t.at_hand_us, 0.5), p99 = Quantile(t.at_hand_us, 0.99);
  // Functional bound, not a benchmark (the figures are printed below and
  // written in docs/BENCHMARKS.md, "Field profile across namespaces"): the
  // set-point must leave within half a cycle period, or the move and the
  // next frame miss the next tick (times VERGE_TEST_TIME_FACTOR in a
  // sanitizer tree, whose code runs several times slower).
  const double half_period_us = 0.5 * 0.7 / TimeScale() * 1e6;
  EXPECT_LT(p50, half_period_us * VERGE_TEST_TIME_FACTOR);
  std::printf("multihost[%s]: both tasks served after %.1f s; link cut noticed after %.2f s (lease %.1f s); "
              "rediscovered %.2f s, served again %.2f s (-1: not) after the link came back; %zu frames, "
              "%d with every outcome\n"
              "multihost[%s]: grant received -> first set-point, frame at hand: n=%zu p50 %.0f us p99 %.0f us "
              "max %.0f us; first frame awaited: n=%zu\n",
              GetParam() ? "discovery-server" : "initial-peers", served_s, notice_s, kFieldLeaseS, rejoin_s, resume_s,
              frames.size(), complete, GetParam() ? "discovery-server" : "initial-peers", t.at_hand_us.size(), p50,
              p99, *std::max_element(t.at_hand_us.begin(), t.at_hand_us.end()), t.awaited_us.size());
  RecordProperty("notice_s", std::to_string(notice_s));
  RecordProperty("setpoint_p50_us", std::to_string(p50));
  RecordProperty("setpoint_p99_us", std::to_string(p99));
}

INSTANTIATE_TEST_SUITE_P(Field, Multihost, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "DiscoveryServer" : "InitialPeers";
                         });

}  // namespace
}  // namespace verge::deploy_testing
