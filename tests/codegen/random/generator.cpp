// Writes the random corpus of the differential test of frontier-ad (tests/codegen/random): random functions
// rf_N(const double x[NX], double y[NY]) and the helpers they call, a probe copy that records kinks, and the
// registry that ties each function to its generated tangent. The bodies mix the constructs the README lists
// as supported (all but char variables): scalars and arrays, the operators and math functions, if/else,
// for/while/do with break and continue, for loops that declare and update a real variable in their header,
// switch on an int, assignments used as values, calls of helpers with every kind of parameter.
//
//   random_corpus_generator SEED COUNT PARTS OUTDIR [--avoid value-output-alias]
//
// writes OUTDIR/random_corpus.cpp (the input of frontier-ad), random_corpus_probe.cpp, random_part_K.cpp for K
// < PARTS (the registry, split so that the generated tangents compile in parallel) and random_parts.cpp.
//
// The output depends only on SEED and COUNT: random numbers are raw std::mt19937_64 outputs reduced by our
// own arithmetic, since the std distributions differ between standard libraries.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  bool percent(int p) { return below(100) < p; }
  template <class V>
  const typename V::value_type& pick(const V& v) {
    return v[static_cast<std::size_t>(below(static_cast<int>(v.size())))];
  }

 private:
  std::mt19937_64 engine_;
};

// The same code in two spellings: `plain` goes to the corpus that frontier-ad differentiates, `probe` to the
// copy in which every kink and every branch on a real value calls kink_probe.hpp. Both are built by the same
// random choices, so they compute the same function.
struct Src {
  std::string plain, probe;
};
Src same(const std::string& s) { return {s, s}; }
Src operator+(const Src& a, const Src& b) { return {a.plain + b.plain, a.probe + b.probe}; }
Src operator+(const Src& a, const std::string& b) { return {a.plain + b, a.probe + b}; }
Src operator+(const std::string& a, const Src& b) { return {a + b.plain, a + b.probe}; }
// `plain_name(args)` in the corpus, `probe_name(args)` in the probe copy.
Src call(const std::string& plain_name, const std::string& probe_name, const std::vector<Src>& args) {
  Src out{plain_name + "(", probe_name + "("};
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i > 0) out = out + ", ";
    out = out + args[i];
  }
  return out + ")";
}
Src call(const std::string& name, const std::vector<Src>& args) { return call(name, name, args); }

// A decimal literal in (0, 2], two digits: exact text, no formatting of doubles involved.
std::string constant(Rng& rng) {
  const int k = rng.between(5, 200);
  return std::to_string(k / 100) + "." + std::to_string(k / 10 % 10) + std::to_string(k % 10);
}

struct Array {
  std::string name;
  int size;
};

struct LoopVar {
  std::string name;
  int bound;  // takes the values 0 .. bound-1
};

enum class ParamKind { kScalar, kPassiveInt, kArrayIn, kRef, kArrayOut };
struct Param {
  ParamKind kind;
  std::string name;
  int size = 0;              // arrays: number of elements read or written
  bool bracket = false;      // arrays: `const double v[K]` rather than `const double* v`
};
struct Helper {
  std::string name;
  std::vector<Param> params;
  bool returns = false;
  bool pure() const {
    for (const Param& p : params) {
      if (p.kind == ParamKind::kRef || p.kind == ParamKind::kArrayOut) return false;
    }
    return returns;
  }
};

// What the code being generated can see at the current point.
struct Scope {
  std::vector<std::string> readable;    // real scalars that hold a value
  std::vector<std::string> assignable;  // real scalars that may be written
  std::vector<Array> arrays;            // real arrays that hold values (x and the filled locals)
  std::vector<Array> writable_arrays;   // real arrays that may be written (y and the locals)
  std::vector<LoopVar> loops;           // enclosing loop counters, innermost last
  std::vector<std::string> ints;        // passive int variables with a value in [1, 3]
};

// Everything in scope that must be read before the end: scalars, the first element of each local or
// parameter array, and the ints.
std::vector<std::string> leftovers(const Scope& s) {
  std::vector<std::string> terms = s.readable;
  for (const Array& a : s.arrays) {
    if (a.name != "x" && a.name != "y") terms.push_back(a.name + "[0]");
  }
  for (const std::string& i : s.ints) terms.push_back("static_cast<double>(" + i + ")");
  return terms;
}

class Generator {
 public:
  Generator(std::uint64_t seed, bool avoid_value_output_alias)
      : rng_(seed), avoid_value_output_alias_(avoid_value_output_alias) {}

  void helpers(int count, std::string& plain, std::string& probe);
  void function(const std::string& name, int nx, int ny, Src& out);

 private:
  static constexpr int kMaxDepth = 3;

  std::string fresh(const std::string& prefix);
  Src expression(Scope& s, int depth);
  Src leaf(Scope& s);
  Src index(Scope& s, int size);
  Src condition(Scope& s, int depth);
  Src bounded(Scope& s, int depth);
  Src off(const Src& e);
  Src helper_call_expression(Scope& s, int depth);
  void statements(Scope& s, int count, int nesting, int indent, Src& out);
  void statement(Scope& s, int nesting, int indent, Src& out);
  void assignment(Scope& s, int indent, Src& out);
  void assignment_as_value(Scope& s, int indent, Src& out);
  void active_header_loop(Scope& s, int nesting, int indent, Src& out);
  void switch_statement(Scope& s, int nesting, int indent, Src& out);
  bool helper_call_statement(Scope& s, int indent, Src& out);
  void consume_locals(const Scope& inner, const Scope& outer, int indent, Src& out);
  static void line(int indent, const Src& text, Src& out) {
    out = out + std::string(static_cast<std::size_t>(2 * indent), ' ') + text + "\n";
  }

