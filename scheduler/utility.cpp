#include "scheduler/utility.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "common/error.h"
#include "common/yaml_util.h"

namespace verge::sched {

// Recursive descent over  expr := term (('+'|'-') term)* ; term := unary
// (('*'|'/') unary)* ; unary := '-' unary | power ; power := atom ('^' unary)? ;
// atom := number | name | name '(' expr (',' expr)? ')' | '(' expr ')'.
class ExpressionParser {
 public:
  using Op = UtilityFunction::Op;
  ExpressionParser(const std::string& text, const std::string& where) : s_(text), where_(where) {}

  std::vector<Op> Parse() {
    Expr();
    Skip();
    if (pos_ != s_.size()) Fail(fmt::format("unexpected '{}'", s_[pos_]));
    return std::move(out_);
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(where_, fmt::format("expression \"{}\": {} at column {}", s_, what, pos_ + 1));
  }
  void Skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool Eat(char c) {
    Skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void Emit(Op::Code c, double v = 0.0) { out_.push_back(Op{c, v}); }
  void Expr() { LeftAssociative(&ExpressionParser::Term, '+', Op::kAdd, '-', Op::kSub); }
  void Term() { LeftAssociative(&ExpressionParser::Unary, '*', Op::kMul, '/', Op::kDiv); }
  // operand ((a | b) operand)*, each operator emitted after its right operand.
  void LeftAssociative(void (ExpressionParser::*operand)(), char a, Op::Code op_a, char b, Op::Code op_b) {
    (this->*operand)();
    while (true) {
      if (Eat(a)) { (this->*operand)(); Emit(op_a); }
      else if (Eat(b)) { (this->*operand)(); Emit(op_b); }
      else return;
    }
  }
  void Unary() {
    if (Eat('-')) { Unary(); Emit(Op::kNeg); return; }
    if (Eat('+')) { Unary(); return; }
    Atom();
    if (Eat('^')) { Unary(); Emit(Op::kPow); }
  }
  void Atom() {
    Skip();
    if (pos_ >= s_.size()) Fail("unexpected end");
    if (Eat('(')) {
      Expr();
      if (!Eat(')')) Fail("expected ')'");
      return;
    }
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      size_t used = 0;
      double v = 0;
      try {
        v = std::stod(s_.substr(pos_), &used);
      } catch (const std::exception&) {
        Fail("bad number");
      }
      pos_ += used;
      Emit(Op::kNum, v);
      return;
    }
    if (!std::isalpha(static_cast<unsigned char>(c))) Fail(fmt::format("unexpected '{}'", c));
    const size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    const std::string name = s_.substr(start, pos_ - start);
    if (name == "r") return Emit(Op::kR);
    if (name == "acc") return Emit(Op::kAcc);
    if (name == "k") return Emit(Op::kK);
    struct Fn { const char* name; int args; Op::Code code; };
    static const Fn kFns[] = {{"min", 2, Op::kMin}, {"max", 2, Op::kMax}, {"sqrt", 1, Op::kSqrt},
                              {"exp", 1, Op::kExp}, {"log", 1, Op::kLog}};
    for (const auto& f : kFns) {
      if (name != f.name) continue;
      if (!Eat('(')) Fail("expected '(' after " + name);
      Expr();
      if (f.args == 2) {
        if (!Eat(',')) Fail("expected ',' in " + name);
        Expr();
      }
      if (!Eat(')')) Fail("expected ')'");
      return Emit(f.code);
    }
    pos_ = start;
    Fail("unknown name '" + name + "' (variables r, acc, k; functions min, max, sqrt, exp, log)");
  }

