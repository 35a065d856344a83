// Truncated Taylor series by operator overloading, evaluated order by order on a tape.
//
// The Asymptotic Numerical Method expands a solution branch as U(a) = U_0 + a U_1 + ... + a^K U_K and needs,
// at each order k, the order-k coefficient of R(U(a)). `Taylor` is the scalar type that the residual (the
// code frontier-ad generates, or any template on its scalar type) runs on: running it once records every
// operation on a `Tape`, with its value at U_0. The tape then computes coefficients:
//
//   * `sweep(k)` computes the order-k coefficient of every intermediate from the lower ones, with the inputs'
//     order-k coefficients as they are set (zero: then the outputs hold F_k = R_k|_{U_k = 0});
//   * `add_linear(k, du)` adds the part of the order-k coefficients that is linear in the inputs' order-k
//     coefficients, once U_k is known: O(1) per operation, since a recurrence uses u_k only linearly and
//     with the order-0 derivative as its factor;
//   * `linear(du, dy)` is the same first-order sweep on its own: a Jacobian-vector product at U_0.
//
// Design: a tape rather than series that keep their state, because the residual is ordinary C++ whose
// temporaries do not survive from one call to the next; the tape keeps every intermediate's coefficients, so
// order k costs O(k) per operation and a patch of order K costs O(K^2 · operations), not O(K^3).
//
// Stored are normalised coefficients w_k = (1/k!) d^k w / da^k. Recurrences (k >= 1):
//   w = u v   : w_k = Σ_{j=0..k} u_j v_{k-j}
//   w = u / v : w_k = (u_k - Σ_{j=1..k} v_j w_{k-j}) / v_0
//   w = √u    : w_k = (u_k - Σ_{j=1..k-1} w_j w_{k-j}) / (2 w_0)
//   w = e^u   : w_k = (1/k) Σ_{j=1..k} j u_j w_{k-j}
//   w = ln u  : w_k = (u_k - (1/k) Σ_{j=1..k-1} j w_j u_{k-j}) / u_0
//   w = u^r   : w_k = (1/(k u_0)) Σ_{j=1..k} (r j - (k - j)) u_j w_{k-j}          (real r, u_0 != 0)
//   s = sin u, c = cos u   : s_k = (1/k) Σ j u_j c_{k-j},  c_k = -(1/k) Σ j u_j s_{k-j}
//   s = sinh u, c = cosh u : s_k = (1/k) Σ j u_j c_{k-j},  c_k =  (1/k) Σ j u_j s_{k-j}
//   w' = u' / q (atan: q = 1 + u², asin: q = √(1 - u²)) : w_k = (u_k - (1/k) Σ_{j=1..k-1} j w_j q_{k-j}) /
//   q_0
// and tan = sin/cos, tanh = sinh/cosh, acos = π/2 - asin, atan2 through atan of the better-conditioned
// ratio, hypot = √(a² + b²), cbrt and pow with a real exponent through u^r, pow with an integer exponent by
// repeated multiplication (exact at u_0 = 0).
//
// Non-smooth functions follow the transformer's kink rule (codegen/lib/derivative_rules.h): abs and fabs are
// u or -u by the sign of u_0 (u at 0), min and max select an argument by comparing order-0 values (the first
// one at a tie). Comparisons compare order-0 values, so control flow is that of U_0 for the whole patch.
//
// NaN policy: where a function has no Taylor series at U_0 the coefficients are what IEEE arithmetic gives,
// inf or NaN, never a finite substitute: √u and u^r (non-integer r) at u_0 = 0, ln u at u_0 <= 0, u / v at
// v_0 = 0, asin and acos at |u_0| = 1. A division by a small but non-zero v_0 is exact to rounding: its
// coefficients grow like v_0^{-k}, as those of the function do.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace frontier {

class Tape;

namespace detail {
inline Tape*& current_tape() {
  thread_local Tape* tape = nullptr;
  return tape;
}
}  // namespace detail

/// The active scalar: a value recorded on the current tape, or a constant.
class Taylor {
 public:
  Taylor() = default;
  Taylor(double constant) : value_(constant) {}  // NOLINT: constants mix freely with active values

