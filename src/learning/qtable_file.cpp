#include "learning/qtable_file.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "common/checksummed_file.h"
#include "common/error.h"
#include "common/yaml_util.h"

namespace verge {
namespace {

template <typename T>
std::string FlowList(const std::vector<T>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    if constexpr (std::is_floating_point_v<T>) {
      s += fmt::format("{:.17g}", v[i]);
    } else {
      s += fmt::format("{}", v[i]);
    }
  }
  return s + "]";
}

std::string Quote(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

template <typename T>
std::vector<T> ReadList(const YAML::Node& doc, const std::string& key, const std::string& path, size_t expected) {
  const YAML::Node n = doc[key];
  if (!n || !n.IsSequence()) throw InputError(path, "missing list '" + key + "'");
  if (n.size() != expected) {
    throw InputError(path, fmt::format("'{}' has {} entries, the table's shape needs {}", key, n.size(), expected));
  }
  std::vector<T> out;
  out.reserve(expected);
  try {
    for (const auto& x : n) out.push_back(x.as<T>());
  } catch (const YAML::Exception&) {
    throw InputError(path, "'" + key + "' holds a value of the wrong type");
  }
  if constexpr (std::is_floating_point_v<T>) {
    for (T v : out) {
      if (!std::isfinite(v)) throw InputError(path, "'" + key + "' holds a non-finite number");
    }
  }
  return out;
}

}  // namespace

void SaveLearnerState(const std::string& path, const LearnerState& st) {
  const LearningConfig& c = st.table.config();
  std::string b;
  b += fmt::format("max_cycles: {}\n", c.max_cycles);
  b += "action_set: " + c.actions.name() + "\n";
  if (c.actions.kind == ActionSet::Kind::kPaperSteps) {
    b += "actions_deg: " + FlowList(c.actions.values) + "\n";
  } else {  // everything the action needs: gains and the inverse map's parameter
    b += "action_gains: " + FlowList(c.actions.values) + "\n";
    b += "action_map: " + c.actions.map_name() + "\n";
    if (c.actions.map == ActionSet::Map::kGeometric) {
      b += fmt::format("action_map_focal_px: {:.17g}\n", c.actions.focal_px);
    } else {  // the table itself, so that a served table needs no calibration file
      std::string t;
      for (const auto& [p, d] : c.actions.map_table) t += fmt::format("{}[{:.17g}, {:.17g}]", t.empty() ? "" : ", ", p, d);
      b += "action_map_table: [" + t + "]\n";
    }
  }
  b += "p_edges_px: " + FlowList(c.quantizer.edges_px) + "\n";
  b += fmt::format("state_has_executed: {}\n", c.state_has_executed);
  b += fmt::format("exploration: {}\n", c.exploration == LearningConfig::Exploration::kSoftmax ? "softmax" : "epsilon");
  b += fmt::format("tau0: {:.17g}\ntau_decay: {:.17g}\nepsilon: {:.17g}\nmin_alpha: {:.17g}\n", c.tau0, c.tau_decay,
                   c.epsilon, c.min_alpha);
  b += "reward: " + ToString(c.reward) + "\n";
  b += "update: " + ToString(c.update) + "\n";
  b += fmt::format("shaping_trials_per_length: {}\ntraining_trials: {}\n", c.shaping_trials_per_length, c.training_trials);
  b += fmt::format("trials_done: {}\nseed: {}\n", st.trials_done, st.seed);
  b += "scenario: " + Quote(st.scenario) + "\n";
  b += fmt::format("matcher: {}\n", ToString(st.matcher));
  b += "explorer_rng: " + Quote(st.explorer_rng) + "\n";
  b += fmt::format("num_states: {}\nnum_actions: {}\n", st.table.num_states(), st.table.num_actions());
  b += "q: " + FlowList(st.table.raw_q()) + "\n";
  b += "visits_sa: " + FlowList(st.table.raw_visits_sa()) + "\n";
  b += "visits_s: " + FlowList(st.table.raw_visits_s()) + "\n";
  WriteChecksummedYaml(path, "verge-qtable", kQTableFileVersion, b);
}

LearnerState LoadLearnerState(const std::string& path) {
  const YAML::Node doc = ReadChecksummedYaml(path, "verge-qtable", kQTableFileVersion);
  LearningConfig c;
  c.max_cycles = YamlGet<int>(doc, "max_cycles", path);
  // Files without `action_set` predate the gain actions: the paper's steps.
  const std::string action_set = YamlGet<std::string>(doc, "action_set", path, std::string("paper"));
  if (action_set != "paper" && action_set != "gain") {
    throw InputError(path, "action_set must be 'paper' or 'gain', got '" + action_set + "'");
  }
  const std::string acts_key = action_set == "paper" ? "actions_deg" : "action_gains";
  const YAML::Node acts = doc[acts_key];
  const YAML::Node edges = doc["p_edges_px"];
  if (!acts || !acts.IsSequence() || !edges || !edges.IsSequence()) throw InputError(path, "missing " + acts_key + " or p_edges_px");
  c.actions.values = ReadList<double>(doc, acts_key, path, acts.size());
  if (action_set == "gain") {
    c.actions.kind = ActionSet::Kind::kMapGains;
    const std::string map = YamlGet<std::string>(doc, "action_map", path);
    if (map == "geometric") {
      c.actions.focal_px = YamlGet<double>(doc, "action_map_focal_px", path);
    } else if (map == "theta_m") {
      c.actions.map = ActionSet::Map::kThetaM;
      const YAML::Node t = doc["action_map_table"];
      if (!t || !t.IsSequence()) throw InputError(path, "action_map theta_m needs the list 'action_map_table'");
      try {
        for (const auto& pt : t) {
          if (!pt.IsSequence() || pt.size() != 2) throw InputError(path, "'action_map_table' entries must be [p_px, delta_deg]");
          c.actions.map_table.emplace_back(pt[0].as<double>(), pt[1].as<double>());
        }
      } catch (const YAML::Exception&) {
        throw InputError(path, "'action_map_table' holds a non-number");
      }
    } else {
      throw InputError(path, "action_map must be 'geometric' or 'theta_m', got '" + map + "'");
    }
  }
  c.quantizer.edges_px = ReadList<double>(doc, "p_edges_px", path, edges.size());
  c.state_has_executed = YamlGet<bool>(doc, "state_has_executed", path);
  const std::string expl = YamlGet<std::string>(doc, "exploration", path);
  if (expl == "softmax") {
    c.exploration = LearningConfig::Exploration::kSoftmax;
  } else if (expl == "epsilon") {
    c.exploration = LearningConfig::Exploration::kEpsilonGreedy;
  } else {
    throw InputError(path, "exploration must be 'softmax' or 'epsilon', got '" + expl + "'");
  }
  c.tau0 = YamlGet<double>(doc, "tau0", path);
  c.tau_decay = YamlGet<double>(doc, "tau_decay", path);
  c.epsilon = YamlGet<double>(doc, "epsilon", path);
  c.min_alpha = YamlGet<double>(doc, "min_alpha", path);
  // Files without `reward` predate the truth reward: the measured one.
  c.reward = ParseReward(YamlGet<std::string>(doc, "reward", path, std::string("measured")), path + ": reward");
  // Files without `update` predate the Monte Carlo rule: the paper's Q-learning.
  c.update = ParseUpdate(YamlGet<std::string>(doc, "update", path, std::string("q_learning")), path + ": update");
  c.shaping_trials_per_length = YamlGet<int>(doc, "shaping_trials_per_length", path);
  c.training_trials = YamlGet<int>(doc, "training_trials", path);
  c.Validate(path);

  LearnerState st{QTable(c)};
  st.trials_done = YamlGet<int64_t>(doc, "trials_done", path);
  if (st.trials_done < 0) throw InputError(path, "trials_done is negative");
  st.seed = YamlGet<uint64_t>(doc, "seed", path);
  st.scenario = YamlGet<std::string>(doc, "scenario", path, std::string());
  st.matcher = ParseMatcherKind(YamlGet<std::string>(doc, "matcher", path, "dense"), path + ": matcher");
  st.explorer_rng = YamlGet<std::string>(doc, "explorer_rng", path);
  const size_t ns = st.table.num_states(), na = st.table.num_actions();
  if (YamlGet<size_t>(doc, "num_states", path) != ns || YamlGet<size_t>(doc, "num_actions", path) != na) {
    throw InputError(path, "num_states/num_actions do not match the table's configuration");
  }
  st.table.raw_q() = ReadList<double>(doc, "q", path, ns * na);
  st.table.raw_visits_sa() = ReadList<uint32_t>(doc, "visits_sa", path, ns * na);
  st.table.raw_visits_s() = ReadList<uint32_t>(doc, "visits_s", path, ns);
  return st;
}

// Alike RequireCalibrationMatcher (rig/calibrator.cpp) on purpose: each file
// kind words its mismatch and its remedy (train / calibrate) its own way.
void RequireMatcher(const LearnerState& state, MatcherKind wanted, const std::string& path) {
  if (state.matcher == wanted) return;
  throw InputError(path, fmt::format("was learned with matcher '{}', refusing to use it with matcher '{}' (train a table "
                                     "with --matcher {}, or select matcher '{}')",
                                     ToString(state.matcher), ToString(wanted), ToString(wanted), ToString(state.matcher)));
}

void RequireCompatible(const LearningConfig& file, const LearningConfig& wanted, const std::string& path) {
  auto fail = [&](const std::string& what) {
    throw InputError(path, "was made with a different " + what + " than requested; refusing to mix (use another output file)");
  };
  if (file.max_cycles != wanted.max_cycles) fail(fmt::format("K ({} vs {})", file.max_cycles, wanted.max_cycles));
  if (!(file.actions == wanted.actions)) {
    throw InputError(path, "holds " + file.actions.Describe() + ", but " + wanted.actions.Describe() +
                               " was requested; refusing to mix (use another output file, or the file's action set)");
  }
  if (file.quantizer.edges_px != wanted.quantizer.edges_px) fail("|p| quantisation");
  if (file.state_has_executed != wanted.state_has_executed) fail("state layout (cycles-executed variable)");
  if (file.reward != wanted.reward) fail("reward (" + ToString(file.reward) + " vs " + ToString(wanted.reward) + ")");
  if (file.update != wanted.update) fail("update rule (" + ToString(file.update) + " vs " + ToString(wanted.update) + ")");
}

}  // namespace verge
