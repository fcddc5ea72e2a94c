// Persistence: a `verge train` killed with SIGKILL restarts from its
// last good checkpoint, and the checkpoint file is never seen torn; a corrupt
// or truncated Q-table or profiles file is refused (exit 2, a message naming
// the file) and its bytes are left as they were.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/error.h"
#include "learning/qtable_file.h"
#include "profiles/profile_file.h"
#include "support/child_process.h"

namespace verge {
namespace {

namespace fs = std::filesystem;

const std::string kVerge = std::string(VERGE_BINARY_DIR) + "/bin/verge";

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

struct TempDir {
  std::string path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "verge_rel_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

// Starts `verge args...` with stdout and stderr to `log`.
std::unique_ptr<testing::ChildProcess> Spawn(const std::vector<std::string>& args, const std::string& log) {
  EXPECT_EQ(::access(kVerge.c_str(), X_OK), 0) << "cannot start " << kVerge;
  std::vector<std::string> argv = {kVerge};
  argv.insert(argv.end(), args.begin(), args.end());
  return std::make_unique<testing::ChildProcess>(argv, log);
}

// Runs `verge args...` to the end (10 minutes at most); returns its exit
// status (-signal if killed, -SIGKILL when it did not end).
int RunVerge(const std::vector<std::string>& args, const std::string& log) {
  const auto child = Spawn(args, log);
  const auto status = child->Wait(600.0);
  if (!status) return -SIGKILL;
  return WIFEXITED(*status) ? WEXITSTATUS(*status) : -WTERMSIG(*status);
}

TEST(Persistence, TrainingKilledWithSigkillResumesFromLastCheckpoint) {
  ASSERT_TRUE(fs::exists(kVerge)) << kVerge;
  TempDir dir;
  const std::string q = dir.path + "/qtable.yaml";
  const std::vector<std::string> args = {"train", "--checkpoint-every", "50", "--trials", "400", "--seed", "3",
                                         "--out", dir.path};
  std::mt19937 rng(7);
  int64_t last_seen = -1;
  int loads = 0;
  // Three kills at random moments once a checkpoint exists: the file read
  // between them (while the trainer rewrites it) must always load whole.
  for (int round = 0; round < 3; ++round) {
    const auto trainer = Spawn(args, dir.path + "/run" + std::to_string(round) + ".log");
    const auto t0 = std::chrono::steady_clock::now();
    const int64_t kill_after = last_seen + 50 + static_cast<int64_t>(rng() % 50);
    bool exited = false;
    while (!exited) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5 + rng() % 20));
      if (!trainer->Running()) {
        exited = true;
        break;
      }
      if (!fs::exists(q)) continue;
      try {
        const LearnerState s = LoadLearnerState(q);
        ++loads;
        ASSERT_EQ(s.trials_done % 50, 0) << "checkpoint at trial " << s.trials_done;
        ASSERT_GE(s.trials_done, last_seen) << "checkpoint went backwards";
        last_seen = s.trials_done;
        if (s.trials_done >= kill_after) break;
      } catch (const InputError& e) {
        FAIL() << "torn or unreadable checkpoint while training: " << e.what();
      }
      ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::minutes(10));
    }
    if (exited) break;  // finished before the kill (a fast machine)
    // Kill at a random point of the next trials, possibly in a write.
    std::this_thread::sleep_for(std::chrono::milliseconds(rng() % 200));
    trainer->Kill();
    const LearnerState after = LoadLearnerState(q);  // throws (fails) if torn
    EXPECT_EQ(after.trials_done % 50, 0);
    EXPECT_GE(after.trials_done, last_seen);
    last_seen = after.trials_done;
    if (after.trials_done >= 400) break;
  }
  ASSERT_GE(last_seen, 50);
  const std::string log = dir.path + "/final.log";
  ASSERT_EQ(RunVerge(args, log), 0) << ReadAll(log);
  const std::string out = ReadAll(log);
  if (last_seen < 400) {
    EXPECT_NE(out.find("resuming " + q + " at trial " + std::to_string(last_seen)), std::string::npos) << out;
  }
  EXPECT_EQ(LoadLearnerState(q).trials_done, 400);
  EXPECT_GT(loads, 0);
}

// A valid Q-table of a few trials, made by the CLI itself.
std::string MakeQTable(const std::string& dir) {
  const std::string log = dir + "/make.log";
  EXPECT_EQ(RunVerge({"train", "--trials", "3", "--checkpoint-every", "0", "--out", dir}, log), 0) << ReadAll(log);
  return dir + "/qtable.yaml";
}

