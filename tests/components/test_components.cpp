// Multi-process tests: sim_head and vergence_component as child
// processes, each test with its own DDS domain and UDP ports for CAN, and a
// test participant in the scheduler's role.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <vector>

#include "support/component_fixture.h"
#include "support/components.h"
#include "support/ports.h"
#include "support/test_domain.h"
#include "learning/qtable_file.h"
#include "profiles/profile_file.h"
#include "vergence/policy.h"

namespace verge::testing {
namespace {

namespace fs = std::filesystem;

class Components : public ComponentFixture {
 protected:
  void SetUp() override {
    SetUpProcesses("verge_components");
    learned_ = served_ = COMPONENTS_LEARNED_DIR;
    ASSERT_TRUE(EnsureLearnedFiles(learned_.string(), (dir_ / "train.log").string())) << "training did not finish";
  }
  void TearDown() override {
    component_.reset();
    head_.reset();
    if (HasFailure()) {
      for (const char* log : {"sim_head.log", "vergence.log"}) {
        std::ifstream in(dir_ / log);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.size() > 6000) text = text.substr(text.size() - 6000);
        std::cerr << "---- " << log << " ----\n" << text << "\n";
      }
    }
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Starts both processes at `time_scale` and waits for the component's
  // profiles. Unless `comp_args` give a --config, the component serves
  // grants of `grant_period_s` wall seconds (ComponentConfig).
  void Start(double time_scale, std::vector<std::string> head_args = {}, std::vector<std::string> comp_args = {},
             double grant_period_s = 0.7) {
    if (std::find(comp_args.begin(), comp_args.end(), "--config") == comp_args.end()) {
      comp_args.push_back("--config");
      comp_args.push_back(ComponentConfig((dir_ / "component.yaml").string(), Axes(), grant_period_s, time_scale));
    }
    const std::string scale = std::to_string(time_scale);
    std::vector<std::string> h = {Bin("sim_head"), "--bus", sim_bus_, "--domain", std::to_string(domain_),
                                  "--time-scale", scale, "--log-level", "info"};
    h.insert(h.end(), head_args.begin(), head_args.end());
    head_ = std::make_unique<ChildProcess>(h, (dir_ / "sim_head.log").string(), child_env_);
    std::vector<std::string> c = {Bin("vergence_component"), "--bus", comp_bus_, "--domain", std::to_string(domain_),
                                  "--task", task_, "--time-scale", scale, "--qtable",
                                  (served_ / "qtable.yaml").string(), "--profiles",
                                  (served_ / "profiles.yaml").string(), "--log-level", "debug"};
    c.insert(c.end(), comp_args.begin(), comp_args.end());
    component_ = std::make_unique<ChildProcess>(c, (dir_ / "vergence.log").string(), child_env_);
  }

  std::vector<std::string> child_env_;  // added to the children's environment by Start()

  std::unique_ptr<dds::Reader<dds::msg::PerformanceProfile>> ProfileReader(
      dds::Participant& p, std::map<std::string, dds::msg::PerformanceProfile>* seen, std::mutex* mutex) {
    return std::make_unique<dds::Reader<dds::msg::PerformanceProfile>>(
        p, dds::Reader<dds::msg::PerformanceProfile>::Options{
               .on_sample = [=, this](const dds::msg::PerformanceProfile& prof, const dds::SampleMeta&) {
                 if (prof.task().to_string() != task_) return;
                 std::lock_guard lock(*mutex);
                 (*seen)[prof.policy().to_string() + "|" + prof.condition().to_string()] = prof;
               }});
  }

  // Waits until the component serves (its profiles arrived at `peer`).
  void WaitForService(SchedulerPeer& peer) {
    std::mutex mutex;
    std::map<std::string, dds::msg::PerformanceProfile> seen;
    auto reader = ProfileReader(peer.participant(), &seen, &mutex);
    const bool up = WaitUntil([&] {
      std::lock_guard lock(mutex);
      return !seen.empty() && peer.grants().matched_readers() >= 1;
    }, 150.0);
    ASSERT_TRUE(up) << "the component never published its profiles / matched the grant writer";
    ASSERT_TRUE(head_->Running()) << "sim_head exited";
    ASSERT_TRUE(component_->Running()) << "vergence_component exited";
  }

  // A component configuration with online learning on, checkpointing to
  // `checkpoint`; `settings` adds online_learning keys (indented lines).
  // Grants of 0.7 wall seconds at time scale 10.
  std::string OnlineConfig(const fs::path& checkpoint, const std::string& settings) {
    return ComponentConfig((dir_ / "online_config.yaml").string(), Axes(), 0.7, 10.0,
                           "online_learning:\n  enabled: true\n  checkpoint: " + checkpoint.string() + "\n" + settings);
  }
  static std::string Axes() { return std::string(VERGE_SOURCE_DIR) + "/deploy/axes"; }

  std::vector<dds::msg::TaskOutcome> AwaitOutcome(SchedulerPeer& peer, uint64_t seq, double timeout_s = 60.0) {
    WaitUntil([&] { return !peer.OutcomesOf(seq).empty(); }, timeout_s);
    return peer.OutcomesOf(seq);
  }

