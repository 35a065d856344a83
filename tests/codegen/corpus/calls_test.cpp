// Checks the tangents frontier-ad generates for calls.cpp against finite differences and dual numbers:
// calls of functions of the same file, which get their own tangent routine per activity pattern.
#include "corpus_harness.hpp"

// The corpus as written (for finite differences) and on dual numbers; see corpus_harness.hpp.
namespace corpus_primal {
#include "calls.cpp"
}  // namespace corpus_primal
namespace corpus_dual {
#define double Dual
#include "calls.cpp"
#undef double
}  // namespace corpus_dual

#include "calls_all.hpp"

namespace {

using corpus::Interval;
using corpus::tangent_agrees;
using namespace corpus_primal;
namespace ad = corpus_ad;

const std::vector<Interval> kOne = {{-2.0, 2.0}};
const std::vector<Interval> kTwo = {{-2.0, 2.0}, {-2.0, 2.0}};

TEST(CorpusCalls, CalleeReturningAValue) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = call_returning_value(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_returning_value::call_returning_value_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusCalls, CalleeWithReferenceOutputs) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_with_outputs(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_with_outputs::call_with_outputs_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, EveryActivityPatternOfOneCallee) {
  // y is passive: multiply(y, 1.5) needs the primal copy of multiply.
  constexpr double y_value = 0.9;
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = several_activity_patterns(x[0], y_value); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::several_activity_patterns::several_activity_patterns_d(x[0], xd, y_value, yd, nb);
      }));
}

TEST(CorpusCalls, NestedCalls) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = nested_calls(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::nested_calls::nested_calls_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, LocalArrayPassedToArrayParameter) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_with_local_array(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_with_local_array::call_with_local_array_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, CallsInLoopOnArrayElements) {
  EXPECT_TRUE(tangent_agrees(
      {{-2.0, 2.0}, {-2.0, 2.0}, {-2.0, 2.0}}, 3, [](const auto* x, auto* y) { call_in_loop(x, y); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::call_in_loop::call_in_loop_d(x, xd, y, yd, nb);
      }));
}

TEST(CorpusCalls, ArrayElementPassedByReference) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_on_array_element(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_on_array_element::call_on_array_element_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, CalleeFillingAnOutputArray) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_with_output_array(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_with_output_array::call_with_output_array_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, CallInBranchCondition) {
  for (const auto& domain : {std::vector<Interval>{{1.2, 2.0}}, std::vector<Interval>{{-0.8, 0.8}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = call_in_condition(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::call_in_condition::call_in_condition_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusCalls, ExpressionsAsArguments) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = call_with_expression_argument(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_with_expression_argument::call_with_expression_argument_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusCalls, CalleeAssigningItsByValueParameter) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_of_callee_modifying_copy(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_of_callee_modifying_copy::call_of_callee_modifying_copy_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, ChainOfThreeLevels) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_chain(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_chain::call_chain_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, VoidCallUpdatingALocalTwice) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_as_statement_on_reference(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_as_statement_on_reference::call_as_statement_on_reference_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, CallsInCompoundAssignments) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_in_compound_assignment(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_in_compound_assignment::call_in_compound_assignment_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, UserNameLikeTheTangentOfACallResult) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = call_result_name_collision(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::call_result_name_collision::call_result_name_collision_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, SameVariableAsByValueInputAndReferenceOutput) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = aliased_arguments(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::aliased_arguments::aliased_arguments_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, CallChangingAnActiveArrayInAPassiveStatement) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = active_output_in_passive_statement(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::active_output_in_passive_statement::active_output_in_passive_statement_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusCalls, ByValueParameterPassedOnAsAReferenceOutput) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = parameter_as_output_argument(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::parameter_as_output_argument::parameter_as_output_argument_d(x[0], xd, yd, nb);
      }));
}

}  // namespace
