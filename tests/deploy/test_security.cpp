// DDS Security: with the material of deploy/security/make_certs.sh
// and the secure_<identity> profiles, a participant without valid credentials
// (its own CA, or no security at all) and one whose permissions do not allow
// it (the monitor identity, subscribe-only) try to publish grants and
// profiles; nothing of theirs reaches a legitimate subscriber, while the
// legitimate scheduler's grants and a task's profile do.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "launch_test_util.h"
#include "support/test_domain.h"

namespace verge::deploy_testing {
namespace {

TEST(Security, OnlyPermittedParticipantsPublishGrantsAndProfiles) {
  if (::system("command -v openssl > /dev/null 2>&1") != 0) {
    if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") FAIL() << "openssl missing under CI";
    GTEST_SKIP() << "openssl is not installed (tools/setup.sh installs it)";
  }
  // Certificates into the build folder, never the source tree.
  const std::string certs = std::string(VERGE_BINARY_DIR) + "/deploy-test-certs-" + std::to_string(::getpid());
  std::filesystem::remove_all(certs);
  ScratchDir logs("security");
  const auto made = RunProcess({"/bin/sh", std::string(VERGE_SOURCE_DIR) + "/deploy/security/make_certs.sh",
                                "--rogue", certs}, logs.path(), 60);
  ASSERT_EQ(made.exit_status, 0) << made.out << made.err;
  struct Cleanup {
    std::string dir;
    ~Cleanup() { std::filesystem::remove_all(dir); }
  } cleanup{certs};

  const std::string domain = std::to_string(verge::testing::TestDomain());
  auto peer = [&](const std::string& name, const std::string& profile, std::vector<std::string> args,
                  const std::string& qos_dir = "") {
    std::vector<std::string> argv{DEPLOY_PEER};
    argv.insert(argv.end(), args.begin(), args.end());
    return std::make_unique<ChildProcess>(
        argv, logs.path() + "/" + name + ".log",
        std::vector<std::string>{"VERGE_PROCESS=" + name, "VERGE_QOS_PROFILE=" + profile,
                                 "VERGE_QOS_DIR=" + (qos_dir.empty() ? certs + "/qos" : qos_dir),
                                 "VERGE_DDS_DOMAIN=" + domain, "SKIP_DEFAULT_XML_FILE=1"});
  };
  // Legitimate subscribers: a task listens to grants, the scheduler to profiles.
  auto grant_listener = peer("l_grants", "secure_vergence", {"--role", "listen", "--duration", "9"});
  auto profile_listener = peer("l_profiles", "secure_scheduler", {"--role", "listen", "--duration", "9"});
  // Legitimate publishers (the positive control).
  auto scheduler = peer("sched", "secure_scheduler", {"--role", "scheduler", "--task", "vergence", "--duration", "8"});
  auto task = peer("task_a", "secure_task_a", {"--role", "task", "--task", "task_a", "--duration", "8"});
  // Intruders, writing grants for "vergence" and profiles of their own every 0.1 s.
  auto not_permitted = peer("i_monitor", "secure_monitor", {"--role", "intruder", "--duration", "7"});
  auto untrusted = peer("i_rogue", "secure_rogue", {"--role", "intruder", "--duration", "7"});
  auto unsecured = peer("i_plain", "loopback", {"--role", "intruder", "--duration", "7"},
                        std::string(VERGE_SOURCE_DIR) + "/deploy/qos");

  for (auto* p : {grant_listener.get(), profile_listener.get(), scheduler.get(), task.get(), not_permitted.get(),
                  untrusted.get(), unsecured.get()}) {
    EXPECT_EQ(ExitCode(p->Wait(20)), 0) << p->Log();
  }
  const std::string grants = grant_listener->Log();
  const std::string profiles = profile_listener->Log();

  // The legitimate traffic flows.
  const auto received_grants = LinesWith(grants, "event=grant_received");
  EXPECT_GE(received_grants.size(), 5u) << grants;
  EXPECT_EQ(LinesWith(profiles, "event=profile_received task=task_a ").size(), 1u) << profiles;

  // Nothing of the intruders: their grants carry epoch 42, their profiles "intruder-*".
  for (const auto& line : received_grants) EXPECT_NE(Field(line, "epoch"), "42") << line;
  EXPECT_TRUE(LinesWith(profiles, "task=intruder-").empty()) << profiles;
  EXPECT_TRUE(LinesWith(grants, "task=intruder-").empty()) << grants;

  // How each intruder was kept out.
  const std::string monitor = not_permitted->Log();
  EXPECT_FALSE(LinesWith(monitor, "event=writer_refused topic=cycle_grant").empty())
      << "access control refuses the monitor a grant writer:\n" << monitor;
  EXPECT_FALSE(LinesWith(monitor, "event=writer_refused topic=performance_profile").empty()) << monitor;
  for (auto* intruder : {untrusted.get(), unsecured.get()}) {
    const std::string out = intruder->Log();
    const auto attempts = LinesWith(out, "event=intrusion");
    EXPECT_GE(attempts.size(), 20u) << out;
    for (const auto& line : attempts) {
      EXPECT_EQ(Field(line, "grant_readers"), "0") << "an untrusted writer matched a reader: " << line;
      EXPECT_EQ(Field(line, "profile_readers"), "0") << line;
    }
  }
}

}  // namespace
}  // namespace verge::deploy_testing
