// verge_launch: output prefixes, bounded restarts, signal forwarding, clean
// stop with SIGKILL after the timeout, nothing left behind, exit statuses,
// and clear errors for bad launch files. The processes are small shell
// commands; the real components plug in the same way (deploy/launch/).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "common/error.h"
#include "launch_config.h"
#include "launch_test_util.h"

namespace verge::launch {
namespace {

using namespace verge::deploy_testing;

RunResult Launch(const ScratchDir& dir, const std::string& yaml, std::vector<std::string> extra = {},
                 const std::function<void(pid_t)>& during = {}, double limit_s = 20) {
  const std::string file = dir.Write("launch.yaml", yaml);
  std::vector<std::string> argv{VERGE_LAUNCH_BIN, file};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return RunProcess(argv, dir.path(), limit_s, during);
}

TEST(Launch, PrefixesEveryLineWithTheProcessName) {
  ScratchDir dir("prefix");
  dir.Write("talk.sh", "#!/bin/sh\necho \"hello from $VERGE_PROCESS\"\necho oops >&2\nprintf 'last'\n", true);
  const auto r = Launch(dir, R"(
processes:
  - name: talker
    command: ./talk.sh
    required: false    # the first to end must not stop the other
  - name: t2
    command: ./talk.sh
    required: false
)");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("talker | hello from talker\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("t2     | hello from t2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("talker | last\n"), std::string::npos) << "a last line without newline: " << r.out;
  EXPECT_NE(r.err.find("talker | oops\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("oops"), std::string::npos) << "stderr stays on stderr";
}

// Alike OnFailureDoesNotRestartACleanExitAndAlwaysDoes on purpose: each case's launch file in full.
TEST(Launch, RestartsAFailingProcessABoundedNumberOfTimes) {
  ScratchDir dir("restart");
  dir.Write("fail.sh", "#!/bin/sh\necho run\nexit 3\n", true);
  const auto r = Launch(dir, R"(
processes:
  - name: failer
    command: ./fail.sh
    restart: {policy: on-failure, max_restarts: 2, delay_s: 0.05}
)");
  EXPECT_EQ(r.exit_status, 1) << "a process that failed for good fails the launch";
  EXPECT_EQ(CountOccurrences(r.out, "failer | run"), 3) << r.out;  // first run + 2 restarts
  EXPECT_NE(r.err.find("no restarts left"), std::string::npos) << r.err;
  EXPECT_LT(r.elapsed_s, 5.0);
}

// Alike RestartsAFailingProcessABoundedNumberOfTimes on purpose: each case's launch file in full.
TEST(Launch, OnFailureDoesNotRestartACleanExitAndAlwaysDoes) {
  ScratchDir dir("always");
  dir.Write("ok.sh", "#!/bin/sh\necho run\nexit 0\n", true);
  const auto r = Launch(dir, R"(
processes:
  - name: once
    command: ./ok.sh
    restart: {policy: on-failure, max_restarts: 5, delay_s: 0.01}
    required: false
  - name: again
    command: ./ok.sh
    restart: {policy: always, max_restarts: 2, delay_s: 0.01}
)");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(CountOccurrences(r.out, "once  | run"), 1) << r.out;
  EXPECT_EQ(CountOccurrences(r.out, "again | run"), 3) << r.out;
}

TEST(Launch, ARequiredProcessThatEndsStopsTheOthers) {
  ScratchDir dir("required");
  dir.Write("sleeper.sh", "#!/bin/sh\necho $$ > sleeper.pid\nexec sleep 30\n", true);
  const auto r = Launch(dir, R"(
stop_timeout_s: 2
processes:
  - name: sleeper
    command: ./sleeper.sh
    working_dir: .
  - name: short
    command: sh
    args: [-c, "sleep 0.5; exit 0"]
)");
  EXPECT_EQ(r.exit_status, 0) << "stopped by the launcher within the timeout: clean\n" << r.err;
  EXPECT_LT(r.elapsed_s, 2.5);
  const pid_t sleeper = ReadPid(dir.path() + "/sleeper.pid");
  ASSERT_GT(sleeper, 0);
  EXPECT_FALSE(Alive(sleeper));
}

TEST(Launch, ForwardsSigtermAndSigintToEveryProcess) {
  for (int sig : {SIGTERM, SIGINT}) {
    ScratchDir dir("forward");
    const std::string name = sig == SIGTERM ? "TERM" : "INT";
    dir.Write("trap.sh", "#!/bin/sh\ntrap 'echo got " + name + "; exit 0' " + name +
                             "\necho ready\nwhile true; do sleep 0.05; done\n", true);
    const auto r = Launch(dir, R"(
processes:
  - name: a
    command: ./trap.sh
  - name: b
    command: ./trap.sh
)", {}, [&](pid_t pid) {
      (void)pid;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      ::kill(pid, sig);
    });
    EXPECT_EQ(r.exit_status, 0) << name << ": " << r.err;
    EXPECT_NE(r.out.find("a | got " + name), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("b | got " + name), std::string::npos) << r.out;
    EXPECT_LT(r.elapsed_s, 3.0);
  }
}

TEST(Launch, KillsAProcessThatIgnoresSigtermAfterTheTimeout) {
  ScratchDir dir("stubborn");
  dir.Write("stubborn.sh", "#!/bin/sh\ntrap '' TERM\necho $$ > stubborn.pid\nwhile true; do sleep 0.05; done\n",
            true);
  const auto r = Launch(dir, R"(
stop_timeout_s: 1
processes:
  - name: stubborn
    command: ./stubborn.sh
    working_dir: .
  - name: polite
    command: sleep
    args: ["30"]
)", {"--duration", "0.5"});
  EXPECT_EQ(r.exit_status, 1) << "a process that had to be SIGKILLed fails the launch";
  EXPECT_NE(r.err.find("did not stop within 1 s: SIGKILL"), std::string::npos) << r.err;
  EXPECT_GT(r.elapsed_s, 1.4);
  EXPECT_LT(r.elapsed_s, 3.5);
  const pid_t stubborn = ReadPid(dir.path() + "/stubborn.pid");
  ASSERT_GT(stubborn, 0);
  EXPECT_FALSE(Alive(stubborn));
}

TEST(Launch, LeavesNoDescendantBehind) {
  ScratchDir dir("descendants");
  // One leaves a child in its process group, one escapes it with setsid.
  dir.Write("bg.sh", "#!/bin/sh\nsleep 30 &\necho $! > bg.pid\nsetsid sleep 30 &\necho $! > escaped.pid\n"
                     "sleep 0.3\nexit 0\n", true);
  const auto r = Launch(dir, R"(
processes:
  - name: parent
    command: ./bg.sh
    working_dir: .
)");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_LT(r.elapsed_s, 5.0);
  const pid_t bg = ReadPid(dir.path() + "/bg.pid"), escaped = ReadPid(dir.path() + "/escaped.pid");
  ASSERT_GT(bg, 0);
  ASSERT_GT(escaped, 0);
  EXPECT_TRUE(WaitUntil([&] { return !Alive(bg) && !Alive(escaped); }, 2.0))
      << "bg alive " << Alive(bg) << ", escaped alive " << Alive(escaped);
}

TEST(Launch, ChildrenDieWithAKilledLauncher) {
  ScratchDir dir("pdeathsig");
  dir.Write("child.sh", "#!/bin/sh\necho $$ > child.pid\nexec sleep 30\n", true);
  pid_t child = 0;
  const auto r = Launch(dir, R"(
processes:
  - name: child
    command: ./child.sh
    working_dir: .
)", {}, [&](pid_t launcher) {
    WaitUntil([&] { return (child = ReadPid(dir.path() + "/child.pid")) > 0; }, 5.0);
    ::kill(launcher, SIGKILL);
  });
  EXPECT_EQ(r.term_signal, SIGKILL);
  ASSERT_GT(child, 0);
  EXPECT_TRUE(WaitUntil([&] { return !Alive(child); }, 2.0)) << "PR_SET_PDEATHSIG";
}

TEST(Launch, PassesQosConfigAndEnvironmentToTheProcess) {
  ScratchDir dir("env");
  dir.Write("conf/task.yaml", "a: 1\n");
  dir.Write("qos/myprofile.xml", "<dds/>\n");
  const auto r = Launch(dir, R"(
domain: 42
qos: {profile: loopback}
environment: {GREETING: hi}
processes:
  - name: show
    command: sh
    args: [-c, 'echo "$VERGE_DDS_DOMAIN $VERGE_QOS_PROFILE $VERGE_QOS_DIR $VERGE_CONFIG $GREETING $EXTRA ${VERGE_PROCESS} $SKIP_DEFAULT_XML_FILE"']
    config: conf/task.yaml
    qos: {profile: myprofile, dir: qos}
    environment: {EXTRA: "${GREETING}-there"}
)");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  const std::string expected = "show | 42 myprofile " + dir.path() + "/qos " + dir.path() +
                               "/conf/task.yaml hi hi-there show 1";
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out << "\nexpected: " << expected;
}

// Bad launch files: exit 2 and a message naming the file and the key.
TEST(Launch, BadLaunchFilesNameTheFileAndTheKey) {
  struct Case {
    std::string yaml;
    std::string expected;  // in the error message, after the file name
  };
  const std::vector<Case> cases = {
      {"processes:\n  - name: a\n    command: [unclosed\n", "not valid YAML at line"},
      {"processes:\n  - name: a\n    command: sleep\n    restart: {polcy: always}\n",
       "processes[0] (a): restart: unknown key 'polcy'"},
      {"processes:\n  - name: a\n    command: sleep\n    restart: {policy: sometimes}\n",
       "processes[0] (a): restart: policy: 'sometimes' is not one of never, on-failure, always"},
      {"processes:\n  - name: a\n", "processes[0] (a): missing required key 'command'"},
      {"processes:\n  - name: a\n    command: sleep\n  - name: a\n    command: sleep\n",
       "processes[1]: name: 'a' is used twice"},
      {"processes:\n  - name: a\n    command: sleep\n    args: ['${NOPE_NOT_SET}']\n",
       "processes[0] (a): args[0]: unknown variable ${NOPE_NOT_SET}"},
      {"processes:\n  - name: a\n    command: ./no-such-program\n", "processes[0] (a): command: '"},
      {"processes:\n  - name: a\n    command: sleep\n    config: missing.yaml\n",
       "processes[0] (a): config: '"},
      {"processes:\n  - name: a\n    command: sleep\n    qos: {profile: nosuchprofile}\n",
       "processes[0] (a): qos: profile: '"},
      {"stop_timeout_s: -1\nprocesses:\n  - name: a\n    command: sleep\n", "stop_timeout_s: must be in [0, 600]"},
      {"processes: []\n", "processes: must be a non-empty list"},
      {"procesess:\n  - name: a\n", "unknown key 'procesess'"},
      {"processes:\n  - name: a\n    command: sleep\n    required: maybe\n", "'required' has the wrong type"},
  };
  for (const auto& c : cases) {
    ScratchDir dir("bad");
    const auto r = Launch(dir, c.yaml);
    EXPECT_EQ(r.exit_status, 2) << c.yaml << r.err;
    const std::string file = dir.path() + "/launch.yaml";
    EXPECT_NE(r.err.find("verge_launch: error: " + file), std::string::npos) << c.yaml << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << r.err;
  }
}

// Every launch file in deploy/launch/ is valid, with stand-in executables in
// place of components that may not be built yet.
TEST(Launch, TheProjectsLaunchFilesAreValid) {
  ScratchDir bin("bin");
  for (const char* name : {"scheduler", "vergence_component", "sim_head", "anytime_task", "deploy_peer", "verge"}) {
    bin.Write(name, "#!/bin/sh\nexit 0\n", true);
  }
  LoadContext context;
  context.bin_dir = bin.path();
  context.source_dir = VERGE_SOURCE_DIR;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VERGE_SOURCE_DIR) + "/deploy/launch")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    try {
      const LaunchConfig config = LoadLaunchConfig(entry.path().string(), context);
      EXPECT_FALSE(config.processes.empty()) << entry.path();
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(files, 1);
}

