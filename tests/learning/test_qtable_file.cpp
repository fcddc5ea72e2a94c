#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "common/checksummed_file.h"
#include "common/error.h"
#include "learning/qtable_file.h"

namespace verge {
namespace {

// LoadLearnerState(path) refuses the file with an InputError naming the path and `needle`.
void ExpectLoadRefused(const std::string& path, const std::string& needle) {
  try {
    LoadLearnerState(path);
    ADD_FAILURE() << "accepted: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

class QTableFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("verge_qt_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "q.yaml").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  LearnerState MakeState(const LearningConfig& config = LearningConfig{}) {
    LearnerState st{QTable(config)};
    Explorer e(st.table, 5);
    for (int i = 0; i < 200; ++i) {
      const QState s = st.table.MakeState(i % 40, i % 3 == 0, i % 5, 0);
      st.table.CountStateVisit(s);
      st.table.Update(s, e.Select(s), -0.37 * (i % 11), std::nullopt);
    }
    st.trials_done = 1234;
    st.seed = 99;
    st.scenario = "default";
    st.explorer_rng = e.SaveRng();
    return st;
  }

  // path_'s body (what WriteChecksummedYaml seals: no header, no crc32 line).
  std::string SealedBody() const {
    std::string body = ReadFile(path_);
    body = body.substr(0, body.rfind("crc32:"));
    body = body.substr(body.find('\n') + 1);  // WriteChecksummedYaml writes the header again
    return body.substr(body.find('\n') + 1);
  }
  // Writes `body` with its first `from` replaced by `to`, sealed again.
  void Reseal(std::string body, const std::string& from, const std::string& to) const {
    body.replace(body.find(from), from.size(), to);
    WriteChecksummedYaml(path_, "verge-qtable", kQTableFileVersion, body);
  }
  // RequireCompatible(file, wanted) refuses, naming `needle`.
  void ExpectIncompatible(const LearningConfig& file, const LearningConfig& wanted, const std::string& needle) const {
    try {
      RequireCompatible(file, wanted, path_);
      ADD_FAILURE() << "a checkpoint was accepted whose " << needle << " differs";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }

  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(QTableFile, RoundTripIsExact) {
  const LearnerState a = MakeState();
  SaveLearnerState(path_, a);
  const LearnerState b = LoadLearnerState(path_);
  EXPECT_EQ(b.table.raw_q(), a.table.raw_q());
  EXPECT_EQ(b.table.raw_visits_sa(), a.table.raw_visits_sa());
  EXPECT_EQ(b.table.raw_visits_s(), a.table.raw_visits_s());
  EXPECT_EQ(b.trials_done, 1234);
  EXPECT_EQ(b.seed, 99u);
  EXPECT_EQ(b.explorer_rng, a.explorer_rng);
  // The generator resumes exactly where it was.
  Explorer e1(a.table, 0), e2(b.table, 0);
  e1.LoadRng(a.explorer_rng);
  e2.LoadRng(b.explorer_rng);
  const QState s = a.table.MakeState(2, true, 0, 0);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(e1.Select(s), e2.Select(s));
}

TEST_F(QTableFile, GainActionSetRoundTripsWithItsMap) {
  const LearningConfig cfg = LearningConfigForActions("gain", 612.5, "test");
  const LearnerState a = MakeState(cfg);
  SaveLearnerState(path_, a);
  const std::string text = ReadFile(path_);
  EXPECT_NE(text.find("action_set: gain\n"), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("action_map_focal_px: 612.5\n"), std::string::npos);
  const LearnerState b = LoadLearnerState(path_);
  EXPECT_EQ(b.table.config().actions, cfg.actions);
  EXPECT_EQ(b.table.config().quantizer.edges_px, cfg.quantizer.edges_px);
  EXPECT_EQ(b.table.raw_q(), a.table.raw_q());
  // The loaded table commands exactly what the saved one does.
  for (double p : {0.1, 0.4, 2.0, 33.0}) {
    for (int i = 0; i < b.table.num_actions(); ++i) {
      EXPECT_EQ(b.table.config().actions.Magnitude(i, p), a.table.config().actions.Magnitude(i, p));
    }
  }
  // The paper's set round-trips too, and is what a file without action_set means.
  SaveLearnerState(path_, MakeState());
  EXPECT_EQ(LoadLearnerState(path_).table.config().actions, ActionSet::Paper());
}

TEST_F(QTableFile, ThetaMMapRoundTripsWithItsTable) {
  LearningConfig cfg = LearningConfigForActions("gain", 620, "test");
  // Values that need 17 digits to come back exactly.
  cfg.actions = WithActionMap(cfg.actions, "theta_m", {{0.0, 0.0}, {0.1 + 0.2, 1.0 / 3.0}, {2.0 / 3.0, 0.45}, {11.7, 2.6}},
                              "test");
  const LearnerState a = MakeState(cfg);
  SaveLearnerState(path_, a);
  const std::string text = ReadFile(path_);
  EXPECT_NE(text.find("action_map: theta_m\n"), std::string::npos) << text.substr(0, 600);
  EXPECT_NE(text.find("action_map_table: [[0, 0], [0.30000000000000004, 0.33333333333333331]"), std::string::npos)
      << text.substr(0, 600);
  EXPECT_EQ(text.find("action_map_focal_px"), std::string::npos);
  const LearnerState b = LoadLearnerState(path_);
  EXPECT_EQ(b.table.config().actions, cfg.actions);
  EXPECT_EQ(b.table.raw_q(), a.table.raw_q());
  for (double p : {0.0, 0.1, 0.3, 0.5, 2.0, 9.0, 33.0}) {
    for (int i = 0; i < b.table.num_actions(); ++i) {
      EXPECT_EQ(b.table.config().actions.Magnitude(i, p), a.table.config().actions.Magnitude(i, p)) << p;
    }
  }
  // Another map or another table is another action set.
  EXPECT_THROW(RequireCompatible(b.table.config(), LearningConfigForActions("gain", 620, "test"), path_), InputError);
  LearningConfig other = cfg;
  other.actions.map_table.back().second = 2.7;
  EXPECT_THROW(RequireCompatible(b.table.config(), other, path_), InputError);
  EXPECT_NO_THROW(RequireCompatible(b.table.config(), cfg, path_));

  // A file whose table is missing or invalid is refused, naming the file.
  std::string body = text.substr(0, text.rfind("crc32:"));
  body = body.substr(body.find('\n') + 1);
  body = body.substr(body.find('\n') + 1);
  auto refused = [&](const std::string& from, const std::string& to, const std::string& needle) {
    std::string bb = body;
    bb.replace(bb.find(from), from.size(), to);
    WriteChecksummedYaml(path_, "verge-qtable", kQTableFileVersion, bb);
    ExpectLoadRefused(path_, needle);
  };
  refused("action_map_table:", "action_map_tab:", "needs the list 'action_map_table'");
  refused("[11.699999999999999, 2.6000000000000001]", "[0.1, 2.6]", "sorted");
  refused("[11.699999999999999, 2.6000000000000001]", "[11.7, x]", "non-number");
}

TEST_F(QTableFile, GainFileWithABadMapIsRefused) {
  SaveLearnerState(path_, MakeState(LearningConfigForActions("gain", 620, "test")));
  const std::string body = SealedBody();
  auto reseal = [&](const std::string& from, const std::string& to) { Reseal(body, from, to); };
  auto expect_refused = [&](const std::string& needle) {
    try {
      LoadLearnerState(path_);
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  reseal("action_map_focal_px: 620", "action_map_focal_px: -3");
  expect_refused("focal length > 0 px, got -3");
  reseal("action_map: geometric", "action_map: table");
  expect_refused("action_map must be 'geometric' or 'theta_m', got 'table'");
  reseal("action_set: gain", "action_set: finer");
  expect_refused("action_set must be 'paper' or 'gain', got 'finer'");
  reseal("action_gains: [0, 0.25", "action_gains: [-1, 0.25");
  expect_refused("gain -1 is not in [0, 4]");
}

TEST_F(QTableFile, TruncatedCorruptAndForeignFilesAreRefusedAndKept) {
  SaveLearnerState(path_, MakeState());
  const std::string good = ReadFile(path_);
  auto expect_refused = [&](const std::string& bytes, const std::string& needle) {
    WriteFileAtomic(path_, bytes);
    ExpectLoadRefused(path_, needle);
    EXPECT_EQ(ReadFile(path_), bytes);  // refused, never rewritten
  };
  expect_refused(good.substr(0, good.size() / 2), "truncated");
  std::string flipped = good;
  flipped[flipped.size() / 3] ^= 0x01;
  expect_refused(flipped, "corrupt");
  expect_refused("", "empty");
  expect_refused("hello: world\n", "truncated");
}

TEST_F(QTableFile, MismatchedConfigurationIsRefused) {
  LearningConfig other;
  other.max_cycles = 7;
  EXPECT_THROW(RequireCompatible(LearningConfig{}, other, path_), InputError);
  other = LearningConfig{};
  other.actions.values = {0.5, 1.0};
  EXPECT_THROW(RequireCompatible(LearningConfig{}, other, path_), InputError);
  EXPECT_NO_THROW(RequireCompatible(LearningConfig{}, LearningConfig{}, path_));
  // The file's action set against the one asked for: the message names the file and both sets.
  // Alike rig/test_rig.cpp's matcher check on purpose: each refusal's message, named part by part.
  const LearningConfig gain = LearningConfigForActions("gain", 620, "test");
  try {
    RequireCompatible(gain, LearningConfigForActions("paper", 620, "test"), path_);
    ADD_FAILURE() << "a gain table was accepted for the paper's action set";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path_), std::string::npos) << m;
    EXPECT_NE(m.find("action set 'gain'"), std::string::npos) << m;
    EXPECT_NE(m.find("action set 'paper'"), std::string::npos) << m;
  }
  LearningConfig other_f = LearningConfigForActions("gain", 600, "test");
  EXPECT_THROW(RequireCompatible(gain, other_f, path_), InputError);  // same gains, another map
  EXPECT_NO_THROW(RequireCompatible(gain, LearningConfigForActions("gain", 620, "test"), path_));
}

// The file records the reward the table was learned with; a file without
// the key (written before the truth reward) reads as measured; another word
// is refused naming the key; a checkpoint of another reward is not resumed.
TEST_F(QTableFile, RewardIsRecordedAndAMismatchIsNotResumed) {
  LearningConfig truth = LearningConfigForActions("gain", 620, "test");
  truth.reward = LearningConfig::Reward::kTruth;
  SaveLearnerState(path_, MakeState(truth));
  EXPECT_EQ(LoadLearnerState(path_).table.config().reward, LearningConfig::Reward::kTruth);
  const std::string body = SealedBody();
  Reseal(body, "reward: truth\n", "");
  EXPECT_EQ(LoadLearnerState(path_).table.config().reward, LearningConfig::Reward::kMeasured);
  Reseal(body, "reward: truth", "reward: oracle");
  ExpectLoadRefused(path_, "reward must be 'measured' or 'truth', got 'oracle'");
  LearningConfig measured = truth;
  measured.reward = LearningConfig::Reward::kMeasured;
  ExpectIncompatible(truth, measured, "reward (truth vs measured)");
}

// The file records the update rule; a file without the key (written before
// the Monte Carlo rule) reads as the paper's Q-learning; another word is
// refused naming the key; a checkpoint of another rule is not resumed.
TEST_F(QTableFile, UpdateRuleIsRecordedAndAMismatchIsNotResumed) {
  LearningConfig mc = LearningConfigForActions("gain", 620, "test");
  mc.update = LearningConfig::Update::kMonteCarlo;
  SaveLearnerState(path_, MakeState(mc));
  EXPECT_EQ(LoadLearnerState(path_).table.config().update, LearningConfig::Update::kMonteCarlo);
  const std::string body = SealedBody();
  Reseal(body, "update: monte_carlo\n", "");
  EXPECT_EQ(LoadLearnerState(path_).table.config().update, LearningConfig::Update::kQLearning);
  Reseal(body, "update: monte_carlo", "update: sarsa");
  ExpectLoadRefused(path_, "update must be 'q_learning' or 'monte_carlo', got 'sarsa'");
  LearningConfig q = mc;
  q.update = LearningConfig::Update::kQLearning;
  ExpectIncompatible(mc, q, "update rule (monte_carlo vs q_learning)");
}

// The file records the matcher the table was learned with; a table is
// refused for another matcher (the message names the file and both); a file
// without the key (written before there was a choice) reads as dense.
TEST_F(QTableFile, MatcherIsRecordedAndAMismatchIsRefused) {
  LearnerState a = MakeState();
  a.matcher = MatcherKind::kFixed;
  SaveLearnerState(path_, a);
  const LearnerState b = LoadLearnerState(path_);
  EXPECT_EQ(b.matcher, MatcherKind::kFixed);
  EXPECT_NO_THROW(RequireMatcher(b, MatcherKind::kFixed, path_));
  try {
    RequireMatcher(b, MatcherKind::kDense, path_);
    ADD_FAILURE() << "a fixed-matcher table was accepted for the dense matcher";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), path_);
    EXPECT_NE(e.problem().find("'fixed'"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("'dense'"), std::string::npos) << e.what();
  }
  // An older file: the same body without the matcher line.
  std::ifstream in(path_);
  std::string line, body;
  while (std::getline(in, line))
    if (line.rfind("format:", 0) != 0 && line.rfind("version:", 0) != 0 && line.rfind("crc32:", 0) != 0 &&
        line.rfind("matcher:", 0) != 0)
      body += line + "\n";
  in.close();
  WriteChecksummedYaml(path_, "verge-qtable", kQTableFileVersion, body);
  const LearnerState old = LoadLearnerState(path_);
  EXPECT_EQ(old.matcher, MatcherKind::kDense);
  EXPECT_EQ(old.table.raw_q(), a.table.raw_q());
  EXPECT_THROW(RequireMatcher(old, MatcherKind::kFixed, path_), InputError);
  // A bad value names the file and the key.
  WriteChecksummedYaml(path_, "verge-qtable", kQTableFileVersion, body + "matcher: sparse\n");
  try {
    LoadLearnerState(path_);
    ADD_FAILURE() << "accepted matcher: sparse";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), path_ + ": matcher");
    EXPECT_NE(e.problem().find("sparse"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace verge