  Rng rng_;
  bool avoid_value_output_alias_;
  std::vector<Helper> helpers_;
  std::vector<std::string> globals_;
  std::set<std::string> names_;  // taken in the current function
  int counter_ = 0;
};

// Names clash-prone in the generated code (its tangent names, loop counter, temporaries, template parameter and
// namespace) are drawn now and then, so that the transformer's renaming is exercised too.
const std::vector<std::string> kTrickyNames = {"tmp", "tmp0", "tmp1", "nd", "xd", "yd", "nbdirs", "T",
                                               "frontier", "s0d", "td"};

std::string Generator::fresh(const std::string& prefix) {
  if (rng_.percent(6)) {
    const std::string& t = rng_.pick(kTrickyNames);
    if (names_.insert(t).second) return t;
  }
  std::string name;
  do {
    name = prefix + std::to_string(counter_++);
  } while (!names_.insert(name).second);
  return name;
}

// An index into an array of `size` elements: a constant, or a loop counter kept in range.
Src Generator::index(Scope& s, int size) {
  if (!s.loops.empty() && rng_.percent(70)) {
    const LoopVar& v = rng_.pick(s.loops);
    if (v.bound <= size && rng_.percent(50)) {
      return rng_.percent(70) ? same(v.name) : same(std::to_string(size - 1) + " - " + v.name);
    }
    return same("(" + v.name + " + " + std::to_string(rng_.below(size)) + ") % " + std::to_string(size));
  }
  return same(std::to_string(rng_.below(size)));
}

Src Generator::leaf(Scope& s) {
  const int r = rng_.below(100);
  if ((r < 45 || s.readable.empty()) && !s.arrays.empty()) {
    const Array& a = rng_.pick(s.arrays);
    return same(a.name + "[") + index(s, a.size) + "]";
  }
  if (r < 75 && !s.readable.empty()) return same(rng_.pick(s.readable));
  if (r < 80 && !s.loops.empty()) return same("static_cast<double>(" + rng_.pick(s.loops).name + ")");
  if (r < 83 && !s.ints.empty()) return same("static_cast<double>(" + rng_.pick(s.ints) + ")");
  if (r < 86) return same("M_PI");
  if (r < 90 && !globals_.empty()) return same(rng_.pick(globals_));
  return same(constant(rng_));
}

// `e` moved by a random constant. Kinks and comparisons take their (second) argument through this, so that no
// kink sits at a structural tie (as fmin(a, a), fabs(a - a), or a helper's min(p, q) called with p = q), where
// finite differences never apply; the kink is still crossed at random points.
Src Generator::off(const Src& e) {
  return "(" + e + (rng_.percent(50) ? " + " : " - ") + constant(rng_) + ")";
}

// A factor whose magnitude stays below about 3, so that products and powers cannot grow without bound when a loop
// feeds a variable back into itself.
Src Generator::bounded(Scope& s, int depth) {
  switch (rng_.below(7)) {
    case 0: return call("sin", {expression(s, depth)});
    case 1: return call("cos", {expression(s, depth)});
    case 2: return call("tanh", {expression(s, depth)});
    case 3: return call("atan", {expression(s, depth)});
    case 4: return call("exp", {"0.5 * " + call("sin", {expression(s, depth)})});
    case 5:  // an independent, which lies in [-1, 1] (helpers have none)
      if (!s.arrays.empty() && s.arrays[0].name == "x") return same("x[" + std::to_string(rng_.below(s.arrays[0].size)) + "]");
      return same(constant(rng_));
    default: return same(constant(rng_));
  }
}

// A comparison of real values: a branch, so a kink for finite differences.
Src Generator::condition(Scope& s, int depth) {
  static const char* const ops[] = {"<", "<=", ">", ">="};
  static const char* const probes[] = {"rprobe::klt", "rprobe::kle", "rprobe::kgt", "rprobe::kge"};
  const int op = rng_.below(4);
  const Src a = expression(s, depth), b = off(expression(s, depth));
  return Src{a.plain + " " + ops[op] + " " + b.plain, std::string(probes[op]) + "(" + a.probe + ", " + b.probe + ")"};
}

Src Generator::helper_call_expression(Scope& s, int depth) {
  std::vector<const Helper*> pure;
  for (const Helper& h : helpers_) {
    if (h.pure()) pure.push_back(&h);
  }
  if (pure.empty()) return expression(s, depth);
  const Helper& h = *rng_.pick(pure);
  std::vector<Src> args;
  for (const Param& p : h.params) {
    if (p.kind == ParamKind::kScalar) {
      // A constant argument makes that parameter passive: another activity pattern of the helper.
      args.push_back(rng_.percent(20) ? same(constant(rng_)) : expression(s, depth));
    } else if (p.kind == ParamKind::kPassiveInt) {
      args.push_back(same(std::to_string(rng_.between(1, 3))));
    } else {
      std::vector<Array> fit;
      for (const Array& a : s.arrays) {
        if (a.size >= p.size) fit.push_back(a);
      }
      if (fit.empty()) return expression(s, depth);
      args.push_back(same(rng_.pick(fit).name));
    }
  }
  return call(h.name, args);
}