  // In place of a fixed wait before a "nothing more came" check: one more
  // grant, `seq` (k = 1, of `period_s`), and its outcome. The component runs
  // its grants one after another and its outcome writer is reliable: an
  // outcome it wrote before that one (a duplicate, an answer to a grant it
  // must ignore) has arrived by then, and the grants before it had at least
  // the marker's tick for their last telemetry.
  void AwaitALaterGrantsOutcome(SchedulerPeer& peer, uint64_t seq, double period_s = 0.7) {
    peer.grants().Write(SchedulerPeer::MakeGrant(task_, seq, 1, period_s));
    AwaitOutcome(peer, seq, 30.0);
  }

  fs::path learned_;
  fs::path served_;  // the folder whose qtable.yaml and profiles.yaml Start() serves (default learned_)
  std::unique_ptr<ChildProcess> head_, component_;
};

TEST_F(Components, LateJoiningReaderReceivesEveryProfile) {
  Start(4.0);
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  const auto expected = LoadProfiles((learned_ / "profiles.yaml").string());
  ASSERT_EQ(expected.size(), 3u);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // A participant that joins after the publication.
  dds::Participant late(dds::ParticipantOptions{.domain_id = domain_, .name = "late-joiner"});
  std::mutex mutex;
  std::map<std::string, dds::msg::PerformanceProfile> seen;
  auto reader = ProfileReader(late, &seen, &mutex);
  EXPECT_TRUE(WaitUntil([&] {
    std::lock_guard lock(mutex);
    return seen.size() >= expected.size();
  }, 10.0));
  std::lock_guard lock(mutex);
  ASSERT_EQ(seen.size(), expected.size());
  int serving = 0;
  for (const auto& p : expected) {
    auto it = seen.find(p.policy + "|" + p.condition);
    ASSERT_NE(it, seen.end()) << "profile " << p.policy << " missing";
    ASSERT_EQ(it->second.budgets().size(), p.budgets.size());
    for (size_t k = 0; k < p.budgets.size(); ++k) {
      EXPECT_EQ(it->second.budgets()[k].k(), k + 1);
      EXPECT_DOUBLE_EQ(it->second.budgets()[k].success_rate(), p.budgets[k].success_rate);
      EXPECT_EQ(it->second.budgets()[k].trials(), p.budgets[k].trials);
    }
    serving += it->second.serving() ? 1 : 0;
  }
  EXPECT_EQ(serving, 1);
  EXPECT_TRUE(seen.at("specialised|").serving());
}

TEST_F(Components, GrantOfKCyclesGivesOneOutcomeAndTelemetryPerCycle) {
  Start(4.0);
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  for (int k : {1, 3}) {
    const uint64_t seq = static_cast<uint64_t>(k);
    ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, seq, k)));
    const auto outs = AwaitOutcome(peer, seq);
    ASSERT_EQ(outs.size(), 1u) << "k=" << k;
    const auto& o = outs.front();
    EXPECT_EQ(o.cycles_executed() + o.cycles_dropped(), k) << "failure: " << o.failure().to_string();
    EXPECT_EQ(o.cycles_returned(), 0);
    EXPECT_GE(o.cycles_executed(), 1);
    EXPECT_EQ(o.failure().to_string(), "");
    EXPECT_EQ(o.task().to_string(), task_);
    ASSERT_TRUE(WaitUntil([&] { return peer.TelemetryOf(seq).size() >= static_cast<size_t>(k); }, 5.0));
    std::set<int> cycles;
    for (const auto& t : peer.TelemetryOf(seq)) cycles.insert(t.cycle_index());
    EXPECT_EQ(cycles.size(), static_cast<size_t>(k));
    EXPECT_EQ(*cycles.rbegin(), k - 1);
  }
  // More than K = 5: the length-K policy, the rest returned.
  ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, 8, 8)));
  const auto outs = AwaitOutcome(peer, 8);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].cycles_executed() + outs[0].cycles_dropped(), 5);
  EXPECT_EQ(outs[0].cycles_returned(), 3);
  // A grant whose deadline passes while it waits behind another (3 cycles of
  // 0.7 s) runs no cycle: the final match, however good (the head has just
  // converged), is not its success.
  ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, 10, 3)));
  auto late = SchedulerPeer::MakeGrant(task_, 9, 3);
  late.deadline_unix_s(late.start_unix_s() + 0.5);
  ASSERT_TRUE(peer.grants().Write(late));
  ASSERT_EQ(AwaitOutcome(peer, 10).size(), 1u);
  const auto none = AwaitOutcome(peer, 9);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].cycles_executed(), 0);
  EXPECT_EQ(none[0].cycles_returned(), 3);
  EXPECT_FALSE(none[0].success());
  EXPECT_EQ(none[0].utility(), 0.0);
  AwaitALaterGrantsOutcome(peer, 11);
  EXPECT_EQ(peer.OutcomesOf(1).size(), 1u);
  EXPECT_EQ(peer.OutcomesOf(3).size(), 1u);
  EXPECT_EQ(peer.OutcomesOf(8).size(), 1u);
  EXPECT_EQ(peer.TelemetryOf(8).size(), 5u);
}