// ${VERGE_DATA_DIR} is the data folder (common/data_dir.h; here given), and a
// QoS profile without qos.dir is looked for in its qos/, where the processes' default is.
TEST(LaunchConfig, DataFolderVariableAndDefaultQosFolder) {
  ScratchDir data("data");
  data.Write("qos/mine.xml", "<dds/>\n");
  LoadContext context;
  context.data_dir = data.path();
  context.environment = {{"PATH", "/usr/bin:/bin"}};
  const auto parse = [&](const std::string& profile) {
    const std::string yaml = "processes:\n  - name: a\n    command: sh\n    args: ['${VERGE_DATA_DIR}/config/a.yaml']\n"
                             "    qos: {profile: " + profile + "}\n";
    return ParseLaunchConfig(YAML::Load(yaml), "t.yaml", data.path(), context);
  };
  const LaunchConfig config = parse("mine");
  ASSERT_EQ(config.processes.size(), 1u);
  EXPECT_EQ(config.processes[0].args.at(0), data.path() + "/config/a.yaml");
  try {
    parse("loopback");
    ADD_FAILURE() << "a profile missing from the data folder's qos/ was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(data.path() + "/qos/loopback.xml' does not exist"), std::string::npos) << e.what();
  }
}

TEST(LaunchConfig, ExpandsVariablesAndRejectsUnknownOnes) {
  const std::map<std::string, std::string> vars{{"A", "x"}, {"B", "y"}};
  EXPECT_EQ(Expand("${A}/${B}-$$-$1", vars, "w"), "x/y-$-$1");
  EXPECT_THROW(Expand("${C}", vars, "w"), InputError);
  EXPECT_THROW(Expand("${A", vars, "w"), InputError);
}

}  // namespace
}  // namespace verge::launch
