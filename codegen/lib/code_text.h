//===- code_text.h - C++ expression text with its precedence ---------------===//
//
// The transformer prints every expression again (it never copies source text), so that types can be
// rewritten to the scalar template parameter `T` and calls redirected to generated routines. A `Code` is
// the printed text of an expression together with the precedence of its top-level operator, so that
// parentheses are added exactly where the grammar needs them and the output reads like hand-written C++.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <string>
#include <utility>

namespace frontier::ad {

/// C++ operator precedence, smaller binds tighter (the numbering of the C++ reference tables).
enum Precedence : int {
  kPrimary = 1,         // names, literals, calls, subscripts, parenthesised expressions
  kUnary = 3,           // -x, !x, casts written as static_cast are primary
  kMultiplicative = 5,  // * / %
  kAdditive = 6,        // + -
  kRelational = 9,      // < <= > >=
  kEquality = 10,       // == !=
  kLogicalAnd = 14,
  kLogicalOr = 15,
  kConditional = 16,  // ?: and assignments
};

/// Printed expression. `is_t` says whether its value has the scalar template type `T` in the generated
/// code (it depends on a T-typed variable), so that a temporary holding it is declared with the right type.
struct Code {
  std::string text;
  int prec = kPrimary;
  bool is_t = false;

  static Code atom(std::string t, bool is_t = false) { return Code{std::move(t), kPrimary, is_t}; }

  /// The text, parenthesised when its operator binds less tightly than `max_prec` allows.
  std::string at(int max_prec) const { return prec > max_prec ? "(" + text + ")" : text; }

  bool is_literal(const char* value) const { return text == value; }
};

/// `a op b` for a left-associative binary operator of precedence `prec`.
inline Code binary(const Code& a, const char* op, const Code& b, int prec) {
  return Code{a.at(prec) + " " + op + " " + b.at(prec - 1), prec, a.is_t || b.is_t};
}

inline Code negate(const Code& a) { return Code{"-" + a.at(kUnary), kUnary, a.is_t}; }

}  // namespace frontier::ad
