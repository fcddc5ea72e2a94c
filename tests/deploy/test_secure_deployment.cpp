// DDS Security with the real processes: sim_head, vergence_component, the
// scheduler and two anytime tasks, each on its own identity's secure profile
// (deploy/security/make_certs.sh, a QoS folder without loopback.xml), serve
// grants end to end; `verge record` (recorder identity) and `verge top`
// (monitor identity) read the deployment; then intruders write forged grants
// and forged profiles for the vergence task: a participant without security,
// one with a certificate from its own CA, one with a valid certificate that
// may not write them (monitor), and task_b's identity writing in the vergence
// task's partition. None of it changes anything: the component executes only
// the scheduler's grants, the scheduler never plans with a forged profile,
// and the deployment keeps serving.
//
// Private DDS domain (TestDomain) and CAN-over-UDP ports from the kernel
// (FreeUdpPorts); certificates in the build folder; time scale 5 (a frame of 10 slots x 0.7 s = 1.4 s wall).
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <set>

#include "launch_test_util.h"
#include "support/paths.h"
#include "support/ports.h"
#include "support/test_domain.h"

namespace verge::deploy_testing {
namespace {

namespace fs = std::filesystem;
using verge::testing::Bin;

std::string Config(const std::string& name) { return std::string(VERGE_SOURCE_DIR) + "/deploy/config/" + name; }
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// deploy_peer's forged profiles claim success 0.999 at every budget: the
// frame log's curve, and r(K) as `verge record` writes it.
constexpr const char* kForgedCurve = "0.999000/0.999000/0.999000";
constexpr const char* kForgedRAtK = "0.9990";
const std::set<std::string> kTasks{"vergence", "task_a", "task_b"};

// "frame frame=N ... outcomes=A/B" lines with every grant of the frame answered and all three tasks planned.
int FullyServedFrames(const std::string& scheduler_log) {
  int n = 0;
  for (const auto& line : LinesWith(scheduler_log, "msg=frame frame=")) {
    const std::string o = Field(line, "outcomes");
    const auto slash = o.find('/');
    if (slash == std::string::npos) continue;
    if (std::stoi(o.substr(0, slash)) >= 3 && o.substr(0, slash) == o.substr(slash + 1)) ++n;
  }
  return n;
}

// The cells of every data row of a CSV file (no quoted commas in these files).
std::vector<std::vector<std::string>> CsvRows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadText(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

class SecureDeployment : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::system("command -v openssl > /dev/null 2>&1") != 0) {
      if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") FAIL() << "openssl missing under CI";
      GTEST_SKIP() << "openssl is not installed (tools/setup.sh installs it)";
    }
    ASSERT_TRUE(fs::exists(learned_ + "/qtable.yaml") && fs::exists(learned_ + "/profiles.yaml"))
        << learned_ << ": no Q-table/profiles; the ctest fixture components_learn trains them";
    const auto made = RunProcess({"/bin/sh", std::string(VERGE_SOURCE_DIR) + "/deploy/security/make_certs.sh",
                                  "--rogue", "--site", "testsite", certs_root_}, logs_.path(), 60);
    ASSERT_EQ(made.exit_status, 0) << made.out << made.err;
    ASSERT_FALSE(fs::exists(qos() + "/loopback.xml"));
    // task_b's identity with its writers in the vergence task's partition.
    std::string text = ReadText(qos() + "/secure_task_b.xml");
    text = std::regex_replace(text, std::regex("profile_name=\"secure_task_b\""),
                              "profile_name=\"secure_task_b_as_vergence\"");
    text = std::regex_replace(text, std::regex("<names><name>task_b</name></names>"),
                              "<names><name>vergence</name></names>");
    std::ofstream(qos() + "/secure_task_b_as_vergence.xml") << text;
    std::ofstream(logs_.path() + "/scheduler.yaml") << "scheduler: {horizon_slots: 10, period_s: 0.7, policy: exact, "
                                                       "max_k: 16}\nfirst_frame_s: 1.0\nrequest_grace_s: 1.0\n";
  }
  void TearDown() override {
    for (auto& [name, p] : procs_) p->Kill();
    std::error_code ec;
    fs::remove_all(certs_root_, ec);
  }