  /// The order-0 coefficient: the value at the expansion point.
  double value() const { return value_; }
  /// The tape node, or -1 for a constant.
  int node() const { return node_; }
  bool is_constant() const { return node_ < 0; }

  explicit operator double() const { return value_; }

  Taylor& operator+=(const Taylor& o);
  Taylor& operator-=(const Taylor& o);
  Taylor& operator*=(const Taylor& o);
  Taylor& operator/=(const Taylor& o);

 private:
  friend class Tape;
  Taylor(int node, double value) : node_(node), value_(value) {}
  int node_ = -1;
  double value_ = 0.0;
};

/// The record of one evaluation, and the coefficients of every recorded value.
class Tape {
 public:
  enum class Op : unsigned char {
    kInput,
    kAdd,
    kSub,
    kMul,
    kDiv,
    kAddConst,
    kMulConst,
    kConstSub,
    kConstDiv,
    kSqrt,
    kExp,
    kLog,
    kPowReal,
    kSin,
    kCos,
    kSinh,
    kCosh,
    kIntegral
  };

  /// Starts recording on this tape in the current thread (tapes nest: the previous one is restored).
  class Recording {
   public:
    explicit Recording(Tape& tape) : previous_(detail::current_tape()) {
      tape.clear();
      detail::current_tape() = &tape;
    }
    ~Recording() { detail::current_tape() = previous_; }
    Recording(const Recording&) = delete;
    Recording& operator=(const Recording&) = delete;

   private:
    Tape* previous_;
  };

  /// An independent variable with value `value`; inputs are numbered in the order they are made.
  Taylor input(double value) {
    const int n = push(Op::kInput, -1, -1, 0.0, value);
    inputs_.push_back(n);
    return Taylor(n, value);
  }
  /// Marks `y` as a dependent; outputs are numbered in the order they are marked. A constant output is
  /// recorded as a node of its own so that every output has coefficients.
  void output(const Taylor& y) {
    outputs_.push_back(y.is_constant() ? push(Op::kAddConst, -1, -1, y.value(), y.value()) : y.node());
  }

  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  int size() const { return static_cast<int>(nodes_.size()); }

  /// Allocates coefficients up to `order`, all zero but the recorded order-0 values.
  void prepare(int order) {
    order_ = order;
    coef_.assign(nodes_.size() * static_cast<std::size_t>(order + 1), 0.0);
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      coef_[i * static_cast<std::size_t>(order + 1)] = nodes_[i].value;
  }
  int order() const { return order_; }

  double& input_coefficient(int input, int k) { return at(inputs_[static_cast<std::size_t>(input)], k); }
  double output_coefficient(int output, int k) const {
    return at(outputs_[static_cast<std::size_t>(output)], k);
  }

  /// Order-k coefficients of every node from the lower ones and the inputs' order-k coefficients.
  void sweep(int k);
  /// Adds to the order-k coefficients the part that is linear in the inputs' order-k coefficients `du`
  /// (also added to the inputs themselves).
  void add_linear(int k, const double* du);
  /// Jacobian-vector product at the expansion point: dy = R'(U_0) du.
  void linear(const double* du, double* dy) const;
  /// The Jacobian R'(U_0), outputs x inputs, column-major into `J`: one forward pass that carries the
  /// derivatives with respect to every input at once (cheaper than one `linear` per column).
  void jacobian(double* J) const;

  // Recording (used by the operators below).
  static Tape& active() {
    Tape* t = detail::current_tape();
    assert(t && "an active Taylor value was used while no tape was recording");
    return *t;
  }
  Taylor record(Op op, const Taylor& a, const Taylor& b, double c, double value) {
    return Taylor(find_or_push(op, a.node(), b.node(), c, value), value);
  }
  Taylor record(Op op, const Taylor& a, double c, double value) {
    return Taylor(find_or_push(op, a.node(), -1, c, value), value);
  }
  /// A node whose companion (cos for sin, ...) is recorded right after it. sin u and cos u of the same u
  /// are one pair however often the code asks for either.
  Taylor record_pair(Op first, Op second, const Taylor& a, double v1, double v2, Taylor* partner) {
    int n1 = find(first, a.node(), -1, 0.0);
    if (n1 < 0) {
      n1 = push(first, a.node(), -1, 0.0, v1);
      const int n2 = push(second, a.node(), n1, 0.0, v2);
      nodes_[static_cast<std::size_t>(n1)].b = n2;
      remember(n1);
    }
    const Node& first_node = nodes_[static_cast<std::size_t>(n1)];
    *partner = Taylor(first_node.b, nodes_[static_cast<std::size_t>(first_node.b)].value);
    return Taylor(n1, first_node.value);
  }

