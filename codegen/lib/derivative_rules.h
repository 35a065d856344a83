//===- derivative_rules.h - The derivative of every supported intrinsic ----===//
//
// One table, one entry per math function: its name, its arity and the partial derivative with respect to
// each argument, written as a C++ expression template in which `$0`, `$1` stand for the arguments and `$r`
// for the function's value. The tangent of `f(a, b)` is `∂f/∂a · ad + ∂f/∂b · bd`. The transformer only
// substitutes plain names or literals into the templates, so they need no extra parentheses.
//
// Kinks follow one documented rule: the derivative is that of the branch the primal value takes.
//   abs(x), fabs(x)  : +1 for x >= 0 (so +1 at 0), -1 below.
//   fmin/min(a, b)   : the result is `b < a ? b : a`, so at a tie the derivative is that of `a`.
//   fmax/max(a, b)   : the result is `a < b ? b : a`, so at a tie the derivative is that of `a`.
// Where the derivative is infinite or undefined (sqrt, cbrt and hypot at 0, asin and acos at ±1, log at 0,
// pow(a, b) with an active exponent and a <= 0), the generated code produces inf or NaN, as the
// mathematics does; it never substitutes a finite value silently.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <string>
#include <vector>

#include "code_text.h"

namespace frontier::ad {

struct PartialRule {
  std::string expression;  // in terms of $0, $1, $r
  int prec;                // precedence of its top-level operator
  bool negative = false;   // the partial is minus `expression`
};

struct DerivativeRule {
  std::string name;
  int arity;
  std::vector<PartialRule> partials;  // one per argument
  bool uses_result() const;
};

/// The rule for the math function `name` taking `arity` floating-point arguments, or null.
const DerivativeRule* find_derivative_rule(const std::string& name, int arity);

/// Every function name that may appear in generated code unqualified after `using std::name;`.
const std::vector<std::string>& intrinsic_names();

/// Substitutes the argument and result names into a partial's expression.
Code instantiate_partial(const PartialRule& rule, const std::vector<Code>& args, const Code& result);

}  // namespace frontier::ad
