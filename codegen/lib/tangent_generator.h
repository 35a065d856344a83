//===- tangent_generator.h - Multi-directional tangent routines -----------===//
//
// Writes, for a function of the translation unit and an activity pattern, its multi-directional tangent
// routine in Tapenade's conventions, as a C++ template on the scalar type `T`:
//
//   * each parameter with a tangent is followed by it (`x` then `xd`); a tangent is a flat array in which
//     direction k of element i is `xd[i * nbdirs + k]`; a non-void routine returns its primal value and
//     writes the tangent of that value to `NAME_retd`, placed just before the trailing `int nbdirs`;
//   * every statement that assigns an active variable becomes, in this order, the temporaries it needs,
//     one loop over the directions for the tangent (before the primal statement, which may overwrite its
//     inputs), and the primal statement;
//   * the partial derivatives of a statement are computed once, outside the loop over directions;
//   * a called function of the translation unit gets its own routine, specialised to which of its
//     arguments are active: `f_d`, then `f_d1`, ... for further patterns, and plain `f` (a copy templated
//     on `T`) where none is.
//
// Every construct the generator does not support is reported at its location as an error; the generator
// then goes on to report further errors, but its output must not be used.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <map>
#include <string>
#include <vector>

#include "activity.h"
#include "clang/AST/ASTContext.h"

namespace frontier::ad {

/// Reports user errors as Clang diagnostics (`file:line:col: error: ...`).
class Reporter {
 public:
  explicit Reporter(clang::DiagnosticsEngine& diags) : diags_(diags) {}
  void error(clang::SourceLocation loc, const std::string& message);
  bool failed() const { return failed_; }

 private:
  clang::DiagnosticsEngine& diags_;
  bool failed_ = false;
};

class TangentGenerator {
 public:
  TangentGenerator(clang::ASTContext& ctx, Reporter& reporter, bool (*scalar_type)(clang::QualType));

  /// The tangent of `fn` with respect to the flagged parameters; its outputs that depend on them get
  /// tangents too. Returns the routine's name.
  std::string require_tangent(const clang::FunctionDecl* fn, const std::vector<bool>& wrt);
  /// A copy of `fn` templated on `T`, without tangents.
  std::string require_primal(const clang::FunctionDecl* fn);
  /// The routine for `fn` and `pattern`, generated with its callees when new. `use` locates the call.
  /// `cleared` flags the parameters whose tangent is an output only (not given by the caller): the routine
  /// sets it to zero on entry, since the body may read it (as in `y += x`). Only the requested routine has
  /// such parameters; a callee's tangent arguments always hold the caller's tangents.
  std::string require(const clang::FunctionDecl* fn, const ActivityPattern& pattern, clang::SourceLocation use,
                      const std::vector<bool>& cleared = {});

  /// A namespace-scope constant used by generated code; returns its name.
  std::string require_global(const clang::VarDecl* var, clang::SourceLocation use);

  /// A comment to print above the routine generated for `fn`, its primal copy or (`tangent`) its tangents
  /// (each line is prefixed with `// `).
  void annotate(const clang::FunctionDecl* fn, bool tangent, const std::string& comment) {
    annotations_[{fn, tangent}] = comment;
  }

  /// The constants, then every routine, callees before their callers.
  std::string code() const;

  clang::ASTContext& context() { return ctx_; }
  Reporter& reporter() { return reporter_; }
  bool is_scalar_type(clang::QualType t) const { return is_scalar_type_(t); }
  bool (*scalar_type_predicate() const)(clang::QualType) { return is_scalar_type_; }

 private:
  struct Key {
    const clang::FunctionDecl* fn;
    ActivityPattern pattern;
    std::vector<bool> cleared;
    bool operator<(const Key& o) const {
      if (fn != o.fn) return fn < o.fn;
      if (pattern < o.pattern || o.pattern < pattern) return pattern < o.pattern;
      return cleared < o.cleared;
    }
  };
  std::string fresh_function_name(const std::string& base);

  clang::ASTContext& ctx_;
  Reporter& reporter_;
  bool (*is_scalar_type_)(clang::QualType);
  std::map<Key, std::string> names_;
  std::map<const clang::FunctionDecl*, int> in_progress_;
  std::map<const clang::FunctionDecl*, int> variants_;
  std::vector<std::string> taken_function_names_;
  struct Routine {
    const clang::FunctionDecl* fn;
    bool tangent;
    std::string text;
  };
  std::vector<Routine> routines_;
  std::map<std::pair<const clang::FunctionDecl*, bool>, std::string> annotations_;
  std::map<const clang::VarDecl*, std::string> globals_;
  std::vector<std::string> global_code_;
};

}  // namespace frontier::ad
