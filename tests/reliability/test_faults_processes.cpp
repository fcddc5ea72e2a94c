// Faults across processes ("Faults"): the real sim_head,
// vergence_component, scheduler and one anytime_task as child processes on a
// private DDS domain (TestDomain), every process at time scale 5 (a frame
// of 10 slots x 0.7 s lasts 1.4 s wall). The test sits on the CAN link as a
// tap (CanTap): sim_head and the component send their CAN-over-UDP packets to
// the tap, which records and forwards them, so the test sees every set-point
// the component sends and every position, statusword, EMCY and heartbeat the
// drives send, and can read a drive's objects by SDO itself. A DDS observer
// (Observer) records every grant, outcome, telemetry sample and profile.
//
//  1. ComponentKilledMidGrant: SIGKILL the vergence component while a move of
//     one of its grants is under way. The scheduler notices within the lease,
//     re-plans (no new grant for the dead task, the anytime task keeps being
//     served), the drives see the controller's heartbeat stop and quick-stop
//     (EMCY 0x8130, not operation enabled, position still); a restarted
//     component republishes its profiles and is served again.
//  2. SchedulerKilled: SIGKILL the scheduler. Once the grants already issued
//     are done no axis moves (no set-point on the bus, positions still) for
//     3 s, the component and the anytime task stay up with their drives
//     enabled, and a new scheduler serves both again.
//  3. GarbageOnTheTopics: raw Fast DDS participants write other types under
//     the project's topic names (never matched), random payloads under the
//     right type names (undecodable), out-of-range samples (NaN, inf, names
//     at the 64-character bound with bad characters, unknown tasks, grants an
//     hour in the past, repeated and older revisions). Nothing crashes, the
//     rejections are in the logs and counters, real grants keep being served.
//  4. CanLinkCutBriefly: the CAN link is cut for 0.6 s; both ends see the
//     heartbeats stop, and the component moves the head again after it.
//  5. SimHeadKilledMidGrant: SIGKILL sim_head (cameras and drives at once)
//     during a move. The component stays up and answers every grant without
//     success, naming why; the anytime task keeps being served; a restarted
//     sim_head is booted again by the component and moved.
//  6. ComponentStoppedAndContinued: SIGSTOP the component for 4 s during a
//     move (a hung process, not a dead one), then SIGCONT. The scheduler
//     takes it for dead within the lease, the drives quick-stop; continued,
//     it answers the grant it was running and moves the head again.
//
// Children get PR_SET_PDEATHSIG and are SIGKILLed at the end whatever happens
// (ChildProcess); each also has a --duration limit where it takes one.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <thread>

#include "can/axis_config.h"
#include "can/cia402.h"
#include "can/udp_bus.h"
#include "common/clock.h"
#include "dds/dds_test_util.h"
#include "dds/endpoint.h"
#include "dds/grant_tracker.h"
#include "scheduler/frame_log.h"
#include "support/child_process.h"
#include "support/components.h"
#include "support/paths.h"
#include "support/ports.h"
#include "support/test_domain.h"
#include "support/wait.h"

namespace verge::faults {
namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using testing::Bin;
using testing::ChildProcess;
using testing::WaitUntil;

constexpr double kTimeScale = 5.0;
constexpr int kHorizon = 10;
constexpr int kDurationS = 100;  // every child's own limit (wall seconds)
// The loopback QoS: participant lease 1.5 s, announced every 0.25 s, "a killed
// peer is noticed within 2 s" (deploy/qos/loopback.xml). The bound asserted
// adds 0.5 s for a loaded 2-core host and this test's 5 ms log polling.
constexpr double kNoticeBoundS = 2.5;

std::string Deploy(const std::string& rel) { return std::string(VERGE_SOURCE_DIR) + "/deploy/" + rel; }

// Seconds since the first call (the test's own clock for every observation).
double Now() {
  static const auto t0 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

uint16_t U16(const can::CanFrame& f, int at) {
  return static_cast<uint16_t>(f.data[static_cast<size_t>(at)] | (f.data[static_cast<size_t>(at) + 1] << 8));
}
int32_t I32(const can::CanFrame& f, int at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | f.data[static_cast<size_t>(at + i)];
  return static_cast<int32_t>(v);
}

// ---------------------------------------------------------------- CAN tap

// A man in the middle of the CAN-over-UDP link. sim_head sends to
// head_side(), the component to component_side(); each packet is recorded
// (decoded with the project's cannelloni decoder) and forwarded unchanged
// from the other socket, so each end sees its packets come from the port it
// expects.
class CanTap {
 public:
  struct Event {
    double t;
    bool from_head;  // sent by sim_head (the drives), else by the component
    can::CanFrame frame;
  };

  CanTap(uint16_t head_port, uint16_t component_port) : head_port_(head_port), component_port_(component_port) {
    head_fd_ = Bind(&head_side_);
    component_fd_ = Bind(&component_side_);
    thread_ = std::thread([this] { Run(); });
    // The tap carries both directions of the link: starved for 0.3 s (a busy
    // host) it would cut the heartbeats both ways. Real-time priority when
    // allowed (best effort; it sleeps in poll() between packets).
    sched_param sp{};
    sp.sched_priority = 10;
    realtime_ = pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &sp) == 0;
  }
  bool realtime() const { return realtime_; }
  // Drops every packet, both ways, for `seconds` (a cut cable).
  void Cut(double seconds) { drop_until_ = Now() + seconds; }
  ~CanTap() {
    stop_ = true;
    thread_.join();
    ::close(head_fd_);
    ::close(component_fd_);
  }
  CanTap(const CanTap&) = delete;
  CanTap& operator=(const CanTap&) = delete;

  uint16_t head_side() const { return head_side_; }
  uint16_t component_side() const { return component_side_; }

  std::vector<Event> Events(const std::function<bool(const Event&)>& keep) const {
    std::lock_guard lock(mutex_);
    std::vector<Event> out;
    for (const auto& e : events_)
      if (keep(e)) out.push_back(e);
    return out;
  }

  // Expedited SDO upload from the drive `node` (the tap acts as an SDO
  // client; the drives answer in any NMT state but stopped).
  std::optional<uint32_t> SdoRead(uint8_t node, uint16_t index, uint8_t sub, double timeout_s = 0.5) {
    can::CanFrame f;
    f.id = 0x600u + node;
    f.dlc = 8;
    f.data = {0x40, static_cast<uint8_t>(index & 0xff), static_cast<uint8_t>(index >> 8), sub, 0, 0, 0, 0};
    const double t0 = Now();
    const auto packet = can::UdpCanBus::Encode({f}, seq_++);
    if (!SendTo(head_fd_, head_port_, packet.data(), packet.size())) return std::nullopt;
    std::optional<uint32_t> value;
    WaitUntil([&] {
      for (const auto& e : Events([&](const Event& e) {
             return e.t >= t0 && e.from_head && e.frame.id == 0x580u + node && e.frame.dlc == 8 &&
                    U16(e.frame, 1) == index && e.frame.data[3] == sub;
           })) {
        if ((e.frame.data[0] & 0xE0) != 0x40) return true;  // an abort
        value = static_cast<uint32_t>(I32(e.frame, 4));
        return true;
      }
      return false;
    }, timeout_s);
    return value;
  }

 private:
  static int Bind(uint16_t* port) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error("socket failed");
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;  // the kernel picks a free port
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("bind failed");
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    *port = ntohs(a.sin_port);
    return fd;
  }
  static bool SendTo(int fd, uint16_t port, const uint8_t* data, size_t n) {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = htons(port);
    return ::sendto(fd, data, n, 0, reinterpret_cast<sockaddr*>(&to), sizeof to) == static_cast<ssize_t>(n);
  }
  void Drain(int from_fd, uint16_t expected_port, bool from_head, int to_fd, uint16_t to_port) {
    for (int i = 0; i < 256; ++i) {
      uint8_t buf[2048];
      sockaddr_in from{};
      socklen_t fl = sizeof from;
      const ssize_t n = ::recvfrom(from_fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &fl);
      if (n < 0) return;
      if (ntohs(from.sin_port) != expected_port) continue;
      if (Now() < drop_until_.load()) continue;
      std::string problem;
      if (auto frames = can::UdpCanBus::Decode(buf, static_cast<size_t>(n), &problem)) {
        const double t = Now();
        std::lock_guard lock(mutex_);
        for (const auto& f : *frames) events_.push_back({t, from_head, f});
      }
      SendTo(to_fd, to_port, buf, static_cast<size_t>(n));  // ECONNREFUSED while the peer is down: dropped
    }
  }
  void Run() {
    while (!stop_) {
      pollfd fds[2] = {{head_fd_, POLLIN, 0}, {component_fd_, POLLIN, 0}};
      if (::poll(fds, 2, 20) <= 0) continue;
      if (fds[0].revents) Drain(head_fd_, head_port_, true, component_fd_, component_port_);
      if (fds[1].revents) Drain(component_fd_, component_port_, false, head_fd_, head_port_);
    }
  }