// A real expression whose value stays bounded and whose every function is evaluated inside its domain.
Src Generator::expression(Scope& s, int depth) {
  if (depth >= kMaxDepth || rng_.percent(15 + 15 * depth)) return leaf(s);
  const int d = depth + 1;
  auto e = [&] { return expression(s, d); };
  const int r = rng_.below(47);
  switch (r) {
    case 0: case 1: case 2: return "(" + e() + " + " + e() + ")";
    case 3: case 4: return "(" + e() + " - " + e() + ")";
    case 5: case 6: case 7: return "(" + e() + " * " + bounded(s, d) + ")";
    case 8: return "-" + leaf(s);
    case 9: { const Src b = e(); return "(" + e() + " / (2 + " + b + " * " + b + "))"; }
    case 10: return "(" + e() + " / (1.5 + " + call("cos", {e()}) + "))";
    case 11: return call("sin", {e()});
    case 12: return call("cos", {e()});
    case 13: return call("tan", {"0.6 * " + call("sin", {e()})});
    case 14: return call("asin", {"0.5 * " + call("tanh", {e()})});
    case 15: return call("acos", {"0.5 * " + call("sin", {e()})});
    case 16: return call("atan", {e()});
    case 17: return call("atan2", {e(), "1.5 + " + call("cos", {e()})});
    case 18: return call("atan2", {"1.5 + " + call("sin", {e()}), e()});
    case 19: return call("sinh", {call("tanh", {e()})});
    case 20: return call("cosh", {call("sin", {e()})});
    case 21: return call("tanh", {e()});
    case 22: return call("exp", {call("tanh", {e()})});
    case 23: return call("exp", {"0.5 * " + call("sin", {e()})});
    case 24: { const Src b = e(); return call("log", {"1.5 + " + b + " * " + b}); }
    case 25: return call("log", {"2 + " + call("sin", {e()})});
    case 26: { const Src b = e(); return call("log10", {"1.5 + " + b + " * " + b}); }
    case 27: return call("sqrt", {"2 + " + call("sin", {e()})});
    case 28: { const Src b = e(); return call("sqrt", {"1 + " + b + " * " + b}); }
    case 29: return call("cbrt", {"2 + " + call("cos", {e()})});
    case 30: return call("cbrt", {call("sin", {e()}) + " - 2"});
    case 31: return call("pow", {"1.5 + " + call("sin", {e()}), "0.5 * " + call("tanh", {e()})});
    case 32: return call("pow", {call("tanh", {e()}), same(rng_.percent(50) ? "2" : "3")});
    case 33: { const Src b = bounded(s, d); return call("pow", {"1 + " + b + " * " + b, same("0.75")}); }
    case 34: return call("pow", {same("2.0"), call("tanh", {e()})});
    case 35: { const Src b = bounded(s, d); return call("hypot", {e(), "0.5 + " + b + " * " + b}); }
    case 36: return call("fabs", "rprobe::kfabs", {off(e())});
    case 37: return call("std::abs", "rprobe::kabs", {off(e())});
    case 38: return call("fmin", "rprobe::kfmin", {e(), off(e())});
    case 39: return call("fmax", "rprobe::kfmax", {e(), off(e())});
    case 40: return call("std::min", "rprobe::kmin", {e(), off(e())});
    case 41: return call("std::max", "rprobe::kmax", {e(), off(e())});
    case 42: case 43: return "(" + condition(s, d + 1) + " ? " + e() + " : " + e() + ")";
    case 44: case 45: if (!helpers_.empty()) return helper_call_expression(s, d); return e();
    default: return "(M_PI * " + e() + ")";
  }
}

// `target op= expression` on a scalar, an array element or an output; factors and divisors stay near 1.
void Generator::assignment(Scope& s, int indent, Src& out) {
  Src target;
  const int pick = rng_.below(100);
  if (pick < 35 && !s.writable_arrays.empty()) {
    const Array& a = rng_.pick(s.writable_arrays);
    target = same(a.name + "[") + index(s, a.size) + "]";
  } else if (!s.assignable.empty()) {
    target = same(rng_.pick(s.assignable));
  } else {
    return;
  }
  // An array element may be read only if its array holds values; a whole-array read is not needed here, so a
  // written element of an unfilled array is only assigned, never updated.
  bool updatable = true;
  for (const Array& a : s.writable_arrays) {
    bool filled = false;
    for (const Array& b : s.arrays) filled = filled || b.name == a.name;
    if (!filled && target.plain.compare(0, a.name.size() + 1, a.name + "[") == 0) updatable = false;
  }
  const int op = updatable ? rng_.below(8) : 0;
  switch (op) {
    case 0: case 1: line(indent, target + " = " + expression(s, 0) + ";", out); break;
    case 2: case 3: line(indent, target + " += " + expression(s, 1) + ";", out); break;
    case 4: line(indent, target + " -= " + expression(s, 1) + ";", out); break;
    case 5: line(indent, target + " *= 0.8 + 0.2 * " + call("sin", {expression(s, 1)}) + ";", out); break;
    case 6: { const Src b = expression(s, 1); line(indent, target + " /= 1.5 + " + b + " * " + b + ";", out); break; }
    default: line(indent, same(rng_.percent(50) ? "++" : "--") + target + ";", out); break;
  }
}

