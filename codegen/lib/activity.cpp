//===- activity.cpp - Scalar typing and activity analysis -----------------===//
#include "activity.h"

#include "clang/AST/ASTContext.h"
#include "clang/AST/Expr.h"
#include "clang/AST/ExprCXX.h"
#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/Basic/SourceManager.h"

namespace frontier::ad {

using namespace clang;

bool ActivityPattern::any() const {
  if (result) return true;
  for (bool p : params) {
    if (p) return true;
  }
  return false;
}

bool has_floating_values(QualType type) {
  type = type.getNonReferenceType();
  while (true) {
    if (const auto* ptr = type->getAs<PointerType>()) {
      type = ptr->getPointeeType();
    } else if (const ArrayType* arr = type->getAsArrayTypeUnsafe()) {
      type = arr->getElementType();
    } else {
      break;
    }
  }
  return type->isRealFloatingType();
}

bool is_output_parameter(const ParmVarDecl* param) {
  QualType t = param->getOriginalType();
  if (!has_floating_values(t)) return false;
  if (t->isReferenceType()) return !t.getNonReferenceType().isConstQualified();
  if (const auto* ptr = t->getAs<PointerType>()) return !ptr->getPointeeType().isConstQualified();
  if (const ArrayType* arr = t->getAsArrayTypeUnsafe()) return !arr->getElementType().isConstQualified();
  return false;
}

const VarDecl* base_variable(const Expr* e) {
  e = e->IgnoreParenImpCasts();
  if (const auto* ref = dyn_cast<DeclRefExpr>(e)) return dyn_cast<VarDecl>(ref->getDecl());
  if (const auto* sub = dyn_cast<ArraySubscriptExpr>(e)) {
    if (const auto* ref = dyn_cast<DeclRefExpr>(sub->getBase()->IgnoreParenImpCasts())) {
      return dyn_cast<VarDecl>(ref->getDecl());
    }
    return nullptr;
  }
  if (const auto* un = dyn_cast<UnaryOperator>(e)) {
    if (un->getOpcode() == UO_Deref) {
      if (const auto* ref = dyn_cast<DeclRefExpr>(un->getSubExpr()->IgnoreParenImpCasts())) {
        return dyn_cast<VarDecl>(ref->getDecl());
      }
    }
  }
  return nullptr;
}

const FunctionDecl* user_callee(const CallExpr* call) {
  const FunctionDecl* fn = call->getDirectCallee();
  if (!fn || isa<CXXMethodDecl>(fn)) return nullptr;
  const FunctionDecl* def = nullptr;
  if (!fn->hasBody(def) || !def) return nullptr;
  const SourceManager& sm = fn->getASTContext().getSourceManager();
  if (sm.isInSystemHeader(def->getLocation())) return nullptr;
  return def;
}

void collect_sources(const Expr* e, std::vector<const VarDecl*>& out) {
  if (!e) return;
  e = e->IgnoreParens();
  if (!has_floating_values(e->getType())) return;
  if (const auto* ref = dyn_cast<DeclRefExpr>(e)) {
    if (const auto* var = dyn_cast<VarDecl>(ref->getDecl())) out.push_back(var);
    return;
  }
  if (const auto* sub = dyn_cast<ArraySubscriptExpr>(e)) {
    collect_sources(sub->getBase(), out);  // the index is an integer
    return;
  }
  if (const auto* cond = dyn_cast<ConditionalOperator>(e)) {
    collect_sources(cond->getTrueExpr(), out);  // the condition is not a value source
    collect_sources(cond->getFalseExpr(), out);
    return;
  }
  if (const auto* bin = dyn_cast<BinaryOperator>(e)) {
    if (bin->getOpcode() == BO_Comma) {
      collect_sources(bin->getRHS(), out);
      return;
    }
  }
  for (const Stmt* child : e->children()) {
    if (const auto* ce = dyn_cast_or_null<Expr>(child)) collect_sources(ce, out);
  }
}

namespace {

// True when `e` contains a call of a routine of the translation unit that returns a floating-point value.
bool contains_t_call(const Expr* e) {
  if (const auto* call = dyn_cast<CallExpr>(e)) {
    if (user_callee(call) && call->getType()->isRealFloatingType()) return true;
  }
  for (const Stmt* child : e->children()) {
    if (const auto* ce = dyn_cast_or_null<Expr>(child)) {
      if (contains_t_call(ce)) return true;
    }
  }
  return false;
}

// Gathers the assignment edges of a function body.
class EdgeCollector : public RecursiveASTVisitor<EdgeCollector> {
 public:
  struct RawEdge {
    const VarDecl* target;
    std::vector<const VarDecl*> sources;
    bool from_call;
    bool t_call = false;  // the value comes from a routine of the translation unit returning T
  };
  std::vector<RawEdge> edges;
  std::vector<const VarDecl*> call_outputs;

  bool VisitBinaryOperator(BinaryOperator* op) {
    if (!op->isAssignmentOp()) return true;
    const VarDecl* target = base_variable(op->getLHS());
    if (!target || !has_floating_values(target->getType())) return true;
    RawEdge edge{target, {}, false, contains_t_call(op->getRHS())};
    collect_sources(op->getRHS(), edge.sources);
    edges.push_back(std::move(edge));
    return true;
  }

  bool VisitVarDecl(VarDecl* var) {
    if (isa<ParmVarDecl>(var) || !var->hasInit() || !has_floating_values(var->getType())) return true;
    RawEdge edge{var, {}, false, contains_t_call(var->getInit())};
    collect_sources(var->getInit(), edge.sources);
    edges.push_back(std::move(edge));
    return true;
  }