 private:
  struct Node {
    Op op;
    int a, b;      // operand nodes (b: second operand, companion, or the q of kIntegral), -1 when unused
    double c;      // constant operand
    double value;  // order-0 value
  };

  void clear() {
    nodes_.clear();
    inputs_.clear();
    outputs_.clear();
    coef_.clear();
    partials_.clear();
    std::fill(table_.begin(), table_.end(), -1);
    order_ = 0;
  }

  // Common subexpressions. Generated tangent code evaluates the same operation on the same operands many
  // times (sin t and cos t in the residual and again in each of its derivatives); recorded once, a node
  // costs its O(k) per order once. An open-addressing table maps (op, a, b, c) to the node; sin/cos and
  // sinh/cosh pairs are looked up by their first node with b = -1 (b holds the companion once recorded).
  static bool same_key(const Node& n, Op op, int a, int b, double c) {
    if (n.op != op || n.a != a) return false;
    if (op == Op::kSin || op == Op::kSinh) return true;
    return n.b == b && std::memcmp(&n.c, &c, sizeof c) == 0;
  }
  static std::size_t hash(Op op, int a, int b, double c) {
    std::uint64_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    if (op == Op::kSin || op == Op::kSinh) b = -1, bits = 0;
    // Multiplicative hashing of each field, folded: cheap, and recording runs for every Jacobian.
    std::uint64_t h = (static_cast<std::uint64_t>(op) + 1) * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) + 1) * 0xC2B2AE3D27D4EB4Full;
    h ^= (static_cast<std::uint64_t>(static_cast<std::uint32_t>(b)) + 1) * 0x165667B19E3779F9ull;
    h ^= bits * 0x27D4EB2F165667C5ull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
  // The node with this key, or -1; `slot` receives the free slot where it would go.
  int find(Op op, int a, int b, double c, std::size_t* slot = nullptr) const {
    if (table_.empty()) return -1;
    const std::size_t mask = table_.size() - 1;
    for (std::size_t i = hash(op, a, b, c) & mask;; i = (i + 1) & mask) {
      const int id = table_[i];
      if (id < 0) {
        if (slot) *slot = i;
        return -1;
      }
      if (same_key(nodes_[static_cast<std::size_t>(id)], op, a, b, c)) return id;
    }
  }
  void remember(int id) {
    if (2 * (nodes_.size() + 1) > table_.size()) {
      // Grow to keep the table at most half full, then re-insert every remembered node.
      std::vector<int> old;
      old.swap(table_);
      std::size_t size = 64;
      while (size < 4 * nodes_.size()) size *= 2;
      table_.assign(size, -1);
      for (int other : old) {
        if (other >= 0) insert(other);
      }
    }
    insert(id);
  }
  void insert(int id) {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    const std::size_t mask = table_.size() - 1;
    std::size_t slot = hash(n.op, n.a, n.b, n.c) & mask;
    while (table_[slot] >= 0) slot = (slot + 1) & mask;
    table_[slot] = id;
  }
  int find_or_push(Op op, int a, int b, double c, double value) {
    std::size_t slot = 0;
    const int known = find(op, a, b, c, &slot);
    if (known >= 0) return known;
    const int id = push(op, a, b, c, value);
    if (!table_.empty() && 2 * (nodes_.size() + 1) <= table_.size()) {
      table_[slot] = id;  // the free slot that the search ended on
    } else {
      remember(id);
    }
    return id;
  }
  int push(Op op, int a, int b, double c, double value) {
    nodes_.push_back(Node{op, a, b, c, value});
    partials_.clear();
    return static_cast<int>(nodes_.size()) - 1;
  }
  // The order-0 partial derivatives of every node with respect to its linear operands (a, and b for the
  // binary operations), computed once per recording: add_linear, linear and jacobian all need them, and a
  // patch calls add_linear K times on the same tape.
  void compute_partials() const;
  double& at(int node, int k) { return coef_[static_cast<std::size_t>(node) * (order_ + 1) + k]; }
  double at(int node, int k) const { return coef_[static_cast<std::size_t>(node) * (order_ + 1) + k]; }
  // d(node)/d(operand) at order 0, for one operand value change `da`, `db`.
  double first_order(const Node& n, int self, double da, double db) const;

  std::vector<Node> nodes_;
  std::vector<int> inputs_, outputs_;
  std::vector<double> coef_;
  int order_ = 0;
  // Caches and scratch space of the first-order sweeps. They make a const tape unsafe to share between
  // threads while it sweeps; a tape belongs to one thread anyway (recording is per thread).
  struct Partial {
    double da, db;
  };
  mutable std::vector<Partial> partials_;
  std::vector<int> table_;  // common subexpressions: node ids by hash, -1 for a free slot (size 2^j)
  mutable std::vector<double> scratch_;
};