  uint16_t head_port_, component_port_;
  uint16_t head_side_ = 0, component_side_ = 0;
  int head_fd_ = -1, component_fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<uint8_t> seq_{0};
  bool realtime_ = false;
  std::atomic<double> drop_until_{0.0};
  mutable std::mutex mutex_;
  std::vector<Event> events_;
  std::thread thread_;
};

// ---------------------------------------------------------------- DDS observer

template <class T>
struct Seen {
  double t;
  T sample;
  std::string writer;
};

class Observer {
 public:
  explicit Observer(int domain)
      : participant_(dds::ParticipantOptions{.domain_id = domain, .name = "faults-observer"}),
        grants_(participant_, {.on_sample = Keep(grants_seen_)}),
        outcomes_(participant_, {.on_sample = Keep(outcomes_seen_)}),
        telemetry_(participant_, {.on_sample = Keep(telemetry_seen_)}),
        profiles_(participant_, {.on_sample = Keep(profiles_seen_)}) {}

  dds::Participant& participant() { return participant_; }
  std::vector<Seen<dds::msg::CycleGrant>> Grants(const std::string& task, double after = -1) {
    return Filter(grants_seen_, task, after);
  }
  std::vector<Seen<dds::msg::TaskOutcome>> Outcomes(const std::string& task, double after = -1) {
    return Filter(outcomes_seen_, task, after);
  }
  std::vector<Seen<dds::msg::VergenceTelemetry>> Telemetry(const std::string& task, double after = -1) {
    return Filter(telemetry_seen_, task, after);
  }
  std::vector<Seen<dds::msg::PerformanceProfile>> Profiles(const std::string& task, double after = -1) {
    return Filter(profiles_seen_, task, after);
  }
  std::optional<Seen<dds::msg::TaskOutcome>> OutcomeOf(const dds::msg::GrantId& id) {
    std::lock_guard lock(mutex_);
    for (const auto& o : outcomes_seen_)
      if (dds::KeyOf(o.sample.grant_id()) == dds::KeyOf(id)) return o;
    return std::nullopt;
  }

 private:
  template <class T>
  std::function<void(const T&, const dds::SampleMeta&)> Keep(std::vector<Seen<T>>& into) {
    return [this, &into](const T& s, const dds::SampleMeta& meta) {
      std::lock_guard lock(mutex_);
      into.push_back({Now(), s, meta.writer});
    };
  }
  template <class T>
  std::vector<Seen<T>> Filter(const std::vector<Seen<T>>& from, const std::string& task, double after) {
    std::lock_guard lock(mutex_);
    std::vector<Seen<T>> out;
    for (const auto& s : from)
      if (s.t > after && s.sample.task().to_string() == task) out.push_back(s);
    return out;
  }

  std::mutex mutex_;
  std::vector<Seen<dds::msg::CycleGrant>> grants_seen_;
  std::vector<Seen<dds::msg::TaskOutcome>> outcomes_seen_;
  std::vector<Seen<dds::msg::VergenceTelemetry>> telemetry_seen_;
  std::vector<Seen<dds::msg::PerformanceProfile>> profiles_seen_;
  dds::Participant participant_;
  dds::Reader<dds::msg::CycleGrant> grants_;
  dds::Reader<dds::msg::TaskOutcome> outcomes_;
  dds::Reader<dds::msg::VergenceTelemetry> telemetry_;
  dds::Reader<dds::msg::PerformanceProfile> profiles_;
};

// ---------------------------------------------------------------- the rig

struct Axis {
  std::string name;
  uint8_t node = 0;
  double counts_per_deg = 1;
};

struct Rig {
  fs::path dir, learned = COMPONENTS_LEARNED_DIR;
  int domain = 0;
  uint16_t head_port = 0, component_port = 0;
  std::string sfx, vergence, anytime;
  std::vector<Axis> axes;
  std::unique_ptr<Observer> obs;
  std::unique_ptr<CanTap> tap;
  std::unique_ptr<ChildProcess> head, component, scheduler, task;
  int component_runs = 0, scheduler_runs = 0;
  double started_s = 0;  // when StartServed() started the processes

  explicit Rig(const std::string& test) {
    domain = testing::TestDomain();
    const std::vector<uint16_t> ports = testing::FreeUdpPorts(2);
    head_port = ports[0];
    component_port = ports[1];
    sfx = std::to_string(::getpid());
    dir = fs::temp_directory_path() / ("verge_faults_" + test + "_" + sfx);
    fs::remove_all(dir);
    fs::create_directories(dir);
    vergence = "vergence-" + sfx;
    anytime = "concave-" + sfx;
    std::ofstream(dir / "scheduler.yaml") << "scheduler: {horizon_slots: " << kHorizon
                                          << ", period_s: 0.7, policy: exact, max_k: 16}\n"
                                             "first_frame_s: 1.0\nrequest_grace_s: 1.0\n";
    for (const char* name : {"pan", "tilt", "vergence"}) {
      const can::AxisConfig a = can::LoadAxisConfig(Deploy(std::string("axes/") + name + ".yaml"));
      axes.push_back({a.name, a.node_id, a.counts_per_degree});
    }
    obs = std::make_unique<Observer>(domain);
    tap = std::make_unique<CanTap>(head_port, component_port);
  }
  ~Rig() {
    for (auto* c : {scheduler.get(), task.get(), component.get(), head.get()})
      if (c) c->Kill();
    if (!::testing::Test::HasFailure()) {
      std::error_code ec;
      fs::remove_all(dir, ec);
    } else {
      std::cout << "logs kept in " << dir << "\n";
    }
  }
  const Axis& vergence_axis() const { return axes.back(); }
  std::string Csv(int run) const { return (dir / ("frames" + std::to_string(run) + ".csv")).string(); }

  std::vector<std::string> Env() const { return {"SKIP_DEFAULT_XML_FILE=1", "VERGE_LOG=info"}; }
  std::string D() const { return std::to_string(domain); }
  std::string S() const { return std::to_string(kTimeScale); }

