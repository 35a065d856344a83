// Taylor series on the tape: every recurrence against a closed-form series, identities, the NaN policy, and
// the order-by-order protocol of the ANM against a plain evaluation of all orders.
#include "frontier/taylor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace {

using frontier::Tape;
using frontier::Taylor;

// A recurrence sums k products of coefficients of size O(1): rounding stays within a few ulps times k.
constexpr double kSeriesTolerance = 1e-13;
constexpr int kOrder = 20;

// Coefficients 0..order of f(x0 + t).
std::vector<double> series(const std::function<Taylor(const Taylor&)>& f, double x0, int order = kOrder) {
  Tape tape;
  {
    Tape::Recording recording(tape);
    const Taylor x = tape.input(x0);
    tape.output(f(x));
  }
  tape.prepare(order);
  tape.input_coefficient(0, 1) = 1.0;
  for (int k = 1; k <= order; ++k) tape.sweep(k);
  std::vector<double> c(static_cast<std::size_t>(order) + 1);
  for (int k = 0; k <= order; ++k) c[static_cast<std::size_t>(k)] = tape.output_coefficient(0, k);
  return c;
}

double factorial(int k) { return std::tgamma(k + 1.0); }
double binomial(double r, int k) {  // r (r-1) ... (r-k+1) / k!
  double b = 1;
  for (int j = 0; j < k; ++j) b *= (r - j) / (j + 1);
  return b;
}

void expect_series(const std::vector<double>& actual, const std::function<double(int)>& expected,
                   double tolerance = kSeriesTolerance) {
  for (std::size_t k = 0; k < actual.size(); ++k) {
    const double e = expected(static_cast<int>(k));
    EXPECT_NEAR(actual[k], e, tolerance * std::max(1.0, std::fabs(e))) << "order " << k;
  }
}

TEST(Taylor, SinAtZero) {
  expect_series(series([](const Taylor& x) { return sin(x); }, 0.0),
                [](int k) { return k % 2 ? std::pow(-1.0, (k - 1) / 2) / factorial(k) : 0.0; });
}

TEST(Taylor, SinAndCosAtAnyPoint) {
  const double x0 = 0.7;
  expect_series(series([](const Taylor& x) { return sin(x); }, x0),
                [&](int k) { return std::sin(x0 + k * M_PI_2) / factorial(k); });
  expect_series(series([](const Taylor& x) { return cos(x); }, x0),
                [&](int k) { return std::cos(x0 + k * M_PI_2) / factorial(k); });
}

TEST(Taylor, Exp) {
  expect_series(series([](const Taylor& x) { return exp(x); }, 0.0), [](int k) { return 1 / factorial(k); });
}

TEST(Taylor, LogOnePlusA) {
  expect_series(series([](const Taylor& x) { return log(1.0 + x); }, 0.0),
                [](int k) { return k == 0 ? 0.0 : std::pow(-1.0, k + 1) / k; });
}

TEST(Taylor, Log10IsLogOverLn10) {
  expect_series(series([](const Taylor& x) { return log10(1.0 + x); }, 0.0),
                [](int k) { return k == 0 ? 0.0 : std::pow(-1.0, k + 1) / k / std::log(10.0); });
}

TEST(Taylor, GeometricSeriesOfOneOverOneMinusA) {
  expect_series(series([](const Taylor& x) { return 1.0 / (1.0 - x); }, 0.0), [](int) { return 1.0; });
}

TEST(Taylor, SqrtOnePlusAIsTheBinomialSeries) {
  expect_series(series([](const Taylor& x) { return sqrt(1.0 + x); }, 0.0),
                [](int k) { return binomial(0.5, k); });
}

TEST(Taylor, PowWithRealExponentIsTheBinomialSeries) {
  expect_series(series([](const Taylor& x) { return pow(1.0 + x, 2.7); }, 0.0),
                [](int k) { return binomial(2.7, k); });
  expect_series(series([](const Taylor& x) { return cbrt(1.0 + x); }, 0.0),
                [](int k) { return binomial(1.0 / 3.0, k); });
}

TEST(Taylor, PowWithIntegerExponentIsExactAtZero) {
  expect_series(series([](const Taylor& x) { return pow(x, 3); }, 0.0),
                [](int k) { return k == 3 ? 1.0 : 0.0; });
  expect_series(series([](const Taylor& x) { return pow(x, 3.0); }, 0.0),
                [](int k) { return k == 3 ? 1.0 : 0.0; });
}

TEST(Taylor, PowWithActiveExponentIsExpOfLog) {
  // 2^t = exp(t ln 2)
  expect_series(series([](const Taylor& x) { return pow(2.0, x); }, 0.0),
                [](int k) { return std::pow(std::log(2.0), k) / factorial(k); });
}

TEST(Taylor, Atan) {
  expect_series(series([](const Taylor& x) { return atan(x); }, 0.0),
                [](int k) { return k % 2 ? std::pow(-1.0, (k - 1) / 2) / k : 0.0; });
}

