// Multi-host (issue 8): two network namespaces joined by a veth pair (created
// and removed here; addresses 10.231.N.1 and .2 inside them only), a Fast DDS
// discovery server, the field profile, and tests/deploy/multihost.yaml run by
// verge_launch: a grant publisher in one namespace, a task answering with
// outcomes in the other. Grants and outcomes flow; when the link is cut the
// publisher notices within the field profile's participant lease (3 s); when
// it comes back the task rejoins and outcomes resume.
// Without `ip netns` (not root, no iproute2) the test skips; under CI=true a
// skip is a failure.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "launch_test_util.h"

namespace verge::deploy_testing {
namespace {

constexpr double kFieldLeaseS = 3.0;  // deploy/qos/field.xml leaseDuration

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int Sh(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

// The two namespaces and the veth pair; removed in the destructor.
class NetnsPair {
 public:
  explicit NetnsPair(int n)
      : a_("verge_sched_" + std::to_string(::getpid())), b_("verge_head_" + std::to_string(::getpid())),
        veth_a_("vga" + std::to_string(::getpid() % 100000)), veth_b_("vgb" + std::to_string(::getpid() % 100000)),
        address_a_("10.231." + std::to_string(n) + ".1"), address_b_("10.231." + std::to_string(n) + ".2") {}
  ~NetnsPair() {
    Sh("ip netns del " + a_);
    Sh("ip netns del " + b_);  // the veth pair goes with its namespaces
  }
  // "" on success, else what failed.
  std::string Create() {
    const std::vector<std::string> steps = {
        "ip netns add " + a_,
        "ip netns add " + b_,
        "ip link add " + veth_a_ + " type veth peer name " + veth_b_,
        "ip link set " + veth_a_ + " netns " + a_,
        "ip link set " + veth_b_ + " netns " + b_,
        "ip -n " + a_ + " addr add " + address_a_ + "/24 dev " + veth_a_,
        "ip -n " + b_ + " addr add " + address_b_ + "/24 dev " + veth_b_,
        "ip -n " + a_ + " link set lo up",
        "ip -n " + b_ + " link set lo up",
        "ip -n " + a_ + " link set " + veth_a_ + " up",
        "ip -n " + b_ + " link set " + veth_b_ + " up",
    };
    for (const auto& step : steps) {
      if (Sh(step) != 0) return step;
    }
    return "";
  }
  bool SetHeadLink(bool up) { return Sh("ip -n " + b_ + " link set " + veth_b_ + (up ? " up" : " down")) == 0; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }
  const std::string& address_a() const { return address_a_; }

 private:
  std::string a_, b_, veth_a_, veth_b_, address_a_, address_b_;
};

bool CiRun() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// Scheduler events (lines "scheduler | event=..."), with their unix times.
struct SchedulerEvent {
  std::string line;
  double t = 0;
};
std::vector<SchedulerEvent> SchedulerEvents(const std::string& output, const std::string& needle) {
  std::vector<SchedulerEvent> out;
  for (const auto& line : LinesWith(output, "scheduler | event=")) {
    if (line.find(needle) == std::string::npos) continue;
    out.push_back({line, std::atof(Field(line, "t").c_str())});
  }
  return out;
}
int CountAfter(const std::vector<SchedulerEvent>& events, double t) {
  int n = 0;
  for (const auto& e : events) n += e.t > t;
  return n;
}
double FirstAfter(const std::vector<SchedulerEvent>& events, double t) {
  for (const auto& e : events) {
    if (e.t > t) return e.t;
  }
  return -1;
}

TEST(Multihost, GrantsFlowALinkCutIsNoticedWithinTheLeaseAndTheTaskRejoins) {
  if (::geteuid() != 0 || Sh("command -v ip") != 0 || Sh("command -v fastdds") != 0) {
    if (CiRun()) FAIL() << "multi-host test needs root, iproute2 and fastdds under CI";
    GTEST_SKIP() << "needs root (ip netns), iproute2 and the fastdds CLI";
  }
  NetnsPair net(1 + ::getpid() % 250);
  if (const std::string failed = net.Create(); !failed.empty()) {
    if (CiRun()) FAIL() << "cannot set up network namespaces: " << failed;
    GTEST_SKIP() << "ip netns is not available here: '" << failed << "' failed";
  }
  ScratchDir dir("multihost");
  const auto qos = RunProcess({"/bin/sh", std::string(VERGE_SOURCE_DIR) + "/deploy/launch/make_qos_dir.sh",
                               "--discovery-server", net.address_a() + ":11811", dir.path() + "/qos"},
                              dir.path(), 10);
  ASSERT_EQ(qos.exit_status, 0) << qos.err;

  BackgroundProcess launch(
      {VERGE_LAUNCH_BIN, std::string(VERGE_SOURCE_DIR) + "/tests/deploy/multihost.yaml"}, dir.path() + "/launch.log",
      {"VERGE_NETNS_SCHEDULER=" + net.a(), "VERGE_NETNS_HEAD=" + net.b(), "VERGE_DISCOVERY_ADDRESS=" + net.address_a(),
       "VERGE_FIELD_QOS_DIR=" + dir.path() + "/qos", "VERGE_DDS_DOMAIN=" + std::to_string(1 + ::getpid() % 230),
       "VERGE_LOG=info"});
  auto outcomes = [&] { return SchedulerEvents(launch.output(), "event=outcome "); };

  // 1. Grants and outcomes flow across the link.
  ASSERT_TRUE(WaitUntil([&] { return outcomes().size() >= 5; }, 20.0)) << launch.output();

  // 2. Cut the link: the scheduler notices within the lease.
  const double cut_at = UnixNow();
  ASSERT_TRUE(net.SetHeadLink(false));
  auto noticed = [&] {
    const std::string out = launch.output();
    double t = -1;
    for (const char* what : {"event=peer kind=lost name=vergence", "event=peer kind=left name=vergence",
                             "event=liveliness topic=task_outcome alive=0"}) {
      const double first = FirstAfter(SchedulerEvents(out, what), cut_at);
      if (first > 0 && (t < 0 || first < t)) t = first;
    }
    return t;
  };
  ASSERT_TRUE(WaitUntil([&] { return noticed() > 0; }, kFieldLeaseS + 5.0)) << launch.output();
  const double notice_s = noticed() - cut_at;
  EXPECT_LE(notice_s, kFieldLeaseS + 0.3) << "the link cut was noticed after " << notice_s << " s";
  // Outcomes stopped (allow for one in flight at the cut).
  EXPECT_LE(CountAfter(outcomes(), cut_at + 0.3), 0) << launch.output();

  // 3. Restore it: the task is rediscovered and served again.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double up_at = UnixNow();
  ASSERT_TRUE(net.SetHeadLink(true));
  ASSERT_TRUE(WaitUntil([&] { return CountAfter(outcomes(), up_at) >= 3; }, 20.0)) << launch.output();
  const double rejoin_s =
      FirstAfter(SchedulerEvents(launch.output(), "event=peer kind=discovered name=vergence"), up_at) - up_at;
  const double resume_s = FirstAfter(outcomes(), up_at) - up_at;
  std::printf("multihost: link cut noticed after %.2f s (lease %.1f s); rejoined %.2f s, outcomes resumed %.2f s "
              "after the link came back\n", notice_s, kFieldLeaseS, rejoin_s, resume_s);
  RecordProperty("notice_s", std::to_string(notice_s));
  RecordProperty("resume_s", std::to_string(resume_s));
  EXPECT_GT(rejoin_s, 0.0) << launch.output();

  // 4. The launcher stops everything cleanly.
  launch.Signal(SIGTERM);
  EXPECT_EQ(launch.Wait(10), 0) << launch.output();
}

}  // namespace
}  // namespace verge::deploy_testing
