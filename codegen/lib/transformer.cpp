//===- transformer.cpp - frontier-ad from a source file to generated code -===//
#include "transformer.h"

#include <fstream>
#include <memory>
#include <sstream>

#include "clang/AST/ASTConsumer.h"
#include "clang/AST/ASTContext.h"
#include "clang/AST/DeclTemplate.h"
#include "clang/Basic/SourceManager.h"
#include "clang/Format/Format.h"
#include "clang/Frontend/CompilerInstance.h"
#include "clang/Frontend/FrontendAction.h"
#include "clang/Tooling/Core/Replacement.h"
#include "clang/Tooling/Tooling.h"
#include "llvm/Support/raw_ostream.h"
#include "tangent_generator.h"

namespace frontier::ad {

using namespace clang;

namespace {

// The template parameter of a templated input, seen through its instantiation (see transformer.h).
bool is_template_scalar(QualType t) { return t->isSpecificBuiltinType(BuiltinType::LongDouble); }

const char* kMarkerType = "long double";

// What the first parse learns about a requested function.
struct FunctionInfo {
  std::string name;
  bool found = false;
  bool is_template = false;
  std::string qualified_name;
};

// What --augment needs to know about the residual NAME(u, v, RW, extra...).
struct ResidualShape {
  std::vector<std::string> names;       // u, v, RW
  std::vector<std::string> sizes;       // n_u, n_v, n_e
  std::string scalar;                   // double, or the marker type for a template
  std::vector<std::string> extra_decl;  // further parameters, as declared
  std::vector<std::string> extra_names;
  std::vector<std::string> extra_sizes;  // of the extra array parameters, "" for a scalar
};

struct Pass {
  const TransformRequest* request;
  bool generate = false;  // second pass: generate; first pass: inspect
  std::vector<FunctionInfo> infos;
  ResidualShape shape;
  bool shape_ok = false;
  bool parse_failed = false;
  TransformResult result;
};

std::vector<const FunctionDecl*> definitions_named(ASTContext& ctx, const std::string& name,
                                                   std::vector<const FunctionTemplateDecl*>* templates) {
  std::vector<const FunctionDecl*> found;
  const SourceManager& sm = ctx.getSourceManager();
  std::function<void(const DeclContext*)> visit = [&](const DeclContext* dc) {
    for (const Decl* d : dc->decls()) {
      if (const auto* ns = dyn_cast<NamespaceDecl>(d)) {
        visit(ns);
        continue;
      }
      const auto* nd = dyn_cast<NamedDecl>(d);
      if (!nd || !sm.isInMainFile(nd->getLocation())) continue;
      const bool matches = nd->getNameAsString() == name || nd->getQualifiedNameAsString() == name;
      if (!matches) continue;
      if (const auto* ft = dyn_cast<FunctionTemplateDecl>(d)) {
        if (ft->getTemplatedDecl()->isThisDeclarationADefinition() && templates) templates->push_back(ft);
      } else if (const auto* fn = dyn_cast<FunctionDecl>(d); fn && fn->isThisDeclarationADefinition()) {
        found.push_back(fn);
      }
    }
  };
  visit(ctx.getTranslationUnitDecl());
  return found;
}

std::string array_size(const ParmVarDecl* p) {
  if (const auto* array = dyn_cast_or_null<ConstantArrayType>(p->getASTContext().getAsArrayType(p->getOriginalType()))) {
    return std::to_string(array->getSize().getZExtValue());
  }
  return "";
}

class Consumer : public ASTConsumer {
 public:
  explicit Consumer(Pass& pass) : pass_(pass) {}

  void HandleTranslationUnit(ASTContext& ctx) override {
    if (ctx.getDiagnostics().hasErrorOccurred()) {
      pass_.parse_failed = true;
      return;
    }
    Reporter reporter(ctx.getDiagnostics());
    if (pass_.generate) {
      generate(ctx, reporter);
    } else {
      inspect(ctx, reporter);
    }
    if (reporter.failed()) pass_.parse_failed = true;
  }

 private:
  SourceLocation file_start(ASTContext& ctx) {
    const SourceManager& sm = ctx.getSourceManager();
    return sm.getLocForStartOfFile(sm.getMainFileID());
  }