  std::string qos() const { return certs_root_ + "/testsite/qos"; }
  std::vector<std::string> Env(const std::string& profile, const std::string& qos_dir = "") const {
    std::vector<std::string> env{"SKIP_DEFAULT_XML_FILE=1", "VERGE_LOG=info", "VERGE_DDS_DOMAIN=" + domain_,
                                 "VERGE_QOS_DIR=" + (qos_dir.empty() ? qos() : qos_dir)};
    if (!profile.empty()) {
      env.push_back("VERGE_QOS_PROFILE=" + profile);
      env.push_back("VERGE_PROCESS=" + profile);
    }
    return env;
  }
  ChildProcess& Start(const std::string& name, std::vector<std::string> argv, const std::string& profile,
                      const std::string& qos_dir = "") {
    auto p = std::make_unique<ChildProcess>(argv, Log(name), Env(profile, qos_dir));
    return *(procs_[name] = std::move(p));
  }
  std::string Log(const std::string& name) const { return logs_.path() + "/" + name + ".log"; }
  std::string Out(const std::string& name) const { return procs_.at(name)->Log(); }

  // The five processes and the recorder, each with its identity's profile
  // (--qos-profile for the processes, VERGE_QOS_PROFILE for the rest).
  void StartDeployment() {
    const std::string scale = "5", p0 = std::to_string(ports_[0]), p1 = std::to_string(ports_[1]);
    Start("record", {Bin("verge"), "record", "--out", logs_.path() + "/record", "--duration", "60"},
          "secure_recorder");
    Start("sim_head", {Bin("sim_head"), "--bus", "udp:127.0.0.1:" + p0 + ":" + p1, "--time-scale", scale,
                       "--log-level", "info", "--qos-profile", "secure_sim_head"}, "");
    Start("vergence", {Bin("vergence_component"), "--bus", "udp:127.0.0.1:" + p1 + ":" + p0, "--task", "vergence",
                       "--time-scale", scale, "--qtable", learned_ + "/qtable.yaml", "--profiles",
                       learned_ + "/profiles.yaml", "--log-level", "info", "--qos-profile", "secure_vergence"}, "");
    Start("scheduler", {Bin("scheduler"), "--config", logs_.path() + "/scheduler.yaml", "--time-scale", scale,
                        "--frames", "200", "--csv", logs_.path() + "/frames.csv", "--duration", "70",
                        "--log-level", "debug", "--qos-profile", "secure_scheduler"}, "");
    for (const auto& [task, config] : {std::pair{"task_a", "anytime_concave.yaml"}, {"task_b", "anytime_table.yaml"}}) {
      Start(task, {Bin("anytime_task"), "--config", Config(config), "--task", task, "--time-scale", scale,
                   "--duration", "70", "--qos-profile", std::string("secure_") + task}, "");
    }
  }

  // Forged grants for vergence (epoch 42) and forged vergence profiles, every 0.1 s for 6 s.
  void StartIntruders() {
    const std::vector<std::string> forge{DEPLOY_PEER, "--role", "intruder", "--task", "vergence",
                                         "--forge-profile-task", "vergence", "--duration", "6"};
    Start("i_monitor", forge, "secure_monitor");
    Start("i_rogue", forge, "secure_rogue");
    Start("i_plain", forge, "loopback", std::string(VERGE_SOURCE_DIR) + "/deploy/qos");
    Start("i_partition", {DEPLOY_PEER, "--role", "task", "--task", "vergence", "--duration", "6"},
          "secure_task_b_as_vergence");
  }

  // How each intruder was kept out.
  void CheckIntruders() {
    const std::string monitor = Out("i_monitor"), partition = Out("i_partition");
    EXPECT_FALSE(LinesWith(monitor, "event=writer_refused topic=cycle_grant").empty()) << monitor;
    EXPECT_FALSE(LinesWith(monitor, "event=writer_refused topic=performance_profile").empty()) << monitor;
    // Access control refuses task_b's identity a writer in the vergence task's partition.
    EXPECT_NE(partition.find("vergence partition not found in rule"), std::string::npos) << partition;
    EXPECT_TRUE(LinesWith(partition, "event=profile_sent").empty()) << partition;
    for (const std::string name : {"i_rogue", "i_plain"}) {
      const std::string out = Out(name);
      const auto attempts = LinesWith(out, "event=intrusion");
      EXPECT_GE(attempts.size(), 20u) << out;
      for (const auto& line : attempts) {
        EXPECT_EQ(Field(line, "grant_readers"), "0") << "an untrusted writer matched a reader: " << line;
        EXPECT_EQ(Field(line, "profile_readers"), "0") << line;
      }
    }
  }