// A Q-table of the gain action set on the calibrated map Theta_m, served:
// every executed cycle commands exactly what the file's greedy policy says for
// its observation, sign(p) * g * Theta_m(|p|) with the file's gains and the
// table stored in the file (no calibration file is given to the component).
// The Q values are those of a short training on the geometric map, re-saved
// with Theta_m: what is tested is that the served actions are the file's.
TEST_F(Components, ServesAGainTableWithTheFilesActions) {
  served_ = dir_ / "gain";
  ChildProcess train({Bin("vergence_component"), "--train-only", "--train-trials", "300", "--eval-trials", "20",
                      "--train-actions", "gain", "--train-out", served_.string(), "--task", "vergence"},
                     (dir_ / "train_gain.log").string());
  ASSERT_TRUE(WaitUntil([&] { return !train.Running(); }, 300.0));
  const std::string qpath = (served_ / "qtable.yaml").string();
  {
    const LearnerState geometric = LoadLearnerState(qpath);
    ASSERT_EQ(geometric.table.config().actions.map, ActionSet::Map::kGeometric);
    LearningConfig c = geometric.table.config();
    c.actions = WithActionMap(c.actions, "theta_m", {{0, 0}, {0.8, 0.25}, {4.9, 1.0}, {24.0, 4.5}}, "test");
    LearnerState theta{QTable(c)};
    theta.table.raw_q() = geometric.table.raw_q();
    theta.table.raw_visits_sa() = geometric.table.raw_visits_sa();
    theta.table.raw_visits_s() = geometric.table.raw_visits_s();
    theta.trials_done = geometric.trials_done;
    theta.seed = geometric.seed;
    theta.explorer_rng = geometric.explorer_rng;
    theta.scenario = geometric.scenario;
    theta.matcher = geometric.matcher;
    SaveLearnerState(qpath, theta);
  }
  const LearnerState gain = LoadLearnerState(qpath);
  const ActionSet& actions = gain.table.config().actions;
  ASSERT_EQ(actions.kind, ActionSet::Kind::kMapGains);
  ASSERT_EQ(actions.map, ActionSet::Map::kThetaM);
  Start(4.0);
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  const int k = 4;
  ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, 1, k)));
  ASSERT_EQ(AwaitOutcome(peer, 1).size(), 1u);
  ASSERT_TRUE(WaitUntil([&] { return peer.TelemetryOf(1).size() >= static_cast<size_t>(k); }, 5.0));
  int checked = 0;
  for (const auto& t : peer.TelemetryOf(1)) {
    if (t.dropped() || !t.match_valid()) continue;
    const bool reliable = std::abs(t.p_col() - t.p2_col()) == 1;
    const QState s = gain.table.MakeState(t.p_px(), reliable, k - 1 - t.cycle_index(), 0);
    const double want = AdjustmentDirection(t.p_px()) * actions.Magnitude(gain.table.GreedyAction(s), t.p_px());
    EXPECT_NEAR(t.action_deg(), want, 1e-9) << "cycle " << t.cycle_index() << " p " << t.p_px();
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

TEST_F(Components, ShortenedGrantStopsEarly) {
  Start(4.0, {}, {}, /*grant_period_s=*/2.0);
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  // Ticks every 2 clock seconds (0.5 s at time scale 4): the revision arrives
  // long before the third tick.
  auto grant = SchedulerPeer::MakeGrant(task_, 21, 5, 2.0);
  ASSERT_TRUE(peer.grants().Write(grant));
  ASSERT_TRUE(WaitUntil([&] { return !peer.TelemetryOf(21).empty(); }, 30.0));
  grant.revision(1);
  grant.cycles(2);
  grant.issued_at_unix_s(UnixTimeNow());
  ASSERT_TRUE(peer.grants().Write(grant));
  const auto outs = AwaitOutcome(peer, 21);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].cycles_executed() + outs[0].cycles_dropped(), 2);
  EXPECT_EQ(outs[0].cycles_returned(), 0);
  EXPECT_EQ(outs[0].revision(), 1u);

  // A revocation (0 cycles) after the first cycle.
  auto revoked = SchedulerPeer::MakeGrant(task_, 22, 5, 2.0);
  ASSERT_TRUE(peer.grants().Write(revoked));
  ASSERT_TRUE(WaitUntil([&] { return !peer.TelemetryOf(22).empty(); }, 30.0));
  revoked.revision(1);
  revoked.cycles(0);
  ASSERT_TRUE(peer.grants().Write(revoked));
  const auto r = AwaitOutcome(peer, 22);
  ASSERT_EQ(r.size(), 1u);
  // The executor reports a cycle when its move is seen finished at the next
  // tick, so the revocation lands during tick 1 at the latest: stopped at 2.
  const int used = r[0].cycles_executed() + r[0].cycles_dropped();
  EXPECT_GE(used, 1);
  EXPECT_LE(used, 2);
  EXPECT_EQ(r[0].revision(), 1u);
  AwaitALaterGrantsOutcome(peer, 23, 2.0);
  EXPECT_EQ(peer.TelemetryOf(22).size(), static_cast<size_t>(used));
  EXPECT_EQ(peer.OutcomesOf(21).size(), 1u);
  EXPECT_EQ(peer.OutcomesOf(22).size(), 1u);
}