  void inspect(ASTContext& ctx, Reporter& reporter) {
    const TransformRequest& req = *pass_.request;
    for (const std::string& name : req.functions) {
      FunctionInfo info;
      info.name = name;
      std::vector<const FunctionTemplateDecl*> templates;
      const auto fns = definitions_named(ctx, name, &templates);
      if (fns.size() + templates.size() == 0) {
        reporter.error(file_start(ctx), "no definition of a function named '" + name + "' in this file");
      } else if (fns.size() + templates.size() > 1) {
        reporter.error((fns.empty() ? templates[1]->getLocation() : fns.back()->getLocation()),
                       "several functions are named '" + name + "'; frontier-ad needs exactly one");
      } else {
        info.found = true;
        info.is_template = !templates.empty();
        const FunctionDecl* fn = info.is_template ? templates[0]->getTemplatedDecl() : fns[0];
        info.qualified_name = fn->getQualifiedNameAsString();
        if (info.is_template) {
          const TemplateParameterList* params = templates[0]->getTemplateParameters();
          if (params->size() != 1 || !isa<TemplateTypeParmDecl>(params->getParam(0))) {
            reporter.error(templates[0]->getLocation(),
                           "a template function must have exactly one type parameter, its scalar type");
            info.found = false;
          }
        }
        if (info.found) check_parameters(fn, reporter);
        if (info.found && req.augment) shape(fn, info.is_template, reporter);
      }
      pass_.infos.push_back(info);
    }
  }

  std::vector<std::string> wrt_names(const FunctionDecl* fn) {
    const TransformRequest& req = *pass_.request;
    if (!req.wrt.empty()) return req.wrt;
    if (req.augment && fn->getNumParams() >= 2) return {fn->getParamDecl(1)->getNameAsString()};
    return {};
  }

  void check_parameters(const FunctionDecl* fn, Reporter& reporter) {
    const std::vector<std::string> wrt = wrt_names(fn);
    if (wrt.empty()) {
      reporter.error(fn->getLocation(), "name the independent parameters of '" + fn->getNameAsString() +
                                            "' with --wrt");
    }
    for (const std::string& w : wrt) {
      const ParmVarDecl* param = nullptr;
      for (const ParmVarDecl* p : fn->parameters()) {
        if (p->getNameAsString() == w) param = p;
      }
      if (!param) {
        reporter.error(fn->getLocation(), "'" + w + "' is not a parameter of '" + fn->getNameAsString() + "'");
      } else if (!has_floating_values(param->getOriginalType()) &&
                 !param->getOriginalType()->isDependentType()) {
        reporter.error(param->getLocation(), "'" + w + "' is not a floating-point parameter of '" +
                                                 fn->getNameAsString() + "' and cannot be an independent");
      }
    }
  }

  void shape(const FunctionDecl* fn, bool is_template, Reporter& reporter) {
    ResidualShape& s = pass_.shape;
    if (fn->getNumParams() < 3) {
      reporter.error(fn->getLocation(), "--augment needs a residual NAME(u, v, RW): outputs, inputs, residuals");
      return;
    }
    if (!fn->getReturnType()->isVoidType()) {
      reporter.error(fn->getLocation(), "--augment needs a residual that returns void and writes RW");
    }
    for (unsigned i = 0; i < 3; ++i) {
      const ParmVarDecl* p = fn->getParamDecl(i);
      const std::string size = array_size(p);
      if (size.empty()) {
        reporter.error(p->getLocation(), "--augment needs the size of '" + p->getNameAsString() +
                                             "' in the declaration, as in 'const double " + p->getNameAsString() +
                                             "[3]'");
      }
      s.names.push_back(p->getNameAsString());
      s.sizes.push_back(size);
    }
    for (const char* reserved : {"Xi", "RWtXi", "nXi"}) {
      for (const ParmVarDecl* p : fn->parameters()) {
        if (p->getName() == reserved) {
          reporter.error(p->getLocation(), std::string("'") + reserved +
                                               "' is the name --augment gives to an argument; rename this parameter");
        }
      }
    }
    const QualType rw = fn->getParamDecl(2)->getOriginalType();
    s.scalar = is_template ? kMarkerType : "double";
    if (!is_template) {
      if (const ArrayType* a = fn->getASTContext().getAsArrayType(rw)) s.scalar = a->getElementType().getAsString();
    }
    PrintingPolicy policy(fn->getASTContext().getLangOpts());
    for (unsigned i = 3; i < fn->getNumParams(); ++i) {
      const ParmVarDecl* p = fn->getParamDecl(i);
      if (is_template) {
        reporter.error(p->getLocation(), "--augment supports extra parameters only for a residual written with double");
        continue;
      }
      std::string decl;
      llvm::raw_string_ostream os(decl);
      p->getOriginalType().print(os, policy, p->getName());
      os.flush();
      s.extra_decl.push_back(decl);
      s.extra_names.push_back(p->getNameAsString());
      s.extra_sizes.push_back(array_size(p));
    }
    pass_.shape_ok = !reporter.failed();
  }

