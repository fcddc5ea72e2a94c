// The scheduler process's frame log: rows read back as they were written,
// names with separators survive, malformed rows are errors naming the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "scheduler/frame_log.h"

namespace verge::sched {
namespace {

TEST(FrameLog, RoundTripsFramesWithConditionsHoldingSeparators) {
  // Alike dds/test_convert.cpp's field-by-field profile on purpose: the record's columns set one by one.
  FrameRecord f;
  f.frame = 7;
  f.start_s = 50.5;
  f.policy = "exact";
  f.plans = 2;
  f.decision_us = {12.5, 3.0};
  f.predicted_utility = 1.25;
  f.realised_utility = 1.5;
  f.grants = 2;
  f.outcomes = 1;
  f.requirements = 1;
  f.requirements_met = 1;
  f.shortened = 1;
  TaskPlan a;
  a.task = "vergence";
  a.cycles = 6;
  a.condition = "pbin=2,nb=1";
  a.realised = 1.5;
  a.weight = 2.0;
  a.utility = {0.0, 0.5, 0.75};
  TaskPlan b;
  b.task = "task:b";
  b.cycles = 4;
  f.tasks = {a, b};
  const auto path = std::filesystem::temp_directory_path() / ("frame_log_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << FrameLogHeader() << FrameLogRow(f);
  }
  const auto back = ReadFrameLog(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), 1u);
  const FrameRecord& g = back[0];
  EXPECT_EQ(g.frame, 7u);
  EXPECT_DOUBLE_EQ(g.start_s, 50.5);
  EXPECT_EQ(g.policy, "exact");
  EXPECT_EQ(g.plans, 2);
  EXPECT_EQ(g.decision_us, (std::vector<double>{12.5, 3.0}));
  EXPECT_DOUBLE_EQ(g.predicted_utility, 1.25);
  EXPECT_DOUBLE_EQ(g.realised_utility, 1.5);
  EXPECT_EQ(g.grants, 2);
  EXPECT_EQ(g.outcomes, 1);
  EXPECT_EQ(g.requirements_met, 1);
  EXPECT_EQ(g.shortened, 1);
  ASSERT_EQ(g.tasks.size(), 2u);
  EXPECT_EQ(g.tasks[0].task, "vergence");
  EXPECT_EQ(g.tasks[0].cycles, 6);
  EXPECT_EQ(g.tasks[0].condition, "pbin=2,nb=1");
  ASSERT_TRUE(g.tasks[0].realised);
  EXPECT_DOUBLE_EQ(*g.tasks[0].realised, 1.5);
  EXPECT_DOUBLE_EQ(g.tasks[0].weight, 2.0);  // the curve it was planned with: why it got 6 cycles
  EXPECT_EQ(g.tasks[0].utility, (std::vector<double>{0.0, 0.5, 0.75}));
  EXPECT_EQ(g.tasks[1].task, "task:b");
  EXPECT_FALSE(g.tasks[1].realised);
  EXPECT_TRUE(g.tasks[1].utility.empty());
}

TEST(FrameLog, MalformedRowNamesFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() / ("frame_log_bad_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << FrameLogHeader() << "1,2,exact\n";
  }
  try {
    ReadFrameLog(path.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(ReadFrameLog("/nonexistent/frames.csv"), InputError);
}

}  // namespace
}  // namespace verge::sched