  // Every grant the component started or saw is the scheduler's (its epoch),
  // and so is every grant and telemetry sample the recorder received.
  void CheckOnlyTheSchedulersGrantsRan() {
    const auto start = LinesWith(Out("scheduler"), "msg=start ");
    ASSERT_EQ(start.size(), 1u) << Out("scheduler");
    const std::string epoch = Field(start[0], "epoch");
    ASSERT_FALSE(epoch.empty());
    const std::string vergence = Out("vergence");
    const std::regex grant_re("grant(?: timing\" id=| )(\\d+):(\\d+)");
    int timed = 0;
    for (auto it = std::sregex_iterator(vergence.begin(), vergence.end(), grant_re); it != std::sregex_iterator(); ++it) {
      EXPECT_EQ((*it)[1].str(), epoch) << "a grant not of the scheduler reached the component: " << it->str();
      timed += it->str().find("timing") != std::string::npos;
    }
    EXPECT_GE(timed, 2) << vergence;
    const auto stopped = LinesWith(vergence, "msg=stopped grants=");
    ASSERT_EQ(stopped.size(), 1u) << vergence;
    const int started = std::stoi(Field(stopped[0], "grants"));
    EXPECT_GE(std::stoi(Field(stopped[0], "outcomes")), started - 1) << stopped[0];
    // What the scheduler issued, from its own log (each new grant at debug
    // level). Not from the recorder: grants are volatile and the recorder's
    // secure handshake with the scheduler may finish after the first grant.
    std::set<std::string> issued_vergence;
    for (const auto& line : LinesWith(Out("scheduler"), "msg=grant task=vergence ")) {
      if (Field(line, "revision") == "0") issued_vergence.insert(Field(line, "id"));
    }
    const auto grants = CsvRows(logs_.path() + "/record/grants.csv");
    for (const auto& g : grants) {
      ASSERT_GE(g.size(), 5u);
      EXPECT_EQ(g[1], epoch) << "recorded a grant not of the scheduler: task " << g[4];
    }
    EXPECT_GE(started, 2);
    EXPECT_LE(static_cast<size_t>(started), issued_vergence.size()) << "the component started more grants than "
                                                                       "the scheduler issued to it";
    const auto telemetry = CsvRows(logs_.path() + "/record/telemetry.csv");
    EXPECT_FALSE(telemetry.empty());
    for (const auto& t : telemetry) {
      ASSERT_GE(t.size(), 3u);
      EXPECT_EQ(t[1], "vergence");
      EXPECT_EQ(t[2], epoch) << "telemetry of a grant not of the scheduler";
    }
    std::cout << "vergence started " << started << " grants (scheduler issued " << issued_vergence.size()
              << " distinct), recorder: " << grants.size() << " grants, " << telemetry.size() << " telemetry\n";
    for (const std::string task : {"task_a", "task_b"}) {
      const auto stop = LinesWith(Out(task), "msg=stop task=" + task);
      ASSERT_EQ(stop.size(), 1u) << Out(task);
      EXPECT_GE(std::stoi(Field(stop[0], "grants")), 2) << stop[0];
      // The last grant may be cut short by the stop (the scheduler stops first).
      EXPECT_GE(std::stoi(Field(stop[0], "outcomes")), std::stoi(Field(stop[0], "grants")) - 1) << stop[0];
    }
  }

  // The scheduler planned only the three tasks and never with a forged
  // vergence profile; no sample was rejected (nothing forged arrived).
  void CheckNoForgedProfilePlanned() {
    const std::string log = Out("scheduler");
    for (const auto& line : LinesWith(log, "msg=plan frame=")) {
      std::stringstream s(Field(line, "grants"));
      for (std::string g; std::getline(s, g, ',');) EXPECT_TRUE(kTasks.count(g.substr(0, g.find(':')))) << line;
    }
    const auto stop = LinesWith(log, "msg=stop frames=");
    ASSERT_EQ(stop.size(), 1u) << log;
    EXPECT_EQ(Field(stop[0], "rejected_samples"), "0") << stop[0];
    const auto frames = CsvRows(logs_.path() + "/frames.csv");
    EXPECT_GE(frames.size(), 5u);
    int vergence_entries = 0;
    for (const auto& f : frames) {
      std::stringstream s(f.back());
      for (std::string entry; std::getline(s, entry, ';');) {
        if (entry.rfind("vergence:", 0) != 0) continue;
        ++vergence_entries;
        EXPECT_EQ(entry.find(kForgedCurve), std::string::npos) << "planned with a forged profile: " << entry;
      }
    }
    EXPECT_GE(vergence_entries, 3);
    // Every vergence profile the scheduler received (its clock check counts
    // them all, before validation) is one the recorder received too, and
    // none the recorder received is forged.
    int recorded = 0;
    for (const auto& r : CsvRows(logs_.path() + "/record/profiles.csv")) {
      ASSERT_GE(r.size(), 7u);
      if (r[1] != "vergence") continue;
      ++recorded;
      EXPECT_NE(r[6], kForgedRAtK) << "recorded a forged profile: policy " << r[2];
    }
    const auto stream = LinesWith(log, "clock stream=vergence:verge/performance_profile");
    ASSERT_EQ(stream.size(), 1u) << log;
    const int received = std::stoi(Field(stream[0], "samples"));
    EXPECT_GE(received, 1);
    EXPECT_LE(received, recorded) << "the scheduler received vergence profiles the recorder did not";
    std::cout << "vergence profiles: scheduler received " << received << ", recorder " << recorded << "\n";
  }