  void generate(ASTContext& ctx, Reporter& reporter) {
    const TransformRequest& req = *pass_.request;
    TangentGenerator gen(ctx, reporter, &is_template_scalar);
    for (const FunctionInfo& info : pass_.infos) {
      const FunctionDecl* fn = find_generated_input(ctx, info);
      if (!fn) {
        reporter.error(file_start(ctx), "internal error: lost function '" + info.name + "'");
        continue;
      }
      std::vector<bool> wrt(fn->getNumParams(), false);
      for (const std::string& w : wrt_names(fn)) {
        for (unsigned i = 0; i < fn->getNumParams(); ++i) {
          if (fn->getParamDecl(i)->getNameAsString() == w) wrt[i] = true;
        }
      }
      if (req.augment) {
        const std::string wrt_list = wrt_names(fn).front();
        gen.annotate(fn, false,
                     "Step 1, augment (the paper's eq. 6): the boundary system of the mechanism.\n"
                     "  RWtXi = RW . Xi, whose derivative with respect to " + wrt_list +
                         " is (R_" + wrt_list + ")^T Xi, and nXi = Xi . Xi - 1.");
        gen.annotate(fn, true,
                     "Step 2, differentiate with respect to " + wrt_list +
                         " in multi-directional tangent mode; seeded with the identity\n"
                         "  (" + wrt_list + "d = I, nbdirs = " + pass_.shape.sizes[wrt[0] ? 0 : 1] +
                         "), RWtXid[j] = ((R_" + wrt_list + ")^T Xi)_j.\n"
                         "Step 3, reduce: the boundary residual is (RW, RWtXid, nXi).");
        gen.require_primal(fn);
      }
      gen.require_tangent(fn, wrt);
    }
    if (reporter.failed()) return;
    pass_.result.code = gen.code();
    if (req.augment) pass_.result.code += sizes_text();
    pass_.result.ok = true;
  }

  // The argument sizes of the residual as constants, so that code calling the generated functions (the
  // mechanism registry) can check its own declarations against them at compile time or at start-up.
  std::string sizes_text() const {
    const ResidualShape& s = pass_.shape;
    std::string text = "// The sizes of the residual's arguments: " + s.names[0] + ", " + s.names[1] + ", " + s.names[2];
    std::string values = s.sizes[0] + ", " + s.sizes[1] + ", " + s.sizes[2];
    for (std::size_t i = 0; i < s.extra_names.size(); ++i) {
      text += ", " + s.extra_names[i];
      values += ", " + (s.extra_sizes[i].empty() ? std::string("1") : s.extra_sizes[i]);
    }
    const std::string& name = pass_.infos.front().name;
    return "\n" + text + " (1 for a scalar).\ninline constexpr int " + name + "_sizes[] = {" + values + "};\n";
  }

  // The function to generate from: the definition itself, the long double instantiation of a template, or
  // the augmented overload.
  const FunctionDecl* find_generated_input(ASTContext& ctx, const FunctionInfo& info) {
    std::vector<const FunctionTemplateDecl*> templates;
    const auto fns = definitions_named(ctx, info.name, &templates);
    if (pass_.request->augment) {
      for (const FunctionDecl* fn : fns) {
        if (fn->getNumParams() == 6 + pass_.shape.extra_names.size()) return fn;
      }
      return nullptr;
    }
    if (!info.is_template) return fns.empty() ? nullptr : fns[0];
    for (const FunctionTemplateDecl* t : templates) {
      for (const FunctionDecl* spec : t->specializations()) {
        const TemplateArgumentList* args = spec->getTemplateSpecializationArgs();
        if (args && args->size() == 1 && args->get(0).getKind() == TemplateArgument::Type &&
            is_template_scalar(args->get(0).getAsType()) && spec->isThisDeclarationADefinition()) {
          return spec;
        }
      }
    }
    return nullptr;
  }

  Pass& pass_;
};

class Action : public ASTFrontendAction {
 public:
  explicit Action(Pass& pass) : pass_(pass) {}
  std::unique_ptr<ASTConsumer> CreateASTConsumer(CompilerInstance&, StringRef) override {
    return std::make_unique<Consumer>(pass_);
  }