/// A tape on loan from a per-thread pool, for code that records, sweeps and forgets: a tape that has been
/// used keeps its storage (nodes, coefficients, the subexpression table), so the next loan allocates nothing.
class ScratchTape {
 public:
  ScratchTape() {
    std::vector<Tape*>& free = pool();
    if (free.empty()) {
      owned().emplace_back(new Tape);
      tape_ = owned().back().get();
    } else {
      tape_ = free.back();
      free.pop_back();
    }
  }
  ~ScratchTape() { pool().push_back(tape_); }
  ScratchTape(const ScratchTape&) = delete;
  ScratchTape& operator=(const ScratchTape&) = delete;
  Tape& operator*() const { return *tape_; }
  Tape* operator->() const { return tape_; }

 private:
  static std::vector<Tape*>& pool() {
    thread_local std::vector<Tape*> free;
    return free;
  }
  static std::vector<std::unique_ptr<Tape>>& owned() {
    thread_local std::vector<std::unique_ptr<Tape>> tapes;
    return tapes;
  }
  Tape* tape_;
};

// ---------------------------------------------------------------------------------------------------------
// Arithmetic. An operation on constants only is computed in double and records nothing. So are the
// identities with an exact constant 0 or 1 that generated tangent code is full of (a derivative seeded with
// the identity multiplies by 0 and 1 and adds 0): x·1 = x, x + 0 = x, x - 0 = x, x·0 = 0. The last one is 0
// also where x has no series (x = √u at u_0 = 0): the product is identically zero, as in exact arithmetic;
// it is folded only where the value of x is finite, so that the double and Taylor runs agree on the value.

namespace detail {
inline bool both_constant(const Taylor& a, const Taylor& b) { return a.is_constant() && b.is_constant(); }
// x + 0 is x, except that IEEE gives -0 + 0 = +0: not folded there, so the value is the double one.
inline bool adds_nothing(const Taylor& a, double zero) {
  return zero == 0.0 && !(a.value() == 0.0 && std::signbit(a.value()));
}
}  // namespace detail

namespace detail {
// c · x for an active x: x itself for c = 1, the constant c · x_0 (a signed zero) for c = 0 and finite x_0.
inline Taylor scaled(const Taylor& x, double c) {
  if (c == 1.0) return x;
  if (c == 0.0 && std::isfinite(x.value())) return c * x.value();
  return Tape::active().record(Tape::Op::kMulConst, x, c, x.value() * c);
}
}  // namespace detail

