// Checks the tangents frontier-ad generates for arithmetic.cpp against finite differences and dual numbers.
#include "corpus_harness.hpp"

// The corpus as written (for finite differences) and on dual numbers; see corpus_harness.hpp.
namespace corpus_primal {
#include "arithmetic.cpp"
}  // namespace corpus_primal
namespace corpus_dual {
#define double Dual
#include "arithmetic.cpp"
#undef double
}  // namespace corpus_dual

#include "arithmetic_all.hpp"

namespace {

using corpus::Interval;
using corpus::tangent_agrees;
using namespace corpus_primal;
namespace ad = corpus_ad;

const std::vector<Interval> kOne = {{-2.0, 2.0}};
const std::vector<Interval> kTwo = {{-2.0, 2.0}, {-2.0, 2.0}};

TEST(CorpusArithmetic, SumAndDifference) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = sum_and_difference(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::sum_and_difference::sum_and_difference_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, ProductOfThreeFactors) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = product_of_three(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::product_of_three::product_of_three_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, QuotientWithActiveDenominator) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = quotient(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::quotient::quotient_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, QuotientOfProducts) {
  // x - y^2 stays away from zero: x in [2, 3], |y| <= 1.
  EXPECT_TRUE(tangent_agrees(
      {{2.0, 3.0}, {-1.0, 1.0}}, 1, [](const auto* x, auto* y) { y[0] = quotient_of_products(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::quotient_of_products::quotient_of_products_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, UnaryMinusAndPlus) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = unary_signs(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::unary_signs::unary_signs_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, CompoundAddAndSubtract) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = compound_add_sub(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::compound_add_sub::compound_add_sub_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, CompoundMultiplyAndDivide) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = compound_mul_div(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::compound_mul_div::compound_mul_div_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, VariableAssignedFromItself) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = self_assignment(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::self_assignment::self_assignment_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, ConditionalExpressionOnBothSides) {
  // Points on both sides of x = y, never on it: x - y in [0.5, 1.5] or [-1.5, -0.5].
  for (const auto& domain : {std::vector<Interval>{{1.0, 2.0}, {-0.5, 0.5}},
                             std::vector<Interval>{{-2.0, -1.0}, {-0.5, 0.5}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = conditional_expression(x[0], x[1]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::conditional_expression::conditional_expression_d(x[0], xd, x[1], xd + nb, yd, nb);
        }));
  }
}

TEST(CorpusArithmetic, NestedConditionalExpressions) {
  for (const auto& domain : {std::vector<Interval>{{-2.0, -0.6}}, std::vector<Interval>{{-0.4, 0.4}},
                             std::vector<Interval>{{0.6, 2.0}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = nested_conditional(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::nested_conditional::nested_conditional_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusArithmetic, LiteralConstexprAndPi) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = literal_and_constexpr(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::literal_and_constexpr::literal_and_constexpr_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, NamespaceScopeConstants) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = global_constants(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::global_constants::global_constants_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, IntegerParameterAndIntegerDivision) {
  for (int n : {3, 4}) {
    EXPECT_TRUE(tangent_agrees(
        kOne, 1, [n](const auto* x, auto* y) { y[0] = integer_parameter(x[0], n); },
        [n](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::integer_parameter::integer_parameter_d(x[0], xd, n, yd, nb);
        }))
        << "n = " << n;
  }
}

TEST(CorpusArithmetic, ExplicitCasts) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = explicit_casts(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::explicit_casts::explicit_casts_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, IncrementAndDecrement) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = increments(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::increments::increments_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, BooleanFlagSelectsAssignment) {
  for (const auto& domain : {std::vector<Interval>{{1.0, 2.0}, {-0.5, 0.5}},
                             std::vector<Interval>{{-2.0, -1.0}, {-0.5, 0.5}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = boolean_flag(x[0], x[1]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::boolean_flag::boolean_flag_d(x[0], xd, x[1], xd + nb, yd, nb);
        }));
  }
}

TEST(CorpusArithmetic, LongExpressionOfThreeVariables) {
  EXPECT_TRUE(tangent_agrees(
      {{-2.0, 2.0}, {0.5, 2.0}, {0.5, 2.0}}, 1,
      [](const auto* x, auto* y) { y[0] = long_expression(x[0], x[1], x[2]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::long_expression::long_expression_d(x[0], xd, x[1], xd + nb, x[2], xd + 2 * nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, UserNamesThatGeneratedCodeAlsoUses) {
  // Only x is an independent; xd, tmp and nd are ordinary parameters that happen to look generated.
  constexpr double xd_value = 0.7, tmp_value = -1.3, nd_value = 2.1;
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = name_collisions(x[0], xd_value, tmp_value, nd_value); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::name_collisions::name_collisions_d(x[0], xd, xd_value, tmp_value, nd_value, yd, nb);
      }));
}

TEST(CorpusArithmetic, SubsetOfParametersIsIndependent) {
  constexpr double y_value = 1.7;
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = independent_subset(x[0], y_value); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::independent_subset::independent_subset_d(x[0], xd, y_value, yd, nb);
      }));
}

TEST(CorpusArithmetic, PassiveLocalsStayDouble) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = passive_locals(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::passive_locals::passive_locals_d(x[0], xd, yd, nb);
      }));
}

// The checker itself must be able to fail: a wrong derivative, and an output tangent left unwritten.
TEST(CorpusHarness, RejectsAWrongDerivative) {
  EXPECT_FALSE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = x[0] * x[0] * x[0]; },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = x[0] * x[0] * x[0];
        for (int k = 0; k < nb; ++k) yd[k] = 2.0 * x[0] * xd[k];  // should be 3 x^2
      }));
}

TEST(CorpusHarness, RejectsAnUnwrittenTangent) {
  EXPECT_FALSE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = 2.0 * x[0]; },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = 2.0 * x[0];
        for (int k = 0; k + 1 < nb; ++k) yd[k] = 2.0 * xd[k];  // the last direction is left out
      }));
}

