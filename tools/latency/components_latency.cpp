// Latency of the vergence component across processes (docs/BENCHMARKS.md):
// starts sim_head and vergence_component (real time unless --time-scale),
// sends N grants of k = 1 one after the other from a scheduler-role
// participant, and prints p50/p99 of
//   grant written -> grant received by the component (DDS),
//   grant received -> first motor set-point sent on the CAN bus (frame at hand),
//   grant written -> outcome received, and the same with the motor time excluded,
//   the wait for a fresh frame after the move (and the final match time).
//
//   build/bin/components_latency [--grants N] [--time-scale S] [--learned DIR] [--realtime-priority P]
//
// --realtime-priority runs the component with SCHED_FIFO priority P (its
// `realtime.priority`), as on a field head; sim_head and this driver stay on
// the default scheduler. Grants whose first cycle had to wait for a frame
// (the head had moved, or the frame had not arrived) are counted apart.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

#include "support/components.h"
#include "support/ports.h"
#include "support/test_domain.h"

using namespace verge;
using namespace verge::testing;

namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

void Print(const std::string& what, const std::vector<double>& us) {
  std::printf("%-58s n=%4zu  p50 %9.1f us  p99 %9.1f us  max %9.1f us\n", what.c_str(), us.size(), Quantile(us, 0.5),
              Quantile(us, 0.99), us.empty() ? 0.0 : *std::max_element(us.begin(), us.end()));
}

}  // namespace

int main(int argc, char** argv) {
  int grants = 200;
  double scale = 1.0;
  std::string learned = COMPONENTS_LEARNED_DIR;
  std::string rt_priority = "0";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--grants") grants = std::atoi(argv[i + 1]);
    else if (a == "--time-scale") scale = std::atof(argv[i + 1]);
    else if (a == "--learned") learned = argv[i + 1];
    else if (a == "--realtime-priority") rt_priority = argv[i + 1];
    else {
      std::cerr << "unknown option " << a << " (--grants N, --time-scale S, --learned DIR, --realtime-priority P)\n";
      return 2;
    }
  }
  if (grants < 1 || grants > 100000 || !(scale > 0)) {
    std::cerr << "--grants must be 1..100000 and --time-scale > 0\n";
    return 2;
  }
  ::setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  const int domain = TestDomain();
  const std::vector<uint16_t> ports = FreeUdpPorts(2);  // sim_head's and the component's CAN-over-UDP ports
  const std::string dir = "/tmp/verge_latency_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  if (!EnsureLearnedFiles(learned, dir + "/train.log")) {
    std::cerr << "training failed; see " << dir << "/train.log\n";
    return 1;
  }
  const std::string s = std::to_string(scale);
  const std::string task = "bench_" + std::to_string(::getpid());
  std::vector<double> dds_us, setpoint_us, outcome_us, outcome_nomotor_us, fresh_us, match_us;
  std::vector<double> setpoint_waited_us, first_frame_wait_us;
  {
    const std::string p0 = std::to_string(ports[0]), p1 = std::to_string(ports[1]);
    ChildProcess head({Bin("sim_head"), "--bus", "udp:127.0.0.1:" + p0 + ":" + p1, "--domain", std::to_string(domain),
                       "--time-scale", s},
                      dir + "/sim_head.log");
    ChildProcess comp({Bin("vergence_component"), "--bus", "udp:127.0.0.1:" + p1 + ":" + p0, "--domain",
                       std::to_string(domain), "--time-scale", s, "--task", task, "--qtable",
                       learned + "/qtable.yaml", "--profiles", learned + "/profiles.yaml", "--log-level", "info",
                       "--realtime-priority", rt_priority},
                      dir + "/vergence.log");
    SchedulerPeer peer(domain);
    std::atomic<bool> up{false};
    verge::dds::Reader<verge::dds::msg::PerformanceProfile> profiles(
        peer.participant(), {.on_sample = [&](const verge::dds::msg::PerformanceProfile& p, const verge::dds::SampleMeta&) {
          if (p.task().to_string() == task) up = true;
        }});
    if (!WaitUntil([&] { return up.load() && peer.grants().matched_readers() > 0; }, 120.0)) {
      std::cerr << "the component did not come up; see " << dir << "\n";
      return 1;
    }
    std::map<uint64_t, double> written;
    for (int i = 0; i < grants; ++i) {
      const uint64_t seq = 100 + i;
      // The component's default tick (0.7 s) in wall seconds: the period it accepts.
      auto g = SchedulerPeer::MakeGrant(task, seq, 1, 0.7 / scale);
      written[seq] = UnixTimeNow();
      peer.grants().Write(g);
      if (!WaitUntil([&] { return !peer.OutcomesOf(seq).empty(); }, 30.0)) {
        std::cerr << "no outcome for grant " << seq << "\n";
        return 1;
      }
    }
    // Outcome arrival times: measured as they arrive would need a callback;
    // the outcome's finished_at plus the DDS latency is close; use the
    // reader-side arrival recorded below instead.
    std::map<uint64_t, double> finished;
    for (const auto& o : peer.outcomes()) finished[o.grant_id().seq()] = o.finished_at_unix_s();
    comp.Stop(SIGTERM, 10.0);
    head.Stop(SIGTERM, 10.0);
    std::ifstream log(dir + "/vergence.log");
    const std::regex re(R"(msg="grant timing" id=7:(\d+) k=1 recv_to_setpoint_us=(-?\d+) motor_us=(-?\d+) )"
                        R"(fresh_frame_wait_us=(-?\d+) final_match_us=(\d+) executed=(\d+) recv_unix=([0-9.]+) )"
                        R"(first_frame_wait_us=(\d+))");
    std::string line;
    while (std::getline(log, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, re)) continue;
      const uint64_t seq = std::stoull(m[1]);
      if (!written.count(seq) || !finished.count(seq)) continue;
      const double recv = std::stod(m[7]);
      const double motor = std::stod(m[3]);
      dds_us.push_back((recv - written[seq]) * 1e6);
      if (std::stod(m[8]) > 0) {  // the first cycle waited for a frame: not "at hand"
        setpoint_waited_us.push_back(std::stod(m[2]));
        first_frame_wait_us.push_back(std::stod(m[8]));
      } else {
        setpoint_us.push_back(std::stod(m[2]));
      }
      outcome_us.push_back((finished[seq] - written[seq]) * 1e6);
      outcome_nomotor_us.push_back((finished[seq] - written[seq]) * 1e6 - motor);
      fresh_us.push_back(std::stod(m[4]));
      match_us.push_back(std::stod(m[5]));
    }
  }
  std::printf("k = 1 grants: %d, time scale %g, component realtime priority %s, %zu with an executed cycle "
              "(%zu with the frame at hand)\n",
              grants, scale, rt_priority.c_str(), setpoint_us.size() + setpoint_waited_us.size(), setpoint_us.size());
  Print("grant written -> received by the component (DDS)", dds_us);
  Print("grant received -> first set-point on the bus (frame at hand)", setpoint_us);
  Print("grant received -> first set-point, first frame awaited", setpoint_waited_us);
  Print("  of which: wait for that frame", first_frame_wait_us);
  Print("grant written -> outcome written", outcome_us);
  Print("grant written -> outcome written, motor time excluded", outcome_nomotor_us);
  Print("  of which: wait for a fresh frame after the move", fresh_us);
  Print("  of which: final stereo match", match_us);
  std::filesystem::remove_all(dir);
  return setpoint_us.empty() ? 1 : 0;
}