  void StartHead() {
    head = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("sim_head"), "--bus",
                                 "udp:127.0.0.1:" + std::to_string(head_port) + ":" + std::to_string(tap->head_side()),
                                 "--domain", D(), "--time-scale", S(), "--frame-rate", "10"},
        (dir / "sim_head.log").string(), Env());
  }
  void StartComponent() {
    ++component_runs;
    component = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("vergence_component"), "--bus",
                                 "udp:127.0.0.1:" + std::to_string(component_port) + ":" +
                                     std::to_string(tap->component_side()),
                                 "--domain", D(), "--task", vergence, "--time-scale", S(), "--qtable",
                                 (learned / "qtable.yaml").string(), "--profiles",
                                 (learned / "profiles.yaml").string()},
        (dir / ("vergence" + std::to_string(component_runs) + ".log")).string(), Env());
  }
  void StartScheduler() {
    ++scheduler_runs;
    scheduler = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("scheduler"), "--config", (dir / "scheduler.yaml").string(), "--domain", D(),
                                 "--time-scale", S(), "--frames", "1000", "--csv", Csv(scheduler_runs), "--duration",
                                 std::to_string(kDurationS)},
        (dir / ("scheduler" + std::to_string(scheduler_runs) + ".log")).string(), Env());
  }
  void StartTask() {
    task = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("anytime_task"), "--config", Deploy("config/anytime_concave.yaml"), "--task",
                                 anytime, "--domain", D(), "--time-scale", S(), "--duration",
                                 std::to_string(kDurationS)},
        (dir / "anytime.log").string(), Env());
  }
  void StartAll() {
    StartHead();
    StartComponent();
    StartScheduler();
    StartTask();
  }
  // The start-up of every test: trains the learned files if needed (outside
  // ctest, no fixture; bounded), starts every process at `started_s` and
  // waits until both tasks were served after it.
  void StartServed() {
    ASSERT_TRUE(verge::testing::EnsureLearnedFiles(learned.string(), (dir / "train.log").string()))
        << "training did not finish";
    started_s = Now();
    StartAll();
    ASSERT_TRUE(WaitUntil([&] { return BothServed(started_s); }, 40.0)) << Diagnostics();
  }

  // `task` received a first revision after `after` and its outcome came back.
  bool Served(const std::string& t, double after, uint64_t epoch = 0) {
    for (const auto& g : obs->Grants(t, after)) {
      if (g.sample.revision() != 0 || g.sample.cycles() == 0) continue;
      if (epoch != 0 && g.sample.id().epoch() != epoch) continue;
      if (obs->OutcomeOf(g.sample.id())) return true;
    }
    return false;
  }
  bool BothServed(double after, uint64_t epoch = 0) { return Served(vergence, after, epoch) && Served(anytime, after, epoch); }

  // Since `t`: a vergence set-point on the bus, and a vergence grant received
  // after `t` whose outcome executed cycles without a failure.
  bool MovedAgain(double t) {
    if (SetPoints(vergence_axis(), t, Now()).empty()) return false;
    for (const auto& g : obs->Grants(vergence, t))
      if (auto o = obs->OutcomeOf(g.sample.id());
          o && o->sample.cycles_executed() > 0 && o->sample.failure().to_string().empty())
        return true;
    return false;
  }
  // The first vergence set-point after `t` (Now() if none).
  double FirstSetPoint(double t) const {
    double first = Now();
    for (const auto& e : SetPoints(vergence_axis(), t, Now())) first = std::min(first, e.t);
    return first;
  }

  // Positions of `axis` reported by the drive (TPDO1 and TPDO2) in [t0, t1].
  std::vector<std::pair<double, double>> Positions(const Axis& axis, double t0, double t1) const {
    std::vector<std::pair<double, double>> out;
    for (const auto& e : tap->Events([&](const CanTap::Event& e) {
           return e.from_head && e.t >= t0 && e.t <= t1 &&
                  ((e.frame.id == 0x180u + axis.node && e.frame.dlc >= 6) ||
                   (e.frame.id == 0x280u + axis.node && e.frame.dlc >= 4));
         })) {
      const int at = e.frame.id == 0x180u + axis.node ? 2 : 0;
      out.emplace_back(e.t, I32(e.frame, at) / axis.counts_per_deg);
    }
    return out;
  }
  // RPDO1 frames of the component to `axis` with the new-set-point bit in [t0, t1].
  std::vector<CanTap::Event> SetPoints(const Axis& axis, double t0, double t1) const {
    return tap->Events([&](const CanTap::Event& e) {
      return !e.from_head && e.t >= t0 && e.t <= t1 && e.frame.id == 0x200u + axis.node && e.frame.dlc >= 6 &&
             (U16(e.frame, 0) & can::cia402::kCwNewSetPoint);
    });
  }

  // The longest silence of the CAN link (both directions) in [t0, t1]: the
  // drives send TPDOs every 20 ms wall, so a gap of 0.25 s means the host
  // stalled (every process at once; the DDS leases of all peers expire too).
  double LinkStall(double t0, double t1) const {
    double last = t0, gap = 0;
    for (const auto& e : tap->Events([&](const CanTap::Event& e) { return e.t >= t0 && e.t <= t1; })) {
      gap = std::max(gap, e.t - last);
      last = e.t;
    }
    return std::max(gap, t1 - last);
  }

  std::string Diagnostics() const {
    std::string s;
    for (const auto* c : {scheduler.get(), component.get(), task.get(), head.get()}) {
      if (!c) continue;
      std::string log = c->Log();
      if (log.size() > 3000) log = "..." + log.substr(log.size() - 3000);
      s += "---- " + c->log_path() + " ----\n" + log + "\n";
    }
    return s;
  }
};

double Span(const std::vector<std::pair<double, double>>& v) {
  if (v.empty()) return 0;
  double lo = v.front().second, hi = lo;
  for (const auto& [t, x] : v) lo = std::min(lo, x), hi = std::max(hi, x);
  return hi - lo;
}

// The time (Now()) at which `needle` first appears in `child`'s log, polled.
std::optional<double> WaitForLog(ChildProcess& child, const std::string& needle, double timeout_s) {
  std::optional<double> at;
  WaitUntil([&] {
    if (child.Log().find(needle) == std::string::npos) return false;
    at = Now();
    return true;
  }, timeout_s);
  return at;
}

uint64_t EpochOf(const std::vector<Seen<dds::msg::CycleGrant>>& grants) {
  return grants.empty() ? 0 : grants.back().sample.id().epoch();
}

// Waits (up to 20 s) for a vergence grant that has started, has no outcome
// yet and for which the component has just sent a set-point (a move under
// way), then sends `sig` to `child`: the grant and when the signal went in
// `*out`. A fatal failure when no such grant comes.
struct Signalled {
  dds::msg::CycleGrant grant;
  double at_s = 0;
};
void SignalDuringAMove(Rig& rig, ChildProcess& child, int sig, Signalled* out) {
  const bool sent = WaitUntil([&] {
    const double now = Now();
    for (const auto& g : rig.obs->Grants(rig.vergence, now - 3.0)) {
      if (g.sample.revision() != 0 || rig.obs->OutcomeOf(g.sample.id())) continue;
      if (g.sample.start_unix_s() > UnixTimeNow()) continue;  // not started yet
      if (rig.SetPoints(rig.vergence_axis(), std::max(g.t, now - 0.05), now).empty()) continue;
      child.Signal(sig);
      *out = Signalled{g.sample, Now()};
      return true;
    }
    return false;
  }, 20.0);
  ASSERT_TRUE(sent) << "no vergence grant with a set-point under way\n" << rig.Diagnostics();
}

// ---------------------------------------------------------------- 1

