#include "learning/q_learning.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "vergence/baseline_policies.h"

namespace verge {

PQuantizer PQuantizer::Default() { return PQuantizer{{0, 0.75, 1.5, 2.5, 4, 6, 9, 13, 18, 25, 34, 46}}; }

PQuantizer PQuantizer::FineCentre() {
  PQuantizer q = Default();
  q.edges_px.insert(q.edges_px.begin() + 1, {0.25, 0.5});
  return q;
}

ActionSet ActionSet::Paper() { return ActionSet{}; }

ActionSet ActionSet::Gains(double focal_px) {
  ActionSet a;
  a.kind = Kind::kMapGains;
  a.values = {0.0, 0.25, 0.5, 0.75, 1.0, 1.25};
  a.focal_px = focal_px;
  return a;
}

ActionSet ActionSet::GainsOnThetaM(std::vector<std::pair<double, double>> theta_m) {
  ActionSet a = Gains(0.0);
  a.map = Map::kThetaM;
  std::sort(theta_m.begin(), theta_m.end());
  a.map_table = std::move(theta_m);
  return a;
}

std::string ActionSet::name() const { return kind == Kind::kPaperSteps ? "paper" : "gain"; }

std::string ActionSet::map_name() const { return map == Map::kGeometric ? "geometric" : "theta_m"; }

double ActionSet::Magnitude(int a, double abs_p_px) const {
  const double v = values[static_cast<size_t>(a)];
  if (kind == Kind::kPaperSteps) return v;
  if (map == Map::kThetaM) return v * InterpolateThetaTable(map_table, abs_p_px);
  return v * 2.0 * std::atan(std::abs(abs_p_px) / focal_px) * 180.0 / M_PI;
}

std::string ActionSet::Describe() const {
  std::string list;
  for (double v : values) list += fmt::format("{}{:g}", list.empty() ? "" : ", ", v);
  if (kind == Kind::kPaperSteps) return fmt::format("action set 'paper' (steps [{}] deg)", list);
  if (map == Map::kThetaM) {
    return fmt::format("action set 'gain' (gains [{}] on Theta_m(|p|), a calibrated table of {} points up to {:g} px)", list,
                       map_table.size(), map_table.empty() ? 0.0 : map_table.back().first);
  }
  return fmt::format("action set 'gain' (gains [{}] on 2 atan(|p|/f), f = {:g} px)", list, focal_px);
}

ActionSet ActionSetByName(const std::string& name, double focal_px, const std::string& where) {
  if (name == "paper") return ActionSet::Paper();
  if (name == "gain") return ActionSet::Gains(focal_px);
  throw InputError(where, "action set must be 'paper' or 'gain', got '" + name + "'");
}

ActionSet WithActionMap(const ActionSet& actions, const std::string& map,
                        const std::vector<std::pair<double, double>>& theta_m, const std::string& where) {
  if (map != "geometric" && map != "theta_m") {
    throw InputError(where, "action map must be 'geometric' or 'theta_m', got '" + map + "'");
  }
  if (map == "geometric") return actions;
  if (actions.kind != ActionSet::Kind::kMapGains) {
    throw InputError(where, "action map 'theta_m' needs the gain action set (--actions gain), not '" + actions.name() + "'");
  }
  if (theta_m.empty()) throw InputError(where, "action map 'theta_m' needs a Theta_m table with at least one point");
  ActionSet out = ActionSet::GainsOnThetaM(theta_m);
  out.values = actions.values;
  return out;
}

int PQuantizer::Bin(double abs_p_px) const {
  const double v = std::abs(abs_p_px);
  auto it = std::upper_bound(edges_px.begin(), edges_px.end(), v);
  return std::max(0, static_cast<int>(it - edges_px.begin()) - 1);
}

std::string PQuantizer::Label(int bin) const {
  if (bin + 1 < bins()) return fmt::format("[{:g},{:g})", edges_px[bin], edges_px[bin + 1]);
  return fmt::format("[{:g},inf)", edges_px[bin]);
}

std::string ToString(LearningConfig::Reward r) { return r == LearningConfig::Reward::kTruth ? "truth" : "measured"; }

LearningConfig::Reward ParseReward(const std::string& word, const std::string& where) {
  if (word == "measured") return LearningConfig::Reward::kMeasured;
  if (word == "truth") return LearningConfig::Reward::kTruth;
  throw InputError(where, "reward must be 'measured' or 'truth', got '" + word + "'");
}

std::string ToString(LearningConfig::Update u) {
  return u == LearningConfig::Update::kMonteCarlo ? "monte_carlo" : "q_learning";
}

LearningConfig::Update ParseUpdate(const std::string& word, const std::string& where) {
  if (word == "q_learning") return LearningConfig::Update::kQLearning;
  if (word == "monte_carlo") return LearningConfig::Update::kMonteCarlo;
  throw InputError(where, "update must be 'q_learning' or 'monte_carlo', got '" + word + "'");
}

void LearningConfig::Validate(const std::string& where) const {
  if (max_cycles < 1 || max_cycles > 64) throw InputError(where, fmt::format("max_cycles must be 1..64, got {}", max_cycles));
  const auto& av = actions.values;
  if (av.empty() || av.size() > 32) throw InputError(where, "the action set must hold 1..32 actions");
  for (double a : av) {
    if (actions.kind == ActionSet::Kind::kPaperSteps && !(a > 0 && a <= 30)) {
      throw InputError(where, fmt::format("action {:g} deg is not in (0, 30]", a));
    }
    if (actions.kind == ActionSet::Kind::kMapGains && !(a >= 0 && a <= 4)) {
      throw InputError(where, fmt::format("gain {:g} is not in [0, 4]", a));
    }
  }
  const bool geometric = actions.kind == ActionSet::Kind::kMapGains && actions.map == ActionSet::Map::kGeometric;
  if (geometric && !(actions.focal_px > 0 && std::isfinite(actions.focal_px))) {
    throw InputError(where, fmt::format("the gain actions need a focal length > 0 px, got {:g}", actions.focal_px));
  }
  if (actions.kind == ActionSet::Kind::kMapGains && actions.map == ActionSet::Map::kThetaM) {
    const auto& t = actions.map_table;
    if (t.empty()) throw InputError(where, "the gain actions on Theta_m need a table with at least one point");
    for (size_t i = 0; i < t.size(); ++i) {
      if (!std::isfinite(t[i].first) || !std::isfinite(t[i].second) || t[i].first < 0 || t[i].second < 0 ||
          t[i].second > 30) {
        throw InputError(where, fmt::format("Theta_m point [{:g}, {:g}] is not finite, >= 0 px and in [0, 30] deg",
                                            t[i].first, t[i].second));
      }
      if (i > 0 && t[i] < t[i - 1]) throw InputError(where, "Theta_m points must be sorted by |p|");
    }
  }
  const auto& e = quantizer.edges_px;
  if (e.empty() || e[0] != 0) throw InputError(where, "quantizer edges must start at 0");
  for (size_t i = 1; i < e.size(); ++i) {
    if (!(e[i] > e[i - 1]) || !std::isfinite(e[i])) throw InputError(where, "quantizer edges must increase and be finite");
  }
  if (!(tau0 > 0) || !(tau_decay > 0 && tau_decay <= 1)) throw InputError(where, "need tau0 > 0 and 0 < tau_decay <= 1");
  if (!(epsilon >= 0 && epsilon <= 1)) throw InputError(where, "epsilon must be in [0, 1]");
  if (!(min_alpha >= 0 && min_alpha <= 1)) throw InputError(where, "min_alpha must be in [0, 1]");
  if (shaping_trials_per_length < 0 || training_trials < 0) throw InputError(where, "trial counts must be >= 0");
}

LearningConfig LearningConfigForActions(const std::string& name, double focal_px, const std::string& where) {
  LearningConfig c;
  c.actions = ActionSetByName(name, focal_px, where);
  if (c.actions.kind == ActionSet::Kind::kMapGains) c.quantizer = PQuantizer::FineCentre();
  c.Validate(where);
  return c;
}

QTable::QTable(LearningConfig config) : config_(std::move(config)) {
  config_.Validate("learning configuration");
  executed_dim_ = config_.state_has_executed ? config_.max_cycles : 1;
  const size_t states = size_t(config_.quantizer.bins()) * 2 * config_.max_cycles * executed_dim_;
  visits_s_.assign(states, 0);
  q_.assign(states * num_actions(), 0.0);
  visits_sa_.assign(states * num_actions(), 0);
}

QState QTable::MakeState(double p_px, bool neighbours, int s_r, int executed) const {
  QState s;
  s.p_bin = config_.quantizer.Bin(std::abs(p_px));
  s.neighbours = neighbours;
  s.s_r = std::clamp(s_r, 0, config_.max_cycles - 1);
  s.executed = config_.state_has_executed ? std::clamp(executed, 0, config_.max_cycles - 1) : 0;
  return s;
}

size_t QTable::StateIndex(const QState& s) const {
  return ((size_t(s.p_bin) * 2 + (s.neighbours ? 1 : 0)) * config_.max_cycles + s.s_r) * executed_dim_ +
         (config_.state_has_executed ? s.executed : 0);
}

int QTable::GreedyAction(const QState& s) const {
  const size_t base = StateIndex(s) * num_actions();
  int best = -1;
  for (int a = 0; a < num_actions(); ++a) {
    if (visits_sa_[base + a] > 0 && (best < 0 || q_[base + a] > q_[base + best])) best = a;
  }
  if (best >= 0) return best;
  const double* row = &q_[base];
  return static_cast<int>(std::max_element(row, row + num_actions()) - row);
}

double QTable::MaxQ(const QState& s) const { return q(s, GreedyAction(s)); }

void QTable::Update(const QState& s, int a, double reward, const std::optional<QState>& next) {
  const size_t i = StateIndex(s) * num_actions() + a;
  const uint32_t k = ++visits_sa_[i];
  double alpha = 1.0 / k;
  if (config_.min_alpha > 0) alpha = std::max(alpha, config_.min_alpha);
  const double target = reward + (next ? MaxQ(*next) : 0.0);
  q_[i] += alpha * (target - q_[i]);
}

Explorer::Explorer(const QTable& table, uint64_t seed) : table_(table), rng_(seed) {}

double Explorer::Temperature(const QState& s) const {
  const auto& c = table_.config();
  return c.tau0 * std::pow(c.tau_decay, double(table_.state_visits(s)));
}

int Explorer::Select(const QState& s) {
  const auto& c = table_.config();
  const int n = table_.num_actions();
  if (c.exploration == LearningConfig::Exploration::kEpsilonGreedy) {
    if (std::uniform_real_distribution<double>(0, 1)(rng_) < c.epsilon) {
      return std::uniform_int_distribution<int>(0, n - 1)(rng_);
    }
    return table_.GreedyAction(s);
  }
  const double tau = Temperature(s);
  if (!(tau > 1e-9)) return table_.GreedyAction(s);
  double qmax = table_.q(s, 0);  // of every action, tried or not: keeps exp() <= 1
  for (int a = 1; a < n; ++a) qmax = std::max(qmax, table_.q(s, a));
  std::vector<double> w(n);
  double sum = 0;
  for (int a = 0; a < n; ++a) sum += (w[a] = std::exp((table_.q(s, a) - qmax) / tau));
  double u = std::uniform_real_distribution<double>(0, sum)(rng_);
  for (int a = 0; a < n; ++a) {
    if ((u -= w[a]) <= 0) return a;
  }
  return n - 1;
}

std::string Explorer::SaveRng() const {
  std::ostringstream ss;
  ss << rng_;
  return ss.str();
}

void Explorer::LoadRng(const std::string& state) {
  std::istringstream ss(state);
  ss >> rng_;
  if (ss.fail()) throw InputError("random generator state", "cannot be parsed");
}

int ShapingSchedule::LengthOf(int64_t trial, std::mt19937_64& rng) const {
  if (per_ > 0 && trial < shaping_trials()) return static_cast<int>(trial / per_) + 1;
  return std::uniform_int_distribution<int>(1, k_)(rng);
}

}  // namespace verge