inline Taylor operator+(const Taylor& a, const Taylor& b) {
  if (detail::both_constant(a, b)) return a.value() + b.value();
  if (b.is_constant()) {
    if (detail::adds_nothing(a, b.value())) return a;
    return Tape::active().record(Tape::Op::kAddConst, a, b.value(), a.value() + b.value());
  }
  if (a.is_constant()) {
    if (detail::adds_nothing(b, a.value())) return b;
    return Tape::active().record(Tape::Op::kAddConst, b, a.value(), a.value() + b.value());
  }
  return Tape::active().record(Tape::Op::kAdd, a, b, 0.0, a.value() + b.value());
}
inline Taylor operator-(const Taylor& a) {
  if (a.is_constant()) return -a.value();
  return Tape::active().record(Tape::Op::kMulConst, a, -1.0, -a.value());
}
inline Taylor operator+(const Taylor& a) { return a; }
inline Taylor operator-(const Taylor& a, const Taylor& b) {
  if (detail::both_constant(a, b)) return a.value() - b.value();
  if (b.is_constant()) {
    if (b.value() == 0.0) return a;  // x - 0 = x exactly, also for x = -0
    return Tape::active().record(Tape::Op::kAddConst, a, -b.value(), a.value() - b.value());
  }
  if (a.is_constant()) return Tape::active().record(Tape::Op::kConstSub, b, a.value(), a.value() - b.value());
  return Tape::active().record(Tape::Op::kSub, a, b, 0.0, a.value() - b.value());
}
inline Taylor operator*(const Taylor& a, const Taylor& b) {
  if (detail::both_constant(a, b)) return a.value() * b.value();
  if (b.is_constant()) return detail::scaled(a, b.value());
  if (a.is_constant()) return detail::scaled(b, a.value());
  return Tape::active().record(Tape::Op::kMul, a, b, 0.0, a.value() * b.value());
}
inline Taylor operator/(const Taylor& a, const Taylor& b) {
  if (detail::both_constant(a, b)) return a.value() / b.value();
  if (b.is_constant())
    return Tape::active().record(Tape::Op::kMulConst, a, 1.0 / b.value(), a.value() / b.value());
  if (a.is_constant()) return Tape::active().record(Tape::Op::kConstDiv, b, a.value(), a.value() / b.value());
  return Tape::active().record(Tape::Op::kDiv, a, b, 0.0, a.value() / b.value());
}
inline Taylor& Taylor::operator+=(const Taylor& o) { return *this = *this + o; }
inline Taylor& Taylor::operator-=(const Taylor& o) { return *this = *this - o; }
inline Taylor& Taylor::operator*=(const Taylor& o) { return *this = *this * o; }
inline Taylor& Taylor::operator/=(const Taylor& o) { return *this = *this / o; }

// Comparisons: order-0 values (control flow is fixed over a patch).
inline bool operator<(const Taylor& a, const Taylor& b) { return a.value() < b.value(); }
inline bool operator>(const Taylor& a, const Taylor& b) { return a.value() > b.value(); }
inline bool operator<=(const Taylor& a, const Taylor& b) { return a.value() <= b.value(); }
inline bool operator>=(const Taylor& a, const Taylor& b) { return a.value() >= b.value(); }
inline bool operator==(const Taylor& a, const Taylor& b) { return a.value() == b.value(); }
inline bool operator!=(const Taylor& a, const Taylor& b) { return a.value() != b.value(); }

// ---------------------------------------------------------------------------------------------------------
// Math functions, each with the rule it follows.