  bool VisitReturnStmt(ReturnStmt* ret) {
    if (!ret->getRetValue()) return true;
    RawEdge edge{nullptr, {}, false};
    collect_sources(ret->getRetValue(), edge.sources);
    edges.push_back(std::move(edge));
    return true;
  }

  bool VisitCallExpr(CallExpr* call) {
    const FunctionDecl* callee = user_callee(call);
    if (!callee) return true;
    std::vector<const VarDecl*> inputs;
    std::vector<const VarDecl*> outputs;
    const unsigned n = std::min(call->getNumArgs(), callee->getNumParams());
    for (unsigned i = 0; i < n; ++i) {
      collect_sources(call->getArg(i), inputs);
      if (is_output_parameter(callee->getParamDecl(i))) {
        if (const VarDecl* out = base_variable(call->getArg(i))) outputs.push_back(out);
      }
    }
    for (const VarDecl* out : outputs) {
      std::vector<const VarDecl*> sources = inputs;
      sources.insert(sources.end(), outputs.begin(), outputs.end());
      edges.push_back(RawEdge{out, std::move(sources), true});
      call_outputs.push_back(out);
    }
    return true;
  }
};

}  // namespace

FunctionActivity::FunctionActivity(const FunctionDecl* fn, bool (*is_scalar_type)(QualType))
    : fn_(fn), is_scalar_type_(is_scalar_type) {
  collect();
}

void FunctionActivity::collect() {
  EdgeCollector collector;
  collector.TraverseStmt(fn_->getBody());
  for (auto& raw : collector.edges) {
    edges_.push_back(Edge{raw.target, std::move(raw.sources), raw.from_call, raw.t_call});
  }
  call_outputs_ = std::move(collector.call_outputs);

  // Scalar typing: parameters, the template's scalar type, and whatever receives a T value or is handed to
  // a generated routine by pointer or reference.
  for (const ParmVarDecl* p : fn_->parameters()) {
    if (has_floating_values(p->getType())) t_typed_.insert(p);
  }
  struct MarkerFinder : RecursiveASTVisitor<MarkerFinder> {
    bool (*is_scalar)(QualType);
    std::set<const VarDecl*>* out;
    bool VisitVarDecl(VarDecl* v) {
      QualType t = v->getType().getNonReferenceType();
      while (const ArrayType* a = t->getAsArrayTypeUnsafe()) t = a->getElementType();
      if (is_scalar(t)) out->insert(v);
      return true;
    }
  } finder;
  finder.is_scalar = is_scalar_type_;
  finder.out = &t_typed_;
  finder.TraverseStmt(fn_->getBody());
  for (const VarDecl* out : call_outputs_) t_typed_.insert(out);
  for (bool changed = true; changed;) {
    changed = false;
    for (const Edge& e : edges_) {
      if (!e.target || t_typed_.count(e.target)) continue;
      bool t = e.t_call;
      for (const VarDecl* s : e.sources) t = t || t_typed_.count(s) != 0;
      if (t) {
        t_typed_.insert(e.target);
        changed = true;
      }
    }
  }
}

std::set<const VarDecl*> FunctionActivity::varied(const std::vector<bool>& seeds) const {
  std::set<const VarDecl*> varied;
  for (unsigned i = 0; i < fn_->getNumParams() && i < seeds.size(); ++i) {
    if (seeds[i]) varied.insert(fn_->getParamDecl(i));
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const Edge& e : edges_) {
      if (!e.target || varied.count(e.target)) continue;
      for (const VarDecl* s : e.sources) {
        if (varied.count(s)) {
          varied.insert(e.target);
          changed = true;
          break;
        }
      }
    }
  }
  return varied;
}

bool FunctionActivity::result_varied(const std::vector<bool>& seeds) const {
  const std::set<const VarDecl*> v = varied(seeds);
  for (const Edge& e : edges_) {
    if (e.target) continue;
    for (const VarDecl* s : e.sources) {
      if (v.count(s)) return true;
    }
  }
  return false;
}

void FunctionActivity::compute(const ActivityPattern& pattern) {
  const std::set<const VarDecl*> varied_vars = varied(pattern.params);

  // Useful: what flagged outputs and a flagged result are computed from; an output of a call that has a
  // varied argument is useful too, so that a routine's outputs always get tangents together.
  std::set<const VarDecl*> useful;
  bool result_useful = pattern.result;
  for (unsigned i = 0; i < fn_->getNumParams() && i < pattern.params.size(); ++i) {
    if (pattern.params[i] && is_output_parameter(fn_->getParamDecl(i))) useful.insert(fn_->getParamDecl(i));
  }
  for (const Edge& e : edges_) {
    if (!e.from_call) continue;
    for (const VarDecl* s : e.sources) {
      if (varied_vars.count(s)) {
        useful.insert(e.target);
        break;
      }
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const Edge& e : edges_) {
      const bool target_useful = e.target ? useful.count(e.target) != 0 : result_useful;
      if (!target_useful) continue;
      for (const VarDecl* s : e.sources) {
        if (useful.insert(s).second) changed = true;
      }
    }
  }

  active_.clear();
  for (const VarDecl* v : varied_vars) {
    if (useful.count(v) && t_typed_.count(v)) active_.insert(v);
  }
  for (unsigned i = 0; i < fn_->getNumParams() && i < pattern.params.size(); ++i) {
    if (pattern.params[i]) active_.insert(fn_->getParamDecl(i));
  }
}

}  // namespace frontier::ad
