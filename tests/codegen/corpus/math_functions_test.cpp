// Checks the tangents frontier-ad generates for math_functions.cpp against finite differences and dual
// numbers: one test per entry of the derivative table, on domains inside the function's domain and on
// each side of its kinks (fabs, abs) and ties (fmin, fmax, std::min, std::max), never on them.
#include "corpus_harness.hpp"

// The corpus as written (for finite differences) and on dual numbers; see corpus_harness.hpp.
namespace corpus_primal {
#include "math_functions.cpp"
}  // namespace corpus_primal
namespace corpus_dual {
#define double Dual
#include "math_functions.cpp"
#undef double
}  // namespace corpus_dual

#include "math_functions_all.hpp"

namespace {

using corpus::tangent_agrees_on_each;
using namespace corpus_primal;
namespace ad = corpus_ad;
using Domains = std::vector<std::vector<corpus::Interval>>;

const Domains kAnywhere = {{{-2.0, 2.0}}};
const Domains kAnywhere2 = {{{-2.0, 2.0}, {-2.0, 2.0}}};

TEST(CorpusMathFunctions, Sin) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_sin(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_sin::math_sin_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Cos) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_cos(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_cos::math_cos_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Tan) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-1.2, 1.2}}}, 1, [](const auto* x, auto* y) { y[0] = math_tan(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_tan::math_tan_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Asin) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-1.8, 1.8}}}, 1, [](const auto* x, auto* y) { y[0] = math_asin(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_asin::math_asin_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Acos) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-0.9, 0.9}}}, 1, [](const auto* x, auto* y) { y[0] = math_acos(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_acos::math_acos_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Atan) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_atan(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_atan::math_atan_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Atan2) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-2.0, 2.0}, {0.3, 2.0}}, {{0.3, 2.0}, {-2.0, -0.3}}}, 1, [](const auto* x, auto* y) { y[0] = math_atan2(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_atan2::math_atan2_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Sinh) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_sinh(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_sinh::math_sinh_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Cosh) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_cosh(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_cosh::math_cosh_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Tanh) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_tanh(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_tanh::math_tanh_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Exp) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_exp(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_exp::math_exp_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Log) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_log(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_log::math_log_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Log10) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{0.2, 3.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_log10(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_log10::math_log10_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Sqrt) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{0.5, 2.0}, {-2.0, 2.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_sqrt(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_sqrt::math_sqrt_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Cbrt) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{0.3, 3.0}}, {{-3.0, -0.3}}}, 1, [](const auto* x, auto* y) { y[0] = math_cbrt(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_cbrt::math_cbrt_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, PowWithActiveBase) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_pow_active_base(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_pow_active_base::math_pow_active_base_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, PowWithActiveExponent) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_pow_active_exponent(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_pow_active_exponent::math_pow_active_exponent_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, PowWithActiveBaseAndExponent) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{0.5, 2.0}, {-2.0, 2.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_pow_both_active(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_pow_both_active::math_pow_both_active_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, Hypot) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{0.5, 2.0}, {-2.0, 2.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_hypot(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_hypot::math_hypot_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, FabsOnEachSideOfItsKink) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{0.5, 2.0}}, {{-2.0, 0.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_fabs(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_fabs::math_fabs_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, AbsOnEachSideOfItsKink) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{0.3, 2.0}}, {{-2.0, -0.3}}}, 1, [](const auto* x, auto* y) { y[0] = math_abs(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_abs::math_abs_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, FminOnEachSideOfTheTie) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-2.0, -0.5}, {0.0, 2.0}}, {{0.5, 2.0}, {-2.0, 0.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_fmin(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_fmin::math_fmin_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, FmaxOnEachSideOfTheTie) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-1.0, 1.0}, {1.5, 2.0}}, {{-2.0, -1.5}, {-1.0, 1.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_fmax(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_fmax::math_fmax_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, StdMinOnEachSideOfTheTie) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-2.0, -0.5}, {0.0, 2.0}}, {{0.5, 2.0}, {-2.0, 0.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_std_min(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_std_min::math_std_min_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, StdMaxOnEachSideOfTheTie) {
  EXPECT_TRUE(tangent_agrees_on_each(
      Domains{{{-2.0, -0.5}, {0.0, 2.0}}, {{0.5, 2.0}, {-2.0, 0.0}}}, 1, [](const auto* x, auto* y) { y[0] = math_std_max(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_std_max::math_std_max_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusMathFunctions, CompositionOfSeveralFunctions) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_composition(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_composition::math_composition_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, PassiveArgumentsOfMathFunctions) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_constant_argument(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_constant_argument::math_constant_argument_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusMathFunctions, IntegerArgumentsOfPowAndPassiveSqrt) {
  EXPECT_TRUE(tangent_agrees_on_each(
      kAnywhere, 1, [](const auto* x, auto* y) { y[0] = math_pow_integer_arguments(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::math_pow_integer_arguments::math_pow_integer_arguments_d(x[0], xd, yd, nb);
      }));
}

}  // namespace
