#include "dds/convert.h"

#include <fmt/format.h>

#include "common/error.h"

namespace verge::dds {
namespace {

eprosima::fastrtps::fixed_string<64> Name(const std::string& field, const std::string& value) {
  if (value.size() > msg::kMaxNameLength) {
    throw InputError("PerformanceProfile." + field,
                     fmt::format("'{}' has {} characters, more than {}", value, value.size(), msg::kMaxNameLength));
  }
  return eprosima::fastrtps::fixed_string<64>(value);
}

}  // namespace

msg::PerformanceProfile ToMsg(const PerformanceProfile& profile) {
  msg::PerformanceProfile out;
  out.task(Name("task", profile.task));
  out.policy(Name("policy", profile.policy));
  out.condition(Name("condition", profile.condition));
  out.serving(profile.serving);
  out.computed_at_unix_s(profile.computed_at_unix_s);
  out.column_px(profile.column_px);
  if (profile.budgets.size() > msg::kMaxBudgets) {
    throw InputError("PerformanceProfile.budgets",
                     fmt::format("{} budgets, more than {}", profile.budgets.size(), msg::kMaxBudgets));
  }
  auto& budgets = out.budgets();
  budgets.reserve(profile.budgets.size());
  for (size_t i = 0; i < profile.budgets.size(); ++i) {
    const BudgetStats& b = profile.budgets[i];
    if (b.accuracy_hist.size() > msg::kMaxHistBins) {
      throw InputError(fmt::format("PerformanceProfile.budgets[{}].accuracy_hist", i),
                       fmt::format("{} bins, more than {}", b.accuracy_hist.size(), msg::kMaxHistBins));
    }
    msg::BudgetStats m;
    // Field by field, alike FromMsg's copy below on purpose: one line per IDL field.
    m.k(static_cast<uint16_t>(b.k));
    m.success_rate(b.success_rate);
    m.success_ci_low(b.success_ci_low);
    m.success_ci_high(b.success_ci_high);
    m.sigma_c(b.sigma_c);
    m.sigma_c_ci_low(b.sigma_c_ci_low);
    m.sigma_c_ci_high(b.sigma_c_ci_high);
    m.accuracy_hist_min_bin(b.accuracy_hist_min_bin);
    m.accuracy_bin_cols(b.accuracy_bin_cols);
    m.accuracy_hist(std::vector<uint32_t>(b.accuracy_hist.begin(), b.accuracy_hist.end()));
    m.cycle_mean_s(b.cycle_mean_s);
    m.cycle_p50_s(b.cycle_p50_s);
    m.cycle_p90_s(b.cycle_p90_s);
    m.cycle_max_s(b.cycle_max_s);
    m.dropped_fraction(b.dropped_fraction);
    m.trials(b.trials);
    budgets.push_back(std::move(m));
  }
  return out;
}

PerformanceProfile FromMsg(const msg::PerformanceProfile& in) {
  PerformanceProfile out;
  out.task = in.task().to_string();
  out.policy = in.policy().to_string();
  out.condition = in.condition().to_string();
  out.serving = in.serving();
  out.computed_at_unix_s = in.computed_at_unix_s();
  out.column_px = in.column_px();
  out.budgets.reserve(in.budgets().size());
  for (const auto& m : in.budgets()) {
    BudgetStats b;
    // Field by field, alike ToMsg's copy above on purpose: one line per IDL field.
    b.k = m.k();
    b.success_rate = m.success_rate();
    b.success_ci_low = m.success_ci_low();
    b.success_ci_high = m.success_ci_high();
    b.sigma_c = m.sigma_c();
    b.sigma_c_ci_low = m.sigma_c_ci_low();
    b.sigma_c_ci_high = m.sigma_c_ci_high();
    b.accuracy_hist_min_bin = m.accuracy_hist_min_bin();
    b.accuracy_bin_cols = m.accuracy_bin_cols();
    b.accuracy_hist.assign(m.accuracy_hist().begin(), m.accuracy_hist().end());
    b.cycle_mean_s = m.cycle_mean_s();
    b.cycle_p50_s = m.cycle_p50_s();
    b.cycle_p90_s = m.cycle_p90_s();
    b.cycle_max_s = m.cycle_max_s();
    b.dropped_fraction = m.dropped_fraction();
    b.trials = m.trials();
    out.budgets.push_back(std::move(b));
  }
  return out;
}

}  // namespace verge::dds