inline Taylor sqrt(const Taylor& u) {  // w_k = (u_k - Σ w_j w_{k-j}) / (2 w_0)
  if (u.is_constant()) return std::sqrt(u.value());
  return Tape::active().record(Tape::Op::kSqrt, u, 0.0, std::sqrt(u.value()));
}
inline Taylor exp(const Taylor& u) {  // w' = w u'
  if (u.is_constant()) return std::exp(u.value());
  return Tape::active().record(Tape::Op::kExp, u, 0.0, std::exp(u.value()));
}
inline Taylor log(const Taylor& u) {  // w' = u' / u
  if (u.is_constant()) return std::log(u.value());
  return Tape::active().record(Tape::Op::kLog, u, 0.0, std::log(u.value()));
}
inline Taylor log10(const Taylor& u) { return log(u) * (1.0 / std::log(10.0)); }
inline Taylor sin(const Taylor& u) {  // with its companion cos u
  if (u.is_constant()) return std::sin(u.value());
  Taylor c;
  return Tape::active().record_pair(Tape::Op::kSin, Tape::Op::kCos, u, std::sin(u.value()),
                                    std::cos(u.value()), &c);
}
inline Taylor cos(const Taylor& u) {
  if (u.is_constant()) return std::cos(u.value());
  Taylor c;
  Tape::active().record_pair(Tape::Op::kSin, Tape::Op::kCos, u, std::sin(u.value()), std::cos(u.value()), &c);
  return c;
}
inline Taylor tan(const Taylor& u) {  // sin / cos
  if (u.is_constant()) return std::tan(u.value());
  Taylor c;
  const Taylor s = Tape::active().record_pair(Tape::Op::kSin, Tape::Op::kCos, u, std::sin(u.value()),
                                              std::cos(u.value()), &c);
  return s / c;
}
inline Taylor sinh(const Taylor& u) {
  if (u.is_constant()) return std::sinh(u.value());
  Taylor c;
  return Tape::active().record_pair(Tape::Op::kSinh, Tape::Op::kCosh, u, std::sinh(u.value()),
                                    std::cosh(u.value()), &c);
}
inline Taylor cosh(const Taylor& u) {
  if (u.is_constant()) return std::cosh(u.value());
  Taylor c;
  Tape::active().record_pair(Tape::Op::kSinh, Tape::Op::kCosh, u, std::sinh(u.value()), std::cosh(u.value()),
                             &c);
  return c;
}
inline Taylor tanh(const Taylor& u) {  // sinh / cosh
  if (u.is_constant()) return std::tanh(u.value());
  Taylor c;
  const Taylor s = Tape::active().record_pair(Tape::Op::kSinh, Tape::Op::kCosh, u, std::sinh(u.value()),
                                              std::cosh(u.value()), &c);
  return s / c;
}
inline Taylor atan(const Taylor& u) {  // w' = u' / (1 + u²)
  if (u.is_constant()) return std::atan(u.value());
  const Taylor q = 1.0 + u * u;
  return Tape::active().record(Tape::Op::kIntegral, u, q, 0.0, std::atan(u.value()));
}
inline Taylor asin(const Taylor& u) {  // w' = u' / √(1 - u²)
  if (u.is_constant()) return std::asin(u.value());
  const Taylor q = sqrt(1.0 - u * u);
  return Tape::active().record(Tape::Op::kIntegral, u, q, 0.0, std::asin(u.value()));
}
inline Taylor acos(const Taylor& u) {  // π/2 - asin u
  if (u.is_constant()) return std::acos(u.value());
  return M_PI_2 - asin(u);
}
inline Taylor atan2(const Taylor& y, const Taylor& x) {
  // The derivative of atan2 is that of atan(y / x) (or of -atan(x / y)); the order-0 value fixes the branch.
  if (detail::both_constant(y, x)) return std::atan2(y.value(), x.value());
  const double value = std::atan2(y.value(), x.value());
  const Taylor series = std::fabs(x.value()) >= std::fabs(y.value()) ? atan(y / x) : -atan(x / y);
  return series + (value - series.value());
}
inline Taylor pow(const Taylor& u, int n) {  // repeated squaring: exact, also at u_0 = 0
  if (u.is_constant()) return std::pow(u.value(), n);
  if (n < 0) return 1.0 / pow(u, -n);
  Taylor result = 1.0;
  Taylor base = u;
  for (int e = n; e > 0; e >>= 1) {
    if (e & 1) result = result * base;
    if (e > 1) base = base * base;
  }
  return result;
}
inline Taylor pow(const Taylor& u, double r) {  // w' = r w u' / u
  if (u.is_constant()) return std::pow(u.value(), r);
  if (r == std::floor(r) && std::fabs(r) < 64) return pow(u, static_cast<int>(r));
  return Tape::active().record(Tape::Op::kPowReal, u, r, std::pow(u.value(), r));
}
inline Taylor pow(const Taylor& u, const Taylor& v) {  // exp(v ln u) for an active exponent
  if (v.is_constant()) return pow(u, v.value());
  if (u.is_constant() && u.value() > 0) return exp(v * std::log(u.value()));
  return exp(v * log(u));
}
inline Taylor pow(double u, const Taylor& v) { return pow(Taylor(u), v); }
inline Taylor cbrt(const Taylor& u) {  // sign(u) |u|^(1/3)
  if (u.is_constant()) return std::cbrt(u.value());
  return u.value() >= 0 ? pow(u, 1.0 / 3.0) : -pow(-u, 1.0 / 3.0);
}
inline Taylor hypot(const Taylor& a, const Taylor& b) { return sqrt(a * a + b * b); }
inline Taylor fabs(const Taylor& u) { return u.value() >= 0 ? u : -u; }
inline Taylor abs(const Taylor& u) { return fabs(u); }
inline Taylor fmin(const Taylor& a, const Taylor& b) { return b.value() < a.value() ? b : a; }
inline Taylor fmax(const Taylor& a, const Taylor& b) { return a.value() < b.value() ? b : a; }
inline Taylor min(const Taylor& a, const Taylor& b) { return fmin(a, b); }
inline Taylor max(const Taylor& a, const Taylor& b) { return fmax(a, b); }

