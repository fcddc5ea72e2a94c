// Utility of a budget, from a performance profile (paper section 5.2: the
// scheduler needs the success rate r and the accuracy distribution).
//
// One rule scores one outcome of a grant: s = 1 if it succeeded (p and p'
// adjacent at the end) else 0, its final p in columns (the profiles'
// accuracy histograms count it in bins of accuracy_bin_cols columns: one
// pixel for the vergence evaluator's), k the cycles executed:
//
//   success    u = s
//   accuracy   u = s * a(p),   a(p) = 1 / (1 + |p| / c)   (c = accuracy_scale_cols, 1)
//   expression u = f(s, s * a(p), k), f an expression of the variables r
//              (= s), acc (= s a(p)) and k, e.g. "0.7*r + 0.3*acc" or
//              "acc - 0.01*k": numbers, + - * / ^, parentheses and min(a,b),
//              max(a,b), sqrt(x), exp(x), log(x).
//
// and a grant that executed no cycle achieves u = f(0, 0, 0) = U(0), whatever
// it reports. The scheduler plans with the expected utility of a budget,
//
//   U(k) = E[u | k] = (1 - r(k)) u(fail, k) + r(k) sum_p h_k(p) u(success, p, k)
//
// over the profile's success rate and its accuracy histogram h_k (the
// distribution of p given success); for `accuracy` that is
// acc(k) = r(k) E[a(p) | success], and for an f linear in (r, acc) it is
// f(r(k), acc(k), k). Without a histogram, p given success is taken as
// |p| = sigma_c. The realised utility of an outcome is u of that outcome
// (Realised): the same function, so that a calibrated profile predicts the
// mean realised utility.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "profiles/performance_profile.h"

namespace verge::sched {

class UtilityFunction {
 public:
  enum class Kind { kSuccessRate, kAccuracy, kExpression };

  // Success rate.
  UtilityFunction();
  // Throws InputError naming `where` on a bad expression (unknown name,
  // syntax error), with the column.
  static UtilityFunction Expression(const std::string& text, const std::string& where, double accuracy_scale_cols = 1.0);
  static UtilityFunction Accuracy(double accuracy_scale_cols = 1.0);
  // YAML: `success`, `accuracy`, or {kind: success|accuracy|expression,
  // expression: "...", accuracy_scale_cols: 1}.
  static UtilityFunction FromYaml(const YAML::Node& node, const std::string& where);

  Kind kind() const { return kind_; }
  std::string Describe() const;

  // f(r, acc, k) of the kind (success: r; accuracy: acc).
  double Eval(double r, double acc, int k) const;
  // Accuracy score a(p) of one final column p.
  double AccuracyScore(double p_cols) const;
  // The rule: u of one outcome (success, final column p, cycles executed k);
  // k <= 0 is U(0).
  double OfOutcome(bool success, double p_cols, int cycles) const;
  // E[u] of `cycles` cycles whose outcomes follow budget `b` (r and the
  // accuracy histogram).
  double Expected(const BudgetStats& b, int cycles) const;
  // U(k) = Expected(budget min(k, K), k) for k = 0..max_k (max_k < 0: the
  // profile's K); U(0) = OfOutcome(false, 0, 0).
  std::vector<double> Curve(const PerformanceProfile& p, int max_k = -1) const;
  // The realised utility of one outcome: OfOutcome with the final column
  // rounded to a whole column (what the histograms count).
  double Realised(bool success, double final_p_cols, int cycles) const;

 private:
  struct Op {
    enum Code : uint8_t { kNum, kR, kAcc, kK, kAdd, kSub, kMul, kDiv, kPow, kNeg, kMin, kMax, kSqrt, kExp, kLog } code;
    double value = 0.0;
  };
  Kind kind_ = Kind::kSuccessRate;
  double scale_cols_ = 1.0;
  std::string text_;
  std::vector<Op> program_;  // postfix
  friend class ExpressionParser;
};

}  // namespace verge::sched
