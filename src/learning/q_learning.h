// Q-learning of time-constrained vergence strategies (paper section 4).
//
// State s = <|p_px| quantised, neighbour bit p-bar, s_r> (optionally also the
// number of cycles already executed: the paper's suggested improvement, end of
// section 5.2). s_r in 0..K-1 is the number of cycles remaining after the
// current one. Actions are magnitudes of change of the total vergence angle
// (ActionSet): the paper's steps {0.1, 0.2, 0.5, 1, 2, 5} deg, or gains g on
// the head's inverse map, g * 2 atan(|p_px| / f); the direction is sign(p_px)
// (see AdjustmentDirection in vergence/policy.h). Reward -|p_px| at the end of a trial, 0 within it;
// non-discounted update  dQ(s,a) = alpha [r + max_a' Q(s',a') - Q(s,a)],
// alpha = 1/k(s,a) (optionally floored at a fixed minimum alpha).
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace verge {

// Bins of |p_px| (pixels). Bin i holds [edges[i], edges[i+1]); the last bin is
// [edges.back(), infinity). edges[0] must be 0 and edges must increase.
struct PQuantizer {
  std::vector<double> edges_px;
  // Default: fine near the fovea, where the paper's accuracy is decided (one
  // 0.1 deg action moves each image by ~0.54 px here), coarse in the periphery.
  static PQuantizer Default();
  // Default() with its central bin [0, 0.75) split at 0.25 and 0.5 px: with
  // the gain actions, whether to hold or to move is decided at the sub-pixel
  // noise floor of p_px, inside the paper's central bin.
  static PQuantizer FineCentre();
  int bins() const { return static_cast<int>(edges_px.size()); }
  int Bin(double abs_p_px) const;
  std::string Label(int bin) const;  // e.g. "[1,2)"
};

// What an action index commands: the magnitude |delta theta| (deg of total
// vergence) of action a when the match says |p_px| (the direction is sign(p)).
//  - kPaperSteps ("paper", section 4.1): values are fixed steps in degrees,
//    |delta theta|_a = values[a], whatever |p|.
//  - kMapGains ("gain"): values are dimensionless gains on an inverse map
//    Theta(|p|) (deg of total vergence), |delta theta|_a = values[a] *
//    Theta(|p_px|). The policy learns how far to trust a measurement in each
//    state and budget. Two maps (`map`):
//     - kGeometric ("geometric"): the head's geometry, Theta_g(p) =
//       2 atan(|p_px| / f) * 180 / pi (the vergence error that shows p px per
//       image through a pinhole of focal length f px, docs/LEARNING.md);
//     - kThetaM ("theta_m"): the calibrated table Theta_m of `verge calibrate`
//       (map_table, interpolated by InterpolateThetaTable exactly as the
//       theta-m baseline does), which also carries what the geometry cannot,
//       e.g. the drive's play taken up on a reversal.
struct ActionSet {
  enum class Kind { kPaperSteps, kMapGains } kind = Kind::kPaperSteps;
  enum class Map { kGeometric, kThetaM } map = Map::kGeometric;  // kMapGains only
  std::vector<double> values{0.1, 0.2, 0.5, 1.0, 2.0, 5.0};  // steps (deg) or gains
  double focal_px = 0.0;                                     // f of Theta_g (kGeometric only)
  // Theta_m as (|p_px|, |delta_deg|) pairs sorted by p (kThetaM only).
  std::vector<std::pair<double, double>> map_table;

  static ActionSet Paper();
  // Gains {0, 0.25, 0.5, 0.75, 1, 1.25} on 2 atan(|p|/f) (docs/LEARNING.md says why).
  static ActionSet Gains(double focal_px);
  // The same gains on the calibrated table Theta_m (`theta_m`: (|p_px|,
  // |delta_deg|) pairs, sorted here).
  static ActionSet GainsOnThetaM(std::vector<std::pair<double, double>> theta_m);
  // "paper" or "gain" (the `--actions` / `actions:` names).
  std::string name() const;
  // "geometric" or "theta_m" (the `--action-map` / `action_map` names).
  std::string map_name() const;
  // |delta theta| in degrees of total vergence for action `a` at |p_px|.
  double Magnitude(int a, double abs_p_px) const;
  // "action set 'gain' (gains [0, 0.25, ...] on 2 atan(|p|/f), f = 620 px)",
  // or "... on Theta_m(|p|), a calibrated table of 40 points ...".
  std::string Describe() const;
  bool operator==(const ActionSet&) const = default;
};

// The action set called `name` ("paper" or "gain"); `focal_px` is the
// inverse map's f (used by "gain"). Throws InputError naming `where` otherwise.
ActionSet ActionSetByName(const std::string& name, double focal_px, const std::string& where);

// `actions` with the inverse map called `map` ("geometric": keeps it as it is;
// "theta_m": GainsOnThetaM(theta_m) with the same gains). Throws InputError
// naming `where` on another name, on "theta_m" for an action set that is not
// "gain", or on an empty or invalid table.
ActionSet WithActionMap(const ActionSet& actions, const std::string& map,
                        const std::vector<std::pair<double, double>>& theta_m, const std::string& where);

struct LearningConfig {
  int max_cycles = 5;  // K: policies for budgets 1..K; s_r in 0..K-1
  ActionSet actions = ActionSet::Paper();
  PQuantizer quantizer = PQuantizer::Default();
  bool state_has_executed = false;  // the paper's suggested extra state variable
  enum class Exploration { kSoftmax, kEpsilonGreedy } exploration = Exploration::kSoftmax;
  double tau0 = 1000.0;        // softmax temperature tau = tau0 * tau_decay^k_s (paper 4.2)
  double tau_decay = 0.99;
  double epsilon = 0.1;        // the paper's 10 % random actions (section 4.1)
  double min_alpha = 0.0;      // > 0: alpha = max(1/k, min_alpha), for adaptation (section 6)
  // The terminal reward: the paper's -|p_px| of the system's own final match
  // (`measured`), or, in simulation only, -|true offset px| of the final
  // frame (`truth`: the simulator's ground truth, never available on a head;
  // online learning on a head always rewards the measured match).
  enum class Reward { kMeasured, kTruth } reward = Reward::kMeasured;
  // How a trial's experience becomes Q values:
  //  - kQLearning ("q_learning", the paper's section 4.1): every cycle's
  //    (s, a) is updated towards r + max_a' Q(s', a'), exploring at every cycle;
  //  - kMonteCarlo ("monte_carlo", beyond the paper): Monte Carlo control
  //    with one exploring cycle per trial (Sutton and Barto's exploring
  //    starts): one cycle of the trial, drawn uniformly among its budget's
  //    ticks, selects by the exploration rule; every other cycle is greedy;
  //    the exploring cycle and the greedy ones after it are updated towards
  //    the trial's own terminal reward, with no bootstrapping. The state
  //    <|p|, p-bar, s_r> does not hold what decides the next match (the
  //    scene, the drive's gain and play), so r + max Q(s') averages over
  //    worlds other than the one the trial is in; the trial's own outcome
  //    under the greedy continuation does not (docs/LEARNING.md).
  enum class Update { kQLearning, kMonteCarlo } update = Update::kQLearning;
  int shaping_trials_per_length = 1000;  // 1000 trials of each length 1..K first (section 4.2)
  int training_trials = 9667;            // the paper's training run

  // Throws InputError naming `where` on an inconsistent configuration.
  void Validate(const std::string& where) const;
};

// The default learning configuration with the action set called `name`
// ("paper": the paper's steps and bins; "gain": ActionSet::Gains(focal_px)
// with PQuantizer::FineCentre()). Throws InputError naming `where`.
// "measured" / "truth", and back (InputError naming `where` on another word).
std::string ToString(LearningConfig::Reward r);
LearningConfig::Reward ParseReward(const std::string& word, const std::string& where);
// "q_learning" / "monte_carlo", and back (InputError naming `where` on another word).
std::string ToString(LearningConfig::Update u);
LearningConfig::Update ParseUpdate(const std::string& word, const std::string& where);

LearningConfig LearningConfigForActions(const std::string& name, double focal_px, const std::string& where);

struct QState {
  int p_bin = 0;
  bool neighbours = false;  // p and p' adjacent (the reliability bit)
  int s_r = 0;              // cycles remaining after this one, 0..K-1
  int executed = 0;         // cycles executed before this one (only with state_has_executed)
};

// The Q-table with its visit counts: everything needed to resume learning.
class QTable {
 public:
  explicit QTable(LearningConfig config);

  const LearningConfig& config() const { return config_; }
  int num_actions() const { return static_cast<int>(config_.actions.values.size()); }
  size_t num_states() const { return visits_s_.size(); }

  QState MakeState(double p_px, bool neighbours, int s_r, int executed) const;
  size_t StateIndex(const QState& s) const;

  double q(const QState& s, int a) const { return q_[StateIndex(s) * num_actions() + a]; }
  uint32_t visits(const QState& s, int a) const { return visits_sa_[StateIndex(s) * num_actions() + a]; }
  uint32_t state_visits(const QState& s) const { return visits_s_[StateIndex(s)]; }
  // The best action among those already tried in s (visits(s, a) > 0), and
  // its value; in a state where none has been tried, the best of all (every
  // Q is then the initial 0). An untried action has no estimate: its initial
  // 0 would beat every experienced reward (rewards are -|p| <= 0), so greedy
  // evaluation would pick it and the bootstrapped target r + max Q(s') of
  // the cycle before would take 0, the best possible outcome, for a state
  // nothing is known about. Exploration (softmax, epsilon) still tries every
  // action (section 4.1).
  int GreedyAction(const QState& s) const;
  double MaxQ(const QState& s) const;

  // Counts a visit of s (k_s, which anneals the softmax temperature).
  void CountStateVisit(const QState& s) { ++visits_s_[StateIndex(s)]; }
  // One update with alpha = 1/k(s,a) (k includes this update).
  // next == nullopt: the trial ended; target = reward. Else target = reward + max_a' Q(next, a').
  void Update(const QState& s, int a, double reward, const std::optional<QState>& next);

  // Raw access for persistence.
  std::vector<double>& raw_q() { return q_; }
  std::vector<uint32_t>& raw_visits_sa() { return visits_sa_; }
  std::vector<uint32_t>& raw_visits_s() { return visits_s_; }
  const std::vector<double>& raw_q() const { return q_; }
  const std::vector<uint32_t>& raw_visits_sa() const { return visits_sa_; }
  const std::vector<uint32_t>& raw_visits_s() const { return visits_s_; }

 private:
  LearningConfig config_;
  int executed_dim_ = 1;
  std::vector<double> q_;
  std::vector<uint32_t> visits_sa_;
  std::vector<uint32_t> visits_s_;
};

// Exploration during training; evaluation is greedy (tau = 0).
class Explorer {
 public:
  Explorer(const QTable& table, uint64_t seed);
  // Softmax: P(a) ~ exp(Q(s,a)/tau), tau = tau0 * decay^k_s; or 10 % random.
  int Select(const QState& s);
  // A uniform draw in 0..n-1 from the same generator (the exploring tick of
  // a Monte Carlo trial).
  int Uniform(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  double Temperature(const QState& s) const;
  // The random generator's state, for exact resumption.
  std::string SaveRng() const;
  void LoadRng(const std::string& state);

 private:
  const QTable& table_;
  std::mt19937_64 rng_;
};

// The shaping schedule (section 4.2): trials 0..999 have length 1, 1000..1999
// length 2, ..., then random lengths in 1..K.
class ShapingSchedule {
 public:
  ShapingSchedule(int max_cycles, int trials_per_length) : k_(max_cycles), per_(trials_per_length) {}
  // The length of trial number `trial` (0-based); `rng` is used after shaping.
  int LengthOf(int64_t trial, std::mt19937_64& rng) const;
  int64_t shaping_trials() const { return int64_t(k_) * per_; }

 private:
  int k_, per_;
};

}  // namespace verge
