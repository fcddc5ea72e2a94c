// `verge top` against stand-in publishers (deploy_peer): the table names the
// participants, the task, its profile, and counts grants and outcomes.
#include <gtest/gtest.h>

#include <regex>

#include "launch_test_util.h"
#include "support/test_domain.h"

namespace verge::deploy_testing {
namespace {

TEST(Top, ShowsParticipantsTasksProfilesGrantsAndOutcomes) {
  ScratchDir dir("top");
  const std::string tag = std::to_string(::getpid());
  const std::string domain = std::to_string(verge::testing::TestDomain());
  const std::vector<std::string> env = {"VERGE_DDS_DOMAIN=" + domain, "VERGE_QOS_PROFILE=loopback",
                                        "SKIP_DEFAULT_XML_FILE=1", "VERGE_QOS_DIR=" VERGE_SOURCE_DIR "/deploy/qos"};
  auto with = [&](const std::string& name) {
    auto e = env;
    e.push_back("VERGE_PROCESS=" + name);
    return e;
  };
  const std::string task = "toptask-" + tag;
  ChildProcess scheduler({DEPLOY_PEER, "--role", "scheduler", "--task", task, "--period", "0.1", "--duration", "12"},
                         dir.path() + "/scheduler.log", with("topsched-" + tag));
  ChildProcess worker({DEPLOY_PEER, "--role", "task", "--task", task, "--duration", "12"},
                      dir.path() + "/task.log", with("topworker-" + tag));

  const auto once = RunProcess({VERGE_BIN, "top", "--once", "--window", "3"}, dir.path(), 20, {}, env);
  ASSERT_EQ(once.exit_status, 0) << once.out << once.err;
  const std::string& table = once.out;
  EXPECT_NE(table.find("PARTICIPANTS"), std::string::npos) << table;
  EXPECT_NE(table.find("topsched-" + tag), std::string::npos) << table;
  EXPECT_NE(table.find("topworker-" + tag), std::string::npos) << table;
  // The task's row: its profile (policy "specialised", K = 5), and grants and
  // outcomes counted (a grant every 0.1 s for about 2 s or more).
  const auto rows = LinesWith(table, "  " + task + " ");
  ASSERT_EQ(rows.size(), 1u) << table;
  std::smatch m;
  const std::regex row_re(R"(^\s+\S+\s+specialised\s+5\s+([0-9.]+)\s+-\s+(\d+)\s+\S+ r0 x3\s+(\d+)\s+(\d+)%)");
  ASSERT_TRUE(std::regex_search(rows[0], m, row_re)) << rows[0];
  EXPECT_GE(std::stoi(m[2]), 5) << "grants: " << rows[0];
  EXPECT_GE(std::stoi(m[3]), 5) << "outcomes: " << rows[0];
  EXPECT_EQ(m[4], "100") << rows[0];

  // Refreshing mode, bounded by --duration: several snapshots, then it ends.
  const auto live = RunProcess({VERGE_BIN, "top", "--duration", "1.5", "--interval", "0.5"}, dir.path(), 20, {}, env);
  EXPECT_EQ(live.exit_status, 0) << live.err;
  EXPECT_GE(CountOccurrences(live.out, "----\n"), 3) << live.out;
  EXPECT_NE(live.out.find(task), std::string::npos) << live.out;
  EXPECT_LT(live.elapsed_s, 6.0);

  // Bad input is exit 2.
  const auto bad = RunProcess({VERGE_BIN, "top", "--interval", "0"}, dir.path(), 10, {}, env);
  EXPECT_EQ(bad.exit_status, 2) << bad.err;
}

}  // namespace
}  // namespace verge::deploy_testing