TEST_F(Components, GrantsForAnotherTaskAndRepeatsAreIgnored) {
  Start(4.0);
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant("someone_else", 31, 2)));
  auto mine = SchedulerPeer::MakeGrant(task_, 32, 2);
  ASSERT_TRUE(peer.grants().Write(mine));
  ASSERT_TRUE(peer.grants().Write(mine));  // the same revision again: idempotent
  const auto outs = AwaitOutcome(peer, 32);
  ASSERT_EQ(outs.size(), 1u);
  AwaitALaterGrantsOutcome(peer, 33);  // behind a second run of the repeat, were there one
  EXPECT_EQ(peer.OutcomesOf(32).size(), 1u);
  EXPECT_TRUE(peer.OutcomesOf(31).empty());
  EXPECT_TRUE(peer.TelemetryOf(31).empty());
  EXPECT_EQ(peer.TelemetryOf(32).size(), 2u);
}

TEST_F(Components, ThousandGrantsNoneLostOrDuplicated) {
  // k = 1 grants at time scale 10, at most 4 outstanding.
  Start(10.0, {"--frame-rate", "15"});
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  constexpr int kGrants = 1000;
  constexpr int kWindow = 4;
  int sent = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (sent < kGrants) {
    const size_t done = peer.outcomes().size();
    if (sent - static_cast<int>(done) < kWindow) {
      ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, 1000 + sent, 1, 0.7)));
      ++sent;
      continue;
    }
    ASSERT_TRUE(WaitUntil([&] { return peer.outcomes().size() > done; }, 30.0))
        << "no outcome for 30 s after " << done << " outcomes";
  }
  ASSERT_TRUE(WaitUntil([&] { return peer.outcomes().size() >= static_cast<size_t>(kGrants); }, 30.0));
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  constexpr uint64_t kMarker = 5000;  // not one of the counted grants
  AwaitALaterGrantsOutcome(peer, kMarker);
  auto outs = peer.outcomes();
  std::erase_if(outs, [](const dds::msg::TaskOutcome& o) { return o.grant_id().seq() == kMarker; });
  std::map<uint64_t, int> per_grant;
  int used_one = 0;
  for (const auto& o : outs) {
    ++per_grant[o.grant_id().seq()];
    used_one += (o.cycles_executed() + o.cycles_dropped() == 1) ? 1 : 0;
  }
  EXPECT_EQ(outs.size(), static_cast<size_t>(kGrants));
  EXPECT_EQ(per_grant.size(), static_cast<size_t>(kGrants));
  for (const auto& [seq, n] : per_grant) {
    EXPECT_EQ(n, 1) << "grant " << seq;
    EXPECT_GE(seq, 1000u);
    EXPECT_LT(seq, 1000u + kGrants);
  }
  EXPECT_EQ(used_one, kGrants);
  std::cerr << "1000 grants in " << wall_s << " s wall, telemetry samples " << peer.telemetry_count() << "\n";
}