 private:
  Pass& pass_;
};

bool run_pass(Pass& pass, const std::string& code, bool quiet) {
  const TransformRequest& req = *pass.request;
  std::vector<std::string> args = {"-std=c++17", "-resource-dir", req.resource_dir};
  if (quiet) args.push_back("-w");
  args.insert(args.end(), req.clang_args.begin(), req.clang_args.end());
  const bool ok = tooling::runToolOnCodeWithArgs(std::make_unique<Action>(pass), code, args, req.input_path,
                                                 "frontier-ad");
  return ok && !pass.parse_failed;
}

// The code the second pass parses: the user's file, then what the transformer adds to it.
std::string augmented_source(const std::string& original, const Pass& inspected) {
  std::ostringstream out;
  out << original << "\n\n// ---- added by frontier-ad ----\n";
  const TransformRequest& req = *inspected.request;
  for (const FunctionInfo& info : inspected.infos) {
    if (req.augment) {
      const ResidualShape& s = inspected.shape;
      const std::string& scalar = s.scalar;
      out << "void " << info.name << "(const " << scalar << " " << s.names[0] << "[" << s.sizes[0] << "], const "
          << scalar << " " << s.names[1] << "[" << s.sizes[1] << "], const " << scalar << " Xi[" << s.sizes[2]
          << "], " << scalar << " " << s.names[2] << "[" << s.sizes[2] << "], " << scalar << "& RWtXi, " << scalar
          << "& nXi";
      for (const std::string& d : s.extra_decl) out << ", " << d;
      out << ") {\n  " << info.qualified_name << "(" << s.names[0] << ", " << s.names[1] << ", " << s.names[2];
      for (const std::string& n : s.extra_names) out << ", " << n;
      out << ");\n  RWtXi = 0;\n  for (int i = 0; i < " << s.sizes[2] << "; ++i) RWtXi += " << s.names[2]
          << "[i] * Xi[i];\n  nXi = -1;\n  for (int i = 0; i < " << s.sizes[2]
          << "; ++i) nXi += Xi[i] * Xi[i];\n}\n";
    } else if (info.is_template) {
      out << "[[maybe_unused]] static auto* const frontier_ad_instance_" << &info - inspected.infos.data() << " = &"
          << info.qualified_name << "<" << kMarkerType << ">;\n";
    }
  }
  return out.str();
}

std::string format_code(const std::string& code) {
  format::FormatStyle style = format::getGoogleStyle(format::FormatStyle::LK_Cpp);
  style.ColumnLimit = 110;
  const tooling::Range all(0, static_cast<unsigned>(code.size()));
  const tooling::Replacements replacements = format::reformat(style, code, {all}, "generated.hpp");
  auto formatted = tooling::applyAllReplacements(code, replacements);
  if (!formatted) {
    llvm::consumeError(formatted.takeError());
    return code;
  }
  return *formatted;
}

std::string banner(const TransformRequest& req) {
  std::string functions;
  for (const std::string& f : req.functions) functions += (functions.empty() ? "" : ", ") + f;
  std::string wrt;
  for (const std::string& w : req.wrt) wrt += (wrt.empty() ? "" : ",") + w;
  std::string text = "// Generated by frontier-ad " + std::string(kVersion) + " from " + req.input_path +
                     ", function " + functions;
  text += req.augment ? " (--augment" + (wrt.empty() ? std::string() : ", --wrt " + wrt) + ").\n"
                      : " (--wrt " + wrt + ").\n";
  text +=
      "// DO NOT EDIT: this file is regenerated from its source. Tangents follow Tapenade's multi-directional\n"
      "// convention: direction k of element i of x is xd[i * nbdirs + k].\n";
  return text;
}

}  // namespace

TransformResult transform(const TransformRequest& request) {
  std::ifstream in(request.input_path, std::ios::binary);
  if (!in) {
    llvm::errs() << request.input_path << ": error: cannot read the file\n";
    return {};
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string original = buffer.str();

  Pass inspect;
  inspect.request = &request;
  if (!run_pass(inspect, original, false)) return {};

  bool needs_second_source = request.augment;
  for (const FunctionInfo& info : inspect.infos) needs_second_source = needs_second_source || info.is_template;
  Pass generate;
  generate.request = &request;
  generate.generate = true;
  generate.infos = inspect.infos;
  generate.shape = inspect.shape;
  const std::string source = needs_second_source ? augmented_source(original, inspect) : original;
  if (!run_pass(generate, source, true) || !generate.result.ok) return {};

  std::string code = banner(request);
  code += "#pragma once\n\n#include <algorithm>\n#include <cmath>\n\n#include \"frontier/local_tangent.hpp\"\n\n";
  if (!request.namespace_name.empty()) code += "namespace " + request.namespace_name + " {\n\n";
  code += generate.result.code;
  if (!request.namespace_name.empty()) code += "\n}  // namespace " + request.namespace_name + "\n";
  TransformResult result;
  result.ok = true;
  result.code = format_code(code);
  return result;
}

}  // namespace frontier::ad