// The Q-table file keeps what `verge train` was asked for: the gains of
// --gains, the reward of --reward and the update rule of --update; a bad
// value exits 2 naming the flag and writes no table.
TEST(Persistence, TrainFlagsGainsAndRewardAreWhatTheTableRecords) {
  TempDir dir;
  const std::string log = dir.path + "/train.log";
  ASSERT_EQ(RunVerge({"train", "--actions", "gain", "--gains", "0.5,0.9,1", "--reward", "truth", "--update",
                      "monte_carlo", "--trials", "3", "--checkpoint-every", "0", "--out", dir.path + "/a"},
                     log),
            0)
      << ReadAll(log);
  const LearnerState s = LoadLearnerState(dir.path + "/a/qtable.yaml");
  EXPECT_EQ(s.table.config().actions.values, (std::vector<double>{0.5, 0.9, 1.0}));
  EXPECT_EQ(s.table.config().reward, LearningConfig::Reward::kTruth);
  EXPECT_EQ(s.table.config().update, LearningConfig::Update::kMonteCarlo);
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"--actions", "gain", "--gains", "1,0.5"}, "--gains: must be strictly increasing"},
      {{"--actions", "gain", "--gains", "0,5"}, "--gains: gain 5 is not in [0, 4]"},
      {{"--actions", "paper", "--gains", "1"}, "--gains: is used only with --actions gain"},
      {{"--reward", "oracle"}, "--reward: reward must be 'measured' or 'truth', got 'oracle'"},
      {{"--update", "sarsa"}, "--update: update must be 'q_learning' or 'monte_carlo', got 'sarsa'"},
  };
  for (const auto& [flags, needle] : bad) {
    std::vector<std::string> args = {"train", "--trials", "3", "--out", dir.path + "/b"};
    args.insert(args.end(), flags.begin(), flags.end());
    EXPECT_EQ(RunVerge(args, log), 2) << needle;
    EXPECT_NE(ReadAll(log).find(needle), std::string::npos) << ReadAll(log);
    EXPECT_FALSE(fs::exists(dir.path + "/b/qtable.yaml")) << needle;
  }
}

std::vector<std::pair<std::string, std::string>> Damaged(const std::string& good) {
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x20;
  return {{"truncated to half", good.substr(0, good.size() / 2)},
          {"truncated by one byte", good.substr(0, good.size() - 1)},
          {"one byte flipped", flipped},
          {"empty", ""},
          {"bytes appended", good + "junk\n"},
          {"not YAML", std::string("\x00\xff\x01 garbage", 12)}};
}

TEST(Persistence, CorruptQTableIsRefusedAndNeverOverwritten) {
  TempDir dir;
  const std::string q = MakeQTable(dir.path);
  const std::string good = ReadAll(q);
  ASSERT_FALSE(good.empty());
  for (const auto& [what, bytes] : Damaged(good)) {
    WriteAll(q, bytes);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"train", "--trials", "5", "--out", dir.path},
          std::vector<std::string>{"train", "--trials", "5", "--fresh", "--out", dir.path},
          std::vector<std::string>{"evaluate", "--trials", "1", "--qtable", q, "--out", dir.path + "/eval"}}) {
      const std::string log = dir.path + "/refused.log";
      EXPECT_EQ(RunVerge(args, log), 2) << what << ": " << args[0] << "\n" << ReadAll(log);
      const std::string msg = ReadAll(log);
      EXPECT_NE(msg.find(q), std::string::npos) << what << ": the message names the file: " << msg;
      EXPECT_EQ(ReadAll(q), bytes) << what << ": the file was changed by " << args[0];
    }
  }
}

TEST(Persistence, CorruptProfilesFileIsRefusedAndNeverOverwritten) {
  TempDir dir;
  const std::string q = MakeQTable(dir.path);
  const std::string p = dir.path + "/profiles.yaml";
  // Alike scheduler/test_experiment.cpp's profile on purpose: a valid file is all this case needs.
  PerformanceProfile prof;
  prof.task = "vergence";
  prof.policy = "specialised";
  prof.serving = true;
  for (int k = 1; k <= 3; ++k) {
    BudgetStats b;
    b.k = k;
    b.success_rate = b.success_ci_low = b.success_ci_high = 0.2 * k;
    b.trials = 10;
    prof.budgets.push_back(b);
  }
  SaveProfiles(p, {prof});
  const std::string good = ReadAll(p);
  ASSERT_EQ(LoadProfiles(p).size(), 1u);
  for (const auto& [what, bytes] : Damaged(good)) {
    WriteAll(p, bytes);
    EXPECT_THROW(LoadProfiles(p), InputError) << what;
    const std::string log = dir.path + "/refused.log";
    EXPECT_EQ(RunVerge({"evaluate", "--trials", "1", "--qtable", q, "--out", dir.path}, log), 2) << what << "\n"
                                                                                           << ReadAll(log);
    EXPECT_NE(ReadAll(log).find(p), std::string::npos) << what << ": " << ReadAll(log);
    EXPECT_EQ(ReadAll(p), bytes) << what << ": the profiles file was changed";
  }
}

}  // namespace
}  // namespace verge