// ---------------------------------------------------------------------------------------------------------
// Sweeps.

inline void Tape::sweep(int k) {
  assert(k >= 1 && k <= order_);
  const double inv_k = 1.0 / k;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const int self = static_cast<int>(i);
    auto a = [&](int j) { return at(n.a, j); };
    auto w = [&](int j) { return at(self, j); };
    double r = 0.0;
    switch (n.op) {
      case Op::kInput:
        continue;  // set by the caller
      case Op::kAdd:
        r = a(k) + at(n.b, k);
        break;
      case Op::kSub:
        r = a(k) - at(n.b, k);
        break;
      case Op::kAddConst:
        r = n.a >= 0 ? a(k) : 0.0;
        break;
      case Op::kMulConst:
        r = n.c * a(k);
        break;
      case Op::kConstSub:
        r = -a(k);
        break;
      case Op::kMul:
        for (int j = 0; j <= k; ++j) r += a(j) * at(n.b, k - j);
        break;
      case Op::kDiv:
        r = a(k);
        for (int j = 1; j <= k; ++j) r -= at(n.b, j) * w(k - j);
        r /= at(n.b, 0);
        break;
      case Op::kConstDiv:
        for (int j = 1; j <= k; ++j) r -= a(j) * w(k - j);
        r /= a(0);
        break;
      case Op::kSqrt:
        r = a(k);
        for (int j = 1; j < k; ++j) r -= w(j) * w(k - j);
        r /= 2.0 * w(0);
        break;
      case Op::kExp:
        for (int j = 1; j <= k; ++j) r += j * a(j) * w(k - j);
        r *= inv_k;
        break;
      case Op::kLog:
        for (int j = 1; j < k; ++j) r += j * w(j) * a(k - j);
        r = (a(k) - r * inv_k) / a(0);
        break;
      case Op::kPowReal:
        for (int j = 1; j <= k; ++j) r += (n.c * j - (k - j)) * a(j) * w(k - j);
        r /= k * a(0);
        break;
      case Op::kSin:
      case Op::kSinh:
        for (int j = 1; j <= k; ++j) r += j * a(j) * at(n.b, k - j);
        r *= inv_k;
        break;
      case Op::kCos:
        for (int j = 1; j <= k; ++j) r -= j * a(j) * at(n.b, k - j);
        r *= inv_k;
        break;
      case Op::kCosh:
        for (int j = 1; j <= k; ++j) r += j * a(j) * at(n.b, k - j);
        r *= inv_k;
        break;
      case Op::kIntegral:
        for (int j = 1; j < k; ++j) r += j * w(j) * at(n.b, k - j);
        r = (a(k) - r * inv_k) / at(n.b, 0);
        break;
    }
    at(self, k) = r;
  }
}

inline double Tape::first_order(const Node& n, int self, double da, double db) const {
  const double w0 = n.value;
  switch (n.op) {
    case Op::kInput:
      return 0.0;
    case Op::kAdd:
      return da + db;
    case Op::kSub:
      return da - db;
    case Op::kAddConst:
      return da;
    case Op::kMulConst:
      return n.c * da;
    case Op::kConstSub:
      return -da;
    case Op::kMul:
      return nodes_[static_cast<std::size_t>(n.b)].value * da +
             nodes_[static_cast<std::size_t>(n.a)].value * db;
    case Op::kDiv:
      return (da - w0 * db) / nodes_[static_cast<std::size_t>(n.b)].value;
    case Op::kConstDiv:
      return -w0 * da / nodes_[static_cast<std::size_t>(n.a)].value;
    case Op::kSqrt:
      return da / (2.0 * w0);
    case Op::kExp:
      return w0 * da;
    case Op::kLog:
      return da / nodes_[static_cast<std::size_t>(n.a)].value;
    case Op::kPowReal:
      return n.c * w0 * da / nodes_[static_cast<std::size_t>(n.a)].value;
    case Op::kSin:
      return nodes_[static_cast<std::size_t>(n.b)].value * da;  // cos u_0
    case Op::kCos:
      return -nodes_[static_cast<std::size_t>(n.b)].value * da;  // -sin u_0
    case Op::kSinh:
    case Op::kCosh:
      return nodes_[static_cast<std::size_t>(n.b)].value * da;
    case Op::kIntegral:
      return da / nodes_[static_cast<std::size_t>(n.b)].value;
  }
  (void)self;
  return 0.0;
}