  const std::string& s_;
  const std::string& where_;
  size_t pos_ = 0;
  std::vector<Op> out_;
};

UtilityFunction::UtilityFunction() = default;

UtilityFunction UtilityFunction::Expression(const std::string& text, const std::string& where, double scale) {
  UtilityFunction u;
  u.kind_ = Kind::kExpression;
  u.text_ = text;
  u.scale_cols_ = scale;
  u.program_ = ExpressionParser(text, where).Parse();
  for (double r : {0.0, 0.5, 1.0}) {
    if (!std::isfinite(u.Eval(r, r, 1))) throw InputError(where, "expression \"" + text + "\" is not finite at r = acc = " + fmt::format("{}", r));
  }
  if (!std::isfinite(u.Eval(0, 0, 0))) throw InputError(where, "expression \"" + text + "\" is not finite at r = acc = k = 0 (U(0))");
  return u;
}

UtilityFunction UtilityFunction::Accuracy(double scale) {
  UtilityFunction u;
  u.kind_ = Kind::kAccuracy;
  u.scale_cols_ = scale;
  return u;
}

UtilityFunction UtilityFunction::FromYaml(const YAML::Node& node, const std::string& where) {
  if (!node || node.IsNull()) return UtilityFunction();
  std::string kind;
  double scale = 1.0;
  std::string text;
  if (node.IsScalar()) {
    kind = node.as<std::string>();
  } else {
    RejectUnknownKeys(node, {"kind", "expression", "accuracy_scale_cols"}, where);
    kind = YamlGet<std::string>(node, "kind", where, node["expression"] ? std::string("expression") : std::string("success"));
    scale = RequireInRange(YamlGet<double>(node, "accuracy_scale_cols", where, 1.0), 1e-6, 1e6, where + ": accuracy_scale_cols");
    text = YamlGet<std::string>(node, "expression", where, std::string());
  }
  if (kind == "success") return UtilityFunction();
  if (kind == "accuracy") return Accuracy(scale);
  if (kind == "expression") {
    if (text.empty()) throw InputError(where, "kind 'expression' needs key 'expression'");
    return Expression(text, where + ": expression", scale);
  }
  throw InputError(where, "unknown utility kind '" + kind + "' (success, accuracy, expression)");
}

std::string UtilityFunction::Describe() const {
  switch (kind_) {
    case Kind::kSuccessRate: return "success";
    case Kind::kAccuracy: return "accuracy";
    case Kind::kExpression: return "expression(" + text_ + ")";
  }
  return "";
}

double UtilityFunction::Eval(double r, double acc, int k) const {
  switch (kind_) {
    case Kind::kSuccessRate: return r;
    case Kind::kAccuracy: return acc;
    case Kind::kExpression: break;
  }
  double stack[32];
  int top = 0;
  for (const Op& op : program_) {
    if (top >= 31) return std::nan("");
    switch (op.code) {
      case Op::kNum: stack[top++] = op.value; break;
      case Op::kR: stack[top++] = r; break;
      case Op::kAcc: stack[top++] = acc; break;
      case Op::kK: stack[top++] = k; break;
      case Op::kNeg: stack[top - 1] = -stack[top - 1]; break;
      case Op::kSqrt: stack[top - 1] = std::sqrt(stack[top - 1]); break;
      case Op::kExp: stack[top - 1] = std::exp(stack[top - 1]); break;
      case Op::kLog: stack[top - 1] = std::log(stack[top - 1]); break;
      default: {
        const double b = stack[--top];
        double& a = stack[top - 1];
        switch (op.code) {
          case Op::kAdd: a += b; break;
          case Op::kSub: a -= b; break;
          case Op::kMul: a *= b; break;
          case Op::kDiv: a /= b; break;
          case Op::kPow: a = std::pow(a, b); break;
          case Op::kMin: a = std::min(a, b); break;
          case Op::kMax: a = std::max(a, b); break;
          default: break;
        }
      }
    }
  }
  return top == 1 ? stack[0] : std::nan("");
}

double UtilityFunction::AccuracyScore(double p_cols) const { return 1.0 / (1.0 + std::abs(p_cols) / scale_cols_); }

double UtilityFunction::OfOutcome(bool success, double p_cols, int cycles) const {
  if (cycles <= 0) return Eval(0.0, 0.0, 0);
  return success ? Eval(1.0, AccuracyScore(p_cols), cycles) : Eval(0.0, 0.0, cycles);
}

// E[g(p) | success] over the budget's accuracy histogram (|p| = sigma_c without one).
template <typename G>
double OverAccuracy(const BudgetStats& b, G g) {
  double total = 0, sum = 0;
  for (size_t i = 0; i < b.accuracy_hist.size(); ++i) {
    const double n = b.accuracy_hist[i];
    total += n;
    if (n > 0) sum += n * g((b.accuracy_hist_min_bin + static_cast<int>(i)) * b.accuracy_bin_cols);
  }
  return total > 0 ? sum / total : g(b.sigma_c);
}

double UtilityFunction::Expected(const BudgetStats& b, int cycles) const {
  const double r = b.success_rate;
  const double given_success = OverAccuracy(b, [&](double p) { return OfOutcome(true, p, cycles); });
  return (1.0 - r) * OfOutcome(false, 0.0, cycles) + r * given_success;
}

std::vector<double> UtilityFunction::Curve(const PerformanceProfile& p, int max_k) const {
  if (max_k < 0) max_k = p.max_k();
  std::vector<double> u(static_cast<size_t>(max_k) + 1);
  u[0] = OfOutcome(false, 0.0, 0);
  for (int k = 1; k <= max_k; ++k)
    u[static_cast<size_t>(k)] = Expected(p.budgets[static_cast<size_t>(std::min(k, p.max_k()) - 1)], k);
  return u;
}

double UtilityFunction::Realised(bool success, double final_p_cols, int cycles) const {
  return OfOutcome(success, final_p_cols, cycles);
}

}  // namespace verge::sched