// An assignment used as a value: `a = b = e`, or `a = (b = e) + f` with f not reading b (the order of that
// read and the assignment would be unspecified in C++).
void Generator::assignment_as_value(Scope& s, int indent, Src& out) {
  if (s.assignable.size() < 2) return assignment(s, indent, out);
  const std::string inner = rng_.pick(s.assignable);
  std::string outer;
  do {
    outer = rng_.pick(s.assignable);
  } while (outer == inner);
  const Src value = expression(s, 1);
  if (rng_.percent(40)) {
    line(indent, same(outer + " = " + inner + " = ") + value + ";", out);
    return;
  }
  Scope without = s;
  without.readable.erase(std::remove(without.readable.begin(), without.readable.end(), inner),
                         without.readable.end());
  const Src rest = bounded(without, 1);
  line(indent,
       same(outer + (rng_.percent(50) ? " = (" : " += (") + inner + " = ") + value + ") * " + rest + ";",
       out);
}

// A for loop whose header declares a real variable (`for (double u = e; k < n; ++k, u *= f)`), counted by an
// int declared before it; the body may read and update the variable, and continue.
void Generator::active_header_loop(Scope& s, int nesting, int indent, Src& out) {
  const std::string k = fresh("k");
  const std::string u = fresh("u");
  const int bound = rng_.between(2, 4);
  line(indent, same("int " + k + " = 0;"), out);
  Src step = same("++" + k);
  if (rng_.percent(70)) {
    step = rng_.percent(50) ? step + same(", " + u + " *= 0.8 + 0.2 * ") + call("sin", {expression(s, 1)})
                            : step + same(", " + u + " += ") + expression(s, 1);
  }
  line(indent,
       "for (double " + u + " = " + expression(s, 0) + "; " + k + " < " + std::to_string(bound) + "; " +
           step + ") {",
       out);
  Scope inner = s;
  inner.loops.push_back({k, bound});
  inner.readable.push_back(u);
  inner.assignable.push_back(u);
  statements(inner, rng_.between(1, 2), nesting + 1, indent + 1, out);
  if (rng_.percent(30)) line(indent + 1, "if (" + condition(inner, 1) + ") continue;", out);
  statements(inner, rng_.below(2), nesting + 1, indent + 1, out);
  consume_locals(inner, s, indent + 1, out);
  line(indent, same("}"), out);
}

// A switch on a passive int (a loop counter or a cast of a real value): two to four cases, each in its own
// block, ending in break or falling through, and sometimes a default.
void Generator::switch_statement(Scope& s, int nesting, int indent, Src& out) {
  Src selector;
  if (!s.loops.empty() && rng_.percent(60)) {
    selector = same("(" + rng_.pick(s.loops).name + " + " + std::to_string(rng_.below(3)) + ") % 3");
  } else if (!s.ints.empty()) {
    selector = same(rng_.pick(s.ints));
  } else {
    const Src e = "1.5 + 1.4 * " + call("sin", {expression(s, 1)});
    selector = Src{"static_cast<int>(" + e.plain + ")", "rprobe::kint(" + e.probe + ")"};
  }
  line(indent, "switch (" + selector + ") {", out);
  const int cases = rng_.between(2, 4);
  for (int c = 0; c < cases; ++c) {
    const bool last = c + 1 == cases;
    const bool is_default = last && rng_.percent(40);
    line(indent + 1, same(is_default ? "default: {" : "case " + std::to_string(c) + ": {"), out);
    Scope inner = s;
    statements(inner, rng_.between(1, 2), nesting + 1, indent + 2, out);
    consume_locals(inner, s, indent + 2, out);
    const bool falls = !last && rng_.percent(30);
    if (!falls) line(indent + 2, same("break;"), out);
    line(indent + 1, same("}"), out);
    if (falls) line(indent + 1, same("[[fallthrough]];"), out);
  }
  line(indent, same("}"), out);
}