TEST(Taylor, Asin) {
  // asin t = Σ (2n)! / (4^n (n!)^2 (2n+1)) t^(2n+1)
  expect_series(series([](const Taylor& x) { return asin(x); }, 0.0), [](int k) {
    if (k % 2 == 0) return 0.0;
    const int n = (k - 1) / 2;
    return factorial(2 * n) / (std::pow(4.0, n) * factorial(n) * factorial(n) * (2 * n + 1));
  });
}

TEST(Taylor, AcosIsHalfPiMinusAsin) {
  const std::vector<double> a = series([](const Taylor& x) { return acos(x); }, 0.3);
  const std::vector<double> b = series([](const Taylor& x) { return asin(x); }, 0.3);
  EXPECT_NEAR(a[0], std::acos(0.3), kSeriesTolerance);
  for (std::size_t k = 1; k < a.size(); ++k)
    EXPECT_NEAR(a[k], -b[k], kSeriesTolerance * std::fabs(b[k]) + 1e-15);
}

TEST(Taylor, Tanh) {
  const double expected[] = {0, 1, 0, -1.0 / 3, 0, 2.0 / 15, 0, -17.0 / 315, 0, 62.0 / 2835};
  const std::vector<double> c = series([](const Taylor& x) { return tanh(x); }, 0.0, 9);
  for (int k = 0; k <= 9; ++k)
    EXPECT_NEAR(c[static_cast<std::size_t>(k)], expected[k], kSeriesTolerance) << k;
}

TEST(Taylor, TanIsSinOverCos) {
  const double expected[] = {0, 1, 0, 1.0 / 3, 0, 2.0 / 15, 0, 17.0 / 315, 0, 62.0 / 2835};
  const std::vector<double> c = series([](const Taylor& x) { return tan(x); }, 0.0, 9);
  for (int k = 0; k <= 9; ++k)
    EXPECT_NEAR(c[static_cast<std::size_t>(k)], expected[k], kSeriesTolerance) << k;
}

TEST(Taylor, SinhAndCosh) {
  expect_series(series([](const Taylor& x) { return sinh(x); }, 0.0),
                [](int k) { return k % 2 ? 1 / factorial(k) : 0.0; });
  expect_series(series([](const Taylor& x) { return cosh(x); }, 0.0),
                [](int k) { return k % 2 ? 0.0 : 1 / factorial(k); });
}

TEST(Taylor, Atan2FollowsTheQuadrantOfItsValue) {
  // atan2(1 + t, -2): value in the second quadrant, derivative x / (x² + y²) = -2/5.
  const std::vector<double> c = series([](const Taylor& y) { return atan2(y, Taylor(-2.0)); }, 1.0, 3);
  EXPECT_NEAR(c[0], std::atan2(1.0, -2.0), kSeriesTolerance);
  EXPECT_NEAR(c[1], -2.0 / 5.0, kSeriesTolerance);
  // atan2(2, t): |x| < |y| takes the other ratio; derivative -y / (x² + y²) = -1/2 at x = 0.
  const std::vector<double> d = series([](const Taylor& x) { return atan2(Taylor(2.0), x); }, 0.0, 3);
  EXPECT_NEAR(d[0], M_PI_2, kSeriesTolerance);
  EXPECT_NEAR(d[1], -0.5, kSeriesTolerance);
}

TEST(Taylor, HypotIsTheNorm) {
  const std::vector<double> c = series([](const Taylor& x) { return hypot(x, Taylor(4.0)); }, 3.0, 2);
  EXPECT_NEAR(c[0], 5.0, kSeriesTolerance);
  EXPECT_NEAR(c[1], 3.0 / 5.0, kSeriesTolerance);
  EXPECT_NEAR(c[2], 0.5 * 16.0 / 125.0, kSeriesTolerance);  // f'' / 2 = b² / (2 r³)
}

TEST(Taylor, KinksFollowTheBranchOfTheOrderZeroValue) {
  EXPECT_EQ(series([](const Taylor& x) { return fabs(x); }, -0.5, 2)[1], -1.0);
  EXPECT_EQ(series([](const Taylor& x) { return fabs(x); }, 0.0, 2)[1], 1.0);  // +1 at the kink
  EXPECT_EQ(series([](const Taylor& x) { return fmin(x, Taylor(1.0)); }, 1.0, 2)[1],
            1.0);  // a tie: the first
  EXPECT_EQ(series([](const Taylor& x) { return fmax(Taylor(1.0), x); }, 2.0, 2)[1], 1.0);
}

TEST(Taylor, SinSquaredPlusCosSquaredIsOne) {
  expect_series(series([](const Taylor& x) { return sin(x) * sin(x) + cos(x) * cos(x); }, 1.3),
                [](int k) { return k == 0 ? 1.0 : 0.0; });
}

TEST(Taylor, ExpOfLogIsTheIdentity) {
  expect_series(series([](const Taylor& x) { return exp(log(x)); }, 2.3),
                [](int k) { return k == 0 ? 2.3 : (k == 1 ? 1.0 : 0.0); });
}