TEST(FaultsProcesses, ComponentKilledMidGrantIsNoticedDrivesStopAndARestartIsServed) {
  Rig rig("component");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  std::cout << "both tasks served after " << Now() - t_start << " s\n";
  const Axis& va = rig.vergence_axis();

  // Kill in the middle of a grant: a vergence grant without its outcome yet,
  // for which the component has just sent a new set-point to the drive.
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.component, SIGKILL, &signalled));
  const double t_kill = signalled.at_s;
  const dds::msg::CycleGrant& victim = signalled.grant;
  rig.component->Kill();  // reap
  std::cout << "component killed during grant " << dds::ToString(victim.id()) << " (" << victim.cycles()
            << " cycles)\n";

  // The scheduler notices within the lease.
  const std::string lost = "msg=\"liveliness lost\" task=" + rig.vergence;
  const auto t_notice = WaitForLog(*rig.scheduler, lost, 5.0);
  ASSERT_TRUE(t_notice.has_value()) << rig.Diagnostics();
  const double notice_s = *t_notice - t_kill;
  EXPECT_LT(notice_s, kNoticeBoundS);
  std::cout << "scheduler noticed the dead component after " << notice_s << " s\n";

  // The drives: the controller's heartbeat stops; the vergence drive sends
  // EMCY 0x8130 (heartbeat error) and quick-stops.
  std::vector<CanTap::Event> emcy;
  ASSERT_TRUE(WaitUntil([&] {
    emcy = rig.tap->Events([&](const CanTap::Event& e) {
      return e.from_head && e.t >= t_kill && e.frame.id == 0x80u + va.node && e.frame.dlc >= 2 &&
             U16(e.frame, 0) == 0x8130;
    });
    return !emcy.empty();
  }, 5.0)) << rig.Diagnostics();
  const double emcy_s = emcy.front().t - t_kill;
  std::cout << "vergence drive EMCY heartbeat error " << emcy_s << " s after the kill\n";
  EXPECT_LT(emcy_s, 1.5);  // drive consumer time 300 ms x time scale 5 = 0.3 s wall, + one heartbeat period
  EXPECT_TRUE(WaitForLog(*rig.head, "controller heartbeat lost", 2.0).has_value()) << rig.head->Log();
  // After the quick stop: not operation enabled, and still. Read by SDO.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::vector<std::pair<double, double>> still;
  for (int i = 0; i < 15; ++i) {
    const auto sw = rig.tap->SdoRead(va.node, can::cia402::kStatusword, 0);
    const auto pos = rig.tap->SdoRead(va.node, 0x6064, 0);
    ASSERT_TRUE(sw && pos) << "the drive did not answer an SDO read\n" << rig.Diagnostics();
    const auto state = can::cia402::DecodeState(static_cast<uint16_t>(*sw));
    EXPECT_NE(state, can::cia402::State::kOperationEnabled) << "statusword 0x" << std::hex << *sw;
    still.emplace_back(Now(), static_cast<int32_t>(*pos) / va.counts_per_deg);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_LT(Span(still), 0.005) << "the vergence axis moved after the quick stop";
  std::cout << "vergence axis after the quick stop: " << still.size() << " SDO reads over "
            << still.back().first - still.front().first << " s, span " << Span(still) << " deg, state "
            << can::cia402::ToString(can::cia402::DecodeState(
                   static_cast<uint16_t>(*rig.tap->SdoRead(va.node, can::cia402::kStatusword, 0))))
            << "\n";
  EXPECT_FALSE(rig.obs->OutcomeOf(victim.id()).has_value()) << "the victim grant was finished before the kill";

  // Re-planned: the anytime task is served in grants issued after the notice;
  // no new grant for the dead task.
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.anytime, *t_notice + 1.5); }, 10.0)) << rig.Diagnostics();
  const double t_restart = Now();
  for (const auto& g : rig.obs->Grants(rig.vergence, *t_notice + 0.1)) {
    EXPECT_FALSE(g.sample.revision() == 0 && g.sample.cycles() > 0)
        << "a new grant " << dds::ToString(g.sample.id()) << " for the dead task " << g.t - *t_notice
        << " s after the notice";
  }
  std::cout << "anytime task served after the notice; dead task: no new grant in " << t_restart - *t_notice
            << " s\n";

  // Restart: the component republishes its profiles and is served again.
  std::set<std::string> old_writers;
  for (const auto& p : rig.obs->Profiles(rig.vergence)) old_writers.insert(p.writer);
  rig.StartComponent();
  double t_profiles = 0;
  ASSERT_TRUE(WaitUntil([&] {
    for (const auto& p : rig.obs->Profiles(rig.vergence, t_restart))
      if (!old_writers.count(p.writer)) {
        t_profiles = p.t;
        return true;
      }
    return false;
  }, 30.0)) << "no profile from the restarted component\n" << rig.Diagnostics();
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.vergence, t_restart); }, 20.0)) << rig.Diagnostics();
  double t_served = Now();
  for (const auto& g : rig.obs->Grants(rig.vergence, t_restart))
    if (auto o = rig.obs->OutcomeOf(g.sample.id())) t_served = std::min(t_served, o->t);
  // The first grants may run invalid cycles (no fresh frame yet): wait for a move.
  EXPECT_TRUE(WaitUntil([&] { return !rig.SetPoints(va, t_restart, Now()).empty(); }, 10.0))
      << "no set-point from the restarted component\n" << rig.Diagnostics();
  std::cout << "restarted component: profiles after " << t_profiles - t_restart << " s, first outcome of a new grant "
            << t_served - t_restart << " s after the restart\n";

  // A restart faster than the lease (as a supervisor does it): SIGKILL and
  // start again at once. The new instance's profiles may reach the scheduler
  // before the old instance's writers are declared lost; their loss must not
  // take the new instance for dead (it did before the fix in
  // components/scheduler/scheduler_process.cpp). It is served 2 s after.
  rig.component->Kill();
  const double t_quick = Now();
  rig.StartComponent();
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.vergence, t_quick + 2.0); }, 20.0)) << rig.Diagnostics();
  {
    const std::string log = rig.scheduler->Log();
    const size_t first_loss = log.find(lost);
    const size_t second_loss = log.find(lost, first_loss + 1);
    std::cout << "quick restart: served again " << Now() - t_quick << " s after the kill; the scheduler "
              << (second_loss == std::string::npos ? "never took the task for dead"
                                                   : "took the task for dead, then back")
              << "\n";
  }
  EXPECT_TRUE(rig.scheduler->Running());
  EXPECT_TRUE(rig.task->Running());
  EXPECT_TRUE(rig.head->Running());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 2

TEST(FaultsProcesses, SchedulerKilledNoAxisMovesTasksKeepStateAndResumeWithANewScheduler) {
  Rig rig("scheduler");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  const uint64_t epoch1 = EpochOf(rig.obs->Grants(rig.vergence));
  const Axis& va = rig.vergence_axis();

  // Kill the scheduler while a vergence grant is under way (started, a
  // set-point just sent, no outcome yet).
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.scheduler, SIGKILL, &signalled));
  const double t_kill = signalled.at_s;
  const dds::msg::CycleGrant& running = signalled.grant;
  rig.scheduler->Kill();
  const size_t moves_before = rig.SetPoints(va, 0, t_kill).size();
  EXPECT_GT(moves_before, 0u);  // the tap does see moves when there are grants
  // Grants issued before the kill still run (the component needs no
  // scheduler for them); every one of them gets its outcome, the first ones
  // included (the scheduler grants a task only once its grant writer matched
  // the task's grant reader; before that fix a grant issued just as the
  // component published its profiles could miss the reader).
  const auto issued = rig.obs->Grants(rig.vergence);
  double t_last = t_kill;
  ASSERT_TRUE(WaitUntil([&] {
    t_last = t_kill;
    for (const auto& g : issued) {
      if (g.sample.cycles() == 0) continue;
      const auto o = rig.obs->OutcomeOf(g.sample.id());
      if (!o) return false;  // a grant revoked before it started has its outcome too
      t_last = std::max(t_last, o->t);
    }
    return true;
  }, 15.0)) << rig.Diagnostics();
  // The grant under way was finished without a scheduler: its outcome came after the kill.
  const auto finished = rig.obs->OutcomeOf(running.id());
  ASSERT_TRUE(finished.has_value());
  EXPECT_GT(finished->t, t_kill);
  std::cout << "scheduler killed during grant " << dds::ToString(running.id()) << " (" << running.cycles()
            << " cycles, " << moves_before << " set-points before the kill); its outcome " << finished->t - t_kill
            << " s after the kill (executed " << finished->sample.cycles_executed() << "), last outcome of the old "
            << "scheduler's grants " << t_last - t_kill << " s after the kill\n";

  // Nothing moves without a grant: 3 s with no set-point, axes still.
  const double w0 = std::max(Now(), t_last + 0.2), w1 = w0 + 3.0;
  std::this_thread::sleep_for(std::chrono::duration<double>(w1 - Now() + 0.05));
  for (const Axis& a : rig.axes) {
    const auto pos = rig.Positions(a, w0, w1);
    EXPECT_GE(pos.size(), 20u) << a.name << ": too few position reports to tell";
    EXPECT_LT(Span(pos), 0.005) << a.name << " moved without a grant";
    EXPECT_TRUE(rig.SetPoints(a, w0, w1).empty()) << a.name << ": set-point sent without a grant";
    std::cout << a.name << ": " << pos.size() << " position reports in " << w1 - w0 << " s without a scheduler, span "
              << Span(pos) << " deg, set-points " << rig.SetPoints(a, w0, w1).size() << "\n";
  }
  EXPECT_TRUE(rig.obs->Telemetry(rig.vergence, w0).empty());
  EXPECT_TRUE(rig.obs->Outcomes(rig.vergence, w0).empty());
  // The tasks keep their state: processes up, drives still enabled.
  EXPECT_TRUE(rig.component->Running()) << rig.Diagnostics();
  EXPECT_TRUE(rig.task->Running()) << rig.Diagnostics();
  EXPECT_TRUE(rig.head->Running()) << rig.Diagnostics();
  // The drives stay enabled (no heartbeat lost) -- unless the host itself
  // stalled for longer than the heartbeat tolerance (0.3 s wall), which cuts
  // the link both ways and is no fault of the processes: then only the claims
  // above (nothing moves, everyone up, served again) are checked.
  const double stall = rig.LinkStall(t_start + 5.0, w1);
  const bool host_stalled = stall > 0.25;
  if (host_stalled) {
    std::cout << "NOTE: the CAN link was silent for " << stall
              << " s (the host stalled): drive-state checks skipped\n";
  } else {
    const auto sw = rig.tap->Events([&](const CanTap::Event& e) {
      return e.from_head && e.t >= w0 && e.frame.id == 0x180u + rig.vergence_axis().node && e.frame.dlc >= 2;
    });
    ASSERT_FALSE(sw.empty());
    EXPECT_EQ(can::cia402::DecodeState(U16(sw.back().frame, 0)), can::cia402::State::kOperationEnabled);
    EXPECT_EQ(rig.head->Log().find("controller heartbeat lost"), std::string::npos) << rig.head->Log();
  }

  // A new scheduler: grants flow again (a new epoch) and outcomes arrive.
  const double t_new = Now();
  rig.StartScheduler();
  ASSERT_TRUE(WaitUntil([&] { return rig.BothServed(t_new); }, 30.0)) << rig.Diagnostics();
  const uint64_t epoch2 = EpochOf(rig.obs->Grants(rig.vergence, t_new));
  EXPECT_NE(epoch2, epoch1);
  double first = 1e9;
  for (const auto& t : {rig.vergence, rig.anytime})
    for (const auto& g : rig.obs->Grants(t, t_new))
      if (auto o = rig.obs->OutcomeOf(g.sample.id())) first = std::min(first, o->t);
  std::cout << "new scheduler (epoch " << epoch2 << ", old " << epoch1 << "): first outcome " << first - t_new
            << " s after its start, both tasks served " << Now() - t_new << " s after\n";
  if (!host_stalled) EXPECT_FALSE(rig.SetPoints(rig.vergence_axis(), t_new, Now()).empty());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 2b

