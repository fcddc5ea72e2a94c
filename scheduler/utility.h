// Utility of a budget, from a performance profile (paper section 5.2: the
// success rate r and the accuracy distribution).
//
//   success   U(k) = r(k)
//   accuracy  U(k) = acc(k) = r(k) * E[ 1 / (1 + |p| / s) | success ]
//             from the accuracy histogram of final columns p (s = scale in
//             columns, default 1; failures score 0). Without a histogram,
//             |p| is taken as sigma_c.
//   expression U(k) = f(r, acc, k), e.g. "0.7*r + 0.3*acc" or "r - 0.01*k":
//             numbers, the variables r, acc, k, + - * / ^, parentheses and
//             min(a,b), max(a,b), sqrt(x), exp(x), log(x).
//
// U(0) = f(0, 0, 0): no cycles, no improvement. The realised utility of an
// outcome is f(1 or 0, its accuracy score, cycles executed).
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

  double Eval(double r, double acc, int k) const;
  // Expected accuracy score acc(k) of one budget.
  double ExpectedAccuracy(const BudgetStats& b) const;
  // Accuracy score of one final column p.
  double AccuracyScore(double p_cols) const;
  // U(k) for k = 0..max_k (max_k < 0: the profile's K).
  std::vector<double> Curve(const PerformanceProfile& p, int max_k = -1) const;
  // The realised utility of one outcome.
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