// Online learning: the component keeps learning from the grants it
// executes (fixed minimum alpha), checkpoints the Q-table atomically,
// re-evaluates the serving profile from the recent outcomes and republishes
// it at a bounded rate; a grant of more than K cycles is spent, not returned.
TEST_F(Components, OnlineLearningLearnsCheckpointsAndRepublishes) {
  const LearnerState before = LoadLearnerState((learned_ / "qtable.yaml").string());
  const int K = before.table.config().max_cycles;
  const fs::path checkpoint = dir_ / "online.yaml";
  constexpr double kRepublishMin = 2.0;  // wall seconds
  Start(10.0, {},
        {"--config", OnlineConfig(checkpoint, "  min_alpha: 0.05\n  checkpoint_every: 5\n  window: 200\n"
                                              "  min_trials: 3\n  republish_min_interval_s: " +
                                                  std::to_string(kRepublishMin) + "\n")});
  SchedulerPeer peer(domain_);
  // Every publication of the serving overall profile, with its arrival time.
  struct Publication {
    double arrived_unix_s;
    dds::msg::PerformanceProfile profile;
  };
  std::mutex mutex;
  std::vector<Publication> serving;
  dds::Reader<dds::msg::PerformanceProfile> reader(
      peer.participant(), {.on_sample = [&](const dds::msg::PerformanceProfile& p, const dds::SampleMeta&) {
        if (p.task().to_string() != task_ || !p.serving() || !p.condition().to_string().empty()) return;
        std::lock_guard lock(mutex);
        serving.push_back({UnixTimeNow(), p});
      }});
  WaitForService(peer);
  ASSERT_TRUE(WaitUntil([&] { std::lock_guard l(mutex); return !serving.empty(); }, 10.0));
  const uint32_t k2_trials_loaded = [&] {
    std::lock_guard l(mutex);
    return serving.front().profile.budgets()[1].trials();
  }();

  constexpr int kGrants = 12;  // of 2 cycles
  // Q updates the learning rule must have made: one per executed cycle but
  // the last, whose update waits for the trial's reward, and that one when the
  // final match was valid (a success implies it; a trial whose final frame
  // timed out has no reward and no terminal update).
  int executed_grants = 0, min_updates = 0;
  for (int i = 0; i < kGrants; ++i) {
    const uint64_t seq = 500 + i;
    ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, seq, 2)));
    const auto outs = AwaitOutcome(peer, seq);
    ASSERT_EQ(outs.size(), 1u) << "grant " << seq;
    EXPECT_EQ(outs[0].cycles_executed() + outs[0].cycles_dropped(), 2) << outs[0].failure().to_string();
    executed_grants += outs[0].cycles_executed() > 0 ? 1 : 0;
    if (outs[0].cycles_executed() > 0) min_updates += outs[0].cycles_executed() - 1 + (outs[0].success() ? 1 : 0);
  }
  // More than K with online learning on: the extra cycles are spent exploring, none returned.
  const uint64_t big = 600;
  ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, big, K + 3)));
  const auto big_out = AwaitOutcome(peer, big, 90.0);
  ASSERT_EQ(big_out.size(), 1u);
  EXPECT_EQ(big_out[0].cycles_executed() + big_out[0].cycles_dropped(), K + 3) << big_out[0].failure().to_string();
  EXPECT_EQ(big_out[0].cycles_returned(), 0);
  executed_grants += big_out[0].cycles_executed() > 0 ? 1 : 0;
  ASSERT_GE(executed_grants, kGrants - 1) << "most grants must execute a cycle";

  // A checkpoint during the run (every 5 learned grants), loadable.
  ASSERT_TRUE(WaitUntil([&] { return fs::exists(checkpoint); }, 10.0)) << "no online checkpoint written";
  // The re-evaluated serving profile: the 2-cycle budget now rests on the
  // online trials (kGrants of them in the window), published at a bounded rate.
  ASSERT_TRUE(WaitUntil(
      [&] {
        std::lock_guard l(mutex);
        return serving.back().profile.budgets()[1].trials() == static_cast<uint32_t>(kGrants);
      },
      3 * kRepublishMin + 5))
      << "the serving profile was not republished from the online outcomes (k=2 trials loaded: " << k2_trials_loaded
      << ")";
  {
    std::lock_guard l(mutex);
    ASSERT_GE(serving.size(), 2u);
    for (size_t i = 2; i < serving.size(); ++i) {  // [0] is the start-up publication, [1] may follow at once
      EXPECT_GE(serving[i].arrived_unix_s - serving[i - 1].arrived_unix_s, kRepublishMin - 0.3)
          << "republications " << i - 1 << " and " << i << " closer than republish_min_interval_s";
    }
    EXPECT_GT(serving.back().profile.computed_at_unix_s(), serving.front().profile.computed_at_unix_s());
    // Budgets without enough online trials keep their evaluated figures.
    EXPECT_EQ(serving.back().profile.budgets()[K - 1].trials(), serving.front().profile.budgets()[K - 1].trials());
  }

  // SIGTERM: the final state is saved; it holds every learned grant.
  const int status = component_->Stop(SIGTERM, 10.0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  const LearnerState after = LoadLearnerState(checkpoint.string());
  EXPECT_EQ(after.trials_done, before.trials_done + executed_grants);
  uint64_t visits_before = 0, visits_after = 0;
  for (uint32_t v : before.table.raw_visits_sa()) visits_before += v;
  for (uint32_t v : after.table.raw_visits_sa()) visits_after += v;
  EXPECT_GE(visits_after, visits_before + static_cast<uint64_t>(min_updates));
  EXPECT_GT(min_updates, 0);
  EXPECT_NE(after.table.raw_q(), before.table.raw_q()) << "the Q values did not change";
  EXPECT_DOUBLE_EQ(after.table.config().min_alpha, 0.05);
  // The file the component was started with is untouched.
  const LearnerState original = LoadLearnerState((learned_ / "qtable.yaml").string());
  EXPECT_EQ(original.trials_done, before.trials_done);
}

