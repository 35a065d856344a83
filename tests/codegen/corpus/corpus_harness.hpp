// The checker shared by the corpus tests: a forward dual-number type and `tangent_agrees`, which compares a
// generated multi-directional tangent with central finite differences and with dual numbers.
//
// Neither reference route uses generated code: both evaluate the corpus function as written. For corpus
// files written with `double`, the test includes the file a second time, inside namespace corpus_dual and
// with `#define double Dual`, after every standard header has been included (so the macro only reaches the
// corpus code, whose own #include lines are then no-ops). Templated corpus functions are simply
// instantiated on Dual. A generic evaluator `[](const auto* x, auto* y)` then reaches the double function
// by ordinary lookup (the test's `using namespace corpus_primal`) and the Dual one by argument-dependent
// lookup, since Dual lives in corpus_dual; Dual has no conversion to double, so the two never compete.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace corpus_dual {

// A value and its derivative in one direction. Implicit from double so that literals and passive doubles
// mix with it as they do with double; explicit to int, as static_cast<int>(x) needs.
struct Dual {
  double v = 0.0;
  double d = 0.0;

  constexpr Dual() = default;
  constexpr Dual(double value) : v(value) {}  // NOLINT(google-explicit-constructor): a double is a constant
  constexpr Dual(double value, double tangent) : v(value), d(tangent) {}
  constexpr explicit operator int() const { return static_cast<int>(v); }

  Dual& operator+=(const Dual& o) { return *this = *this + o; }
  Dual& operator-=(const Dual& o) { return *this = *this - o; }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }
  Dual& operator++() {
    v += 1.0;
    return *this;
  }
  Dual& operator--() {
    v -= 1.0;
    return *this;
  }
  Dual operator++(int) {
    const Dual old = *this;
    v += 1.0;
    return old;
  }
  Dual operator--(int) {
    const Dual old = *this;
    v -= 1.0;
    return old;
  }

  friend Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
  friend Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
  friend Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const double q = a.v / b.v;
    return {q, (a.d - q * b.d) / b.v};
  }
  friend Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
  friend Dual operator+(const Dual& a) { return a; }
  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }
};

// The chain rule for each math function, written independently of codegen/lib/derivative_rules.cpp.
inline Dual chain(double value, double derivative, const Dual& a) { return {value, derivative * a.d}; }
inline Dual sin(const Dual& a) { return chain(std::sin(a.v), std::cos(a.v), a); }
inline Dual cos(const Dual& a) { return chain(std::cos(a.v), -std::sin(a.v), a); }
inline Dual tan(const Dual& a) { return chain(std::tan(a.v), 1.0 / (std::cos(a.v) * std::cos(a.v)), a); }
inline Dual asin(const Dual& a) { return chain(std::asin(a.v), 1.0 / std::sqrt(1.0 - a.v * a.v), a); }
inline Dual acos(const Dual& a) { return chain(std::acos(a.v), -1.0 / std::sqrt(1.0 - a.v * a.v), a); }
inline Dual atan(const Dual& a) { return chain(std::atan(a.v), 1.0 / (1.0 + a.v * a.v), a); }
inline Dual sinh(const Dual& a) { return chain(std::sinh(a.v), std::cosh(a.v), a); }
inline Dual cosh(const Dual& a) { return chain(std::cosh(a.v), std::sinh(a.v), a); }
inline Dual tanh(const Dual& a) { return chain(std::tanh(a.v), 1.0 / (std::cosh(a.v) * std::cosh(a.v)), a); }
inline Dual exp(const Dual& a) { return chain(std::exp(a.v), std::exp(a.v), a); }
inline Dual log(const Dual& a) { return chain(std::log(a.v), 1.0 / a.v, a); }
inline Dual log10(const Dual& a) { return chain(std::log10(a.v), 1.0 / (a.v * std::log(10.0)), a); }
inline Dual sqrt(const Dual& a) { return chain(std::sqrt(a.v), 0.5 / std::sqrt(a.v), a); }
inline Dual cbrt(const Dual& a) { return chain(std::cbrt(a.v), 1.0 / (3.0 * std::cbrt(a.v * a.v)), a); }
inline Dual fabs(const Dual& a) { return a.v < 0 ? -a : a; }
inline Dual abs(const Dual& a) { return a.v < 0 ? -a : a; }
inline Dual atan2(const Dual& y, const Dual& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return {std::atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / r2};
}
inline Dual hypot(const Dual& a, const Dual& b) {
  const double r = std::hypot(a.v, b.v);
  return {r, (a.v * a.d + b.v * b.d) / r};
}
inline Dual pow(const Dual& a, const Dual& b) {
  const double value = std::pow(a.v, b.v);
  double derivative = b.v * std::pow(a.v, b.v - 1.0) * a.d;
  if (b.d != 0.0) derivative += value * std::log(a.v) * b.d;  // only an active exponent needs log(a)
  return {value, derivative};
}
inline Dual fmin(const Dual& a, const Dual& b) { return b.v < a.v ? b : a; }
inline Dual fmax(const Dual& a, const Dual& b) { return a.v < b.v ? b : a; }

}  // namespace corpus_dual

