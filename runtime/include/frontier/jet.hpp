// First derivatives in all directions at once: the forward-mode scalar that gives a residual's Jacobian.
//
// A Jet<N> carries a value and its N partial derivatives with respect to the inputs of one evaluation.
// Evaluating R once on Jets seeded with the identity gives R and its whole Jacobian, with no tape, no
// hashing and no allocation: the Newton corrections, tangents and determinants of the engine ask for
// thousands of Jacobians per graph, and recording a Taylor tape (taylor.hpp) for each was a large part of
// the cost of a complete graph (docs/BENCHMARKS.md). The tape stays the route to the series themselves and
// to second derivatives.
//
// The rules are those of the Taylor scalar at order 1, so that both routes give the same Jacobian to
// rounding: the same kink rule for abs, min and max (decided by the values), comparisons on the values,
// and the same constant folding. A Jet made from a double is a constant: its derivatives are zero and are
// never stored. Products with an exact constant 0 or 1, which generated tangent code is full of (its seeds
// are the identity), are folded as on the tape: x·1 = x, and x·0 = 0 wherever x is finite, even where x
// has no derivative (√u at u = 0); x + 0 = x. Elsewhere IEEE arithmetic decides, as for the series:
// the derivative of √u at u = 0 is inf, that of ln u at u < 0 NaN.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

namespace frontier {

template <int N>
class Jet {
 public:
  static constexpr int kDirections = N;

  Jet() = default;  // uninitialised, like a double: the generated code assigns before it reads
  // NOLINTNEXTLINE: constants mix freely with active values. The derivatives are zeroed although they are
  // never read, so that copying a constant (a local array's entry into a temporary) copies no
  // indeterminate values.
  Jet(double constant) : value_(constant), d_{} {}

  /// Input number `direction` of an evaluation: value `value`, derivative the unit vector e_direction.
  static Jet input(double value, int direction) {
    Jet x;
    x.value_ = value;
    x.constant_ = false;
    x.d_.fill(0.0);
    x.d_[static_cast<std::size_t>(direction)] = 1.0;
    return x;
  }

  double value() const { return value_; }
  bool is_constant() const { return constant_; }
  /// ∂/∂(input k): 0 for a constant.
  double derivative(int k) const { return constant_ ? 0.0 : d_[static_cast<std::size_t>(k)]; }

  explicit operator double() const { return value_; }

  Jet& operator+=(const Jet& o) { return *this = *this + o; }
  Jet& operator-=(const Jet& o) { return *this = *this - o; }
  Jet& operator*=(const Jet& o) { return *this = *this * o; }
  Jet& operator/=(const Jet& o) { return *this = *this / o; }

  // Hidden friends, so that a double converts to a constant Jet on either side.
  friend Jet operator+(const Jet& a) { return a; }
  friend Jet operator-(const Jet& a) { return a.chain(-a.value_, -1.0); }
  friend Jet operator+(const Jet& a, const Jet& b) {
    if (b.constant_) return a.shifted(b.value_);
    if (a.constant_) return b.shifted(a.value_);
    return combine(a.value_ + b.value_, a, 1.0, b, 1.0);
  }
  friend Jet operator-(const Jet& a, const Jet& b) {
    if (b.constant_) return b.value_ == 0.0 ? a : a.shifted(-b.value_);  // x - 0 = x, also for x = -0
    if (a.constant_) return b.chain(a.value_ - b.value_, -1.0);
    return combine(a.value_ - b.value_, a, 1.0, b, -1.0);
  }
  friend Jet operator*(const Jet& a, const Jet& b) {
    if (b.constant_) return a.scaled(b.value_);
    if (a.constant_) return b.scaled(a.value_);
    return combine(a.value_ * b.value_, a, b.value_, b, a.value_);
  }
  friend Jet operator/(const Jet& a, const Jet& b) {
    if (b.constant_) return a.chain(a.value_ / b.value_, 1.0 / b.value_);
    const double w = a.value_ / b.value_;
    if (a.constant_) return b.chain(w, -w / b.value_);
    return combine(w, a, 1.0 / b.value_, b, -w / b.value_);
  }

