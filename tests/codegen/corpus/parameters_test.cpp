// Checks the tangents frontier-ad generates for parameters.cpp against finite differences and dual numbers:
// every kind of parameter, and the layout of tangents of arrays (xd[i * nbdirs + k]).
#include "corpus_harness.hpp"

// The corpus as written (for finite differences) and on dual numbers; see corpus_harness.hpp.
namespace corpus_primal {
#include "parameters.cpp"
}  // namespace corpus_primal
namespace corpus_dual {
#define double Dual
#include "parameters.cpp"
#undef double
}  // namespace corpus_dual

#include "parameters_all.hpp"

namespace {

using corpus::Interval;
using corpus::tangent_agrees;
using namespace corpus_primal;
namespace ad = corpus_ad;

std::vector<Interval> box(int n) { return std::vector<Interval>(static_cast<std::size_t>(n), {-2.0, 2.0}); }

// The incoming value of an output-only argument: passive, so its tangent is zero whatever the caller's yd.
constexpr double kIncoming = 0.7;

TEST(CorpusParameters, PointerInputAndPointerOutput) {
  constexpr int n = 3;
  EXPECT_TRUE(tangent_agrees(
      box(n), n, [](const auto* x, auto* y) { scale_pointer(x, y, n); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::scale_pointer::scale_pointer_d(x, xd, y, yd, n, nb);
      }));
}

TEST(CorpusParameters, SizedArrayInputsAndOutput) {
  EXPECT_TRUE(tangent_agrees(
      box(6), 3, [](const auto* x, auto* y) { cross_product(x, x + 3, y); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::cross_product::cross_product_d(x, xd, x + 3, xd + 3 * nb, y, yd, nb);
      }));
}

TEST(CorpusParameters, ReferenceOutputs) {
  EXPECT_TRUE(tangent_agrees(
      {{0.5, 2.0}, {-3.0, 3.0}}, 2, [](const auto* x, auto* y) { polar_to_cartesian(x[0], x[1], y[0], y[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::polar_to_cartesian::polar_to_cartesian_d(x[0], xd, x[1], xd + nb, y[0], yd, y[1], yd + nb, nb);
      }));
}

TEST(CorpusParameters, ConstReferenceInputs) {
  EXPECT_TRUE(tangent_agrees(
      box(2), 1, [](const auto* x, auto* y) { y[0] = const_reference(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::const_reference::const_reference_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusParameters, ByValueParameterAssignedInBody) {
  EXPECT_TRUE(tangent_agrees(
      box(1), 1, [](const auto* x, auto* y) { y[0] = modified_by_value(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::modified_by_value::modified_by_value_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusParameters, OutputOnlyReferenceUpdatedWithPlusEquals) {
  EXPECT_TRUE(tangent_agrees(
      box(1), 1,
      [](const auto* x, auto* y) {
        y[0] = kIncoming;
        accumulate_into_reference(x[0], y[0]);
      },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = kIncoming;
        ad::accumulate_into_reference::accumulate_into_reference_d(x[0], xd, y[0], yd, nb);
      }));
}

TEST(CorpusParameters, OutputOnlyPointerUpdatedWithPlusEquals) {
  EXPECT_TRUE(tangent_agrees(
      box(1), 1,
      [](const auto* x, auto* y) {
        y[0] = kIncoming;
        accumulate_into_pointer(x[0], y);
      },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = kIncoming;
        ad::accumulate_into_pointer::accumulate_into_pointer_d(x[0], xd, y, yd, nb);
      }));
}

TEST(CorpusParameters, ArrayThatIsInputAndOutput) {
  constexpr int n = 3;
  EXPECT_TRUE(tangent_agrees(
      box(n), n,
      [](const auto* x, auto* y) {
        std::copy(x, x + n, y);
        in_place_array(y);
      },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        std::copy(x, x + n, y);
        std::copy(xd, xd + n * nb, yd);
        ad::in_place_array::in_place_array_d(y, yd, nb);
      }));
}

TEST(CorpusParameters, ReferenceThatIsInputAndOutput) {
  EXPECT_TRUE(tangent_agrees(
      box(2), 1,
      [](const auto* x, auto* y) {
        y[0] = x[0];
        in_place_reference(y[0], x[1]);
      },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = x[0];
        std::copy(xd, xd + nb, yd);
        ad::in_place_reference::in_place_reference_d(y[0], yd, x[1], xd + nb, nb);
      }));
}

TEST(CorpusParameters, ReturnValueAndPointerOutput) {
  EXPECT_TRUE(tangent_agrees(
      box(1), 2, [](const auto* x, auto* y) { y[0] = value_and_output(x[0], y + 1); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::value_and_output::value_and_output_d(x[0], xd, y + 1, yd + nb, yd, nb);
      }));
}

TEST(CorpusParameters, IndependentThatTheBodyIgnores) {
  EXPECT_TRUE(tangent_agrees(
      box(2), 1, [](const auto* x, auto* y) { y[0] = unused_independent(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::unused_independent::unused_independent_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusParameters, OutputElementAssignedAConstant) {
  EXPECT_TRUE(tangent_agrees(
      box(1), 2, [](const auto* x, auto* y) { partially_constant_output(x[0], y); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::partially_constant_output::partially_constant_output_d(x[0], xd, y, yd, nb);
      }));
}

TEST(CorpusParameters, IndexArithmeticOnInputArray) {
  EXPECT_TRUE(tangent_agrees(
      box(4), 1, [](const auto* x, auto* y) { y[0] = finite_differences_of_array(x); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::finite_differences_of_array::finite_differences_of_array_d(x, xd, yd, nb);
      }));
}

TEST(CorpusParameters, OutputThatDoesNotDependOnIndependents) {
  // Only b depends on x, so only b has a tangent; a is still computed.
  constexpr double y_value = 1.3;
  EXPECT_TRUE(tangent_agrees(
      box(1), 2,
      [](const auto* x, auto* y) {
        y[1] = 0.0;
        output_without_dependency(x[0], y_value, y[1], y[0]);
        y[1] = y[1] * 0.0;  // a's value is checked below; here it only has a zero derivative
      },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        double a = 0.0;
        ad::output_without_dependency::output_without_dependency_d(x[0], xd, y_value, a, y[0], yd, nb);
        EXPECT_EQ(a, y_value * y_value);
        y[1] = 0.0;
        for (int k = 0; k < nb; ++k) yd[nb + k] = 0.0;
      }));
}

TEST(CorpusParameters, MixedParameterKinds) {
  constexpr int n = 2;
  EXPECT_TRUE(tangent_agrees(
      box(5), 3, [](const auto* x, auto* y) { mixed_parameter_kinds(x[0], x + 1, x + 3, y[0], y + 1, n); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::mixed_parameter_kinds::mixed_parameter_kinds_d(x[0], xd, x + 1, xd + nb, x + 3, xd + 3 * nb, y[0], yd,
                                                           y + 1, yd + nb, n, nb);
      }));
}

TEST(CorpusParameters, OutputElementsReadBackInBody) {
  EXPECT_TRUE(tangent_agrees(
      box(1), 4, [](const auto* x, auto* y) { y[0] = element_of_output_read_back(x[0], y + 1); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::element_of_output_read_back::element_of_output_read_back_d(x[0], xd, y + 1, yd + nb, yd, nb);
      }));
}

TEST(CorpusParameters, OutputWrittenOnOnlyOneBranch) {
  for (const auto& domain : {std::vector<Interval>{{0.2, 2.0}}, std::vector<Interval>{{-2.0, -0.2}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1,
        [](const auto* x, auto* y) {
          y[0] = kIncoming;
          output_written_in_branch(x[0], y[0]);
        },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = kIncoming;
          ad::output_written_in_branch::output_written_in_branch_d(x[0], xd, y[0], yd, nb);
        }));
  }
}

TEST(CorpusParameters, UnsizedOutputPointerReadByTheBody) {
  // out[2] comes in with a passive value and is read before it is written: its tangent must start at zero,
  // not at the NaN the harness puts in yd.
  EXPECT_TRUE(tangent_agrees(
      box(1), 3,
      [](const auto* x, auto* y) {
        y[2] = kIncoming;
        unsized_output_read_back(x[0], y);
      },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[2] = kIncoming;
        ad::unsized_output_read_back::unsized_output_read_back_d(x[0], xd, y, yd, nb);
      }));
}

TEST(CorpusParameters, UnsizedOutputPointerHandedToARoutineThatReadsIt) {
  EXPECT_TRUE(tangent_agrees(
      box(1), 3,
      [](const auto* x, auto* y) {
        y[1] = kIncoming;
        unsized_output_through_call(x[0], y);
      },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[1] = kIncoming;
        ad::unsized_output_through_call::unsized_output_through_call_d(x[0], xd, y, yd, nb);
      }));
}

}  // namespace
