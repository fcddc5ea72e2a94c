#include "profiles/profile_file.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "common/checksummed_file.h"
#include "common/error.h"
#include "common/yaml_util.h"

namespace verge {

std::string ValidateProfile(const PerformanceProfile& p, int max_budgets, int max_hist_bins) {
  if (p.task.empty() || p.task.size() > 64) return "task name must have 1..64 characters";
  if (p.policy.empty() || p.policy.size() > 64) return "policy name must have 1..64 characters";
  if (p.condition.size() > 64) return "condition must have at most 64 characters";
  if (p.budgets.empty() || p.max_k() > max_budgets) return fmt::format("needs 1..{} budgets, has {}", max_budgets, p.max_k());
  if (!std::isfinite(p.computed_at_unix_s)) return "computed_at is not finite";
  if (!(p.column_px >= 1e-3 && p.column_px <= 1024)) return fmt::format("column_px {} is not in [0.001, 1024]", p.column_px);
  for (size_t i = 0; i < p.budgets.size(); ++i) {
    const BudgetStats& b = p.budgets[i];
    if (b.k != int(i) + 1) return fmt::format("budget {} has k = {}, expected {}", i, b.k, i + 1);
    const double probs[] = {b.success_rate, b.success_ci_low, b.success_ci_high, b.dropped_fraction};
    for (double v : probs) {
      if (!(v >= 0 && v <= 1)) return fmt::format("k = {}: a rate is outside [0, 1] or NaN", b.k);
    }
    const double nonneg[] = {b.sigma_c, b.sigma_c_ci_low, b.sigma_c_ci_high, b.cycle_mean_s,
                             b.cycle_p50_s, b.cycle_p90_s, b.cycle_max_s};
    for (double v : nonneg) {
      if (!(v >= 0) || !std::isfinite(v)) return fmt::format("k = {}: a deviation or duration is negative or not finite", b.k);
    }
    if (int(b.accuracy_hist.size()) > max_hist_bins) return fmt::format("k = {}: histogram too large", b.k);
    if (std::abs(b.accuracy_hist_min_bin) > 10000) return fmt::format("k = {}: histogram start out of range", b.k);
    if (!(b.accuracy_bin_cols >= 1e-3 && b.accuracy_bin_cols <= 1)) {
      return fmt::format("k = {}: hist_bin_cols {} is not in [0.001, 1]", b.k, b.accuracy_bin_cols);
    }
  }
  return "";
}

void SaveProfiles(const std::string& path, const std::vector<PerformanceProfile>& profiles) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "profiles" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : profiles) {
    e << YAML::BeginMap;
    e << YAML::Key << "task" << YAML::Value << p.task;
    e << YAML::Key << "policy" << YAML::Value << p.policy;
    e << YAML::Key << "condition" << YAML::Value << p.condition;
    e << YAML::Key << "serving" << YAML::Value << p.serving;
    e << YAML::Key << "computed_at_unix_s" << YAML::Value << fmt::format("{:.3f}", p.computed_at_unix_s);
    e << YAML::Key << "column_px" << YAML::Value << p.column_px;
    e << YAML::Key << "budgets" << YAML::Value << YAML::BeginSeq;
    for (const auto& b : p.budgets) {
      e << YAML::Flow << YAML::BeginMap;
      e << YAML::Key << "k" << YAML::Value << b.k;
      auto num = [&](const char* key, double v) { e << YAML::Key << key << YAML::Value << fmt::format("{:.6g}", v); };
      num("r", b.success_rate);
      num("r_low", b.success_ci_low);
      num("r_high", b.success_ci_high);
      num("sigma_c", b.sigma_c);
      num("sigma_c_low", b.sigma_c_ci_low);
      num("sigma_c_high", b.sigma_c_ci_high);
      num("cycle_mean_s", b.cycle_mean_s);
      num("cycle_p50_s", b.cycle_p50_s);
      num("cycle_p90_s", b.cycle_p90_s);
      num("cycle_max_s", b.cycle_max_s);
      num("dropped_fraction", b.dropped_fraction);
      e << YAML::Key << "trials" << YAML::Value << b.trials;
      e << YAML::Key << "hist_min_bin" << YAML::Value << b.accuracy_hist_min_bin;
      e << YAML::Key << "hist_bin_cols" << YAML::Value << b.accuracy_bin_cols;
      e << YAML::Key << "hist" << YAML::Value << YAML::Flow << b.accuracy_hist;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  WriteChecksummedYaml(path, "verge-profiles", kProfilesFileVersion, std::string(e.c_str()) + "\n");
}

std::vector<PerformanceProfile> LoadProfiles(const std::string& path) {
  const YAML::Node doc = ReadChecksummedYaml(path, "verge-profiles", kProfilesFileVersion);
  const YAML::Node list = doc["profiles"];
  if (!list || !list.IsSequence()) throw InputError(path, "missing list 'profiles'");
  std::vector<PerformanceProfile> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string where = fmt::format("{}: profiles[{}]", path, i);
    PerformanceProfile p;
    p.task = YamlGet<std::string>(n, "task", where);
    p.policy = YamlGet<std::string>(n, "policy", where);
    p.condition = YamlGet<std::string>(n, "condition", where, std::string());
    p.serving = YamlGet<bool>(n, "serving", where, false);
    p.computed_at_unix_s = YamlGet<double>(n, "computed_at_unix_s", where, 0.0);
    p.column_px = YamlGet<double>(n, "column_px", where, 8.0);
    const YAML::Node budgets = n["budgets"];
    if (!budgets || !budgets.IsSequence()) throw InputError(where, "missing list 'budgets'");
    for (const auto& bn : budgets) {
      BudgetStats b;
      b.k = YamlGet<int>(bn, "k", where);
      b.success_rate = YamlGet<double>(bn, "r", where);
      b.success_ci_low = YamlGet<double>(bn, "r_low", where, b.success_rate);
      b.success_ci_high = YamlGet<double>(bn, "r_high", where, b.success_rate);
      b.sigma_c = YamlGet<double>(bn, "sigma_c", where, 0.0);
      b.sigma_c_ci_low = YamlGet<double>(bn, "sigma_c_low", where, b.sigma_c);
      b.sigma_c_ci_high = YamlGet<double>(bn, "sigma_c_high", where, b.sigma_c);
      b.cycle_mean_s = YamlGet<double>(bn, "cycle_mean_s", where, 0.0);
      b.cycle_p50_s = YamlGet<double>(bn, "cycle_p50_s", where, 0.0);
      b.cycle_p90_s = YamlGet<double>(bn, "cycle_p90_s", where, 0.0);
      b.cycle_max_s = YamlGet<double>(bn, "cycle_max_s", where, 0.0);
      b.dropped_fraction = YamlGet<double>(bn, "dropped_fraction", where, 0.0);
      b.trials = YamlGet<uint32_t>(bn, "trials", where, 0u);
      // Files before sub-column bins: `hist_min_col`, whole columns.
      if (bn["hist_min_bin"] && bn["hist_min_col"]) throw InputError(where, "has both hist_min_bin and hist_min_col");
      b.accuracy_hist_min_bin = bn["hist_min_col"] ? YamlGet<int>(bn, "hist_min_col", where)
                                                   : YamlGet<int>(bn, "hist_min_bin", where, 0);
      b.accuracy_bin_cols = bn["hist_min_col"] ? 1.0 : YamlGet<double>(bn, "hist_bin_cols", where, 1.0);
      if (bn["hist"]) {
        try {
          b.accuracy_hist = bn["hist"].as<std::vector<uint32_t>>();
        } catch (const YAML::Exception&) {
          throw InputError(where, "'hist' must be a list of counts");
        }
      }
      p.budgets.push_back(std::move(b));
    }
    if (const std::string why = ValidateProfile(p); !why.empty()) throw InputError(where, why);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace verge