// A call of a helper as a statement: its reference and array outputs go to distinct locals or outputs.
bool Generator::helper_call_statement(Scope& s, int indent, Src& out) {
  if (helpers_.empty()) return false;
  const Helper& h = rng_.pick(helpers_);
  std::vector<Src> args;
  std::set<std::string> written;
  for (const Param& p : h.params) {
    switch (p.kind) {
      case ParamKind::kScalar: args.push_back(rng_.percent(20) ? same(constant(rng_)) : expression(s, 1)); break;
      case ParamKind::kPassiveInt: args.push_back(same(std::to_string(rng_.between(1, 3)))); break;
      case ParamKind::kArrayIn: {
        std::vector<Array> fit;
        for (const Array& a : s.arrays) {
          if (a.size >= p.size && written.count(a.name) == 0) fit.push_back(a);
        }
        if (fit.empty()) return false;
        args.push_back(same(rng_.pick(fit).name));
        break;
      }
      case ParamKind::kRef: {
        // An in-out reference must hold a value already: only readable scalars.
        std::vector<std::string> fit;
        for (const std::string& v : s.assignable) {
          bool ok = written.count(v) == 0;
          bool has_value = false;
          for (const std::string& r : s.readable) has_value = has_value || r == v;
          if (ok && has_value) fit.push_back(v);
        }
        if (fit.empty()) return false;
        const std::string& v = rng_.pick(fit);
        written.insert(v);
        args.push_back(same(v));
        break;
      }
      case ParamKind::kArrayOut: {
        std::vector<Array> fit;
        for (const Array& a : s.writable_arrays) {
          if (a.size >= p.size && written.count(a.name) == 0) fit.push_back(a);
        }
        if (fit.empty()) return false;
        const Array& a = rng_.pick(fit);
        written.insert(a.name);
        args.push_back(same(a.name));
        break;
      }
    }
  }
  // No argument array may be written through another parameter: aliasing of arrays is outside the tested contract.
  for (std::size_t i = 0; i < h.params.size(); ++i) {
    if (h.params[i].kind == ParamKind::kArrayIn && written.count(args[i].plain) != 0) return false;
  }
  // A by-value argument that names a variable written through another parameter, as in h(s, s) with
  // h(double a, double& r), is valid C++ (a is a copy) and stays in the corpus: it found a transformer bug
  // (FINDINGS.md). --avoid value-output-alias turns it into an expression while that bug is open.
  if (avoid_value_output_alias_) {
    for (std::size_t i = 0; i < h.params.size(); ++i) {
      if (h.params[i].kind != ParamKind::kScalar) continue;
      const std::string& a = args[i].plain;
      bool aliased = written.count(a) != 0;
      for (const std::string& w : written) aliased = aliased || a.compare(0, w.size() + 1, w + "[") == 0;
      if (aliased) args[i] = "(1.0 * " + args[i] + ")";
    }
  }
  if (h.returns && !s.assignable.empty() && rng_.percent(70)) {
    std::vector<std::string> fit;
    for (const std::string& v : s.assignable) {
      if (written.count(v) == 0) fit.push_back(v);
    }
    if (!fit.empty()) {
      line(indent, same(rng_.pick(fit) + (rng_.percent(50) ? " = " : " += ")) + call(h.name, args) + ";", out);
      return true;
    }
  }
  line(indent, call(h.name, args) + ";", out);
  return true;
}

// Folds every scalar that `inner` declared beyond `outer` into an outer scalar before the block closes, so that
// no local is left unread (-Wunused-but-set-variable) and every one reaches the outputs.
void Generator::consume_locals(const Scope& inner, const Scope& outer, int indent, Src& out) {
  for (std::size_t i = outer.readable.size(); i < inner.readable.size(); ++i) {
    if (outer.assignable.empty()) {
      line(indent, same("static_cast<void>(" + inner.readable[i] + ");"), out);
    } else {
      line(indent, same(rng_.pick(outer.assignable) + " += 0.5 * " + inner.readable[i] + ";"), out);
    }
  }
}

void Generator::statements(Scope& s, int count, int nesting, int indent, Src& out) {
  for (int i = 0; i < count; ++i) statement(s, nesting, indent, out);
}

