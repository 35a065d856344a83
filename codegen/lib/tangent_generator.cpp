//===- tangent_generator.cpp - Multi-directional tangent routines ---------===//
#include "tangent_generator.h"

#include <algorithm>
#include <regex>
#include <set>
#include <utility>

#include "clang/AST/Attr.h"
#include "clang/AST/Expr.h"
#include "clang/AST/ExprCXX.h"
#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/AST/StmtCXX.h"
#include "clang/Basic/SourceManager.h"
#include "clang/Lex/Lexer.h"
#include "derivative_rules.h"
#include "llvm/Support/raw_ostream.h"

namespace frontier::ad {

using namespace clang;

void Reporter::error(SourceLocation loc, const std::string& message) {
  const unsigned id = diags_.getCustomDiagID(DiagnosticsEngine::Error, "%0");
  diags_.Report(loc, id) << message;
  failed_ = true;
}

namespace {

// ---------------------------------------------------------------------------------------------------------
// Tangents as linear combinations.
//
// The tangent of an expression is kept as Σ coef_j · source_j, where each source is the tangent element of
// an active variable in the current direction (`xd[nd]`, `ad[i * nbdirs + nd]`) and each coefficient is a
// partial derivative. A statement `y = e` then becomes one loop `yd[nd] = Σ coef_j · source_j`.

struct Coef {
  Code value = Code::atom("1");
  bool negative = false;
  bool one = true;