  friend bool operator<(const Jet& a, const Jet& b) { return a.value_ < b.value_; }
  friend bool operator>(const Jet& a, const Jet& b) { return a.value_ > b.value_; }
  friend bool operator<=(const Jet& a, const Jet& b) { return a.value_ <= b.value_; }
  friend bool operator>=(const Jet& a, const Jet& b) { return a.value_ >= b.value_; }
  friend bool operator==(const Jet& a, const Jet& b) { return a.value_ == b.value_; }
  friend bool operator!=(const Jet& a, const Jet& b) { return a.value_ != b.value_; }

  /// f(a) from f(a_0) = `value` and f'(a_0) = `slope`: the chain rule of every elementary function.
  Jet chain(double value, double slope) const {
    if (constant_) return Jet(value);
    Jet w;
    w.value_ = value;
    w.constant_ = false;
    for (int k = 0; k < N; ++k) w.d_[k] = slope * d_[k];
    return w;
  }

 private:
  // x + c for a constant c (x + 0 = x, except -0 + 0 = +0 as IEEE says).
  Jet shifted(double c) const {
    if (c == 0.0 && !(value_ == 0.0 && std::signbit(value_))) return *this;
    Jet w = *this;
    w.value_ = value_ + c;
    return w;
  }
  // c · x for a constant c: x for c = 1, the constant c · x_0 for c = 0 and finite x_0.
  Jet scaled(double c) const {
    if (c == 1.0) return *this;
    if (c == 0.0 && std::isfinite(value_)) return Jet(c * value_);
    return chain(value_ * c, c);
  }
  // value with derivative ca · a' + cb · b', both active.
  static Jet combine(double value, const Jet& a, double ca, const Jet& b, double cb) {
    Jet w;
    w.value_ = value;
    w.constant_ = false;
    for (int k = 0; k < N; ++k) w.d_[k] = ca * a.d_[k] + cb * b.d_[k];
    return w;
  }