namespace corpus {

using corpus_dual::Dual;

// Generated tangent against dual numbers: the same derivative, evaluated in a different order, so they
// agree to a few units of rounding relative to the derivative's size.
inline constexpr double kDualTolerance = 1e-12;
// Central differences with step h = kFiniteDifferenceStep * max(1, |x|_inf) along a seed direction have a
// truncation error O(h^2) and a rounding error O(eps / h), both well below this relative tolerance.
inline constexpr double kFiniteDifferenceStep = 1e-6;
inline constexpr double kFiniteDifferenceTolerance = 1e-6;
// The generated routine computes the primal value with the same operations as the original.
inline constexpr double kPrimalTolerance = 1e-14;
// Random points per function, and the numbers of directions they cycle through.
inline constexpr int kPoints = 6;
inline constexpr int kDirectionCounts[] = {2, 3};

// The interval each input is drawn from; each test picks intervals inside the domain and away from kinks.
struct Interval {
  double lo;
  double hi;
};

// |a - b| <= tolerance * max(1, |reference|): relative for large values, absolute near zero.
inline bool close(double a, double reference, double tolerance) {
  return std::fabs(a - reference) <= tolerance * std::max(1.0, std::fabs(reference));
}

// Checks `tangent` against central differences and dual numbers at kPoints random points, each with a
// random seed matrix of 2 or 3 directions.
//   eval(const S* x, S* y): the original function on the flat inputs x (every scalar an independent),
//     writing the flat outputs y; called with S = double and S = Dual.
//   tangent(const double* x, const double* xd, double* y, double* yd, int nbdirs): the generated routine,
//     with xd[i * nbdirs + k] the seed of input i in direction k and yd[j * nbdirs + k] its result for
//     output j. yd starts filled with NaN, so an output tangent that is never written fails the check.
template <class Eval, class Tangent>
::testing::AssertionResult tangent_agrees(const std::vector<Interval>& domain, int outputs, Eval eval,
                                          Tangent tangent, unsigned seed = 20240611u) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = domain.size();
  const std::size_t m = static_cast<std::size_t>(outputs);
  std::ostringstream failures;
  int failure_count = 0;
  auto fail = [&](const std::string& route, int point, std::size_t j, int k, double got, double want,
                  const std::vector<double>& x) {
    if (++failure_count > 8) return;
    failures << "\n  " << route << ": point " << point << " (x =";
    for (double xi : x) failures << " " << xi;
    failures << "), output " << j << ", direction " << k << ": generated " << got << ", reference " << want;
  };

  for (int point = 0; point < kPoints; ++point) {
    const int nbdirs = kDirectionCounts[point % 2];
    const std::size_t nb = static_cast<std::size_t>(nbdirs);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = domain[i].lo + (domain[i].hi - domain[i].lo) * (0.5 + 0.5 * unit(rng));
    }
    std::vector<double> seeds(n * nb);
    for (double& s : seeds) s = unit(rng);

    std::vector<double> y(m, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> yd(m * nb, std::numeric_limits<double>::quiet_NaN());
    tangent(x.data(), seeds.data(), y.data(), yd.data(), nbdirs);

    std::vector<double> y_primal(m, 0.0);
    eval(x.data(), y_primal.data());
    for (std::size_t j = 0; j < m; ++j) {
      if (!close(y[j], y_primal[j], kPrimalTolerance)) fail("primal value", point, j, -1, y[j], y_primal[j], x);
    }

    double scale = 1.0;
    for (double xi : x) scale = std::max(scale, std::fabs(xi));
    const double h = kFiniteDifferenceStep * scale;
    for (int k = 0; k < nbdirs; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      std::vector<Dual> xdual(n);
      std::vector<double> xp(n), xm(n);
      for (std::size_t i = 0; i < n; ++i) {
        xdual[i] = Dual(x[i], seeds[i * nb + kk]);
        xp[i] = x[i] + h * seeds[i * nb + kk];
        xm[i] = x[i] - h * seeds[i * nb + kk];
      }
      std::vector<Dual> ydual(m);
      eval(xdual.data(), ydual.data());
      std::vector<double> yp(m, 0.0), ym(m, 0.0);
      eval(xp.data(), yp.data());
      eval(xm.data(), ym.data());
      for (std::size_t j = 0; j < m; ++j) {
        const double got = yd[j * nb + kk];
        if (!close(got, ydual[j].d, kDualTolerance)) fail("dual numbers", point, j, k, got, ydual[j].d, x);
        const double fd = (yp[j] - ym[j]) / (2.0 * h);
        if (!close(got, fd, kFiniteDifferenceTolerance)) fail("finite differences", point, j, k, got, fd, x);
      }
    }
  }
  if (failure_count == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << failure_count << " mismatches:" << failures.str();
}

// tangent_agrees on each of several domains (each on one side of a kink or a branch).
template <class Eval, class Tangent>
::testing::AssertionResult tangent_agrees_on_each(const std::vector<std::vector<Interval>>& domains, int outputs,
                                                  Eval eval, Tangent tangent) {
  for (std::size_t i = 0; i < domains.size(); ++i) {
    ::testing::AssertionResult r = tangent_agrees(domains[i], outputs, eval, tangent);
    if (!r) return r << "\n  (on domain " << i << ")";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace corpus