// The CAN link cut for 0.6 s (both ways): the drives lose the controller's
// heartbeat and quick-stop, the component loses the drives' heartbeats. Once
// the link is back the component must move the head again: it did not before
// the fix in components/vergence_component/vergence_app.cpp (a lost heartbeat
// stays a fault of the axis until it boots again; a fault reset does not
// clear it, so every later set-point was refused).
TEST(FaultsProcesses, CanLinkCutBrieflyTheComponentMovesTheHeadAgain) {
  Rig rig("cut");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  const Axis& va = rig.vergence_axis();
  const double t_cut = Now();
  rig.tap->Cut(0.6);
  ASSERT_TRUE(WaitForLog(*rig.head, "controller heartbeat lost", 5.0).has_value()) << rig.Diagnostics();
  ASSERT_TRUE(WaitForLog(*rig.component, "heartbeat lost", 5.0).has_value()) << rig.Diagnostics();
  const double t_back = t_cut + 0.6;
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, t_back - Now())));
  // Served again: a grant received after the link came back, with executed
  // cycles, and set-points on the bus.
  auto moved_again = [&] {
    if (rig.SetPoints(va, t_back, Now()).empty()) return false;
    for (const auto& g : rig.obs->Grants(rig.vergence, t_back))
      if (auto o = rig.obs->OutcomeOf(g.sample.id()); o && o->sample.cycles_executed() > 0) return true;
    return false;
  };
  ASSERT_TRUE(WaitUntil(moved_again, 20.0)) << rig.Diagnostics();
  double first = Now();
  for (const auto& e : rig.SetPoints(va, t_back, Now())) first = std::min(first, e.t);
  std::cout << "link cut 0.6 s: first set-point " << first - t_back << " s after it came back\n";
  EXPECT_TRUE(rig.component->Running() && rig.scheduler->Running() && rig.head->Running());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 3

// Raw Fast DDS participants (none of verge_dds's writers) and random-bytes
// types: tests/dds/dds_test_util.h. The loopback profile they use is loaded by
// the Observer's participant.
using dds::testing::RandomBytesType;
using dds::testing::RawParticipant;

template <class T>
int WriteRandomPayloads(fdds::DataWriter* w, std::mt19937& rng, int n) {
  const uint32_t size = typename dds::TopicTraits<T>::PubSubType().m_typeSize;
  RandomBytesType::Sample s;
  int written = 0;
  for (int i = 0; i < n; ++i) {
    s.bytes.resize(4 + rng() % std::min<uint32_t>(size, 2048));
    for (auto& b : s.bytes) b = static_cast<uint8_t>(rng());
    if (i % 2 == 0) s.bytes[0] = 0, s.bytes[1] = 1, s.bytes[2] = 0, s.bytes[3] = 0;  // CDR little endian header
    written += w->write(&s) ? 1 : 0;
  }
  return written;
}

dds::msg::CycleGrant Grant(const std::string& task, uint64_t epoch, uint64_t seq, uint32_t revision, int cycles) {
  dds::msg::CycleGrant g;
  g.id(dds::MakeGrantId(epoch, seq));
  g.revision(revision);
  g.task(task);
  g.cycles(static_cast<uint16_t>(cycles));
  const double now = UnixTimeNow();
  g.start_unix_s(now + 0.05);
  g.period_s(0.7 / kTimeScale);
  g.deadline_unix_s(0.0);
  g.issued_at_unix_s(now);
  return g;
}

dds::msg::PerformanceProfile Profile(const std::string& task, int k_max) {
  dds::msg::PerformanceProfile p;
  p.task(task);
  p.policy("specialised");
  p.condition("");
  p.serving(true);
  p.computed_at_unix_s(UnixTimeNow());
  for (int k = 1; k <= k_max; ++k) {
    dds::msg::BudgetStats b;
    b.k(static_cast<uint16_t>(k));
    b.success_rate(0.5);
    b.success_ci_low(0.4);
    b.success_ci_high(0.6);
    b.sigma_c(1.0);
    b.sigma_c_ci_low(0.5);
    b.sigma_c_ci_high(1.5);
    b.cycle_mean_s(0.5);
    b.cycle_p50_s(0.5);
    b.cycle_p90_s(0.6);
    b.cycle_max_s(0.7);
    b.trials(10);
    p.budgets().push_back(b);
  }
  return p;
}

dds::msg::CycleRequest Request(const std::string& task) {
  dds::msg::CycleRequest r;
  r.task(task);
  r.max_cycles(5);
  r.wanted_cycles(3);
  r.min_cycles(1);
  r.weight(1.0);
  r.sent_at_unix_s(UnixTimeNow());
  return r;
}

dds::msg::TaskOutcome Outcome(const std::string& task, uint64_t epoch, uint64_t seq) {
  dds::msg::TaskOutcome o;
  o.grant_id(dds::MakeGrantId(epoch, seq));
  o.task(task);
  o.cycles_executed(1);
  o.finished_at_unix_s(UnixTimeNow());
  return o;
}

template <class T>
void WriteOrFail(fdds::DataWriter* w, T sample) {
  ASSERT_TRUE(w->write(&sample));
}