  double value_ = 0.0;
  bool constant_ = true;
  std::array<double, N> d_;  // meaningful only when !constant_
};

// ---------------------------------------------------------------------------------------------------------
// Elementary functions: f(u_0) and f'(u_0), through Jet::chain.

template <int N>
Jet<N> sqrt(const Jet<N>& u) {
  const double w = std::sqrt(u.value());
  return u.chain(w, 0.5 / w);
}
template <int N>
Jet<N> exp(const Jet<N>& u) {
  const double w = std::exp(u.value());
  return u.chain(w, w);
}
template <int N>
Jet<N> log(const Jet<N>& u) {
  return u.chain(std::log(u.value()), 1.0 / u.value());
}
template <int N>
Jet<N> log10(const Jet<N>& u) {
  return u.chain(std::log10(u.value()), 1.0 / (u.value() * std::log(10.0)));
}
template <int N>
Jet<N> sin(const Jet<N>& u) {
  return u.chain(std::sin(u.value()), std::cos(u.value()));
}
template <int N>
Jet<N> cos(const Jet<N>& u) {
  return u.chain(std::cos(u.value()), -std::sin(u.value()));
}
template <int N>
Jet<N> tan(const Jet<N>& u) {
  const double c = std::cos(u.value());
  return u.chain(std::tan(u.value()), 1.0 / (c * c));
}
template <int N>
Jet<N> sinh(const Jet<N>& u) {
  return u.chain(std::sinh(u.value()), std::cosh(u.value()));
}
template <int N>
Jet<N> cosh(const Jet<N>& u) {
  return u.chain(std::cosh(u.value()), std::sinh(u.value()));
}
template <int N>
Jet<N> tanh(const Jet<N>& u) {
  const double c = std::cosh(u.value());
  return u.chain(std::tanh(u.value()), 1.0 / (c * c));
}
template <int N>
Jet<N> atan(const Jet<N>& u) {
  return u.chain(std::atan(u.value()), 1.0 / (1.0 + u.value() * u.value()));
}
template <int N>
Jet<N> asin(const Jet<N>& u) {
  return u.chain(std::asin(u.value()), 1.0 / std::sqrt(1.0 - u.value() * u.value()));
}
template <int N>
Jet<N> acos(const Jet<N>& u) {
  return u.chain(std::acos(u.value()), -1.0 / std::sqrt(1.0 - u.value() * u.value()));
}
template <int N>
Jet<N> atan2(const Jet<N>& y, const Jet<N>& x) {
  // d atan2(y, x) = (x dy - y dx) / (x² + y²); the value fixes the branch.
  if (y.is_constant() && x.is_constant()) return std::atan2(y.value(), x.value());
  const double r2 = x.value() * x.value() + y.value() * y.value();
  const Jet<N> linear = y * (x.value() / r2) - x * (y.value() / r2);
  return linear + (std::atan2(y.value(), x.value()) - linear.value());
}
template <int N>
Jet<N> pow(const Jet<N>& u, int n) {  // repeated squaring, as on the tape: exact also at u_0 = 0
  if (u.is_constant()) return std::pow(u.value(), n);
  if (n < 0) return 1.0 / pow(u, -n);
  Jet<N> result = 1.0;
  Jet<N> base = u;
  for (int e = n; e > 0; e >>= 1) {
    if (e & 1) result = result * base;
    if (e > 1) base = base * base;
  }
  return result;
}
template <int N>
Jet<N> pow(const Jet<N>& u, double r) {
  if (r == std::floor(r) && std::fabs(r) < 64) return pow(u, static_cast<int>(r));
  const double w = std::pow(u.value(), r);
  return u.chain(w, r * w / u.value());
}
template <int N>
Jet<N> pow(const Jet<N>& u, const Jet<N>& v) {  // exp(v ln u) for an active exponent
  if (v.is_constant()) return pow(u, v.value());
  if (u.is_constant() && u.value() > 0) return exp(v * std::log(u.value()));
  return exp(v * log(u));
}
template <int N>
Jet<N> pow(double u, const Jet<N>& v) {
  return pow(Jet<N>(u), v);
}
template <int N>
Jet<N> cbrt(const Jet<N>& u) {  // sign(u) |u|^(1/3)
  if (u.is_constant()) return std::cbrt(u.value());
  return u.value() >= 0 ? pow(u, 1.0 / 3.0) : -pow(-u, 1.0 / 3.0);
}
template <int N>
Jet<N> hypot(const Jet<N>& a, const Jet<N>& b) {
  return sqrt(a * a + b * b);
}
template <int N>
Jet<N> fabs(const Jet<N>& u) {
  return u.value() >= 0 ? u : -u;
}
template <int N>
Jet<N> abs(const Jet<N>& u) {
  return fabs(u);
}
template <int N>
Jet<N> fmin(const Jet<N>& a, const Jet<N>& b) {
  return b.value() < a.value() ? b : a;
}
template <int N>
Jet<N> fmax(const Jet<N>& a, const Jet<N>& b) {
  return a.value() < b.value() ? b : a;
}
template <int N>
Jet<N> min(const Jet<N>& a, const Jet<N>& b) {
  return fmin(a, b);
}
template <int N>
Jet<N> max(const Jet<N>& a, const Jet<N>& b) {
  return fmax(a, b);
}

/// R and its Jacobian at U, for a generic `f(const T* U, T* R)` with n unknowns and m equations, on
/// Jet<N> (n <= N, m <= N + 1): R into `R` (m values), ∂R_i/∂U_j into J[i + ld j] (column-major, m x n,
/// leading dimension ld >= m).
template <int N, class F>
void jet_jacobian(const F& f, int n, int m, const double* U, double* R, double* J, int ld) {
  std::array<Jet<N>, N> in;
  std::array<Jet<N>, N + 1> out;  // m = n - 1 for a curve system, but any m <= N + 1 is accepted
  for (int j = 0; j < n; ++j) in[static_cast<std::size_t>(j)] = Jet<N>::input(U[j], j);
  f(in.data(), out.data());
  for (int i = 0; i < m; ++i) {
    const Jet<N>& r = out[static_cast<std::size_t>(i)];
    R[i] = r.value();
    for (int j = 0; j < n; ++j) J[i + ld * j] = r.derivative(j);
  }
}

/// The Jet sizes the Jacobian routes are compiled for: the smallest of them holding n unknowns is used.
constexpr int kSmallJet = 8;
constexpr int kLargeJet = 16;

/// make(std::integral_constant<int, N>()) for the Jet size N that holds n unknowns (kSmallJet or
/// kLargeJet), or Route() (no Jacobian on Jets) beyond kLargeJet. One rule for every Jacobian route.
template <class Route, class Make>
Route for_jet_size(int n, Make make) {
  if (n <= kSmallJet) return make(std::integral_constant<int, kSmallJet>());
  if (n <= kLargeJet) return make(std::integral_constant<int, kLargeJet>());
  return Route();
}

}  // namespace frontier