  Code signed_code() const {
    if (one) return negative ? Code{"-1.0", kUnary} : Code::atom("1.0");
    return negative ? negate(value) : value;
  }
};

struct Term {
  Coef coef;
  std::string source;
};

struct Diff {
  Code primal;
  std::vector<Term> terms;
  bool active() const { return !terms.empty(); }
};

Coef scaled(const Coef& c, const Code& factor, bool factor_negative = false) {
  Coef r;
  r.negative = c.negative != factor_negative;
  r.one = false;
  r.value = c.one ? factor : binary(factor, "*", c.value, kMultiplicative);
  return r;
}

// `integral`: d is an integer, so a unit numerator must be floating-point (1 / n would truncate to 0).
Coef divided(const Coef& c, const Code& d, bool integral) {
  Coef r;
  r.negative = c.negative;
  r.one = false;
  r.value = binary(c.one ? Code::atom(integral ? "1.0" : "1") : c.value, "/", d, kMultiplicative);
  return r;
}

Coef summed(const Coef& a, const Coef& b) {
  Coef r;
  r.one = false;
  const Code av = a.one ? Code::atom("1") : a.value;
  const Code bv = b.one ? Code::atom("1") : b.value;
  if (a.negative == b.negative) {
    r.negative = a.negative;
    r.value = binary(av, "+", bv, kAdditive);
  } else if (a.negative) {
    r.value = binary(bv, "-", av, kAdditive);
  } else {
    r.value = binary(av, "-", bv, kAdditive);
  }
  return r;
}

void add_term(std::vector<Term>& into, const Term& t) {
  for (Term& existing : into) {
    if (existing.source == t.source) {
      existing.coef = summed(existing.coef, t.coef);
      return;
    }
  }
  into.push_back(t);
}

std::vector<Term> merged(std::vector<Term> a, const std::vector<Term>& b) {
  for (const Term& t : b) add_term(a, t);
  return a;
}

std::vector<Term> negated(std::vector<Term> terms) {
  for (Term& t : terms) t.coef.negative = !t.coef.negative;
  return terms;
}

std::vector<Term> scaled(std::vector<Term> terms, const Code& factor, bool negative = false) {
  for (Term& t : terms) t.coef = scaled(t.coef, factor, negative);
  return terms;
}

std::vector<Term> divided(std::vector<Term> terms, const Code& d, bool integral) {
  for (Term& t : terms) t.coef = divided(t.coef, d, integral);
  return terms;
}

// True when `e` is an integer before its implicit conversion to floating point, as `n` in `x / n`.
bool is_integral_operand(const Expr* e) { return e->IgnoreParenImpCasts()->getType()->isIntegralOrEnumerationType(); }

// A name, a non-negative literal, or an element with a simple index: cheap to write twice.
bool is_cheap(const Code& c) {
  const std::string& s = c.text;
  if (s.empty() || c.prec != kPrimary) return false;
  int depth = 0;
  for (char ch : s) {
    if (ch == '[') ++depth;
    else if (ch == ']') --depth;
    else if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.') continue;
    else if (depth > 0 && (ch == ' ' || ch == '*' || ch == '+')) continue;
    else return false;
  }
  return true;
}

const char* kMathConstants[] = {"M_PI",   "M_PI_2", "M_PI_4", "M_1_PI",  "M_2_PI",    "M_2_SQRTPI",
                                "M_E",    "M_LN2",  "M_LN10", "M_LOG2E", "M_LOG10E", "M_SQRT2",
                                "M_SQRT1_2"};

std::string replace_floating_types(const std::string& s, const std::string& t) {
  static const std::regex floating(R"(\b(long double|double|float)\b)");
  return std::regex_replace(s, floating, t);
}

std::string cpp_name(const NamedDecl* d) { return d->getNameAsString(); }

// Collects every identifier a function declares or names, so that generated names never collide.
class NameCollector : public RecursiveASTVisitor<NameCollector> {
 public:
  std::set<std::string>* names;
  bool VisitNamedDecl(NamedDecl* d) {
    if (d->getIdentifier()) names->insert(d->getNameAsString());
    return true;
  }
  bool VisitDeclRefExpr(DeclRefExpr* e) {
    if (e->getDecl()->getIdentifier()) names->insert(e->getDecl()->getNameAsString());
    return true;
  }
};

// True when `body` assigns, increments or decrements `var`, or hands it to a call as an output argument.
bool is_assigned(const Stmt* body, const VarDecl* var) {
  struct Finder : RecursiveASTVisitor<Finder> {
    const VarDecl* var;
    bool found = false;
    bool VisitBinaryOperator(BinaryOperator* op) {
      if (op->isAssignmentOp() && base_variable(op->getLHS()) == var) found = true;
      return true;
    }
    bool VisitCallExpr(CallExpr* call) {
      if (const FunctionDecl* callee = user_callee(call)) {
        for (unsigned i = 0; i < callee->getNumParams() && i < call->getNumArgs(); ++i) {
          if (is_output_parameter(callee->getParamDecl(i)) && base_variable(call->getArg(i)) == var) found = true;
        }
      }
      return true;
    }
    bool VisitUnaryOperator(UnaryOperator* op) {
      if (op->isIncrementDecrementOp() && base_variable(op->getSubExpr()) == var) found = true;
      return true;
    }
  } finder;
  finder.var = var;
  finder.TraverseStmt(const_cast<Stmt*>(body));
  return finder.found;
}

// ---------------------------------------------------------------------------------------------------------
// Output-only tangents of the requested routine.
//
// The caller gives no tangent for an output that is not an independent, so the routine must not read its
// tangent before writing it. It sets it to zero on entry, unless the body provably writes every element
// before anything reads it (`y = ...` as the first statement that names y, as Tapenade would generate).

// True when `s` names `var`.
bool mentions_var(const Stmt* s, const VarDecl* var) {
  struct Finder : RecursiveASTVisitor<Finder> {
    const VarDecl* var;
    bool found = false;
    bool VisitDeclRefExpr(DeclRefExpr* e) {
      if (e->getDecl() == var) found = true;
      return !found;
    }
  } finder;
  finder.var = var;
  finder.TraverseStmt(const_cast<Stmt*>(s));
  return finder.found;
}

// The number of elements of an output parameter: 1 for a reference, N for `T p[N]`; for a pointer, one more
// than the largest constant index the body uses (`*p` is p[0], and p handed to a routine of the translation
// unit counts with that routine's size for its parameter), or -1 when unknown (an index that is not a
// constant, a negative one, any other use of p), since only the elements the body can reach need a tangent
// cleared.
long long output_size(const ParmVarDecl* p, int depth = 0) {
  const QualType type = p->getOriginalType();
  if (type->isReferenceType()) return 1;
  if (const auto* array = dyn_cast_or_null<ConstantArrayType>(p->getASTContext().getAsArrayType(type))) {
    return static_cast<long long>(array->getSize().getZExtValue());
  }
  struct Finder : RecursiveASTVisitor<Finder> {
    const VarDecl* var;
    ASTContext* ctx;
    int depth;
    long long largest = 0;
    bool unknown = false;
    int mentions = 0;  // every name of var
    int counted = 0;   // those in an element access or a call argument accounted for
    bool names_var(const Expr* e) const {
      const auto* ref = dyn_cast<DeclRefExpr>(e->IgnoreParenImpCasts());
      return ref && ref->getDecl() == var;
    }
    void reaches(long long size) {
      if (size < 0) unknown = true;
      largest = std::max(largest, size - 1);
      ++counted;
    }
    bool VisitDeclRefExpr(DeclRefExpr* e) {
      mentions += e->getDecl() == var;
      return true;
    }
    bool VisitArraySubscriptExpr(ArraySubscriptExpr* e) {
      if (!names_var(e->getBase())) return true;
      Expr::EvalResult value;
      const bool constant = e->getIdx()->EvaluateAsInt(value, *ctx) && !value.Val.getInt().isNegative();
      reaches(constant ? value.Val.getInt().getExtValue() + 1 : -1);
      return true;
    }
    bool VisitUnaryOperator(UnaryOperator* e) {
      if (e->getOpcode() == UO_Deref && names_var(e->getSubExpr())) reaches(1);
      return true;
    }
    bool VisitCallExpr(CallExpr* call) {
      const FunctionDecl* callee = user_callee(call);
      for (unsigned i = 0; i < call->getNumArgs(); ++i) {
        if (!names_var(call->getArg(i))) continue;
        const bool known = callee && i < callee->getNumParams() && depth < 8;
        reaches(known ? output_size(callee->getParamDecl(i), depth + 1) : -1);
      }
      return true;
    }
  } finder;
  finder.var = p;
  finder.ctx = &p->getASTContext();
  finder.depth = depth;
  const FunctionDecl* fn = dyn_cast<FunctionDecl>(p->getDeclContext());
  if (fn && fn->getBody()) finder.TraverseStmt(fn->getBody());
  return finder.unknown || finder.counted != finder.mentions ? -1 : finder.largest + 1;
}

// True when `e` is `var`, `*var` or `var[c]` with a constant c; sets `index` to c (0 for the first two).
bool is_element_of(const Expr* e, const VarDecl* var, long long* index) {
  e = e->IgnoreParenImpCasts();
  if (const auto* ref = dyn_cast<DeclRefExpr>(e)) {
    *index = 0;
    return ref->getDecl() == var;
  }
  if (const auto* un = dyn_cast<UnaryOperator>(e); un && un->getOpcode() == UO_Deref) {
    const auto* ref = dyn_cast<DeclRefExpr>(un->getSubExpr()->IgnoreParenImpCasts());
    *index = 0;
    return ref && ref->getDecl() == var;
  }
  if (const auto* sub = dyn_cast<ArraySubscriptExpr>(e)) {
    const auto* ref = dyn_cast<DeclRefExpr>(sub->getBase()->IgnoreParenImpCasts());
    Expr::EvalResult value;
    if (!ref || ref->getDecl() != var || !sub->getIdx()->EvaluateAsInt(value, var->getASTContext())) return false;
    *index = value.Val.getInt().getExtValue();
    return true;
  }
  return false;
}

// True when the body of `fn` writes all `size` elements of its parameter `p` before reading any of them,
// as far as straight-line code at the top of the body shows; false when unsure.
bool written_before_read(const FunctionDecl* fn, const ParmVarDecl* p, long long size, int depth = 0) {
  const auto* body = dyn_cast_or_null<CompoundStmt>(fn->getBody());
  if (!body || size < 1 || depth > 8) return false;
  std::set<long long> written;
  for (const Stmt* s : body->body()) {
    if (!mentions_var(s, p)) continue;
    const Expr* e = dyn_cast<Expr>(s);
    if (const auto* cleanups = dyn_cast_or_null<ExprWithCleanups>(e)) e = cleanups->getSubExpr();
    if (e) e = e->IgnoreParens();
    long long index = 0;
    if (const auto* op = dyn_cast_or_null<BinaryOperator>(e);
        op && op->getOpcode() == BO_Assign && !mentions_var(op->getRHS(), p) &&
        is_element_of(op->getLHS(), p, &index) && index >= 0 && index < size) {
      written.insert(index);
    } else if (const auto* call = dyn_cast_or_null<CallExpr>(e)) {
      // A call that hands p itself to a parameter the callee fully writes first.
      const FunctionDecl* callee = user_callee(call);
      if (!callee || call->getNumArgs() != callee->getNumParams()) return false;
      bool handled = false;
      for (unsigned i = 0; i < call->getNumArgs(); ++i) {
        if (!mentions_var(call->getArg(i), p)) continue;
        const auto* ref = dyn_cast<DeclRefExpr>(call->getArg(i)->IgnoreParenImpCasts());
        const ParmVarDecl* param = callee->getParamDecl(i);
        if (handled || !ref || ref->getDecl() != p || !is_output_parameter(param) || output_size(param) != size ||
            !written_before_read(callee, param, size, depth + 1)) {
          return false;
        }
        handled = true;
      }
      for (long long k = 0; k < size; ++k) written.insert(k);
    } else {
      return false;
    }
    if (static_cast<long long>(written.size()) == size) return true;
  }
  return false;
}

// True when the body reads `p` in any way: anything but the target of a plain `=`.
bool is_read(const FunctionDecl* fn, const ParmVarDecl* p) {
  struct Finder : RecursiveASTVisitor<Finder> {
    const VarDecl* var;
    int targets = 0;
    int mentions = 0;
    bool VisitBinaryOperator(BinaryOperator* op) {
      if (op->getOpcode() == BO_Assign && base_variable(op->getLHS()) == var) ++targets;
      return true;
    }
    bool VisitDeclRefExpr(DeclRefExpr* e) {
      if (e->getDecl() == var) ++mentions;
      return true;
    }
  } finder;
  finder.var = p;
  if (fn->getBody()) finder.TraverseStmt(fn->getBody());
  return finder.mentions > finder.targets;
}

// True when evaluating `e` changes a variable: an assignment, ++, --, or a call of a routine of the
// translation unit with an output parameter.
bool mutates(const Expr* e) {
  if (!e) return false;
  if (const auto* bin = dyn_cast<BinaryOperator>(e); bin && bin->isAssignmentOp()) return true;
  if (const auto* un = dyn_cast<UnaryOperator>(e); un && un->isIncrementDecrementOp()) return true;
  if (const auto* call = dyn_cast<CallExpr>(e)) {
    if (const FunctionDecl* callee = user_callee(call)) {
      for (const ParmVarDecl* p : callee->parameters()) {
        if (is_output_parameter(p)) return true;
      }
    }
  }
  for (const Stmt* child : e->children()) {
    if (mutates(dyn_cast_or_null<Expr>(child))) return true;
  }
  return false;
}

// True for `[[fallthrough]];`.
bool is_fallthrough(const Stmt* s) {
  const auto* attributed = dyn_cast<AttributedStmt>(s);
  if (!attributed) return false;
  for (const Attr* attr : attributed->getAttrs()) {
    if (isa<FallThroughAttr>(attr)) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------------------
// One generated routine.

class FunctionEmitter {
 public:
  FunctionEmitter(TangentGenerator& gen, const FunctionDecl* fn, const ActivityPattern& pattern,
                  std::string name, std::vector<bool> cleared)
      : gen_(gen),
        ctx_(gen.context()),
        fn_(fn),
        pattern_(pattern),
        name_(std::move(name)),
        cleared_(std::move(cleared)),
        activity_(fn, gen.scalar_type_predicate()),
        policy_(ctx_.getLangOpts()) {
    policy_.SuppressTagKeyword = true;
    activity_.compute(pattern_);
  }

  std::string emit();

 private:
  // Diagnostics.
  void error(SourceLocation loc, const std::string& message) { gen_.reporter().error(loc, message); }
  Code bad(const Stmt* s, const std::string& message) {
    error(s->getBeginLoc(), message);
    return Code::atom("0");
  }

  // Names.
  std::string fresh(const std::string& base) {
    if (used_names_.insert(base).second) return base;
    for (int k = 0;; ++k) {
      std::string candidate = base + std::to_string(k);
      if (used_names_.insert(candidate).second) return candidate;
    }
  }
  std::string tangent_of(const VarDecl* v) const { return tangent_names_.at(v); }
  bool is_active(const VarDecl* v) const { return tangent_names_.count(v) != 0; }
  bool is_local_tangent(const VarDecl* v) const { return local_tangents_.count(v) != 0; }

  // Types.
  std::string scalar_type_name(QualType t) const {
    if (t->isRealFloatingType() && gen_.is_scalar_type(t)) return t_;
    return t.getUnqualifiedType().getAsString(policy_);
  }
  std::string declarator(const VarDecl* v, bool t_typed) const;

  // Expressions.
  Code print(const Expr* e);
  /// The value of an expression whose tangent is not needed. A call in it that changes an active variable
  /// through an output argument still goes through its tangent routine, hoisted before the statement.
  Code passive_value(const Expr* e) { return changes_active_variable(e) ? diff(e).primal : print(e); }
  bool changes_active_variable(const Expr* e) const;
  Diff diff(const Expr* e);
  Diff diff_call(const CallExpr* call);
  Diff user_call(const CallExpr* call, bool as_statement, std::string* statement);
  Code intrinsic_call_text(const std::string& name, const std::vector<Code>& args) const;
  bool refers_to_active(const Expr* e) const;
  Code literal(const Expr* e) const;
  Code hoist(const Code& c, QualType type);
  Code hoist_t(const Code& c) { return hoist(c, QualType()); }
  std::string source(const VarDecl* v, const Code* index) const;
  std::string tangent_pointer(const VarDecl* v, const Code* index) const;
  std::string tangent_sum(std::vector<Term>& terms);
  const FunctionDecl* intrinsic_callee(const CallExpr* call, std::string* name) const;

  // Statements.
  void emit_line(const std::string& s) { out_ += s + "\n"; }
  void flush_pending() {
    for (const std::string& s : pending_) emit_line(s);
    pending_.clear();
  }
  void statement(const Stmt* s);
  void local(const VarDecl* v);
  void assignment(const BinaryOperator* op);
  void tangent_loop(const std::string& target, const char* op, std::vector<Term> terms);
  const Expr* hoisted_assignment(const BinaryOperator* op);
  Code evaluated_once(const Expr* e);
  std::string loop_header_part(const Stmt* s);
  bool needs_tangent_code(const Stmt* s) const;
  void for_loop(const ForStmt* loop);
  void while_loop(const WhileStmt* loop);
  void do_loop(const DoStmt* loop);
  void loop_body(const Stmt* body, const std::string& before_continue);
  void guarded_loop(const Code& cond, const std::string& cond_code, const Stmt* body,
                    const std::string& step);
  void switch_statement(const SwitchStmt* s);
  const Stmt* switch_label(const SwitchCase* label);
  /// What `emit` writes, taken aside instead of appended to the routine.
  template <class Emit>
  std::string rendered(Emit emit) {
    std::string text = std::exchange(out_, std::string());
    std::vector<std::string> pending = std::exchange(pending_, {});
    emit();
    flush_pending();
    std::swap(text, out_);  // text now holds what emit wrote
    pending_ = std::move(pending);
    return text;
  }

  TangentGenerator& gen_;
  ASTContext& ctx_;
  const FunctionDecl* fn_;
  ActivityPattern pattern_;
  std::string name_;
  std::vector<bool> cleared_;
  FunctionActivity activity_;
  PrintingPolicy policy_;

  std::set<std::string> used_names_;
  std::map<const VarDecl*, std::string> tangent_names_;
  std::set<const VarDecl*> local_tangents_;  // LocalTangent objects rather than pointers
  std::string t_, nbdirs_, nd_, retd_;
  std::vector<std::string> pending_;
  std::string out_;
  // Per enclosing loop, innermost last: the code a `continue` must run first (a for loop's increment moved
  // into its body, a do loop's hoisted condition code), empty when none.
  std::vector<std::string> continue_code_;
  // Above zero while printing code that runs only on a condition (a branch of ?:, the right of && and ||),
  // where an assignment cannot be hoisted before the statement.
  int conditional_depth_ = 0;
};

std::string FunctionEmitter::declarator(const VarDecl* v, bool t_typed) const {
  std::string s;
  llvm::raw_string_ostream os(s);
  QualType type = isa<ParmVarDecl>(v) ? cast<ParmVarDecl>(v)->getOriginalType() : v->getType();
  type.print(os, policy_, v->getName());
  os.flush();
  if (t_typed) s = replace_floating_types(s, t_);
  return s;
}

Code FunctionEmitter::literal(const Expr* e) const {
  const SourceManager& sm = ctx_.getSourceManager();
  SourceLocation loc = e->getBeginLoc();
  if (loc.isMacroID()) {
    const StringRef macro = Lexer::getImmediateMacroName(loc, sm, ctx_.getLangOpts());
    for (const char* c : kMathConstants) {
      if (macro == c) return Code::atom(c);
    }
    loc = sm.getSpellingLoc(loc);
  }
  const CharSourceRange range = CharSourceRange::getTokenRange(loc, loc);
  return Code::atom(Lexer::getSourceText(range, sm, ctx_.getLangOpts()).str());
}

bool FunctionEmitter::refers_to_active(const Expr* e) const {
  if (!e) return false;
  if (const auto* ref = dyn_cast<DeclRefExpr>(e)) {
    if (const auto* v = dyn_cast<VarDecl>(ref->getDecl())) return is_active(v);
    return false;
  }
  for (const Stmt* child : e->children()) {
    if (const auto* ce = dyn_cast_or_null<Expr>(child)) {
      if (refers_to_active(ce)) return true;
    }
  }
  return false;
}

bool FunctionEmitter::changes_active_variable(const Expr* e) const {
  if (!e) return false;
  if (const auto* call = dyn_cast<CallExpr>(e)) {
    if (const FunctionDecl* callee = user_callee(call)) {
      for (unsigned i = 0; i < callee->getNumParams() && i < call->getNumArgs(); ++i) {
        if (!is_output_parameter(callee->getParamDecl(i))) continue;
        if (const VarDecl* out = base_variable(call->getArg(i)); out && is_active(out)) return true;
      }
    }
  }
  for (const Stmt* child : e->children()) {
    if (const auto* ce = dyn_cast_or_null<Expr>(child)) {
      if (changes_active_variable(ce)) return true;
    }
  }
  return false;
}

Code FunctionEmitter::hoist(const Code& c, QualType type) {
  if (is_cheap(c)) return c;
  const std::string name = fresh("tmp");
  const std::string type_name = c.is_t || type.isNull() ? t_ : scalar_type_name(type);
  pending_.push_back("const " + type_name + " " + name + " = " + c.text + ";");
  return Code::atom(name, c.is_t || type.isNull());
}

std::string FunctionEmitter::source(const VarDecl* v, const Code* index) const {
  const std::string base = tangent_of(v);
  if (!index || index->text == "0") return base + "[" + nd_ + "]";
  return base + "[" + index->at(kMultiplicative) + " * " + nbdirs_ + " + " + nd_ + "]";
}

std::string FunctionEmitter::tangent_pointer(const VarDecl* v, const Code* index) const {
  std::string base = tangent_of(v);
  if (is_local_tangent(v)) base += ".data()";
  if (!index || index->text == "0") return base;
  return base + " + " + index->at(kMultiplicative) + " * " + nbdirs_;
}

const FunctionDecl* FunctionEmitter::intrinsic_callee(const CallExpr* call, std::string* name) const {
  const FunctionDecl* fn = call->getDirectCallee();
  if (!fn || user_callee(call)) return nullptr;
  const DeclContext* dc = fn->getDeclContext()->getRedeclContext();
  if (!(dc->isTranslationUnit() || fn->isInStdNamespace())) return nullptr;
  if (!fn->getIdentifier()) return nullptr;
  bool floating_args = call->getNumArgs() > 0;
  for (const Expr* arg : call->arguments()) {
    floating_args = floating_args && arg->getType()->isArithmeticType();
  }
  bool any_floating = false;
  for (const Expr* arg : call->arguments()) any_floating = any_floating || arg->getType()->isRealFloatingType();
  if (!floating_args || !any_floating) return nullptr;
  if (!find_derivative_rule(fn->getName().str(), static_cast<int>(call->getNumArgs()))) return nullptr;
  *name = fn->getName().str();
  return fn;
}

Code FunctionEmitter::intrinsic_call_text(const std::string& name, const std::vector<Code>& args) const {
  std::string text = name + "(";
  bool is_t = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    text += (i ? ", " : "") + args[i].text;
    is_t = is_t || args[i].is_t;
  }
  return Code{text + ")", kPrimary, is_t};
}

// Prints an expression as primal code, without tangents and without temporaries.
Code FunctionEmitter::print(const Expr* e) {
  if (const auto* p = dyn_cast<ParenExpr>(e)) return print(p->getSubExpr());
  if (const auto* m = dyn_cast<MaterializeTemporaryExpr>(e)) return print(m->getSubExpr());
  if (const auto* c = dyn_cast<ExprWithCleanups>(e)) return print(c->getSubExpr());
  if (const auto* c = dyn_cast<ConstantExpr>(e)) return print(c->getSubExpr());  // as a case label
  if (const auto* d = dyn_cast<CXXDefaultArgExpr>(e)) return print(d->getExpr());
  if (const auto* cast = dyn_cast<ImplicitCastExpr>(e)) {
    Code sub = print(cast->getSubExpr());
    // (The conversion inside a static_cast is printed by the explicit cast itself.)
    if ((cast->getCastKind() == CK_FloatingToIntegral || cast->getCastKind() == CK_FloatingToBoolean) &&
        sub.is_t && !cast->isPartOfExplicitCast()) {
      return Code::atom("static_cast<" + scalar_type_name(cast->getType()) + ">(" + sub.text + ")");
    }
    return sub;
  }
  if (const auto* cast = dyn_cast<ExplicitCastExpr>(e)) {
    const QualType to = cast->getTypeAsWritten();
    Code sub = print(cast->getSubExpr());
    if (to->isRealFloatingType()) {
      if (sub.is_t) return sub;  // a conversion between floating types: the identity on T
      return Code::atom("static_cast<" + scalar_type_name(to) + ">(" + sub.text + ")",
                        gen_.is_scalar_type(to));
    }
    if (to->isIntegralOrEnumerationType() || to->isBooleanType()) {
      return Code::atom("static_cast<" + to.getUnqualifiedType().getAsString(policy_) + ">(" + sub.text + ")");
    }
    if (to->isVoidType()) return Code{"(void)" + sub.at(kUnary), kUnary};
    return bad(e, "cast to '" + to.getAsString(policy_) + "' is not supported by frontier-ad");
  }
  if (const auto* ref = dyn_cast<DeclRefExpr>(e)) {
    if (const auto* v = dyn_cast<VarDecl>(ref->getDecl())) {
      if (v->hasGlobalStorage() && !v->isStaticLocal()) {
        return Code::atom(gen_.require_global(v, e->getBeginLoc()));
      }
      return Code::atom(cpp_name(v), activity_.is_t_typed(v));
    }
    if (const auto* ec = dyn_cast<EnumConstantDecl>(ref->getDecl())) {
      return Code::atom(llvm::toString(ec->getInitVal(), 10));
    }
    return bad(e, "reference to '" + ref->getDecl()->getNameAsString() + "' is not supported by frontier-ad");
  }
  if (isa<IntegerLiteral>(e) || isa<FloatingLiteral>(e) || isa<CharacterLiteral>(e)) return literal(e);
  if (const auto* b = dyn_cast<CXXBoolLiteralExpr>(e)) return Code::atom(b->getValue() ? "true" : "false");
  if (const auto* un = dyn_cast<UnaryOperator>(e)) {
    const Code sub = print(un->getSubExpr());
    switch (un->getOpcode()) {
      case UO_Minus: return negate(sub);
      case UO_Plus: return Code{"+" + sub.at(kUnary), kUnary, sub.is_t};
      case UO_LNot: return Code{"!" + sub.at(kUnary), kUnary};
      case UO_Deref: return Code{"*" + sub.at(kUnary), kUnary, sub.is_t};
      case UO_PreInc: return Code{"++" + sub.at(kUnary), kUnary, sub.is_t};
      case UO_PreDec: return Code{"--" + sub.at(kUnary), kUnary, sub.is_t};
      case UO_PostInc: return Code{sub.at(kPrimary) + "++", kPrimary, sub.is_t};
      case UO_PostDec: return Code{sub.at(kPrimary) + "--", kPrimary, sub.is_t};
      default: return bad(e, "operator '" + UnaryOperator::getOpcodeStr(un->getOpcode()).str() +
                                 "' is not supported by frontier-ad");
    }
  }
  if (const auto* bin = dyn_cast<BinaryOperator>(e)) {
    const BinaryOperatorKind op = bin->getOpcode();
    if (op == BO_Comma) return bad(e, "the comma operator is not supported by frontier-ad");
    if (bin->isAssignmentOp()) {
      const VarDecl* target = base_variable(bin->getLHS());
      if (target && is_active(target)) return print(hoisted_assignment(bin));
    }
    int prec = kConditional;
    switch (op) {
      case BO_Mul: case BO_Div: case BO_Rem: prec = kMultiplicative; break;
      case BO_Add: case BO_Sub: prec = kAdditive; break;
      case BO_LT: case BO_GT: case BO_LE: case BO_GE: prec = kRelational; break;
      case BO_EQ: case BO_NE: prec = kEquality; break;
      case BO_LAnd: prec = kLogicalAnd; break;
      case BO_LOr: prec = kLogicalOr; break;
      case BO_Assign: case BO_MulAssign: case BO_DivAssign: case BO_RemAssign: case BO_AddAssign:
      case BO_SubAssign: prec = kConditional; break;
      default:
        return bad(e, "operator '" + BinaryOperator::getOpcodeStr(op).str() + "' is not supported by frontier-ad");
    }
    const Code l = print(bin->getLHS());
    const bool conditional = op == BO_LAnd || op == BO_LOr;  // the right runs only on a condition
    conditional_depth_ += conditional;
    const Code r = print(bin->getRHS());
    conditional_depth_ -= conditional;
    const std::string ops = BinaryOperator::getOpcodeStr(op).str();
    if (prec == kConditional) {  // assignments are right-associative
      return Code{l.at(kUnary) + " " + ops + " " + r.at(kConditional), kConditional, l.is_t};
    }
    Code c = binary(l, ops.c_str(), r, prec);
    if (prec != kMultiplicative && prec != kAdditive) c.is_t = false;  // comparisons are bool
    return c;
  }
  if (const auto* cond = dyn_cast<ConditionalOperator>(e)) {
    const Code c = print(cond->getCond());
    ++conditional_depth_;
    const Code a = print(cond->getTrueExpr());
    const Code b = print(cond->getFalseExpr());
    --conditional_depth_;
    return Code{c.at(kLogicalOr) + " ? " + a.at(kConditional) + " : " + b.at(kConditional), kConditional,
                a.is_t || b.is_t};
  }
  if (const auto* sub = dyn_cast<ArraySubscriptExpr>(e)) {
    const Expr* base = sub->getBase()->IgnoreParenImpCasts();
    if (!isa<DeclRefExpr>(base)) {
      return bad(e, isa<ArraySubscriptExpr>(base)
                        ? "multi-dimensional arrays are not supported by frontier-ad; use a flat array"
                        : "subscript of an expression that is not a variable is not supported by frontier-ad");
    }
    const Code b = print(base);
    const Code i = print(sub->getIdx());
    return Code{b.text + "[" + i.text + "]", kPrimary, b.is_t};
  }
  if (const auto* init = dyn_cast<InitListExpr>(e)) {
    std::string text = "{";
    for (unsigned i = 0; i < init->getNumInits(); ++i) {
      if (isa<ImplicitValueInitExpr>(init->getInit(i))) break;
      text += (i ? ", " : "") + print(init->getInit(i)).text;
    }
    return Code::atom(text + "}");
  }
  if (const auto* call = dyn_cast<CallExpr>(e)) {
    if (isa<CXXMemberCallExpr>(call)) return bad(e, "member function calls are not supported by frontier-ad");
    if (isa<CXXOperatorCallExpr>(call)) return bad(e, "overloaded operators are not supported by frontier-ad");
    std::vector<Code> args;
    for (const Expr* a : call->arguments()) args.push_back(print(a));
    std::string intrinsic;
    if (intrinsic_callee(call, &intrinsic)) return intrinsic_call_text(intrinsic, args);
    if (const FunctionDecl* callee = user_callee(call)) {
      for (unsigned i = 0; i < callee->getNumParams() && i < call->getNumArgs(); ++i) {
        const VarDecl* out = is_output_parameter(callee->getParamDecl(i)) ? base_variable(call->getArg(i)) : nullptr;
        if (out && is_active(out)) {
          return bad(e, "this call of '" + cpp_name(callee) + "' changes the active variable '" + cpp_name(out) +
                            "' where frontier-ad cannot follow its tangent; call it as a statement");
        }
      }
      const std::string name = gen_.require_primal(callee);
      std::string text = name + "<" + t_ + ">(";
      for (std::size_t i = 0; i < args.size(); ++i) text += (i ? ", " : "") + args[i].text;
      return Code{text + ")", kPrimary, callee->getReturnType()->isRealFloatingType()};
    }
    const FunctionDecl* direct = call->getDirectCallee();
    if (!direct) return bad(e, "indirect calls (through a function pointer or object) are not supported by frontier-ad");
    bool t_args = false;
    for (const Code& a : args) t_args = t_args || a.is_t;
    if (t_args || call->getType()->isRealFloatingType()) {
      bool any_t = t_args;
      if (any_t || refers_to_active(e)) {
        return bad(e, "call to '" + direct->getQualifiedNameAsString() +
                          "', which has no body in this translation unit and no derivative rule");
      }
    }
    // A passive call of a function outside the translation unit (std::abs on integers, ...): as written.
    std::string text = direct->getQualifiedNameAsString() + "(";
    for (std::size_t i = 0; i < args.size(); ++i) text += (i ? ", " : "") + args[i].text;
    return Code::atom(text + ")");
  }
  if (isa<ImplicitValueInitExpr>(e)) return Code::atom("0");
  return bad(e, std::string("expression '") + e->getStmtClassName() + "' is not supported by frontier-ad");
}

// The primal value and the tangent of an expression; may add temporaries to `pending_`.
Diff FunctionEmitter::diff(const Expr* e) {
  if (const auto* bin = dyn_cast<BinaryOperator>(e->IgnoreParens()); bin && bin->isAssignmentOp()) {
    return diff(hoisted_assignment(bin));
  }
  if (!refers_to_active(e)) return Diff{evaluated_once(e), {}};
  if (const auto* p = dyn_cast<ParenExpr>(e)) return diff(p->getSubExpr());
  if (const auto* m = dyn_cast<MaterializeTemporaryExpr>(e)) return diff(m->getSubExpr());
  if (const auto* c = dyn_cast<ExprWithCleanups>(e)) return diff(c->getSubExpr());
  if (const auto* cast = dyn_cast<CastExpr>(e)) {
    if (!e->getType()->isRealFloatingType()) return Diff{print(e), {}};
    Diff sub = diff(cast->getSubExpr());
    if (!cast->getSubExpr()->getType()->isRealFloatingType()) return Diff{print(e), {}};
    return sub;  // floating to floating: the identity on T
  }
  if (!has_floating_values(e->getType())) return Diff{print(e), {}};
  if (const auto* ref = dyn_cast<DeclRefExpr>(e)) {
    const auto* v = cast<VarDecl>(ref->getDecl());
    Diff d{print(e), {}};
    if (is_active(v)) d.terms.push_back(Term{Coef{}, source(v, nullptr)});
    return d;
  }
  if (const auto* sub = dyn_cast<ArraySubscriptExpr>(e)) {
    Diff d{print(e), {}};
    if (const VarDecl* v = base_variable(e); v && is_active(v)) {
      const Code index = print(sub->getIdx());
      d.terms.push_back(Term{Coef{}, source(v, &index)});
    }
    return d;
  }
  if (const auto* un = dyn_cast<UnaryOperator>(e)) {
    switch (un->getOpcode()) {
      case UO_Minus: {
        Diff d = diff(un->getSubExpr());
        return Diff{negate(d.primal), negated(d.terms)};
      }
      case UO_Plus: return diff(un->getSubExpr());
      case UO_Deref: {
        Diff d{print(e), {}};
        if (const VarDecl* v = base_variable(e); v && is_active(v)) d.terms.push_back(Term{Coef{}, source(v, nullptr)});
        return d;
      }
      default:
        return Diff{bad(e, "operator '" + UnaryOperator::getOpcodeStr(un->getOpcode()).str() +
                               "' on an active value inside an expression is not supported by frontier-ad"),
                    {}};
    }
  }
  if (const auto* bin = dyn_cast<BinaryOperator>(e)) {
    const BinaryOperatorKind op = bin->getOpcode();
    if (op != BO_Add && op != BO_Sub && op != BO_Mul && op != BO_Div) return Diff{print(e), {}};
    Diff a = diff(bin->getLHS());
    Diff b = diff(bin->getRHS());
    switch (op) {
      case BO_Add: return Diff{binary(a.primal, "+", b.primal, kAdditive), merged(a.terms, b.terms)};
      case BO_Sub: return Diff{binary(a.primal, "-", b.primal, kAdditive), merged(a.terms, negated(b.terms))};
      case BO_Mul: {
        if (a.active() && b.active()) {
          a.primal = hoist(a.primal, bin->getLHS()->getType());
          b.primal = hoist(b.primal, bin->getRHS()->getType());
        }
        return Diff{binary(a.primal, "*", b.primal, kMultiplicative),
                    merged(scaled(a.terms, b.primal), scaled(b.terms, a.primal))};
      }
      default: {  // BO_Div: (a / b)' = a' / b - (a / b) · b' / b
        if (!b.active()) {
          return Diff{binary(a.primal, "/", b.primal, kMultiplicative),
                      divided(a.terms, b.primal, is_integral_operand(bin->getRHS()))};
        }
        b.primal = hoist(b.primal, bin->getRHS()->getType());
        const Code q = hoist_t(binary(a.primal, "/", b.primal, kMultiplicative));
        return Diff{q, merged(divided(a.terms, b.primal, false),
                              scaled(b.terms, binary(q, "/", b.primal, kMultiplicative), true))};
      }
    }
  }
  if (const auto* cond = dyn_cast<ConditionalOperator>(e)) {
    Code c = print(cond->getCond());
    ++conditional_depth_;
    Diff a = diff(cond->getTrueExpr());
    Diff b = diff(cond->getFalseExpr());
    --conditional_depth_;
    c = hoist(c, cond->getCond()->getType());
    Diff d{Code{c.at(kLogicalOr) + " ? " + a.primal.at(kConditional) + " : " + b.primal.at(kConditional),
                kConditional, a.primal.is_t || b.primal.is_t},
           {}};
    std::vector<std::string> sources;
    for (const Term& t : a.terms) sources.push_back(t.source);
    for (const Term& t : b.terms) {
      if (std::find(sources.begin(), sources.end(), t.source) == sources.end()) sources.push_back(t.source);
    }
    for (const std::string& s : sources) {
      Code ca = Code::atom("0.0");
      Code cb = Code::atom("0.0");
      for (const Term& t : a.terms) {
        if (t.source == s) ca = t.coef.signed_code();
      }
      for (const Term& t : b.terms) {
        if (t.source == s) cb = t.coef.signed_code();
      }
      Coef coef;
      coef.one = false;
      coef.value = Code{c.at(kLogicalOr) + " ? " + ca.at(kConditional) + " : " + cb.at(kConditional), kConditional,
                        ca.is_t || cb.is_t};
      d.terms.push_back(Term{coef, s});
    }
    return d;
  }
  if (const auto* call = dyn_cast<CallExpr>(e)) return diff_call(call);
  return Diff{print(e), {}};
}

Diff FunctionEmitter::diff_call(const CallExpr* call) {
  std::string name;
  if (intrinsic_callee(call, &name)) {
    const DerivativeRule* rule = find_derivative_rule(name, static_cast<int>(call->getNumArgs()));
    std::vector<Diff> args;
    std::vector<Code> arg_codes;
    for (unsigned i = 0; i < call->getNumArgs(); ++i) {
      args.push_back(diff(call->getArg(i)));
      args.back().primal = hoist(args.back().primal, call->getArg(i)->getType());
      arg_codes.push_back(args.back().primal);
    }
    Code result = intrinsic_call_text(name, arg_codes);
    if (rule->uses_result()) result = hoist_t(result);
    Diff d{result, {}};
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (!args[i].active()) continue;
      const PartialRule& partial = rule->partials[i];
      d.terms = merged(d.terms, scaled(args[i].terms, instantiate_partial(partial, arg_codes, result), partial.negative));
    }
    return d;
  }
  if (user_callee(call)) return user_call(call, false, nullptr);
  return Diff{print(call), {}};
}

// A call of a routine of the translation unit with active arguments: the call of its tangent routine. With
// `as_statement` the call text goes to `statement`; otherwise the call is hoisted into a temporary and the
// result's tangent into a LocalTangent.
Diff FunctionEmitter::user_call(const CallExpr* call, bool as_statement, std::string* statement) {
  const FunctionDecl* callee = user_callee(call);
  if (call->getNumArgs() != callee->getNumParams()) {
    return Diff{bad(call, "calls with default or variadic arguments are not supported by frontier-ad"), {}};
  }
  ActivityPattern pattern;
  pattern.params.assign(callee->getNumParams(), false);
  std::vector<std::string> args;
  std::vector<std::string> tangents;
  // Variables this call may change: a by-value argument naming one of them is a copy in the primal, so its
  // tangent must be copied too rather than aliased with the output's (as in f(s, s) with f(double, double&)).
  std::set<const VarDecl*> changed;
  for (unsigned i = 0; i < callee->getNumParams(); ++i) {
    if (is_output_parameter(callee->getParamDecl(i))) {
      if (const VarDecl* v = base_variable(call->getArg(i))) changed.insert(v);
    }
  }
  for (unsigned i = 0; i < callee->getNumParams(); ++i) {
    const ParmVarDecl* param = callee->getParamDecl(i);
    const Expr* arg = call->getArg(i);
    const QualType type = param->getOriginalType();
    std::string tangent;
    if (!has_floating_values(type)) {
      args.push_back(print(arg).text);
    } else if (type->isPointerType() || type->isArrayType() ||
               (type->isReferenceType() && is_output_parameter(param))) {
      const VarDecl* v = base_variable(arg);
      const Expr* bare = arg->IgnoreParenImpCasts();
      if (!v || !(isa<DeclRefExpr>(bare) || (type->isReferenceType() && isa<ArraySubscriptExpr>(bare)))) {
        return Diff{bad(arg, "pass a variable to the pointer, array or reference parameter '" + cpp_name(param) +
                                 "' of '" + cpp_name(callee) + "'; frontier-ad does not support other expressions there"),
                    {}};
      }
      args.push_back(print(arg).text);
      if (is_active(v)) {
        if (const auto* sub = dyn_cast<ArraySubscriptExpr>(bare)) {
          const Code index = print(sub->getIdx());
          tangent = tangent_pointer(v, &index);
        } else {
          tangent = tangent_pointer(v, nullptr);
        }
      }
    } else {  // by value, or by const reference
      Diff d = diff(arg);
      if (!d.active()) {
        args.push_back(d.primal.text);
      } else {
        const VarDecl* v = base_variable(arg);
        const Expr* bare = arg->IgnoreParenImpCasts();
        const bool aliased = v && changed.count(v) && !type->isReferenceType();
        if (v && is_active(v) && !aliased && (isa<DeclRefExpr>(bare) || isa<ArraySubscriptExpr>(bare))) {
          args.push_back(d.primal.text);
          if (const auto* sub = dyn_cast<ArraySubscriptExpr>(bare)) {
            const Code index = print(sub->getIdx());
            tangent = tangent_pointer(v, &index);
          } else {
            tangent = tangent_pointer(v, nullptr);
          }
        } else {
          const Code value = hoist_t(d.primal);
          // (An aliased argument may be an element such as a[i], which cannot name a tangent.)
          const bool named = std::regex_match(value.text, std::regex("[A-Za-z_][A-Za-z0-9_]*"));
          const std::string td = fresh((named ? value.text : std::string("tmp")) + "d");
          pending_.push_back("frontier::LocalTangent<" + t_ + "> " + td + "(" + nbdirs_ + ");");
          const std::string sum = tangent_sum(d.terms);
          flush_pending();
          emit_line("for (int " + nd_ + " = 0; " + nd_ + " < " + nbdirs_ + "; ++" + nd_ + ") " + td + "[" + nd_ +
                    "] = " + sum + ";");
          args.push_back(value.text);
          tangent = td + ".data()";
        }
      }
    }
    if (!tangent.empty()) {
      pattern.params[i] = true;
      tangents.push_back(tangent);
    } else {
      tangents.emplace_back();
    }
  }
  const bool returns_value = callee->getReturnType()->isRealFloatingType();
  pattern.result = returns_value && pattern.any() && !as_statement;
  const std::string routine = gen_.require(callee, pattern, call->getBeginLoc());
  std::string text = routine + "<" + t_ + ">(";
  for (std::size_t i = 0; i < args.size(); ++i) {
    text += (i ? ", " : "") + args[i];
    if (!tangents[i].empty()) text += ", " + tangents[i];
  }
  std::string result_tangent;
  if (pattern.result) {
    // Both the value's name and its tangent's (the name with a d) must be free.
    do {
      result_tangent = fresh("tmp");
    } while (!used_names_.insert(result_tangent + "d").second);
    pending_.push_back("frontier::LocalTangent<" + t_ + "> " + result_tangent + "d(" + nbdirs_ + ");");
    text += ", " + result_tangent + "d.data()";
  }
  if (pattern.any()) text += std::string(args.empty() ? "" : ", ") + nbdirs_;
  text += ")";
  if (as_statement) {
    *statement = text;
    return Diff{};
  }
  if (!returns_value) return Diff{bad(call, "a call of a void function cannot be used as a value"), {}};
  if (!pattern.result) return Diff{Code{text, kPrimary, true}, {}};
  pending_.push_back("const " + t_ + " " + result_tangent + " = " + text + ";");
  Diff d{Code::atom(result_tangent, true), {}};
  d.terms.push_back(Term{Coef{}, result_tangent + "d[" + nd_ + "]"});
  return d;
}

// Σ coef · source for the current direction; coefficients that are not cheap become temporaries, computed
// once before the loop over directions.
std::string FunctionEmitter::tangent_sum(std::vector<Term>& terms) {
  if (terms.empty()) return "0";
  std::string text;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    Coef& c = terms[i].coef;
    if (!c.one) c.value = hoist_t(c.value);
    std::string product = c.one ? terms[i].source : c.value.at(kMultiplicative) + " * " + terms[i].source;
    if (i == 0) {
      text = c.negative ? "-" + product : product;
    } else {
      text += (c.negative ? " - " : " + ") + product;
    }
  }
  return text;
}

void FunctionEmitter::tangent_loop(const std::string& target, const char* op, std::vector<Term> terms) {
  const std::string sum = tangent_sum(terms);
  flush_pending();
  emit_line("for (int " + nd_ + " = 0; " + nd_ + " < " + nbdirs_ + "; ++" + nd_ + ") " + target + " " + op + " " +
            sum + ";");
}

void FunctionEmitter::assignment(const BinaryOperator* op) {
  const Expr* lhs = op->getLHS()->IgnoreParens();
  const VarDecl* var = base_variable(lhs);
  if (!var || !(isa<DeclRefExpr>(lhs) || isa<ArraySubscriptExpr>(lhs) || isa<UnaryOperator>(lhs))) {
    bad(lhs, "assignment to this expression is not supported by frontier-ad; assign a variable or an array element");
    return;
  }
  const std::string ops = BinaryOperator::getOpcodeStr(op->getOpcode()).str();
  if (!is_active(var)) {  // passive, or varied without influence on any output: no tangent needed
    const Code l = print(lhs);
    const Code r = passive_value(op->getRHS());
    flush_pending();
    emit_line(l.text + " " + ops + " " + r.text + ";");
    return;
  }
  Code index;
  const Code* index_ptr = nullptr;
  if (const auto* sub = dyn_cast<ArraySubscriptExpr>(lhs)) {
    index = print(sub->getIdx());
    index_ptr = &index;
  }
  const std::string target = source(var, index_ptr);
  const Code l = print(lhs);
  Diff r = diff(op->getRHS());
  switch (op->getOpcode()) {
    case BO_Assign: tangent_loop(target, "=", r.terms); break;
    case BO_AddAssign:
      if (r.active()) tangent_loop(target, "+=", r.terms);
      break;
    case BO_SubAssign:
      if (r.active()) tangent_loop(target, "-=", r.terms);
      break;
    case BO_MulAssign: {  // (l · r)' = r · l' + l · r'
      if (r.active()) r.primal = hoist(r.primal, op->getRHS()->getType());
      std::vector<Term> self{Term{Coef{}, target}};
      tangent_loop(target, "=", merged(scaled(self, r.primal), scaled(r.terms, l)));
      break;
    }
    case BO_DivAssign: {  // (l / r)' = l' / r - (l / r) · r' / r
      std::vector<Term> self{Term{Coef{}, target}};
      if (!r.active()) {
        tangent_loop(target, "=", divided(self, r.primal, is_integral_operand(op->getRHS())));
        break;
      }
      r.primal = hoist(r.primal, op->getRHS()->getType());
      const Code q = hoist_t(binary(l, "/", r.primal, kMultiplicative));
      tangent_loop(target, "=",
                   merged(divided(self, r.primal, false), scaled(r.terms, binary(q, "/", r.primal, kMultiplicative), true)));
      flush_pending();
      emit_line(l.text + " = " + q.text + ";");
      return;
    }
    default:
      bad(op, "operator '" + ops + "' on an active variable is not supported by frontier-ad");
      return;
  }
  flush_pending();
  emit_line(l.text + " " + ops + " " + r.primal.text + ";");
}

// An assignment used as a value, as in `r = (s = x * y) + 1`, `return r = e` or `a = b = x`, where its target
// is active or its text could be written twice (see evaluated_once): it is written as its own statement
// (tangent, then primal) before the statement that uses it, whose value is then the assigned variable. C++
// leaves the order of the assignment and the other operands' reads of its target unspecified (undefined, for
// a scalar), so code that is valid reads it only afterwards; this holds unless the assignment runs on a
// condition, which a statement hoisted in front cannot express.
const Expr* FunctionEmitter::hoisted_assignment(const BinaryOperator* op) {
  const Expr* lhs = op->getLHS();
  if (conditional_depth_ > 0) {
    const VarDecl* target = base_variable(lhs);
    bad(op, "an assignment to " + (target ? "the variable '" + cpp_name(target) + "'" : std::string("this")) +
                " inside a branch of ?: or on the right of && or || is not supported by frontier-ad in an "
                "expression that has a derivative; make it a statement");
  } else if (lhs->HasSideEffects(ctx_)) {
    bad(lhs, "an assignment used as a value must have a target without side effects");
  } else {
    assignment(op);
  }
  return lhs;
}

// A value without a tangent, as part of an expression that has one. The tangent code may repeat its text (as
// a factor of a partial derivative, and in the primal statement), so a value whose evaluation changes a
// variable (`k++`, a call with outputs) is evaluated once, into a temporary, before the statement.
Code FunctionEmitter::evaluated_once(const Expr* e) {
  if (!mutates(e)) return print(e);
  const auto* bin = dyn_cast<BinaryOperator>(e->IgnoreParenLValueCasts());
  if (bin && bin->isAssignmentOp()) return print(hoisted_assignment(bin));  // `s = e;`, then the value s
  const Code c = print(e);
  if (conditional_depth_ > 0) {
    return bad(e,
               "an expression that changes a variable inside a branch of ?: or on the right of && or || "
               "is not supported by frontier-ad in an expression that has a derivative; make it a statement");
  }
  return hoist(c, e->getType());
}

void FunctionEmitter::local(const VarDecl* v) {
  QualType type = v->getType();
  if (type->isReferenceType()) {
    error(v->getLocation(), "local reference '" + cpp_name(v) + "' is not supported by frontier-ad");
    return;
  }
  if (v->isStaticLocal() && !type.isConstQualified()) {
    error(v->getLocation(), "static local variable '" + cpp_name(v) + "' is not supported by frontier-ad");
    return;
  }
  QualType element = type;
  unsigned long long size = 0;
  if (const auto* array = dyn_cast_or_null<ConstantArrayType>(ctx_.getAsArrayType(type))) {
    element = array->getElementType();
    size = array->getSize().getZExtValue();
    if (ctx_.getAsArrayType(element)) {
      error(v->getLocation(), "multi-dimensional arrays are not supported by frontier-ad; use a flat array");
      return;
    }
  } else if (type->isArrayType()) {
    error(v->getLocation(), "array '" + cpp_name(v) + "' must have a constant size");
    return;
  }
  if (!element->isArithmeticType()) {
    error(v->getLocation(), "local variable '" + cpp_name(v) + "' of type '" + type.getAsString(policy_) +
                                "' is not supported by frontier-ad");
    return;
  }
  const bool t_typed = activity_.is_t_typed(v);
  std::string decl = declarator(v, t_typed);
  if (v->isConstexpr()) {  // constexpr already implies const; a T value cannot be constexpr
    decl = std::regex_replace(decl, std::regex("^const "), "");
    decl = (t_typed ? "const " : "constexpr ") + decl;
  }
  if (v->isStaticLocal()) decl = "static " + decl;
  const bool active = is_active(v);
  if (active) {
    const std::string count = size ? std::to_string(size) + " * " + nbdirs_ : nbdirs_;
    emit_line("frontier::LocalTangent<" + t_ + "> " + tangent_of(v) + "(" + count + ");");
  }
  const Expr* init = v->getInit();
  if (!init) {
    flush_pending();
    emit_line(decl + ";");
    return;
  }
  if (const auto* list = dyn_cast<InitListExpr>(init->IgnoreImplicit()); list && size) {
    std::vector<std::string> elements;
    std::vector<std::pair<std::string, std::vector<Term>>> loops;
    for (unsigned i = 0; i < list->getNumInits(); ++i) {
      if (isa<ImplicitValueInitExpr>(list->getInit(i))) break;
      Diff d = active ? diff(list->getInit(i)) : Diff{print(list->getInit(i)), {}};
      elements.push_back(d.primal.text);
      const Code index = Code::atom(std::to_string(i));
      if (d.active()) loops.emplace_back(source(v, &index), d.terms);
    }
    for (auto& [target, terms] : loops) tangent_loop(target, "=", terms);
    std::string text = decl + " = {";
    for (std::size_t i = 0; i < elements.size(); ++i) text += (i ? ", " : "") + elements[i];
    flush_pending();
    emit_line(text + "};");
    return;
  }
  const Expr* value = init;
  if (const auto* list = dyn_cast<InitListExpr>(init->IgnoreImplicit()); list && list->getNumInits() == 1) {
    value = list->getInit(0);
  }
  if (active) {
    Diff d = diff(value);
    if (d.active()) tangent_loop(source(v, nullptr), "=", d.terms);
    flush_pending();
    emit_line(decl + " = " + d.primal.text + ";");
  } else {
    const Code c = passive_value(value);
    flush_pending();
    emit_line(decl + " = " + c.text + ";");
  }
}

// The init or increment of a for loop that needs no tangent code (see needs_tangent_code).
std::string FunctionEmitter::loop_header_part(const Stmt* s) {
  if (!s) return "";
  if (const auto* decls = dyn_cast<DeclStmt>(s)) {
    std::string text;
    for (const Decl* d : decls->decls()) {
      const auto* v = dyn_cast<VarDecl>(d);
      if (!v) {
        error(d->getLocation(), "this declaration is not supported in a for-loop header by frontier-ad");
        return "";
      }
      std::string part = text.empty() ? declarator(v, activity_.is_t_typed(v)) : cpp_name(v);
      if (v->getInit()) part += " = " + print(v->getInit()).text;
      text += (text.empty() ? "" : ", ") + part;
    }
    return text;
  }
  // A temporary in the header (a constant bound to std::min's reference) wraps it in ExprWithCleanups.
  if (const auto* cleanups = dyn_cast<ExprWithCleanups>(s)) s = cleanups->getSubExpr();
  if (const auto* bin = dyn_cast<BinaryOperator>(s); bin && bin->getOpcode() == BO_Comma) {
    return loop_header_part(bin->getLHS()) + ", " + loop_header_part(bin->getRHS());  // `++i, --j`
  }
  if (const auto* e = dyn_cast<Expr>(s)) return print(e).text;
  error(s->getBeginLoc(), "unsupported for-loop header");
  return "";
}

// True when `s` declares or assigns an active variable, or calls a routine with active arguments: it then
// becomes several statements (temporaries, tangent loops, the primal one), which a loop header cannot hold.
bool FunctionEmitter::needs_tangent_code(const Stmt* s) const {
  if (!s) return false;
  if (const auto* decls = dyn_cast<DeclStmt>(s)) {
    for (const Decl* d : decls->decls()) {
      if (const auto* v = dyn_cast<VarDecl>(d); v && is_active(v)) return true;
    }
  }
  if (const auto* bin = dyn_cast<BinaryOperator>(s); bin && bin->isAssignmentOp()) {
    if (const VarDecl* target = base_variable(bin->getLHS()); target && is_active(target)) return true;
  }
  if (const auto* call = dyn_cast<CallExpr>(s); call && user_callee(call) && refers_to_active(call))
    return true;
  for (const Stmt* child : s->children()) {
    if (needs_tangent_code(child)) return true;
  }
  return false;
}

// A loop body, in braces; a `continue` in it (not in a nested loop) runs `before_continue` first.
void FunctionEmitter::loop_body(const Stmt* body, const std::string& before_continue) {
  continue_code_.push_back(before_continue);
  const bool wrap = !isa<CompoundStmt>(body);
  if (wrap) emit_line("{");
  statement(body);
  if (wrap) emit_line("}");
  continue_code_.pop_back();
}

// `while (cond) { body step }`, or, when the condition needs code of its own (an assignment hoisted out of
// it), `while (true) { cond_code if (!cond) break; body step }`; `continue` runs `step` first, as a for
// loop's continue runs its increment.
void FunctionEmitter::guarded_loop(const Code& cond, const std::string& cond_code, const Stmt* body,
                                   const std::string& step) {
  if (cond_code.empty()) {
    emit_line("while (" + cond.text + ") {");
  } else {
    emit_line("while (true) {");
    out_ += cond_code;
    emit_line("if (!" + cond.at(kUnary) + ") break;");
  }
  loop_body(body, step);
  out_ += step;
  emit_line("}");
}

// A for loop as written, unless its init or increment needs tangent code (an active variable declared in the
// header, `t *= x` as the increment) or its condition does: then
// `{ init  while (cond) { body  increment } }`.
void FunctionEmitter::for_loop(const ForStmt* loop) {
  if (loop->getConditionVariable()) {
    error(loop->getBeginLoc(), "a for loop with a condition variable is not supported by frontier-ad");
    return;
  }
  Code cond = Code::atom("true");
  const std::string cond_code = loop->getCond() ? rendered([&] { cond = print(loop->getCond()); }) : "";
  if (cond_code.empty() && !needs_tangent_code(loop->getInit()) && !needs_tangent_code(loop->getInc())) {
    const std::string init = loop_header_part(loop->getInit());
    const std::string inc = loop_header_part(loop->getInc());
    emit_line("for (" + init + "; " + (loop->getCond() ? cond.text : "") + "; " + inc + ")");
    loop_body(loop->getBody(), "");
    return;
  }
  emit_line("{");  // the scope of the variables the header declares
  statement(loop->getInit());
  const std::string step = rendered([&] { statement(loop->getInc()); });
  guarded_loop(cond, cond_code, loop->getBody(), step);
  emit_line("}");
}

void FunctionEmitter::while_loop(const WhileStmt* loop) {
  if (loop->getConditionVariable()) {
    error(loop->getBeginLoc(), "a while loop with a condition variable is not supported by frontier-ad");
    return;
  }
  Code cond;
  const std::string cond_code = rendered([&] { cond = print(loop->getCond()); });
  if (!cond_code.empty()) return guarded_loop(cond, cond_code, loop->getBody(), "");
  emit_line("while (" + cond.text + ")");
  loop_body(loop->getBody(), "");
}

// The code a hoisted assignment in the condition needs goes at the end of the body, and before each continue.
void FunctionEmitter::do_loop(const DoStmt* loop) {
  Code cond;
  const std::string cond_code = rendered([&] { cond = print(loop->getCond()); });
  if (cond_code.empty()) {
    emit_line("do");
    loop_body(loop->getBody(), "");
  } else {
    emit_line("do {");
    loop_body(loop->getBody(), cond_code);
    out_ += cond_code;
    emit_line("}");
  }
  emit_line("while (" + cond.text + ");");
}

// Emits `case K:` or `default:` and returns the statement the label is on.
const Stmt* FunctionEmitter::switch_label(const SwitchCase* label) {
  if (const auto* c = dyn_cast<CaseStmt>(label)) {
    if (c->caseStmtIsGNURange()) error(c->getBeginLoc(), "case ranges are not supported by frontier-ad");
    emit_line("case " + print(c->getLHS()).text + ":");
  } else {
    emit_line("default:");
  }
  return label->getSubStmt();
}

// A switch as written: labels, breaks and fall-through keep their places, and a `continue` in it belongs to
// the enclosing loop. The statements after each label go in a block of their own, since their tangent code
// declares temporaries and tangents, which a jump to a later label must not cross; a variable the user
// declares after a label is in scope up to the next label only, as C++ requires already.
void FunctionEmitter::switch_statement(const SwitchStmt* s) {
  if (s->getInit() || s->getConditionVariable()) {
    error(s->getBeginLoc(),
          "switch with an initialiser or a condition variable is not supported by frontier-ad");
    return;
  }
  const auto* body = dyn_cast<CompoundStmt>(s->getBody());
  if (!body) {
    error(s->getBody()->getBeginLoc(), "the body of a switch must be a block for frontier-ad");
    return;
  }
  emit_line("switch (" + print(s->getCond()).text + ") {");
  bool open = false;
  auto close = [&] {
    if (open) emit_line("}");
    open = false;
  };
  for (const Stmt* child : body->body()) {
    const Stmt* stmt = child;
    while (const auto* label = dyn_cast<SwitchCase>(stmt)) {
      close();
      stmt = switch_label(label);
    }
    if (is_fallthrough(stmt)) {
      close();
      emit_line("[[fallthrough]];");
      continue;
    }
    if (!open) emit_line("{");
    open = true;
    statement(stmt);
  }
  close();
  emit_line("}");
}

void FunctionEmitter::statement(const Stmt* s) {
  if (!s) return;
  if (const auto* block = dyn_cast<CompoundStmt>(s)) {
    emit_line("{");
    for (const Stmt* child : block->body()) statement(child);
    emit_line("}");
    return;
  }
  if (const auto* decls = dyn_cast<DeclStmt>(s)) {
    for (const Decl* d : decls->decls()) {
      if (const auto* v = dyn_cast<VarDecl>(d)) {
        local(v);
      } else {
        error(d->getLocation(), "this declaration is not supported inside a function by frontier-ad");
      }
    }
    return;
  }
  if (const auto* ret = dyn_cast<ReturnStmt>(s)) {
    const Expr* value = ret->getRetValue();
    if (!value) {
      emit_line("return;");
      return;
    }
    if (pattern_.result) {
      Diff d = diff(value);
      tangent_loop(retd_ + "[" + nd_ + "]", "=", d.terms);
      flush_pending();
      emit_line("return " + d.primal.text + ";");
    } else {
      const Code c = passive_value(value);
      flush_pending();
      emit_line("return " + c.text + ";");
    }
    return;
  }
  if (const auto* branch = dyn_cast<IfStmt>(s)) {
    if (branch->getInit() || branch->getConditionVariable()) {
      error(s->getBeginLoc(), "if with an initialiser or a condition variable is not supported by frontier-ad");
      return;
    }
    emit_line("if (" + print(branch->getCond()).text + ")");
    if (!isa<CompoundStmt>(branch->getThen())) emit_line("{");
    statement(branch->getThen());
    if (!isa<CompoundStmt>(branch->getThen())) emit_line("}");
    if (const Stmt* otherwise = branch->getElse()) {
      emit_line("else");
      // An `else if` stays one, unless its condition needs statements of its own (a hoisted assignment).
      const auto* chained = dyn_cast<IfStmt>(otherwise);
      const bool wrap =
          !isa<CompoundStmt>(otherwise) && !(chained && !needs_tangent_code(chained->getCond()));
      if (wrap) emit_line("{");
      statement(otherwise);
      if (wrap) emit_line("}");
    }
    return;
  }
  if (const auto* loop = dyn_cast<ForStmt>(s)) return for_loop(loop);
  if (const auto* loop = dyn_cast<WhileStmt>(s)) return while_loop(loop);
  if (const auto* loop = dyn_cast<DoStmt>(s)) return do_loop(loop);
  if (const auto* sw = dyn_cast<SwitchStmt>(s)) return switch_statement(sw);
  if (isa<SwitchCase>(s)) {
    error(s->getBeginLoc(),
          "a case label inside a nested statement of its switch is not supported by frontier-ad");
    return;
  }
  if (is_fallthrough(s)) return emit_line("[[fallthrough]];");
  if (const auto* attributed = dyn_cast<AttributedStmt>(s)) {
    return statement(attributed->getSubStmt());  // [[likely]] and the like change no value
  }
  if (isa<BreakStmt>(s)) return emit_line("break;");
  if (isa<ContinueStmt>(s)) {
    if (continue_code_.empty() || continue_code_.back().empty()) return emit_line("continue;");
    // The code may declare temporaries, which the loop's own copy of it declares again: give them a scope.
    // (A continue is never the only statement of an unbraced body: if, loops and cases add braces.)
    const std::string& code = continue_code_.back();
    const bool declares =
        code.find("const ") != std::string::npos || code.find("LocalTangent") != std::string::npos;
    if (declares) emit_line("{");
    out_ += code;
    emit_line("continue;");
    if (declares) emit_line("}");
    return;
  }
  if (isa<NullStmt>(s)) return;
  if (isa<GotoStmt>(s) || isa<IndirectGotoStmt>(s)) {
    error(s->getBeginLoc(), "goto is not supported by frontier-ad");
    return;
  }
  if (isa<LabelStmt>(s)) {
    error(s->getBeginLoc(), "labels (goto targets) are not supported by frontier-ad");
    return;
  }
  if (isa<CXXForRangeStmt>(s)) {
    error(s->getBeginLoc(), "range-based for loops are not supported by frontier-ad; use an index loop");
    return;
  }
  if (isa<CXXTryStmt>(s) || isa<CXXThrowExpr>(s)) {
    error(s->getBeginLoc(), "exceptions are not supported by frontier-ad");
    return;
  }
  if (const auto* e = dyn_cast<Expr>(s)) {
    const Expr* bare = e->IgnoreParens();
    if (const auto* cleanups = dyn_cast<ExprWithCleanups>(bare)) bare = cleanups->getSubExpr();
    if (const auto* bin = dyn_cast<BinaryOperator>(bare); bin && bin->getOpcode() == BO_Comma) {
      statement(bin->getLHS());  // `a = x, b = y;` is `a = x; b = y;`: the comma sequences them
      return statement(bin->getRHS());
    }
    if (const auto* bin = dyn_cast<BinaryOperator>(bare); bin && bin->isAssignmentOp()) return assignment(bin);
    if (const auto* call = dyn_cast<CallExpr>(bare); call && user_callee(call) && refers_to_active(call)) {
      std::string text;
      user_call(call, true, &text);
      flush_pending();
      emit_line(text + ";");
      return;
    }
    const Code c = print(bare);
    flush_pending();
    emit_line(c.text + ";");
    return;
  }
  error(s->getBeginLoc(), std::string("statement '") + s->getStmtClassName() + "' is not supported by frontier-ad");
}

std::string FunctionEmitter::emit() {
  // Reserve every name the function uses, then name the generated entities.
  NameCollector names;
  names.names = &used_names_;
  names.TraverseDecl(const_cast<FunctionDecl*>(fn_));
  t_ = fresh("T");
  const bool with_tangents = pattern_.any();
  if (with_tangents) {
    nbdirs_ = fresh("nbdirs");
    nd_ = fresh("nd");
  }
  if (pattern_.result) retd_ = fresh(cpp_name(fn_) + "_retd");

  std::vector<std::string> prologue;
  std::vector<std::string> params;
  for (unsigned i = 0; i < fn_->getNumParams(); ++i) {
    const ParmVarDecl* p = fn_->getParamDecl(i);
    const bool floating = has_floating_values(p->getOriginalType());
    params.push_back(declarator(p, floating));
    if (!pattern_.params[i]) {
      if (activity_.is_active(p)) {  // a by-value parameter assigned an active value
        tangent_names_[p] = fresh(cpp_name(p) + "d");
        local_tangents_.insert(p);
        prologue.push_back("frontier::LocalTangent<" + t_ + "> " + tangent_names_[p] + "(" + nbdirs_ + ");");
      }
      continue;
    }
    if (p->getName().empty()) {
      error(p->getLocation(), "a parameter that has a tangent must have a name");
      continue;
    }
    const std::string td = fresh(cpp_name(p) + "d");
    const bool output = is_output_parameter(p);
    params.push_back((output ? "" : "const ") + t_ + "* " + td);
    tangent_names_[p] = td;
    const QualType type = p->getOriginalType();
    if (i < cleared_.size() && cleared_[i]) {
      const long long size = output_size(p);
      const std::string count = size > 1 ? std::to_string(size) + " * " + nbdirs_ : nbdirs_;
      prologue.push_back("for (int " + nd_ + " = 0; " + nd_ + " < " + count + "; ++" + nd_ + ") " + td + "[" + nd_ +
                         "] = 0;");
    }
    const bool by_value = !type->isPointerType() && !type->isArrayType() && !type->isReferenceType();
    if (by_value && is_assigned(fn_->getBody(), p)) {
      // The body may assign the parameter: work on a copy of its tangent.
      const std::string copy = fresh(td);
      prologue.push_back("frontier::LocalTangent<" + t_ + "> " + copy + "(" + nbdirs_ + ");");
      prologue.push_back("for (int " + nd_ + " = 0; " + nd_ + " < " + nbdirs_ + "; ++" + nd_ + ") " + copy + "[" +
                         nd_ + "] = " + td + "[" + nd_ + "];");
      tangent_names_[p] = copy;
      local_tangents_.insert(p);
    }
  }
  if (pattern_.result) params.push_back(t_ + "* " + retd_);
  if (with_tangents) params.push_back("int " + nbdirs_);

  // Locals in declaration order.
  struct Locals : RecursiveASTVisitor<Locals> {
    std::vector<const VarDecl*> vars;
    bool VisitVarDecl(VarDecl* v) {
      if (!isa<ParmVarDecl>(v)) vars.push_back(v);
      return true;
    }
  } locals;
  locals.TraverseStmt(fn_->getBody());
  for (const VarDecl* v : locals.vars) {
    if (activity_.is_active(v)) {
      tangent_names_[v] = fresh(cpp_name(v) + "d");
      local_tangents_.insert(v);
    }
  }
  for (unsigned i = 0; i < fn_->getNumParams(); ++i) {
    const ParmVarDecl* p = fn_->getParamDecl(i);
    if (!pattern_.params[i] && activity_.is_active(p) && !local_tangents_.count(p)) {
      error(p->getLocation(), "internal error: parameter '" + cpp_name(p) + "' is active but has no tangent");
    }
  }

  for (const std::string& line : prologue) emit_line(line);
  if (const auto* body = dyn_cast<CompoundStmt>(fn_->getBody())) {
    for (const Stmt* s : body->body()) statement(s);
  }
  const std::string body = out_;

  // Mark tangent arguments the body does not read, so that the routine compiles without warnings.
  std::string unused;
  auto mentions = [&](const std::string& name) {
    return std::regex_search(body, std::regex("\\b" + name + "\\b"));
  };
  for (unsigned i = 0; i < fn_->getNumParams(); ++i) {
    const ParmVarDecl* p = fn_->getParamDecl(i);
    // A parameter the body ignores (the user may have marked it [[maybe_unused]], which is not printed).
    if (!p->getName().empty() && !mentions(cpp_name(p))) unused += "(void)" + cpp_name(p) + ";\n";
    if (pattern_.params[i] && tangent_names_.count(p) && !local_tangents_.count(p) && !mentions(tangent_names_[p])) {
      unused += "(void)" + tangent_names_[p] + ";\n";
    }
  }
  if (with_tangents && !mentions(nbdirs_)) unused += "(void)" + nbdirs_ + ";\n";
  std::string usings;
  for (const std::string& f : intrinsic_names()) {
    if (std::regex_search(body, std::regex("(^|[^A-Za-z0-9_:.])" + f + "\\("))) usings += "using std::" + f + ";\n";
  }

  const QualType ret = fn_->getReturnType();
  const std::string ret_type = ret->isRealFloatingType() ? t_ : ret.getAsString(policy_);
  std::string text = "template <class " + t_ + ">\n" + ret_type + " " + name_ + "(";
  for (std::size_t i = 0; i < params.size(); ++i) text += (i ? ", " : "") + params[i];
  text += ") {\n" + usings + unused + body + "}\n";
  return text;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------

TangentGenerator::TangentGenerator(ASTContext& ctx, Reporter& reporter, bool (*scalar_type)(QualType))
    : ctx_(ctx), reporter_(reporter), is_scalar_type_(scalar_type) {
  for (const Decl* d : ctx.getTranslationUnitDecl()->decls()) {
    if (const auto* nd = dyn_cast<NamedDecl>(d); nd && nd->getIdentifier()) {
      taken_function_names_.push_back(nd->getNameAsString());
    }
  }
}

std::string TangentGenerator::fresh_function_name(const std::string& base) {
  auto taken = [&](const std::string& n) {
    return std::find(taken_function_names_.begin(), taken_function_names_.end(), n) != taken_function_names_.end();
  };
  // Only the user's names are avoided: routines generated for different functions may share a name, as
  // C++ overloads, when those functions do (the augmented residual and the residual it calls).
  std::string name = base;
  for (int k = 0; taken(name); ++k) name = base + "_" + std::to_string(k);
  return name;
}

std::string TangentGenerator::require_tangent(const FunctionDecl* fn, const std::vector<bool>& wrt) {
  FunctionActivity activity(fn, is_scalar_type_);
  const std::set<const VarDecl*> varied = activity.varied(wrt);
  ActivityPattern pattern;
  pattern.params = wrt;
  for (unsigned i = 0; i < fn->getNumParams(); ++i) {
    if (is_output_parameter(fn->getParamDecl(i)) && varied.count(fn->getParamDecl(i))) pattern.params[i] = true;
  }
  pattern.result = fn->getReturnType()->isRealFloatingType() && activity.result_varied(wrt);
  std::vector<bool> cleared(fn->getNumParams(), false);
  bool any_cleared = false;
  for (unsigned i = 0; i < fn->getNumParams(); ++i) {
    const ParmVarDecl* p = fn->getParamDecl(i);
    if (!pattern.params[i] || (i < wrt.size() && wrt[i])) continue;
    const long long size = output_size(p);
    if (size < 0) {
      // Its size is unknown, so its tangent cannot be cleared: only a body that never reads it is correct.
      if (is_read(fn, p)) {
        reporter_.error(p->getLocation(), "the body reads the output '" + p->getNameAsString() +
                                              "', whose tangent frontier-ad must then set to zero on entry; "
                                              "declare its size, as in 'double " + p->getNameAsString() + "[3]'");
      }
      continue;
    }
    if (!written_before_read(fn, p, size)) cleared[i] = any_cleared = true;
  }
  if (!any_cleared) cleared.clear();
  return require(fn, pattern, fn->getLocation(), cleared);
}

std::string TangentGenerator::require_primal(const FunctionDecl* fn) {
  ActivityPattern none;
  none.params.assign(fn->getNumParams(), false);
  return require(fn, none, fn->getLocation());
}

std::string TangentGenerator::require(const FunctionDecl* fn, const ActivityPattern& pattern, SourceLocation use,
                                      const std::vector<bool>& cleared) {
  const Key key{fn, pattern, cleared};
  if (in_progress_[fn] > 0) {
    reporter_.error(use, "recursive call of '" + fn->getNameAsString() + "' is not supported by frontier-ad");
    return fn->getNameAsString();
  }
  if (auto it = names_.find(key); it != names_.end()) return it->second;
  std::string name;
  if (!pattern.any()) {
    name = fn->getNameAsString();
  } else {
    const int variant = variants_[fn]++;
    name = fresh_function_name(fn->getNameAsString() + "_d" + (variant ? std::to_string(variant) : ""));
  }
  names_[key] = name;
  ++in_progress_[fn];
  FunctionEmitter emitter(*this, fn, pattern, name, cleared);
  std::string text = emitter.emit();
  --in_progress_[fn];
  routines_.push_back(Routine{fn, pattern.any(), std::move(text)});
  return name;
}

std::string TangentGenerator::require_global(const VarDecl* var, SourceLocation use) {
  if (auto it = globals_.find(var); it != globals_.end()) return it->second;
  const std::string name = var->getNameAsString();
  globals_[var] = name;
  const QualType type = var->getType();
  if (!type.isConstQualified() || !var->getInit()) {
    reporter_.error(use, "global variable '" + name +
                             "' is not a constant; frontier-ad supports only const and constexpr globals");
    return name;
  }
  if (var->getDeclContext()->getRedeclContext()->isRecord()) {
    reporter_.error(use, "static data member '" + name + "' is not supported by frontier-ad");
    return name;
  }
  // Print the initialiser through a routine-less emitter would need a function; constants are passive and
  // built from literals and other constants, which the source text already shows as the user wrote them.
  const SourceManager& sm = ctx_.getSourceManager();
  const Expr* init = var->getInit();
  std::string init_text =
      Lexer::getSourceText(sm.getExpansionRange(init->getSourceRange()), sm,
                           ctx_.getLangOpts())
          .str();
  // Constants the initialiser names come first.
  struct Refs : RecursiveASTVisitor<Refs> {
    std::vector<const VarDecl*> vars;
    bool VisitDeclRefExpr(DeclRefExpr* e) {
      if (const auto* v = dyn_cast<VarDecl>(e->getDecl()); v && v->hasGlobalStorage()) vars.push_back(v);
      return true;
    }
  } refs;
  refs.TraverseStmt(const_cast<Expr*>(init));
  for (const VarDecl* v : refs.vars) require_global(v, use);
  PrintingPolicy policy(ctx_.getLangOpts());
  std::string decl;
  llvm::raw_string_ostream os(decl);
  type.getUnqualifiedType().print(os, policy, name);
  os.flush();
  // The const of an array's elements is printed with the element type: drop it, the prefix says it.
  decl = std::regex_replace(decl, std::regex("^const "), "");
  global_code_.push_back((var->isConstexpr() ? "constexpr " : "const ") + decl + " = " + init_text + ";\n");
  return name;
}

std::string TangentGenerator::code() const {
  std::string text;
  for (const std::string& g : global_code_) text += g;
  if (!global_code_.empty()) text += "\n";
  for (std::size_t i = 0; i < routines_.size(); ++i) {
    if (i) text += "\n";
    const Routine& routine = routines_[i];
    if (auto it = annotations_.find({routine.fn, routine.tangent}); it != annotations_.end()) {
      std::string::size_type start = 0;
      while (start < it->second.size()) {
        const std::string::size_type end = it->second.find('\n', start);
        text += "// " + it->second.substr(start, end - start) + "\n";
        if (end == std::string::npos) break;
        start = end + 1;
      }
    }
    text += routine.text;
  }
  return text;
}

}  // namespace frontier::ad