void Generator::statement(Scope& s, int nesting, int indent, Src& out) {
  const int r = rng_.below(112);
  const bool top = nesting == 0;
  if (r >= 100 && r < 104 && nesting < 2) return active_header_loop(s, nesting, indent, out);
  if (r >= 104 && r < 108 && nesting < 2) return switch_statement(s, nesting, indent, out);
  if (r >= 108) return assignment_as_value(s, indent, out);
  if (r < 14) {  // a scalar local
    const std::string v = fresh("s");
    if (rng_.percent(10)) {
      line(indent, same("constexpr double " + v + " = " + constant(rng_) + ";"), out);
      s.readable.push_back(v);
      return;
    }
    line(indent, "double " + v + " = " + expression(s, 0) + ";", out);
    s.readable.push_back(v);
    s.assignable.push_back(v);
    return;
  }
  if (r < 20 && top) {  // a filled array local
    const std::string v = fresh("t");
    const int size = rng_.between(2, 5);
    const std::string i = fresh("i");
    line(indent, same("double " + v + "[" + std::to_string(size) + "];"), out);
    s.loops.push_back({i, size});
    line(indent, same("for (int " + i + " = 0; " + i + " < " + std::to_string(size) + "; ++" + i + ") ") + v +
                     "[" + i + "] = " + expression(s, 0) + ";",
         out);
    s.loops.pop_back();
    s.arrays.push_back({v, size});
    s.writable_arrays.push_back({v, size});
    return;
  }
  if (r < 45) {
    assignment(s, indent, out);
    return;
  }
  if (r < 55 && nesting < 2) {  // if / else on real values
    line(indent, "if (" + condition(s, 1) + ") {", out);
    Scope inner = s;
    statements(inner, rng_.between(1, 3), nesting + 1, indent + 1, out);
    consume_locals(inner, s, indent + 1, out);
    if (rng_.percent(60)) {
      line(indent, same("} else {"), out);
      Scope other = s;
      statements(other, rng_.between(1, 2), nesting + 1, indent + 1, out);
      consume_locals(other, s, indent + 1, out);
    }
    line(indent, same("}"), out);
    return;
  }
  if (r < 67 && nesting < 2) {  // a counted for loop, with an occasional continue or break
    const std::string i = fresh("i");
    std::string bound;
    int range;
    if (!s.ints.empty() && rng_.percent(25)) {
      bound = rng_.pick(s.ints);
      range = 3;
    } else {
      range = rng_.between(2, 5);
      bound = std::to_string(range);
    }
    line(indent, same("for (int " + i + " = 0; " + i + " < " + bound + "; ++" + i + ") {"), out);
    Scope inner = s;
    inner.loops.push_back({i, range});
    if (rng_.percent(25)) line(indent + 1, same("if (" + i + " == " + std::to_string(rng_.below(range)) + ") continue;"), out);
    statements(inner, rng_.between(1, 3), nesting + 1, indent + 1, out);
    if (rng_.percent(25)) line(indent + 1, "if (" + condition(inner, 1) + ") break;", out);
    if (rng_.percent(15)) line(indent + 1, "if (" + condition(inner, 1) + ") continue;", out);
    statements(inner, rng_.below(2), nesting + 1, indent + 1, out);
    consume_locals(inner, s, indent + 1, out);
    line(indent, same("}"), out);
    return;
  }
  if (r < 73 && nesting < 2) {  // while or do-while: the counter moves first, so that continue cannot spin
    const std::string k = fresh("k");
    const int bound = rng_.between(2, 4);
    const bool active = !s.assignable.empty() && rng_.percent(40);
    Src cond = same(k + " < " + std::to_string(bound));
    std::string grow;
    if (active) {
      grow = rng_.pick(s.assignable);
      const std::string limit = constant(rng_);
      cond = cond + Src{" && " + grow + " < " + limit, " && rprobe::klt(" + grow + ", " + limit + ")"};
    }
    line(indent, same("int " + k + " = 0;"), out);
    const bool do_while = rng_.percent(40);
    line(indent, do_while ? same("do {") : "while (" + cond + ") {", out);
    line(indent + 1, same(rng_.percent(50) ? "++" + k + ";" : k + "++;"), out);
    Scope inner = s;
    inner.loops.push_back({k, bound + 1});
    if (active) line(indent + 1, same(grow + " += 0.25 + 0.1 * ") + call("sin", {expression(inner, 1)}) + ";", out);
    statements(inner, rng_.between(1, 2), nesting + 1, indent + 1, out);
    consume_locals(inner, s, indent + 1, out);
    line(indent, do_while ? "} while (" + cond + ");" : same("}"), out);
    return;
  }
  if (r < 78) {  // a passive flag from a comparison, used at once
    const std::string f = fresh("f");
    line(indent, "const bool " + f + " = " + condition(s, 1) + ";", out);
    if (!s.assignable.empty()) {
      const std::string& v = rng_.pick(s.assignable);
      line(indent, same(v + " = " + f + " ? ") + expression(s, 1) + " : " + expression(s, 1) + ";", out);
    } else {
      line(indent, same("static_cast<void>(" + f + ");"), out);
    }
    return;
  }
  if (r < 81 && top) {  // a passive int from a cast: a step function of x, used as a loop bound later
    const std::string m = fresh("m");
    const Src e = "2.3 + 0.9 * " + call("sin", {expression(s, 1)});
    line(indent, Src{"const int " + m + " = static_cast<int>(" + e.plain + ");",
                     "const int " + m + " = rprobe::kint(" + e.probe + ");"},
         out);
    s.ints.push_back(m);
    return;
  }
  if (r < 90) {
    if (!helper_call_statement(s, indent, out)) assignment(s, indent, out);
    return;
  }
  if (r < 94 && nesting < 2) {  // a block-local
    line(indent, same("{"), out);
    Scope inner = s;
    const std::string v = fresh("b");
    line(indent + 1, "double " + v + " = " + expression(inner, 0) + ";", out);
    inner.readable.push_back(v);
    inner.assignable.push_back(v);
    statements(inner, rng_.between(1, 2), nesting + 1, indent + 1, out);
    consume_locals(inner, s, indent + 1, out);
    line(indent, same("}"), out);
    return;
  }
  assignment(s, indent, out);
}