// Persistence while learning online: the component is SIGKILLed
// right after checkpoints while grants run; every read of the checkpoint
// loads and never goes back; a restart resumes from the last checkpoint.
TEST_F(Components, OnlineLearningSigkillResumesFromTheLastCheckpoint) {
  const LearnerState before = LoadLearnerState((learned_ / "qtable.yaml").string());
  const fs::path checkpoint = dir_ / "online.yaml";
  const std::vector<std::string> args = {
      "--config", OnlineConfig(checkpoint, "  checkpoint_every: 1\n  republish_min_interval_s: 600\n")};
  Start(10.0, {}, args);
  std::mt19937 rng(static_cast<unsigned>(::getpid()));
  uint64_t seq = 900;
  int64_t last_seen = before.trials_done;
  // Reads the checkpoint: it must load whenever it exists, and never go back.
  auto read_checkpoint = [&]() -> int64_t {
    if (!fs::exists(checkpoint)) return last_seen;
    const LearnerState s = LoadLearnerState(checkpoint.string());  // throws on a torn file: the test fails
    EXPECT_GE(s.trials_done, last_seen) << "the checkpoint went back";
    last_seen = std::max(last_seen, s.trials_done);
    return s.trials_done;
  };
  for (int round = 0; round < 3; ++round) {
    SchedulerPeer peer(domain_);
    WaitForService(peer);
    const int64_t at_start = last_seen;
    // Grants of 1 cycle, two outstanding, until 3 more checkpoints; then a
    // kill 0-40 ms after the next one changes (a write may be under way).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    int64_t seen = at_start;
    size_t sent = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (sent < peer.outcomes().size() + 2) {
        ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, seq++, 1)));
        ++sent;
      }
      const int64_t now_seen = read_checkpoint();
      if (now_seen >= at_start + 4 && now_seen > seen) break;
      seen = now_seen;
      std::this_thread::sleep_for(std::chrono::milliseconds(3));
    }
    ASSERT_GE(last_seen, at_start + 4) << "no checkpoints while learning online (round " << round << ")";
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 40)(rng)));
    component_->Stop(SIGKILL, 5.0);
    const int64_t kept = read_checkpoint();
    // Restart: it must resume from that checkpoint, not from the Q-table file.
    std::vector<std::string> c = {Bin("vergence_component"), "--bus", comp_bus_, "--domain", std::to_string(domain_),
                                  "--task", task_, "--time-scale", "10", "--qtable",
                                  (learned_ / "qtable.yaml").string(), "--profiles",
                                  (learned_ / "profiles.yaml").string(), "--log-level", "info"};
    c.insert(c.end(), args.begin(), args.end());
    const std::string log = (dir_ / ("vergence_restart" + std::to_string(round) + ".log")).string();
    component_ = std::make_unique<ChildProcess>(c, log);
    ASSERT_TRUE(WaitUntil(
        [&] {
          std::ifstream in(log);
          const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
          return text.find("online learning resumes from " + checkpoint.string() + " at trial " +
                           std::to_string(kept)) != std::string::npos;
        },
        30.0))
        << "the restarted component did not resume from the checkpoint at trial " << kept;
  }
  EXPECT_GE(last_seen, before.trials_done + 12);
  // The Q-table file the component was started with is untouched.
  EXPECT_EQ(LoadLearnerState((learned_ / "qtable.yaml").string()).trials_done, before.trials_done);
}

// The environment that gives a child a thread started before main() with an
// empty signal mask (tests/support/early_thread_preload.c), as OpenBLAS's
// library constructor does on a machine where it is the BLAS.
std::vector<std::string> EarlyThreadEnvironment() {
  std::string asan = std::getenv("ASAN_OPTIONS") ? std::getenv("ASAN_OPTIONS") : "";
  // An instrumented child: the preloaded library comes before the ASan runtime.
  asan += std::string(asan.empty() ? "" : ":") + "verify_asan_link_order=0";
  // Kept: what the run preloads already (tools/sanitize.sh under TSan).
  const char* preload = std::getenv("LD_PRELOAD");
  const std::string before = preload && *preload ? std::string(preload) + ":" : "";
  return {"LD_PRELOAD=" + before + EARLY_THREAD_PRELOAD, "ASAN_OPTIONS=" + asan};
}

std::string ReadProcFile(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The "SigBlk:" mask of the child's preloaded thread, "" when there is none.
std::string EarlyThreadSigBlk(pid_t pid) {
  std::error_code ec;
  for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    if (ReadProcFile(task.path() / "comm") != "verge_early\n") continue;
    const std::string status = ReadProcFile(task.path() / "status");
    const size_t at = status.find("SigBlk:");
    if (at == std::string::npos) return "";
    const size_t end = status.find('\n', at);
    std::string mask = status.substr(at + 7, end - at - 7);
    mask.erase(0, mask.find_first_not_of(" \t"));
    return mask;
  }
  return "";
}

// True once the child catches SIGTERM (its main() installed the handler).
bool CatchesSigterm(pid_t pid) {
  const std::string status = ReadProcFile("/proc/" + std::to_string(pid) + "/status");
  const size_t at = status.find("SigCgt:");
  if (at == std::string::npos) return false;
  const unsigned long long caught = std::stoull(status.substr(at + 7, 24), nullptr, 16);
  return (caught >> (SIGTERM - 1)) & 1ULL;
}

void ExpectCleanExit(ChildProcess& child, const std::string& name) {
  const int status = child.Stop(SIGTERM, 10.0);
  EXPECT_FALSE(child.needed_sigkill()) << name;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << name << ": wait status " << status
      << (WIFSIGNALED(status) ? " (killed by signal " + std::to_string(WTERMSIG(status)) + ")" : "");
}