// The operand whose order-k change enters the node's order-k coefficient linearly: `a` always; `b` only for
// the binary operations (for the others b is a companion or q, which enters at lower orders only).
namespace detail {
inline bool second_operand_is_linear(Tape::Op op) {
  return op == Tape::Op::kAdd || op == Tape::Op::kSub || op == Tape::Op::kMul || op == Tape::Op::kDiv;
}
}  // namespace detail

inline void Tape::compute_partials() const {
  if (partials_.size() == nodes_.size()) return;
  partials_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    // Every first_order rule is linear in (da, db): its coefficients are its values at (1, 0) and (0, 1).
    partials_[i].da = n.a >= 0 ? first_order(n, static_cast<int>(i), 1.0, 0.0) : 0.0;
    partials_[i].db =
        detail::second_operand_is_linear(n.op) ? first_order(n, static_cast<int>(i), 0.0, 1.0) : 0.0;
  }
}

inline void Tape::add_linear(int k, const double* du) {
  compute_partials();
  // Every entry of `delta` is written before it is read (inputs from du, the rest in node order), so the
  // scratch space is only sized, not cleared: a patch calls this K times.
  if (scratch_.size() < nodes_.size()) scratch_.resize(nodes_.size());
  double* delta = scratch_.data();
  for (std::size_t i = 0; i < inputs_.size(); ++i) delta[inputs_[i]] = du[i];
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (n.op != Op::kInput) {
      const Partial& p = partials_[i];
      double d = n.a >= 0 ? p.da * delta[n.a] : 0.0;
      if (p.db != 0.0) d += p.db * delta[n.b];
      delta[i] = d;
    }
    at(static_cast<int>(i), k) += delta[i];
  }
}

inline void Tape::linear(const double* du, double* dy) const {
  compute_partials();
  scratch_.assign(nodes_.size(), 0.0);
  double* delta = scratch_.data();
  for (std::size_t i = 0; i < inputs_.size(); ++i) delta[inputs_[i]] = du[i];
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (n.op == Op::kInput) continue;
    const Partial& p = partials_[i];
    double d = n.a >= 0 ? p.da * delta[n.a] : 0.0;
    if (p.db != 0.0) d += p.db * delta[n.b];
    delta[i] = d;
  }
  for (std::size_t j = 0; j < outputs_.size(); ++j) dy[j] = delta[outputs_[j]];
}

inline void Tape::jacobian(double* J) const {
  compute_partials();
  const std::size_t m = inputs_.size();
  scratch_.assign(nodes_.size() * m, 0.0);
  double* grad = scratch_.data();  // row i: d(node i)/d(inputs)
  for (std::size_t j = 0; j < m; ++j) grad[static_cast<std::size_t>(inputs_[j]) * m + j] = 1.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (n.op == Op::kInput || n.a < 0) continue;
    const Partial& p = partials_[i];
    double* g = grad + i * m;
    const double* ga = grad + static_cast<std::size_t>(n.a) * m;
    if (p.db != 0.0) {
      const double* gb = grad + static_cast<std::size_t>(n.b) * m;
      for (std::size_t j = 0; j < m; ++j) g[j] = p.da * ga[j] + p.db * gb[j];
    } else {
      for (std::size_t j = 0; j < m; ++j) g[j] = p.da * ga[j];
    }
  }
  const std::size_t rows = outputs_.size();
  for (std::size_t r = 0; r < rows; ++r) {
    const double* g = grad + static_cast<std::size_t>(outputs_[r]) * m;
    for (std::size_t j = 0; j < m; ++j) J[j * rows + r] = g[j];
  }
}

}  // namespace frontier