void Generator::helpers(int count, std::string& plain, std::string& probe) {
  // Namespace-scope constants, read by helpers and functions alike.
  for (int g = 0; g < 4; ++g) {
    const std::string name = "kG" + std::to_string(g);
    const std::string text = "constexpr double " + name + " = " + constant(rng_) + ";\n";
    plain += text;
    probe += text;
    globals_.push_back(name);
  }
  plain += "\n";
  probe += "\n";
  for (int j = 0; j < count; ++j) {
    names_.clear();
    counter_ = 0;
    Helper h;
    // One helper is named like the tangent of the one before, to exercise the naming of routines.
    h.name = j > 0 && j % 7 == 3 ? helpers_.back().name + "_d" : "h_" + std::to_string(j);
    h.returns = rng_.percent(75);
    const int nparams = rng_.between(1, 4);
    bool has_output = false;
    for (int p = 0; p < nparams; ++p) {
      Param param;
      const int k = rng_.below(100);
      param.kind = k < 45 ? ParamKind::kScalar
                   : k < 55 ? ParamKind::kPassiveInt
                   : k < 75 ? ParamKind::kArrayIn
                   : k < 88 ? ParamKind::kRef
                            : ParamKind::kArrayOut;
      param.size = rng_.between(1, 3);
      param.bracket = rng_.percent(50);
      param.name = fresh(param.kind == ParamKind::kPassiveInt ? "n" : "a");
      has_output = has_output || param.kind == ParamKind::kRef || param.kind == ParamKind::kArrayOut;
      h.params.push_back(param);
    }
    if (!has_output) h.returns = true;
    // At least one real input, so that the helper has something to differentiate.
    bool has_input = false;
    for (const Param& p : h.params) has_input = has_input || p.kind == ParamKind::kScalar || p.kind == ParamKind::kArrayIn;
    if (!has_input) h.params.push_back({ParamKind::kScalar, fresh("a"), 0, false});

    Scope s;
    std::string signature = std::string(h.returns ? "double " : "void ") + h.name + "(";
    for (std::size_t p = 0; p < h.params.size(); ++p) {
      const Param& q = h.params[p];
      if (p > 0) signature += ", ";
      const std::string size = std::to_string(q.size);
      switch (q.kind) {
        case ParamKind::kScalar:
          signature += "double " + q.name;
          s.readable.push_back(q.name);
          s.assignable.push_back(q.name);
          break;
        case ParamKind::kPassiveInt:
          signature += "int " + q.name;
          s.ints.push_back(q.name);
          break;
        case ParamKind::kArrayIn:
          signature += q.bracket ? "const double " + q.name + "[" + size + "]" : "const double* " + q.name;
          s.arrays.push_back({q.name, q.size});
          break;
        case ParamKind::kRef:
          signature += "double& " + q.name;
          s.readable.push_back(q.name);
          s.assignable.push_back(q.name);
          break;
        case ParamKind::kArrayOut:
          signature += q.bracket ? "double " + q.name + "[" + size + "]" : "double* " + q.name;
          s.writable_arrays.push_back({q.name, q.size});
          break;
      }
    }
    signature += ")";
    Src body = same(signature + " {\n");
    // Outputs are filled first, so that the body may read them.
    for (const Param& q : h.params) {
      if (q.kind != ParamKind::kArrayOut) continue;
      const std::string i = fresh("i");
      s.loops.push_back({i, q.size});
      line(1, same("for (int " + i + " = 0; " + i + " < " + std::to_string(q.size) + "; ++" + i + ") " + q.name +
                   "[" + i + "] = ") + expression(s, 1) + ";",
           body);
      s.loops.pop_back();
      s.arrays.push_back({q.name, q.size});
    }
    statements(s, rng_.between(1, 4), 1, 1, body);
    for (const Param& q : h.params) {
      if (q.kind == ParamKind::kRef) line(1, same(q.name + " += ") + expression(s, 1) + ";", body);
    }
    // Every parameter and local is read at the end: no unused-parameter or unused-variable warnings.
    std::string rest;
    for (const std::string& t : leftovers(s)) rest += " + 0.25 * " + t;
    if (h.returns) {
      line(1, "return " + expression(s, 0) + rest + ";", body);
    } else {
      const Array& o = s.writable_arrays.empty() ? Array{"", 0} : s.writable_arrays.front();
      std::string target = o.name.empty() ? "" : o.name + "[0]";
      for (const Param& q : h.params) {
        if (q.kind == ParamKind::kRef) target = q.name;
      }
      line(1, same(target + " += 0.125 * (0" + rest + ");"), body);
    }
    body = body + "}\n\n";
    plain += body.plain;
    probe += body.probe;
    helpers_.push_back(h);
  }
}

void Generator::function(const std::string& name, int nx, int ny, Src& out) {
  names_.clear();
  names_.insert("x");
  names_.insert("y");
  counter_ = 0;
  Scope s;
  s.arrays.push_back({"x", nx});
  s.writable_arrays.push_back({"y", ny});
  Src body;
  // Sometimes the outputs get values first, so that the body may read and update them.
  const bool early = rng_.percent(40);
  if (early) {
    const std::string i = fresh("i");
    s.loops.push_back({i, ny});
    line(1, same("for (int " + i + " = 0; " + i + " < " + std::to_string(ny) + "; ++" + i + ") y[" + i + "] = ") +
                expression(s, 1) + ";",
         body);
    s.loops.pop_back();
    s.arrays.push_back({"y", ny});
  }
  // A first scalar local, so that blocks always have a scalar of the function to fold their locals into.
  const std::string first = fresh("s");
  line(1, "double " + first + " = " + expression(s, 1) + ";", body);
  s.readable.push_back(first);
  s.assignable.push_back(first);
  statements(s, rng_.between(3, 9), 0, 1, body);
  // Every output ends with a direct dependence on x, and every top-level local reaches an output.
  const std::vector<std::string> terms = leftovers(s);
  for (int i = 0; i < ny; ++i) {
    Src e = expression(s, 1) + " + " + constant(rng_) + " * x[" + std::to_string(rng_.below(nx)) + "]";
    for (std::size_t v = static_cast<std::size_t>(i); v < terms.size(); v += static_cast<std::size_t>(ny)) {
      e = e + " + 0.25 * " + terms[v];
    }
    line(1, same("y[" + std::to_string(i) + "] " + (early ? "+=" : "=") + " ") + e + ";", body);
  }
  out = out + "void " + name + "(const double x[" + std::to_string(nx) + "], double y[" + std::to_string(ny) +
        "]) {\n" + body + "}\n\n";
}