  std::string Diagnostics() const {
    std::string s;
    for (const auto& [name, p] : procs_) {
      std::string log = p->Log();
      if (log.size() > 3000) log = "..." + log.substr(log.size() - 3000);
      s += "---- " + name + " ----\n" + log + "\n";
    }
    return s;
  }

  ScratchDir logs_{"secure_deployment"};
  const std::string learned_ = COMPONENTS_LEARNED_DIR;
  const std::string certs_root_ = std::string(VERGE_BINARY_DIR) + "/secure-deployment-certs-" + std::to_string(::getpid());
  const std::string domain_ = std::to_string(verge::testing::TestDomain());
  const std::vector<uint16_t> ports_ = verge::testing::FreeUdpPorts(2);  // sim_head's, the component's
  std::map<std::string, std::unique_ptr<ChildProcess>> procs_;
};

TEST_F(SecureDeployment, RealProcessesServeGrantsAndKeepIntrudersOut) {
  const auto t0 = Clock::now();
  StartDeployment();
  // (a) Served end to end: frames in which all three tasks had grants and every outcome came back.
  ASSERT_TRUE(WaitUntil([&] { return FullyServedFrames(Out("scheduler")) >= 2; }, 40.0)) << Diagnostics();
  std::cout << "served on the secure profiles after " << Since(t0) << " s\n";

  // `verge top` on the monitor identity sees the deployment.
  const auto top = RunProcess({Bin("verge"), "top", "--once", "--window", "3", "--qos-profile", "secure_monitor"},
                              logs_.path(), 20, {}, Env("secure_monitor"));
  EXPECT_EQ(top.exit_status, 0) << top.out << top.err;
  for (const std::string name : {"scheduler", "sim_head", "vergence-vergence", "task_a", "task_b"})
    EXPECT_NE(top.out.find(name), std::string::npos) << name << " missing in verge top:\n" << top.out << top.err;

  // (b, c) Intruders.
  const int served_before = FullyServedFrames(Out("scheduler"));
  StartIntruders();
  for (const std::string name : {"i_monitor", "i_rogue", "i_plain"})
    EXPECT_EQ(ExitCode(procs_[name]->Wait(20)), 0) << name << ": " << Out(name);
  EXPECT_NE(ExitCode(procs_["i_partition"]->Wait(20)), 0) << Out("i_partition");
  const int served_after_intrusion = FullyServedFrames(Out("scheduler"));
  // The deployment keeps serving: more fully served frames after the intrusion.
  EXPECT_GT(served_after_intrusion, served_before) << Diagnostics();
  ASSERT_TRUE(WaitUntil([&] { return FullyServedFrames(Out("scheduler")) >= served_after_intrusion + 2; }, 15.0))
      << Diagnostics();

  for (const std::string name : {"scheduler", "task_a", "task_b", "vergence", "sim_head", "record"}) {
    procs_[name]->Signal(SIGTERM);
    EXPECT_EQ(ExitCode(procs_[name]->Wait(10)), 0) << name << ": " << Out(name);
  }
  std::cout << "whole run " << Since(t0) << " s\n";
  CheckIntruders();
  CheckOnlyTheSchedulersGrantsRan();
  CheckNoForgedProfilePlanned();
  if (HasFailure()) std::cout << Diagnostics();
}

}  // namespace
}  // namespace verge::deploy_testing
