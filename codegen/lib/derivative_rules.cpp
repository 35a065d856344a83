//===- derivative_rules.cpp - The derivative table ------------------------===//
#include "derivative_rules.h"

namespace frontier::ad {
namespace {

// clang-format off
const std::vector<DerivativeRule>& table() {
  static const std::vector<DerivativeRule> rules = {
      // name    arity  partials (∂/∂$0, ∂/∂$1)
      {"sin",   1, {{"cos($0)", kPrimary}}},                                  // (sin a)' = cos a
      {"cos",   1, {{"sin($0)", kPrimary, true}}},                            // (cos a)' = -sin a
      {"tan",   1, {{"1 + $r * $r", kAdditive}}},                             // (tan a)' = 1 + tan² a
      {"asin",  1, {{"1 / sqrt(1 - $0 * $0)", kMultiplicative}}},             // 1/√(1-a²)
      {"acos",  1, {{"1 / sqrt(1 - $0 * $0)", kMultiplicative, true}}},       // -1/√(1-a²)
      {"atan",  1, {{"1 / (1 + $0 * $0)", kMultiplicative}}},                 // 1/(1+a²)
      {"atan2", 2, {{"$1 / ($0 * $0 + $1 * $1)", kMultiplicative},            // atan2(y, x): x/(x²+y²)
                    {"$0 / ($0 * $0 + $1 * $1)", kMultiplicative, true}}},    //             -y/(x²+y²)
      {"sinh",  1, {{"cosh($0)", kPrimary}}},
      {"cosh",  1, {{"sinh($0)", kPrimary}}},
      {"tanh",  1, {{"1 - $r * $r", kAdditive}}},                             // 1 - tanh² a
      {"exp",   1, {{"$r", kPrimary}}},                                       // e^a
      {"log",   1, {{"1 / $0", kMultiplicative}}},
      {"log10", 1, {{"1 / ($0 * M_LN10)", kMultiplicative}}},
      {"sqrt",  1, {{"0.5 / $r", kMultiplicative}}},                          // 1/(2√a)
      {"cbrt",  1, {{"1 / (3 * $r * $r)", kMultiplicative}}},                 // 1/(3 ∛a²)
      {"pow",   2, {{"$1 * pow($0, $1 - 1)", kMultiplicative},                // b a^(b-1)
                    {"$r * log($0)", kMultiplicative}}},                      // a^b ln a
      {"hypot", 2, {{"$0 / $r", kMultiplicative}, {"$1 / $r", kMultiplicative}}},
      {"fabs",  1, {{"$0 >= 0 ? 1.0 : -1.0", kConditional}}},
      {"abs",   1, {{"$0 >= 0 ? 1.0 : -1.0", kConditional}}},
      {"fmin",  2, {{"$1 < $0 ? 0.0 : 1.0", kConditional}, {"$1 < $0 ? 1.0 : 0.0", kConditional}}},
      {"min",   2, {{"$1 < $0 ? 0.0 : 1.0", kConditional}, {"$1 < $0 ? 1.0 : 0.0", kConditional}}},
      {"fmax",  2, {{"$0 < $1 ? 0.0 : 1.0", kConditional}, {"$0 < $1 ? 1.0 : 0.0", kConditional}}},
      {"max",   2, {{"$0 < $1 ? 0.0 : 1.0", kConditional}, {"$0 < $1 ? 1.0 : 0.0", kConditional}}},
  };
  return rules;
}
// clang-format on

}  // namespace

bool DerivativeRule::uses_result() const {
  for (const PartialRule& p : partials) {
    if (p.expression.find("$r") != std::string::npos) return true;
  }
  return false;
}

const DerivativeRule* find_derivative_rule(const std::string& name, int arity) {
  for (const DerivativeRule& rule : table()) {
    if (rule.name == name && rule.arity == arity) return &rule;
  }
  return nullptr;
}

const std::vector<std::string>& intrinsic_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const DerivativeRule& rule : table()) all.push_back(rule.name);
    return all;
  }();
  return names;
}

Code instantiate_partial(const PartialRule& rule, const std::vector<Code>& args, const Code& result) {
  std::string out;
  bool is_t = false;
  const std::string& e = rule.expression;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i] == '$' && i + 1 < e.size()) {
      const char c = e[i + 1];
      const Code& sub = c == 'r' ? result : args.at(static_cast<std::size_t>(c - '0'));
      out += sub.at(kPrimary);
      is_t = is_t || sub.is_t;
      ++i;
    } else {
      out += e[i];
    }
  }
  return Code{out, rule.prec, is_t};
}

}  // namespace frontier::ad