TEST(Taylor, HighOrdersStayAccurate) {
  expect_series(series([](const Taylor& x) { return exp(x); }, 0.0, 40),
                [](int k) { return 1 / factorial(k); });
}

TEST(Taylor, SqrtAtZeroHasNoSeries) {
  const std::vector<double> c = series([](const Taylor& x) { return sqrt(x); }, 0.0, 3);
  EXPECT_EQ(c[0], 0.0);
  EXPECT_FALSE(std::isfinite(c[1]));  // documented: inf or NaN, never a finite substitute
}

TEST(Taylor, RealPowerAtZeroHasNoSeries) {
  const std::vector<double> c = series([](const Taylor& x) { return pow(x, 2.5); }, 0.0, 3);
  EXPECT_FALSE(std::isfinite(c[1]));
}

TEST(Taylor, DivisionByASmallConstantTermIsExactToRounding) {
  const double eps = 1e-8;  // 1 / (eps + t) = Σ (-1)^k eps^-(k+1) t^k
  const std::vector<double> c = series([&](const Taylor& x) { return 1.0 / (eps + x); }, 0.0, 8);
  for (int k = 0; k <= 8; ++k) {
    const double e = std::pow(-1.0, k) * std::pow(eps, -(k + 1));
    EXPECT_NEAR(c[static_cast<std::size_t>(k)], e, kSeriesTolerance * std::fabs(e)) << k;
  }
}

TEST(Taylor, ConstantsRecordNothing) {
  Tape tape;
  Tape::Recording recording(tape);
  const Taylor a = 2.0, b = 3.0;
  const Taylor c = sin(a) * b + exp(b) / a;
  EXPECT_TRUE(c.is_constant());
  EXPECT_EQ(tape.size(), 0);
  EXPECT_DOUBLE_EQ(c.value(), std::sin(2.0) * 3.0 + std::exp(3.0) / 2.0);
}

// The ANM protocol: at each order the inputs' coefficient is first 0, then known. Sweeping with 0 and adding
// the linear part must give exactly what a sweep with the known coefficient gives.
TEST(Taylor, OrderByOrderProtocolEqualsDirectEvaluation) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  auto f = [](const Taylor& x, const Taylor& y) {
    return sin(x * y) + exp(x) / (2.0 + y * y) + sqrt(3.0 + x) * atan(y) - pow(x - y, 3) +
           tanh(x) * log(2.0 + y);
  };
  const double x0 = 0.3, y0 = -0.4;
  std::vector<double> ux(kOrder + 1), uy(kOrder + 1);
  for (int k = 1; k <= kOrder; ++k) {
    ux[static_cast<std::size_t>(k)] = d(rng) / k;
    uy[static_cast<std::size_t>(k)] = d(rng) / k;
  }
  Tape direct, incremental;
  for (Tape* tape : {&direct, &incremental}) {
    Tape::Recording recording(*tape);
    const Taylor x = tape->input(x0);  // inputs are numbered in the order they are made
    const Taylor y = tape->input(y0);
    tape->output(f(x, y));
    tape->prepare(kOrder);
  }
  for (int k = 1; k <= kOrder; ++k) {
    direct.input_coefficient(0, k) = ux[static_cast<std::size_t>(k)];
    direct.input_coefficient(1, k) = uy[static_cast<std::size_t>(k)];
    direct.sweep(k);
    incremental.sweep(k);  // inputs' order-k coefficients are still 0
    const double du[2] = {ux[static_cast<std::size_t>(k)], uy[static_cast<std::size_t>(k)]};
    incremental.add_linear(k, du);
    EXPECT_NEAR(incremental.output_coefficient(0, k), direct.output_coefficient(0, k),
                kSeriesTolerance * std::max(1.0, std::fabs(direct.output_coefficient(0, k))))
        << "order " << k;
  }
}

TEST(Taylor, LinearSweepIsTheJacobianAgainstFiniteDifferences) {
  auto f = [](const auto& x, const auto& y) {
    using std::atan;
    using std::exp;
    using std::sin;
    using std::sqrt;
    return sin(x * y) + exp(x) / (2.0 + y * y) + sqrt(3.0 + x) * atan(y);
  };
  const double x0 = 0.3, y0 = -0.4;
  Tape tape;
  {
    Tape::Recording recording(tape);
    const Taylor x = tape.input(x0);
    const Taylor y = tape.input(y0);
    tape.output(f(x, y));
  }
  constexpr double kStep = 1e-6, kFiniteDifferenceTolerance = 1e-8;  // central differences: O(h²) + O(ε/h)
  for (int i = 0; i < 2; ++i) {
    double du[2] = {0, 0};
    du[i] = 1;
    double dy = 0;
    tape.linear(du, &dy);
    const double fd =
        (f(x0 + kStep * du[0], y0 + kStep * du[1]) - f(x0 - kStep * du[0], y0 - kStep * du[1])) / (2 * kStep);
    EXPECT_NEAR(dy, fd, kFiniteDifferenceTolerance) << "input " << i;
  }
}

}  // namespace