TEST(FaultsProcesses, GarbageOnTheTopicsCrashesNothingIsRejectedAndRealGrantsAreServed) {
  Rig rig("garbage");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  const uint64_t epoch = EpochOf(rig.obs->Grants(rig.vergence));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  using namespace dds::msg;

  // (a) Other types under the project's topic names: never matched.
  auto wrong_owner = std::make_unique<RawParticipant>(rig.domain);
  RawParticipant& wrong = *wrong_owner;
  std::vector<fdds::DataWriter*> wrong_writers{
      wrong.Writer(fdds::TypeSupport(new CycleRequestPubSubType()), "verge/cycle_grant", "cycle_request.writer"),
      wrong.Writer(fdds::TypeSupport(new TaskOutcomePubSubType()), "verge/performance_profile", "task_outcome.writer"),
      wrong.Writer(fdds::TypeSupport(new CycleGrantPubSubType()), "verge/task_outcome", "cycle_grant.writer"),
      wrong.Writer(fdds::TypeSupport(new CycleGrantPubSubType()), "verge/stereo_frame", "cycle_grant.writer"),
      wrong.Writer(fdds::TypeSupport(new PerformanceProfilePubSubType()), "verge/cycle_request",
                   "performance_profile.writer")};
  for (auto* w : wrong_writers) ASSERT_NE(w, nullptr);
  const double t_garbage = Now();
  for (int i = 0; i < 20; ++i) {
    auto r = Request(rig.vergence);
    wrong_writers[0]->write(&r);
    auto o = Outcome(rig.vergence, epoch, 1);
    wrong_writers[1]->write(&o);
    auto g = Grant(rig.vergence, epoch, 1, 0, 3);
    wrong_writers[2]->write(&g);
    wrong_writers[3]->write(&g);
    auto p = Profile(rig.vergence, 5);
    wrong_writers[4]->write(&p);
  }

  // (b), (c): the right type names.
  auto raw_owner = std::make_unique<RawParticipant>(rig.domain);
  RawParticipant& raw = *raw_owner;
  auto* grants = raw.Writer(fdds::TypeSupport(new CycleGrantPubSubType()), "verge/cycle_grant", "cycle_grant.writer");
  auto* profiles = raw.Writer(fdds::TypeSupport(new PerformanceProfilePubSubType()), "verge/performance_profile",
                              "performance_profile.writer");
  auto* requests =
      raw.Writer(fdds::TypeSupport(new CycleRequestPubSubType()), "verge/cycle_request", "cycle_request.writer");
  auto* outcomes =
      raw.Writer(fdds::TypeSupport(new TaskOutcomePubSubType()), "verge/task_outcome", "task_outcome.writer");
  auto* frames = raw.Writer(fdds::TypeSupport(new StereoFramePubSubType()), "verge/stereo_frame", "stereo_frame.writer");
  ASSERT_TRUE(grants && profiles && requests && outcomes && frames);
  // Volatile topics: wait until every reader matched (grants: the component,
  // the anytime task, the observer; profiles and outcomes: the scheduler, the
  // observer; requests: the scheduler; frames: the component).
  ASSERT_TRUE(WaitUntil([&] {
    return RawParticipant::Matched(grants) >= 3 && RawParticipant::Matched(outcomes) >= 2 &&
           RawParticipant::Matched(profiles) >= 2 && RawParticipant::Matched(requests) >= 1 &&
           RawParticipant::Matched(frames) >= 1;
  }, 20.0)) << "matched readers: grants " << RawParticipant::Matched(grants) << ", outcomes "
            << RawParticipant::Matched(outcomes) << ", profiles " << RawParticipant::Matched(profiles) << ", requests "
            << RawParticipant::Matched(requests) << ", frames " << RawParticipant::Matched(frames) << "\n"
            << rig.Diagnostics();

  const std::string v = rig.vergence;
  const std::string bad_name(64, '\x01'), long_name(64, 'z');
  // Grants to the component, each with its own defect.
  struct BadGrant {
    CycleGrant g;
    std::string reason;  // what the component's log must say
  };
  std::vector<BadGrant> bad_grants;
  auto add = [&](std::function<void(CycleGrant&)> f, std::string reason) {
    CycleGrant g = Grant(v, epoch, 900000 + bad_grants.size(), 0, 2);
    f(g);
    bad_grants.push_back({g, std::move(reason)});
  };
  add([&](CycleGrant& g) { g.period_s(nan); }, "period_s: NaN");
  add([&](CycleGrant& g) { g.period_s(-1); }, "period_s: -1 outside");
  add([&](CycleGrant& g) { g.start_unix_s(inf); }, "start_unix_s: +inf");
  add([&](CycleGrant& g) { g.start_unix_s(UnixTimeNow() - 3600); }, "s in the past, more than one period");
  add([&](CycleGrant& g) { g.start_unix_s(1e300); }, "start_unix_s: more than a day ahead");
  add([&](CycleGrant& g) { g.cycles(65535); }, "cycles: 65535 exceeds the maximum 1000");
  add([&](CycleGrant& g) { g.cycles(0); }, "cycles: 0 in the first revision");
  add([&](CycleGrant& g) { g.task(bad_name); }, "task: character 0 (byte 0x01)");
  add([&](CycleGrant& g) { g.issued_at_unix_s(nan); }, "issued_at_unix_s: NaN");
  add([&](CycleGrant& g) { g.deadline_unix_s(g.start_unix_s() - 1); }, "deadline_unix_s: before start_unix_s");
  for (const auto& b : bad_grants) ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, b.g));
  // Valid grants the component must ignore or refuse: an unknown task (at the
  // 64-character bound), and one grant of a foreign epoch repeated and revised
  // out of order: this participant is not the scheduler's, so none of them is
  // served (grants.scheduler_participant, docs/COMPONENTS.md).
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, Grant(long_name, epoch, 1, 0, 3)));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, Grant("ghost-" + rig.sfx, epoch, 2, 0, 3)));
  const uint64_t foreign = (1ull << 40) + static_cast<uint64_t>(::getpid());
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, Grant(v, foreign, 1, 0, 2)));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, Grant(v, foreign, 1, 0, 2)));  // repeated
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, Grant(v, foreign, 1, 3, 1)));  // shortened to 1
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, Grant(v, foreign, 1, 2, 2)));  // older than 3
  // A valid grant that starts an hour from now (the validator allows up to a
  // day ahead): it must wait without holding up the real grants.
  auto later = Grant(v, foreign + 1, 1, 0, 2);
  later.start_unix_s(UnixTimeNow() + 3600);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(grants, later));

  // Profiles, requests and outcomes to the scheduler.
  auto nan_profile = Profile("nanp-" + rig.sfx, 4);
  nan_profile.budgets()[1].success_rate(nan);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(profiles, nan_profile));
  auto inf_profile = Profile("infp-" + rig.sfx, 4);
  inf_profile.computed_at_unix_s(inf);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(profiles, inf_profile));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(profiles, Profile("hugep-" + rig.sfx, 64)));  // K = 64 > the scheduler's 16
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(profiles, Profile(bad_name, 4)));
  auto nan_weight = Request("nanw-" + rig.sfx);
  nan_weight.weight(nan);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(requests, nan_weight));
  auto inf_deadline = Request("infd-" + rig.sfx);
  inf_deadline.deadline_unix_s(inf);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(requests, inf_deadline));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(requests, Request("ghost-" + rig.sfx)));  // no profile, ever
  auto nan_utility = Outcome(v, epoch, 1);
  nan_utility.utility(nan);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(outcomes, nan_utility));
  auto bad_failure = Outcome(v, epoch, 1);
  bad_failure.failure(std::string(128, '\x07'));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(outcomes, bad_failure));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(outcomes, Outcome(v, epoch, 987654321)));  // a grant never issued
  // Stereo frames to the component: a wrong size, a NaN exposure.
  {
    auto frame = std::make_unique<StereoFrame>();
    frame->width(640);
    frame->height(480);
    frame->left_exposure_unix_s(UnixTimeNow());
    frame->right_exposure_unix_s(UnixTimeNow());
    ASSERT_TRUE(frames->write(frame.get()));
    frame->width(kFrameWidth);
    frame->left_exposure_unix_s(nan);
    ASSERT_TRUE(frames->write(frame.get()));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the specific ones first (logged: the first 20)

  // A flood: random payloads under the right type names, and random values.
  std::mt19937 rng(9);
  {
    RawParticipant bytes(rig.domain);
    auto* rg = bytes.Writer(fdds::TypeSupport(new RandomBytesType(CycleGrantPubSubType().getName(), 4096, false)),
                            "verge/cycle_grant", "cycle_grant.writer");
    auto* ro = bytes.Writer(fdds::TypeSupport(new RandomBytesType(TaskOutcomePubSubType().getName(), 4096, false)),
                            "verge/task_outcome", "task_outcome.writer");
    auto* rp = bytes.Writer(
        fdds::TypeSupport(new RandomBytesType(PerformanceProfilePubSubType().getName(), 65536, true)),
        "verge/performance_profile", "performance_profile.writer");
    auto* rr = bytes.Writer(fdds::TypeSupport(new RandomBytesType(CycleRequestPubSubType().getName(), 4096, true)),
                            "verge/cycle_request", "cycle_request.writer");
    ASSERT_TRUE(rg && ro && rp && rr);
    ASSERT_TRUE(WaitUntil([&] {
      return RawParticipant::Matched(rg) >= 3 && RawParticipant::Matched(ro) >= 2 && RawParticipant::Matched(rp) >= 2 &&
             RawParticipant::Matched(rr) >= 1;
    }, 20.0)) << rig.Diagnostics();
    int n = 0;
    n += WriteRandomPayloads<CycleGrant>(rg, rng, 200);
    n += WriteRandomPayloads<TaskOutcome>(ro, rng, 200);
    n += WriteRandomPayloads<dds::msg::PerformanceProfile>(rp, rng, 100);
    n += WriteRandomPayloads<CycleRequest>(rr, rng, 100);
    EXPECT_GT(n, 500);
    std::uniform_real_distribution<double> any(-1e6, 1e6);
    for (int i = 0; i < 200; ++i) {
      CycleGrant g = Grant(i % 2 ? v : "x" + std::to_string(i), rng(), rng(), static_cast<uint32_t>(rng()),
                           static_cast<int>(rng() % 2000));
      g.period_s(i % 3 == 0 ? nan : any(rng));
      g.start_unix_s(i % 5 == 0 ? -inf : UnixTimeNow() + any(rng));
      grants->write(&g);
      TaskOutcome o = Outcome(i % 2 ? v : rig.anytime, rng(), rng());
      o.final_p_px(any(rng) * 10);
      o.utility(i % 4 == 0 ? inf : any(rng));
      outcomes->write(&o);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  const double t_after = Now();
  std::cout << "garbage written in " << t_after - t_garbage << " s\n";

  // Nothing crashed.
  ASSERT_TRUE(rig.component->Running()) << rig.Diagnostics();
  ASSERT_TRUE(rig.scheduler->Running()) << rig.Diagnostics();
  ASSERT_TRUE(rig.head->Running()) << rig.Diagnostics();
  ASSERT_TRUE(rig.task->Running()) << rig.Diagnostics();

  // The rejections are logged with their reasons.
  std::vector<std::string> component_says, scheduler_says;
  for (const auto& b : bad_grants) component_says.push_back(b.reason);
  component_says.insert(component_says.end(),
                        {"msg=\"rejected sample\" topic=verge/cycle_grant",
                         "grant " + std::to_string(foreign) + ":1 rev 0 rejected",
                         "grant " + std::to_string(foreign) + ":1 rev 3 rejected",
                         "not the scheduler participant 'scheduler'",
                         "msg=\"rejected sample\" topic=verge/stereo_frame", "width x height: 640 x 480",
                         "left_exposure_unix_s: NaN", "msg=\"undecodable sample\" type=" + std::string(CycleGrantPubSubType().getName())});
  scheduler_says = {"budgets[1].success_rate: NaN",
                    "computed_at_unix_s: +inf",
                    "budgets: 64 exceeds the maximum 16",
                    "task: character 0 (byte 0x01)",
                    "weight: NaN",
                    "deadline_unix_s: +inf",
                    "msg=\"rejected request\" task=ghost-" + rig.sfx + " reason=\"unknown task",
                    "utility: NaN",
                    "failure: byte 0 (0x07) is not printable ASCII",
                    // Outcomes for the component's task from this participant: conflicts (task owners).
                    "msg=conflict kind=outcome task=" + v + " participant=",
                    "msg=\"undecodable sample\" type=" + std::string(TaskOutcomePubSubType().getName())};
  auto all_in = [](ChildProcess& c, const std::vector<std::string>& needles) {
    const std::string log = c.Log();
    for (const auto& n : needles)
      if (log.find(n) == std::string::npos) return false;
    return true;
  };
  WaitUntil([&] { return all_in(*rig.component, component_says) && all_in(*rig.scheduler, scheduler_says); }, 10.0);
  {
    const std::string cl = rig.component->Log(), sl = rig.scheduler->Log();
    for (const auto& n : component_says) EXPECT_NE(cl.find(n), std::string::npos) << "component log lacks: " << n;
    for (const auto& n : scheduler_says) EXPECT_NE(sl.find(n), std::string::npos) << "scheduler log lacks: " << n;
    if (::testing::Test::HasFailure()) std::cout << rig.Diagnostics();
  }

  // The garbage participants leave. Their writers sent samples naming the
  // real tasks (outcomes the scheduler refused): their going away must not
  // make the scheduler take a real task for dead (it did, before the fix in
  // components/scheduler/scheduler_process.cpp: a task is lost with the last
  // of its own writers, and a writer is its own once the core accepted one of
  // its samples).
  for (auto* w : wrong_writers) EXPECT_EQ(RawParticipant::Matched(w), 0) << w->get_topic()->get_name();
  wrong_owner.reset();
  raw_owner.reset();
  const double t_left = Now();
  // Real grants keep being served: both tasks, the same scheduler epoch, for
  // longer than the lease of the participants that left.
  ASSERT_TRUE(WaitUntil([&] { return rig.BothServed(t_after, epoch); }, 20.0)) << rig.Diagnostics();
  std::cout << "both tasks served again " << Now() - t_after << " s after the garbage\n";
  ASSERT_TRUE(WaitUntil([&] { return rig.BothServed(t_left + 2.0, epoch); }, 20.0)) << rig.Diagnostics();
  EXPECT_EQ(rig.scheduler->Log().find("msg=\"liveliness lost\" task=" + v), std::string::npos) << rig.Diagnostics();
  // The foreign-epoch grant, valid but not the scheduler's, was not executed: no outcome.
  int foreign_outcomes = 0;
  for (const auto& o : rig.obs->Outcomes(v))
    if (o.sample.grant_id().epoch() == foreign) ++foreign_outcomes;
  EXPECT_EQ(foreign_outcomes, 0);
  EXPECT_FALSE(rig.obs->OutcomeOf(later.id()).has_value()) << "the grant an hour ahead ran already";

  // Counters at a clean stop.
  rig.scheduler->Signal(SIGTERM);
  rig.component->Signal(SIGTERM);
  const auto s = rig.scheduler->Wait(10.0), c = rig.component->Wait(10.0);
  ASSERT_TRUE(s && c) << rig.Diagnostics();
  EXPECT_TRUE(WIFEXITED(*s) && WEXITSTATUS(*s) == 0) << rig.Diagnostics();
  EXPECT_TRUE(WIFEXITED(*c) && WEXITSTATUS(*c) == 0) << rig.Diagnostics();
  // The grant an hour ahead, not the scheduler's, was never queued: no outcome at the stop either.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_FALSE(rig.obs->OutcomeOf(later.id()).has_value());
  std::smatch m;
  const std::string sl = rig.scheduler->Log(), cl = rig.component->Log();
  ASSERT_TRUE(std::regex_search(
      sl, m, std::regex("rejected_samples=(\\d+) rejected_by_core=(\\d+) grant_reader_waits=\\d+ conflicts=(\\d+)")))
      << sl.substr(sl.size() > 2000 ? sl.size() - 2000 : 0);
  const int rejected_samples = std::stoi(m[1]), rejected_by_core = std::stoi(m[2]), conflicts = std::stoi(m[3]);
  EXPECT_GE(rejected_samples, 10);
  EXPECT_GE(rejected_by_core, 1);  // the ghost's request
  EXPECT_GE(conflicts, 2);         // the raw participant's outcomes for the component's task
  ASSERT_TRUE(std::regex_search(cl, m, std::regex("stopped grants=(\\d+) ignored=(\\d+)"))) << cl;
  const int ignored = std::stoi(m[2]);
  EXPECT_GE(ignored, 2);  // the unknown tasks (plus the anytime task's grants)
  ASSERT_TRUE(std::regex_search(cl, m, std::regex("stopped grants=\\d+ ignored=\\d+ rejected=(\\d+)"))) << cl;
  EXPECT_GE(std::stoi(m[1]), 5);  // the foreign grant's four revisions and the one an hour ahead
  const std::regex rej("msg=\"rejected sample\" topic=verge/cycle_grant rejected=(\\d+)");
  int component_rejected = 0;
  for (auto it = std::sregex_iterator(cl.begin(), cl.end(), rej); it != std::sregex_iterator(); ++it)
    component_rejected = std::max(component_rejected, std::stoi((*it)[1]));
  EXPECT_GE(component_rejected, static_cast<int>(bad_grants.size()));
  std::cout << "scheduler: rejected_samples=" << rejected_samples << " rejected_by_core=" << rejected_by_core
            << "; component: grant samples rejected (logged count) >= " << component_rejected
            << ", grants ignored=" << ignored << "\n";
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 5

// The head process dies (power loss of the head: cameras and drives at once)
// while a move of a vergence grant is under way. The component stays up and
// answers every grant it receives: the victim and every grant while the head
// is gone end without success, naming why; the anytime task keeps being
// served. A restarted sim_head (drives booting afresh, pre-operational) is
// brought back by the component: it boots the vergence drive again and moves
// the head in a later grant.
TEST(FaultsProcesses, SimHeadKilledMidGrantFailsItsGrantsByNameAndARestartedHeadIsServed) {
  Rig rig("head");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.head, SIGKILL, &signalled));
  const double t_kill = signalled.at_s;
  const dds::msg::CycleGrant& victim = signalled.grant;
  rig.head->Kill();  // reap

  // The victim's outcome comes back with the reason. (Its success bit may be
  // set: when the refused set-point was the first thing to fail, the final
  // match used a frame exposed after the last finished move, before the head died.)
  std::optional<Seen<dds::msg::TaskOutcome>> out;
  ASSERT_TRUE(WaitUntil([&] { return (out = rig.obs->OutcomeOf(victim.id())).has_value(); }, 15.0))
      << "no outcome for the grant under way when the head died\n" << rig.Diagnostics();
  EXPECT_FALSE(out->sample.failure().to_string().empty());
  std::cout << "grant " << dds::ToString(victim.id()) << " under way when sim_head died: outcome after "
            << out->t - t_kill << " s, success " << out->sample.success() << ", failure \""
            << out->sample.failure().to_string() << "\"\n";

  // While the head is gone: the anytime task is served, and every vergence
  // grant issued then gets an outcome without success.
  const double t_gone = Now();
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.anytime, t_gone); }, 15.0)) << rig.Diagnostics();
  // The grants issued in the 4 s after the kill: each answered (bounded: a
  // grant runs its ticks and the drive's boot attempt before it answers).
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, t_kill + 4.0 - Now())));
  std::vector<dds::msg::CycleGrant> issued;
  for (const auto& g : rig.obs->Grants(rig.vergence, t_kill + 0.1))
    if (g.sample.revision() == 0 && g.sample.cycles() > 0 && g.t <= t_kill + 4.0) issued.push_back(g.sample);
  auto unanswered = [&] {
    int n = 0;
    for (const auto& g : issued) n += !rig.obs->OutcomeOf(g.id());
    return n;
  };
  EXPECT_FALSE(issued.empty()) << "the scheduler granted nothing to the component while its head was gone";
  WaitUntil([&] { return unanswered() == 0; }, 20.0);
  const int pending = unanswered();
  int answered = 0;
  std::set<std::string> reasons;
  for (const auto& g : issued) {
    if (auto o = rig.obs->OutcomeOf(g.id())) {
      ++answered;
      EXPECT_FALSE(o->sample.success()) << dds::ToString(g.id()) << " succeeded without a head";
      EXPECT_FALSE(o->sample.failure().to_string().empty()) << dds::ToString(g.id()) << " failed without a reason";
      reasons.insert(o->sample.failure().to_string());
    }
  }
  EXPECT_EQ(pending, 0) << "grants without an outcome while the head was gone\n" << rig.Diagnostics();
  std::cout << "head gone " << Now() - t_kill << " s: " << answered << " vergence grants answered, failures:";
  for (const auto& r : reasons) std::cout << " \"" << r << "\"";
  std::cout << "\n";
  EXPECT_TRUE(rig.component->Running() && rig.scheduler->Running() && rig.task->Running());

  // A new head: the component boots the drive again and moves it.
  const double t_restart = Now();
  rig.StartHead();
  ASSERT_TRUE(WaitUntil([&] { return rig.MovedAgain(t_restart); }, 30.0))
      << "the component did not move the restarted head\n" << rig.Diagnostics();
  EXPECT_TRUE(rig.component->Log().find("booted again") != std::string::npos) << rig.component->Log();
  std::cout << "restarted sim_head: first set-point " << rig.FirstSetPoint(t_restart) - t_restart
            << " s after its start\n";
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 6

