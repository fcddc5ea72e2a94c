// Experiments: the shipped files load and run; conditional profiles gain;
// bad files name the file and key; a profiles file can stand in for a task.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "common/atomic_file.h"
#include "common/error.h"
#include "profiles/profile_file.h"
#include "scheduler/experiment.h"

namespace verge::sched {
namespace {

std::string Example(const std::string& name) { return std::string(VERGE_SOURCE_DIR) + "/deploy/experiments/" + name; }

const PolicyResult& Row(const ExperimentResult& r, const std::string& policy, const std::string& profiles = "default") {
  for (const auto& s : r.summaries)
    if (s.policy == policy && s.profiles == profiles) return s;
  throw std::runtime_error("no row " + policy);
}

TEST(Experiment, ShippedExamplesRun) {
  for (const char* file : {"shapes.yaml", "vergence.yaml", "conditional.yaml"}) {
    ExperimentSpec spec = ExperimentSpec::Load(Example(file));
    spec.frames = 40;
    spec.seeds = {1, 2};
    const ExperimentResult r = RunExperiment(spec);
    ASSERT_EQ(r.summaries.size(), spec.policies.size() * (spec.compare_conditional ? 2 : 1)) << file;
    for (const auto& s : r.summaries) {
      EXPECT_EQ(s.frames, 80) << file << " " << s.policy;
      EXPECT_GT(s.realised_mean, 0) << file;
      EXPECT_LE(s.realised_ci_low, s.realised_mean);
    }
    // The exact policy predicts the most; the deadline policy misses no deadline.
    const std::string base = spec.compare_conditional ? "overall" : "default";
    for (const auto& s : r.summaries)
      if (s.profiles == base) {
        EXPECT_LE(s.predicted_mean, Row(r, "exact", base).predicted_mean + 1e-9) << file << " " << s.policy;
      }
    for (const auto& s : r.summaries)
      if (s.policy == "deadline") {
        EXPECT_EQ(s.deadline_misses, 0) << file;
      }
    EXPECT_FALSE(FormatExperimentTable(spec, r).empty());
  }
}

TEST(Experiment, ShapesExampleShowsShorteningAndEveryPolicyMeetsTheDeadline) {
  ExperimentSpec spec = ExperimentSpec::Load(Example("shapes.yaml"));
  spec.seeds = {1};
  const ExperimentResult r = RunExperiment(spec);
  EXPECT_GT(Row(r, "exact").shortened, 0);          // the late arrival cuts running grants
  // The step task's grant fits its deadline in every policy's allocation, and
  // the shared ordering step runs it first.
  for (const auto& policy : spec.policies) EXPECT_EQ(Row(r, policy).deadline_misses, 0) << policy;
  EXPECT_EQ(Row(r, "requirement_first").requirements_met, Row(r, "requirement_first").requirements);
  EXPECT_GE(Row(r, "exact").realised_mean, Row(r, "equal_share").realised_mean);
  EXPECT_EQ(Row(r, "exact").calibration_flags, 0);  // synthetic outcomes follow their profiles
}

// Ordering a fixed allocation costs no utility: every policy runs its grants
// so that it misses no deadline the deadline policy meets, unless its own
// allocation makes that impossible (a grant longer than its deadline, which
// no order can meet: greedy and requirement_first give the tracker 8 cycles
// for a deadline at slot 6); and the exact policy then reaches the deadline
// policy's utility, frame by frame.
TEST(Experiment, VergencePoliciesMissNoDeadlineTheDeadlinePolicyMeets) {
  ExperimentSpec spec = ExperimentSpec::Load(Example("vergence.yaml"));
  spec.frames = 50;
  spec.seeds = {1, 2};
  spec.policies = {"deadline", "exact", "greedy", "equal_share", "requirement_first"};
  const ExperimentResult r = RunExperiment(spec);
  std::map<std::pair<uint64_t, uint64_t>, const FrameRecord*> deadline;
  for (const FrameSample& f : r.frames)
    if (f.policy == "deadline") deadline[{f.seed, f.record.frame}] = &f.record;
  ASSERT_EQ(deadline.size(), 100u);
  for (const FrameSample& f : r.frames) {
    const FrameRecord& d = *deadline.at({f.seed, f.record.frame});
    int unavoidable = 0;  // grants that end after their deadline even when run first
    for (const TaskPlan& tp : f.record.tasks)
      if (tp.deadline_slot >= 0 && tp.cycles > tp.deadline_slot) ++unavoidable;
    EXPECT_LE(f.record.deadline_misses, d.deadline_misses + unavoidable)
        << f.policy << " seed " << f.seed << " frame " << f.record.frame;
    if (f.policy == "exact" || f.policy == "equal_share") {
      EXPECT_EQ(unavoidable, 0) << f.policy;
    }
    if (f.policy == "exact") {
      EXPECT_NEAR(f.record.predicted_utility, d.predicted_utility, 1e-9) << "frame " << f.record.frame;
      EXPECT_NEAR(f.record.realised_utility, d.realised_utility, 1e-9) << "frame " << f.record.frame;
    }
  }
  EXPECT_EQ(Row(r, "deadline").deadline_misses, 0);
  EXPECT_EQ(Row(r, "exact").deadline_misses, 0);
  EXPECT_EQ(Row(r, "equal_share").deadline_misses, 0);
  EXPECT_GT(Row(r, "deadline").grants, 0);
}

TEST(Experiment, ConditionalProfilesGainOverOverallProfiles) {
  ExperimentSpec spec = ExperimentSpec::Load(Example("conditional.yaml"));
  spec.policies = {"exact"};
  const ExperimentResult r = RunExperiment(spec);
  const PolicyResult& c = Row(r, "exact", "conditional");
  ASSERT_TRUE(c.gain_mean.has_value());
  EXPECT_GT(*c.gain_ci_low, 0.0) << "gain " << *c.gain_mean;
  EXPECT_GT(c.realised_mean, Row(r, "exact", "overall").realised_mean);
}

TEST(Experiment, BadFileNamesFileAndKey) {
  const std::string dir = ::testing::TempDir() + "/sched_exp";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/bad.yaml";
  WriteFileAtomic(path, "frames: 10\ntasks:\n  - name: a\n    wieght: 2\n    profile: {shape: concave}\n");
  try {
    ExperimentSpec::Load(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": tasks[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wieght"), std::string::npos) << e.what();
  }
  WriteFileAtomic(path, "policies: [exact, best]\ntasks:\n  - {name: a, profile: {shape: concave}}\n");
  EXPECT_THROW(ExperimentSpec::Load(path), InputError);
}

TEST(Experiment, TaskProfileFromAProfilesFile) {
  const std::string dir = ::testing::TempDir() + "/sched_exp_file";
  std::filesystem::create_directories(dir);
  // Alike reliability/test_persistence.cpp's profile on purpose: the success rates this case reads back.
  PerformanceProfile p;
  p.task = "vergence";
  p.policy = "specialised";
  p.serving = true;
  for (int k = 1; k <= 5; ++k) {
    BudgetStats b;
    b.k = k;
    b.success_rate = b.success_ci_low = b.success_ci_high = 0.5 + 0.08 * k;
    b.accuracy_hist_min_bin = -2;
    b.accuracy_hist = {1, 3, 10, 3, 1};
    p.budgets.push_back(b);
  }
  SaveProfiles(dir + "/profiles.yaml", {p});
  WriteFileAtomic(dir + "/exp.yaml",
                  "frames: 20\nscheduler: {horizon_slots: 8}\ntasks:\n"
                  "  - {name: vergence, profile: {shape: file, file: profiles.yaml, task: vergence}}\n"
                  "  - {name: other, profile: {shape: concave, max_k: 6}}\n");
  const ExperimentSpec spec = ExperimentSpec::Load(dir + "/exp.yaml");
  EXPECT_NEAR(spec.tasks[0].task.overall_profile().success_rate(3), 0.74, 1e-9);
  EXPECT_EQ(spec.tasks[0].task.overall_profile().policy, "specialised");
  const ExperimentResult r = RunExperiment(spec);
  EXPECT_EQ(r.summaries.size(), 1u);
}

}  // namespace
}  // namespace verge::sched
