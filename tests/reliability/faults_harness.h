// The harness of the fault tests across processes (test_faults_processes.cpp):
// the real sim_head, vergence_component, scheduler and one anytime_task as
// child processes (Rig) on a private DDS domain, every process at time scale
// 5. The test sits on the CAN link as a tap (CanTap): sim_head and the
// component send their CAN-over-UDP packets to the tap, which records and
// forwards them, so the test sees every set-point the component sends and
// every position, statusword, EMCY and heartbeat the drives send, and can
// read a drive's objects by SDO itself. A DDS observer (Observer) records
// every grant, outcome, telemetry sample and profile.
//
// Children get PR_SET_PDEATHSIG and are SIGKILLed at the end whatever happens
// (ChildProcess); each also has a --duration limit where it takes one.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "can/axis_config.h"
#include "can/cia402.h"
#include "can/udp_bus.h"
#include "common/clock.h"
#include "dds/endpoint.h"
#include "dds/grant_tracker.h"
#include "support/child_process.h"
#include "support/components.h"
#include "support/deployment.h"
#include "support/paths.h"
#include "support/ports.h"
#include "support/test_domain.h"
#include "support/wait.h"

namespace verge::faults {

// Alike scheduler_process/test_scheduler_process.cpp and test_full_deployment.cpp on purpose: each file
// names what it uses, and its time scale and horizon are those its header states.
namespace fs = std::filesystem;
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

inline std::string Deploy(const std::string& rel) { return std::string(VERGE_SOURCE_DIR) + "/deploy/" + rel; }

// Seconds since the first call (the test's own clock for every observation).
inline double Now() {
  static const auto t0 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline uint16_t U16(const can::CanFrame& f, int at) {
  return static_cast<uint16_t>(f.data[static_cast<size_t>(at)] | (f.data[static_cast<size_t>(at) + 1] << 8));
}
inline int32_t I32(const can::CanFrame& f, int at) {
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
    dir = testing::FreshTestDir("verge_faults_" + test + "_" + sfx);
    vergence = "vergence-" + sfx;
    anytime = "concave-" + sfx;
    testing::WriteSchedulerConfig(dir / "scheduler.yaml", kHorizon);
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
  bool BothServed(double after, uint64_t epoch = 0) {
    return Served(vergence, after, epoch) && Served(anytime, after, epoch);
  }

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

inline double Span(const std::vector<std::pair<double, double>>& v) {
  if (v.empty()) return 0;
  double lo = v.front().second, hi = lo;
  for (const auto& [t, x] : v) lo = std::min(lo, x), hi = std::max(hi, x);
  return hi - lo;
}

// The time (Now()) at which `needle` first appears in `child`'s log, polled.
inline std::optional<double> WaitForLog(ChildProcess& child, const std::string& needle, double timeout_s) {
  std::optional<double> at;
  WaitUntil([&] {
    if (child.Log().find(needle) == std::string::npos) return false;
    at = Now();
    return true;
  }, timeout_s);
  return at;
}

inline uint64_t EpochOf(const std::vector<Seen<dds::msg::CycleGrant>>& grants) {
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
inline void SignalDuringAMove(Rig& rig, ChildProcess& child, int sig, Signalled* out) {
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

}  // namespace verge::faults
