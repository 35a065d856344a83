//===- activity.h - Which variables carry a type T, and which a tangent ---===//
//
// Two flow-insensitive analyses over one function body, both conservative (they may mark too much, never too
// little, so a derivative is never silently dropped):
//
//  * Scalar typing. A floating-point variable has type `T` in the generated code when it is a parameter,
//    has the template's scalar type, or receives a value that depends on a `T` variable; any other variable
//    keeps its declared type (a `constexpr double` link length stays a `double`).
//  * Activity (Tapenade's sense). A variable is *varied* when its value depends on an independent input, and
//    *useful* when it influences a dependent output; it is *active*, and gets a tangent, when it is both.
//    Parameters are active exactly when the caller gives them a tangent (the activity pattern).
//
// Every assignment `x = e`, `x op= e`, initialisation and `return e` is an edge from the variables that e's
// floating-point value is computed from to x (array elements are not told apart). A call to a function of
// the translation unit links all its floating-point arguments to all its floating-point output arguments.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <set>
#include <vector>

#include "clang/AST/Decl.h"
#include "clang/AST/Expr.h"

namespace frontier::ad {

/// Which parameters of a routine have a tangent, and whether its return value has one.
struct ActivityPattern {
  std::vector<bool> params;
  bool result = false;

  bool any() const;
  bool operator<(const ActivityPattern& o) const {
    return params != o.params ? params < o.params : result < o.result;
  }
};

/// True for a floating-point type, or a pointer, array or reference to one.
bool has_floating_values(clang::QualType type);
/// True for a non-const pointer or reference to floating-point values, or a non-const array of them.
bool is_output_parameter(const clang::ParmVarDecl* param);

class FunctionActivity {
 public:
  /// `is_scalar_type` recognises the template's scalar type (see transformer.h).
  FunctionActivity(const clang::FunctionDecl* fn, bool (*is_scalar_type)(clang::QualType));

  /// The variables varied by the parameters flagged in `seeds`.
  std::set<const clang::VarDecl*> varied(const std::vector<bool>& seeds) const;

  /// Computes activity for `pattern`; after it, `is_active` answers.
  void compute(const ActivityPattern& pattern);

  bool is_t_typed(const clang::VarDecl* var) const { return t_typed_.count(var) != 0; }
  bool is_active(const clang::VarDecl* var) const { return active_.count(var) != 0; }
  /// True when the function's return value depends on the flagged parameters.
  bool result_varied(const std::vector<bool>& seeds) const;

 private:
  struct Edge {
    const clang::VarDecl* target;  // null: the return value
    std::vector<const clang::VarDecl*> sources;
    bool from_call = false;  // target is an output argument of a call
    bool t_call = false;     // the value comes from a routine returning T
  };
  void collect();

  const clang::FunctionDecl* fn_;
  bool (*is_scalar_type_)(clang::QualType);
  std::vector<Edge> edges_;
  std::vector<const clang::VarDecl*> call_outputs_;
  std::set<const clang::VarDecl*> t_typed_;
  std::set<const clang::VarDecl*> active_;
};

/// The base variable of an lvalue such as `x`, `a[i]` or `*p`, or null when it is none of these.
const clang::VarDecl* base_variable(const clang::Expr* e);

/// The function of the translation unit (with a body) that `call` calls, or null for anything else.
const clang::FunctionDecl* user_callee(const clang::CallExpr* call);

/// The variables whose floating-point values `e`'s floating-point value is computed from.
void collect_sources(const clang::Expr* e, std::vector<const clang::VarDecl*>& out);

}  // namespace frontier::ad