bool write(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  f.close();
  if (!f) std::cerr << "random_corpus_generator: cannot write " << path << "\n";
  return static_cast<bool>(f);
}

int lines_in(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: random_corpus_generator SEED COUNT PARTS OUTDIR [--avoid CONSTRUCT]...\n";
    return 2;
  }
  bool avoid_value_output_alias = false;
  for (int i = 5; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--avoid" && i + 1 < argc && std::string(argv[i + 1]) == "value-output-alias") {
      avoid_value_output_alias = true;
      ++i;
    } else {
      std::cerr << "random_corpus_generator: unknown argument " << a << "\n";
      return 2;
    }
  }
  const std::uint64_t seed = std::strtoull(argv[1], nullptr, 0);
  const int count = std::atoi(argv[2]);
  const int parts = std::atoi(argv[3]);
  const std::string dir = argv[4];
  if (count < 1 || parts < 1) {
    std::cerr << "random_corpus_generator: COUNT and PARTS must be positive\n";
    return 2;
  }

  Generator gen(seed, avoid_value_output_alias);
  Rng shapes(seed ^ 0x9e3779b97f4a7c15ull);
  const std::string banner = "// Generated by tests/codegen/random/generator.cpp (seed " + std::string(argv[1]) +
                             "); DO NOT EDIT.\n";
  std::string plain = banner + "// The random corpus that frontier-ad differentiates.\n#include <algorithm>\n#include <cmath>\n\n";
  std::string probe = banner +
                      "// The probe copy of random_corpus.cpp: kinks and branches record themselves (kink_probe.hpp).\n"
                      "#include <algorithm>\n#include <cmath>\n\n#include \"kink_probe.hpp\"\n\nnamespace rprobe {\n\n";
  gen.helpers(24, plain, probe);

  struct Entry {
    std::string name;
    int nx, ny, line;
  };
  std::vector<Entry> entries;
  for (int n = 0; n < count; ++n) {
    const std::string name = "rf_" + std::to_string(n);
    const int nx = shapes.between(1, 5), ny = shapes.between(1, 4);
    Src f;
    gen.function(name, nx, ny, f);
    entries.push_back({name, nx, ny, lines_in(plain) + 1});
    plain += f.plain;
    probe += f.probe;
  }
  probe += "}  // namespace rprobe\n";

  std::string index = banner + "// The registry of the random corpus, gathered from its parts.\n"
                               "#include \"random_function.hpp\"\n\n";
  for (int p = 0; p < parts; ++p) {
    std::string part = banner + "// Part " + std::to_string(p) + " of the registry of the random corpus.\n" +
                       "#include \"random_corpus_d.hpp\"\n#include \"random_function.hpp\"\n\n";
    std::string decls, table;
    int size = 0;
    for (std::size_t n = static_cast<std::size_t>(p); n < entries.size(); n += static_cast<std::size_t>(parts)) {
      const Entry& e = entries[n];
      const std::string sig = "(const double x[" + std::to_string(e.nx) + "], double y[" + std::to_string(e.ny) + "]);\n";
      decls += "void " + e.name + sig + "namespace rprobe { void " + e.name + sig + "}\n";
      table += "    {\"" + e.name + "\", " + std::to_string(e.nx) + ", " + std::to_string(e.ny) + ", " +
               std::to_string(e.line) + ", &" + e.name + ", &rprobe::" + e.name + ", &rfd::" + e.name +
               "_d<double>},\n";
      ++size;
    }
    part += decls + "\nextern const RandomFunction kRandomPart" + std::to_string(p) + "[];\n" +
            "extern const int kRandomPart" + std::to_string(p) + "Size;\n" + "const RandomFunction kRandomPart" +
            std::to_string(p) + "[] = {\n" + table + "};\nconst int kRandomPart" + std::to_string(p) +
            "Size = " + std::to_string(size) + ";\n";
    if (!write(dir + "/random_part_" + std::to_string(p) + ".cpp", part)) return 1;
    index += "extern const RandomFunction kRandomPart" + std::to_string(p) + "[];\nextern const int kRandomPart" +
             std::to_string(p) + "Size;\n";
  }
  // Back in corpus order: entry n is in part n % parts at position n / parts.
  index += "\nconst std::vector<RandomFunction>& random_functions() {\n  static const std::vector<RandomFunction> all = [] {\n"
           "    const RandomFunction* parts[] = {";
  for (int p = 0; p < parts; ++p) index += (p ? ", " : "") + std::string("kRandomPart") + std::to_string(p);
  index += "};\n    std::vector<RandomFunction> v;\n    for (int n = 0; n < " + std::to_string(count) +
           "; ++n) v.push_back(parts[n % " + std::to_string(parts) + "][n / " + std::to_string(parts) +
           "]);\n    return v;\n  }();\n  return all;\n}\n";
  if (!write(dir + "/random_corpus.cpp", plain) || !write(dir + "/random_corpus_probe.cpp", probe) ||
      !write(dir + "/random_parts.cpp", index)) {
    return 1;
  }
  return 0;
}