// The component's process is stopped (SIGSTOP: a stalled host, a debugger)
// for 4 s while a move is under way, then continued. The scheduler takes the
// task for dead within the lease and serves the anytime task; the drives
// quick-stop on the lost controller heartbeat. Continued, the component
// answers the grant it was running, is taken back by the scheduler and moves
// the head again (booting the drive again first).
TEST(FaultsProcesses, ComponentStoppedAndContinuedIsTakenBackAndMovesTheHeadAgain) {
  Rig rig("stop");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.component, SIGSTOP, &signalled));
  const double t_stop = signalled.at_s;
  const dds::msg::CycleGrant& victim = signalled.grant;
  const std::string lost = "msg=\"liveliness lost\" task=" + rig.vergence;
  const auto t_notice = WaitForLog(*rig.scheduler, lost, 5.0);
  EXPECT_TRUE(t_notice.has_value()) << rig.Diagnostics();
  if (t_notice) {
    EXPECT_LT(*t_notice - t_stop, kNoticeBoundS);
    std::cout << "scheduler took the stopped component for dead after " << *t_notice - t_stop << " s\n";
  }
  EXPECT_TRUE(WaitForLog(*rig.head, "controller heartbeat lost", 3.0).has_value()) << rig.head->Log();
  const double t_gone = Now();
  EXPECT_TRUE(WaitUntil([&] { return rig.Served(rig.anytime, t_gone); }, 10.0)) << rig.Diagnostics();
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, t_stop + 4.0 - Now())));

  rig.component->Signal(SIGCONT);
  const double t_cont = Now();
  // Continued: the grant it was running is answered (late; the scheduler
  // keeps it or drops it as stale, but nothing hangs), the task is served
  // again and the head moves.
  EXPECT_TRUE(WaitUntil([&] { return rig.obs->OutcomeOf(victim.id()).has_value(); }, 15.0))
      << "the continued component never answered the grant it was running\n" << rig.Diagnostics();
  if (auto o = rig.obs->OutcomeOf(victim.id()))
    std::cout << "grant under way at the stop answered " << o->t - t_cont << " s after SIGCONT, success "
              << o->sample.success() << ", failure \"" << o->sample.failure().to_string() << "\"\n";
  ASSERT_TRUE(WaitUntil([&] { return rig.MovedAgain(t_cont); }, 30.0))
      << "the continued component did not move the head\n" << rig.Diagnostics();
  // How it came back: it noticed its own stall and wrote its profiles again
  // (the scheduler had forgotten it and would not get them again otherwise).
  EXPECT_TRUE(WaitForLog(*rig.component, "profiles written again", 5.0).has_value()) << rig.component->Log();
  std::cout << "continued component: first set-point " << rig.FirstSetPoint(t_cont) - t_cont << " s after SIGCONT\n";
  EXPECT_TRUE(rig.component->Running() && rig.scheduler->Running() && rig.task->Running() && rig.head->Running());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

}  // namespace
}  // namespace verge::faults