// Every process with a thread that takes signals, started before main():
// SIGTERM, whichever thread the kernel gives it to, ends in the clean
// shutdown with exit 0 (the scheduler and an anytime task as well as the
// head and the component, serving when the signal comes).
TEST_F(Components, SigtermEndsEveryProcessCleanlyWhicheverThreadTakesIt) {
  child_env_ = EarlyThreadEnvironment();
  Start(4.0);
  const std::string domain = std::to_string(domain_);
  ChildProcess scheduler({Bin("scheduler"), "--domain", domain, "--time-scale", "4", "--log-level", "info"},
                         (dir_ / "scheduler.log").string(), child_env_);
  ChildProcess task({Bin("anytime_task"), "--domain", domain, "--task", "other_" + std::to_string(::getpid()),
                     "--time-scale", "4", "--log-level", "info"},
                    (dir_ / "anytime.log").string(), child_env_);
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the real scheduler grants meanwhile
  for (auto [child, name] : {std::pair{component_.get(), "vergence_component"}, {head_.get(), "sim_head"},
                             {&scheduler, "scheduler"}, {&task, "anytime_task"}}) {
    ASSERT_TRUE(child->Running()) << name << " is not running";
    // The premise: a thread of the process takes signals.
    EXPECT_EQ(EarlyThreadSigBlk(child->pid()), "0000000000000000") << name;
  }
  ExpectCleanExit(*component_, "vergence_component");
  ExpectCleanExit(*head_, "sim_head");
  ExpectCleanExit(scheduler, "scheduler");
  ExpectCleanExit(task, "anytime_task");
}

// SIGTERM during start-up (as soon as main() catches it: DDS discovery, the
// drives booting) also ends in the clean shutdown.
TEST_F(Components, SigtermDuringStartUpEndsCleanly) {
  child_env_ = EarlyThreadEnvironment();
  Start(4.0);
  const std::string domain = std::to_string(domain_);
  ChildProcess scheduler({Bin("scheduler"), "--domain", domain, "--log-level", "info"},
                         (dir_ / "scheduler.log").string(), child_env_);
  ChildProcess task({Bin("anytime_task"), "--domain", domain, "--task", "other_" + std::to_string(::getpid())},
                    (dir_ / "anytime.log").string(), child_env_);
  // (A plain pair, not a structured binding: clang 14, the sanitizer tree's
  // compiler, cannot capture a binding in a lambda.)
  for (const auto& entry : {std::pair{component_.get(), "vergence_component"}, {head_.get(), "sim_head"},
                            {&scheduler, "scheduler"}, {&task, "anytime_task"}}) {
    ChildProcess* child = entry.first;
    ASSERT_TRUE(WaitUntil([&] { return !child->Running() || CatchesSigterm(child->pid()); }, 10.0)) << entry.second;
    ExpectCleanExit(*child, entry.second);
  }
}

TEST_F(Components, SigtermShutsBothDownCleanly) {
  Start(4.0);
  SchedulerPeer peer(domain_);
  WaitForService(peer);
  const int comp = component_->Stop(SIGTERM, 10.0);
  const int head = head_->Stop(SIGTERM, 10.0);
  EXPECT_FALSE(component_->needed_sigkill());
  EXPECT_FALSE(head_->needed_sigkill());
  EXPECT_TRUE(WIFEXITED(comp) && WEXITSTATUS(comp) == 0) << "status " << comp;
  EXPECT_TRUE(WIFEXITED(head) && WEXITSTATUS(head) == 0) << "status " << head;
}

}  // namespace
}  // namespace verge::testing