TEST(CorpusArithmetic, DivisionByIntegers) {
  for (int n : {3, 5}) {
    EXPECT_TRUE(tangent_agrees(
        kOne, 1, [n](const auto* x, auto* y) { y[0] = division_by_integer(x[0], n); },
        [n](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::division_by_integer::division_by_integer_d(x[0], xd, n, yd, nb);
        }))
        << "n = " << n;
  }
}

TEST(CorpusArithmetic, NamespaceScopeConstantArrays) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = constant_arrays(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::constant_arrays::constant_arrays_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, FloatingToIntegerCastIsPiecewiseConstant) {
  // 3x in [1.2, 1.8] and [-1.8, -1.2]: the integer part does not jump there.
  for (const auto& domain : {std::vector<Interval>{{0.4, 0.6}}, std::vector<Interval>{{-0.6, -0.4}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = floating_to_integer_cast(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::floating_to_integer_cast::floating_to_integer_cast_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusArithmetic, PassiveByValueParameterAssignedAnActiveValue) {
  constexpr double y_value = -0.8;
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = by_value_parameter_made_active(x[0], y_value); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::by_value_parameter_made_active::by_value_parameter_made_active_d(x[0], xd, y_value, yd, nb);
      }));
}

TEST(CorpusArithmetic, SeveralDeclaratorsInOneDeclaration) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = multiple_declarators(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::multiple_declarators::multiple_declarators_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, CompoundAssignmentWithItselfOnTheRight) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = self_multiply_and_divide(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::self_multiply_and_divide::self_multiply_and_divide_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, AssignmentUsedAsAValue) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = assignment_as_value(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::assignment_as_value::assignment_as_value_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusArithmetic, ReturnOfAnAssignment) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = return_of_assignment(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::return_of_assignment::return_of_assignment_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, ChainedAssignments) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = chained_assignment(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::chained_assignment::chained_assignment_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusArithmetic, CharacterLiteralsSelectTheBranch) {
  for (char mode : {'a', 'b', 'c'}) {
    EXPECT_TRUE(tangent_agrees(
        kOne, 1, [mode](const auto* x, auto* y) { y[0] = character_literal(x[0], mode); },
        [mode](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::character_literal::character_literal_d(x[0], xd, mode, yd, nb);
        }))
        << "mode = " << mode;
  }
}

TEST(CorpusArithmetic, PassiveSideEffectsRunOnceInAnActiveExpression) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = passive_side_effects_in_product(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::passive_side_effects_in_product::passive_side_effects_in_product_d(x[0], xd, yd, nb);
      }));
}

}  // namespace