namespace verge::testing {
namespace {

// Bad flags and configuration end a process with status 2 and a message naming the input.
TEST(ComponentInput, BadFlagsAndConfigurationAreNamed) {
  const auto dir = std::filesystem::temp_directory_path() / ("verge_badinput_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  struct Case {
    std::vector<std::string> argv;
    std::string expect;
    std::vector<std::string> env = {};
  };
  std::ofstream(dir / "bad.yaml") << "time_scale: 1\nframe_rate_hz: 30\nbogus_key: 1\n";
  std::ofstream(dir / "bad_rt.yaml") << "realtime: {priority: 10, lock_memroy: true}\n";
  std::ofstream(dir / "bad_axes.yaml") << "axes: pan.yaml\nscene: natural.yaml\n";
  std::ofstream(dir / "bad_dynamics.yaml") << "vergence_dynamics: fast\n";
  std::ofstream(dir / "bad_sched.yaml") << "grant_reader_report_s: -1\n";
  std::ofstream(dir / "bad_settle.yaml") << "grant_reader_settle_s: 11\n";
  std::ofstream(dir / "bad_matcher.yaml") << "matcher: sparse\n";
  std::ofstream(dir / "bad_qos.yaml") << "qos_profile: nosuch\n";
  const std::string axes = std::string(VERGE_SOURCE_DIR) + "/deploy/axes";
  const std::string served = "axes: [" + axes + "/pan.yaml, " + axes + "/tilt.yaml, " + axes +
                             "/vergence.yaml]\nqtable: q.yaml\nprofiles: p.yaml\n";
  std::ofstream(dir / "bad_pending.yaml") << served << "grants: {max_pending: 0}\n";
  std::ofstream(dir / "bad_tolerance.yaml") << served << "grants: {period_tolerance: 2}\n";
  std::ofstream(dir / "bad_ahead.yaml") << served << "grants: {max_start_ahead_s: -1}\n";
  std::ofstream(dir / "bad_duration.yaml") << served << "grants: {max_duration_s: 0}\n";
  std::ofstream(dir / "bad_source.yaml") << served << "grants: {scheduler_participant: \"\"}\n";
  std::ofstream(dir / "bad_grants_key.yaml") << served << "grants: {max_pendnig: 3}\n";
  std::ofstream(dir / "bad_grace.yaml") << "outcome_grace_s: -1\n";
  const std::vector<Case> cases = {
      {{Bin("sim_head"), "--time-scale", "0"}, "time_scale"},
      {{Bin("sim_head"), "--config", (dir / "bad.yaml").string()}, "bogus_key"},
      {{Bin("sim_head"), "--bus", "udp:10.0.0.1:1:2"}, "10.0.0.1"},
      {{Bin("vergence_component"), "--qtable", (dir / "missing.yaml").string(), "--profiles",
        (dir / "missing2.yaml").string()},
       "missing.yaml"},
      {{Bin("vergence_component"), "--camera", "webcam"}, "camera.source"},
      {{Bin("vergence_component"), "--realtime-priority", "120"}, "realtime.priority"},
      {{Bin("vergence_component"), "--train-only", "--train-actions", "finer"}, "train.actions"},
      {{Bin("vergence_component"), "--config", (dir / "bad_rt.yaml").string()}, "realtime"},
      // Every process main (RunMain) and the shared head keys.
      {{Bin("sim_head"), "--config", (dir / "bad_axes.yaml").string()}, "'axes' must be a list of files"},
      {{Bin("sim_head"), "--config", (dir / "bad_dynamics.yaml").string()},
       "vergence_dynamics must be 'simulator' or 'file'"},
      // The component moves each drive with its axis file's profile: the emulator's key is refused.
      {{Bin("vergence_component"), "--config", (dir / "bad_dynamics.yaml").string()},
       "vergence_dynamics is a key of sim_head"},
      {{Bin("scheduler"), "--config", (dir / "bad_sched.yaml").string()}, "grant_reader_report_s"},
      {{Bin("scheduler"), "--no-such-flag"}, "--no-such-flag"},
      {{Bin("scheduler"), "--config", (dir / "bad_settle.yaml").string()}, "grant_reader_settle_s"},
      {{Bin("verge_reliability_study"), "--pairs", "0"}, "--pairs"},
      {{Bin("vergence_component"), "--config", (dir / "bad_matcher.yaml").string()}, "matcher: must be fixed or dense"},
      {{Bin("verge_reliability_study"), "--matcher", "sparse"}, "--matcher"},
      {{Bin("anytime_task"), "--time-scale", "-1"}, "--time-scale"},
      // The QoS profile, by flag, environment or file, must exist in the QoS folder.
      {{Bin("sim_head"), "--qos-profile", "nosuch"}, "--qos-profile: QoS profile 'nosuch'"},
      {{Bin("vergence_component"), "--qos-profile", "nosuch"}, "--qos-profile: QoS profile 'nosuch'"},
      {{Bin("scheduler"), "--qos-profile", "no/such"}, "is not a profile name"},
      {{Bin("anytime_task")}, "VERGE_QOS_PROFILE: QoS profile 'nosuch'", {"VERGE_QOS_PROFILE=nosuch"}},
      {{Bin("scheduler"), "--config", (dir / "bad_qos.yaml").string()}, "bad_qos.yaml: qos_profile"},
      {{Bin("verge"), "top", "--once", "--qos-profile", "nosuch"}, "--qos-profile"},
      {{Bin("verge"), "record", "--out", (dir / "rec").string(), "--domain", "300"}, "--domain"},
      {{Bin("verge_launch"), "--check", "--qos-profile", "nosuch", std::string(VERGE_SOURCE_DIR) + "/deploy/launch/demo.yaml"},
       "nosuch.xml"},
      // The grant limits (docs/COMPONENTS.md, "Whose grants are served") and the outcome grace.
      {{Bin("vergence_component"), "--config", (dir / "bad_pending.yaml").string()}, "grants.max_pending"},
      {{Bin("vergence_component"), "--config", (dir / "bad_tolerance.yaml").string()}, "grants.period_tolerance"},
      {{Bin("vergence_component"), "--config", (dir / "bad_ahead.yaml").string()}, "grants.max_start_ahead_s"},
      {{Bin("vergence_component"), "--config", (dir / "bad_duration.yaml").string()}, "grants.max_duration_s"},
      {{Bin("vergence_component"), "--config", (dir / "bad_source.yaml").string()}, "grants.scheduler_participant"},
      {{Bin("vergence_component"), "--config", (dir / "bad_grants_key.yaml").string()}, "max_pendnig"},
      {{Bin("scheduler"), "--config", (dir / "bad_grace.yaml").string()}, "outcome_grace_s"},
  };
  for (const auto& c : cases) {
    const std::string log = (dir / "out.log").string();
    ChildProcess child(c.argv, log, c.env);
    ASSERT_TRUE(WaitUntil([&] { return !child.Running(); }, 30.0)) << c.argv[1];
    const int status = child.Stop(SIGTERM, 1.0);
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << c.argv[1] << " " << c.argv.back() << ": " << text;
    EXPECT_NE(text.find(c.expect), std::string::npos) << text;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace verge::testing
