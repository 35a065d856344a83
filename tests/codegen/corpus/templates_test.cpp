// Checks the tangents frontier-ad generates for templates.cpp (functions written as `template <class S>`)
// against finite differences (S = double) and dual numbers (S = Dual).
#include "corpus_harness.hpp"

// Templates need no second copy: the dual route instantiates them on corpus_dual::Dual.
namespace corpus_primal {
#include "templates.cpp"
}  // namespace corpus_primal

#include "templates_all.hpp"

namespace {

using corpus::Interval;
using corpus::tangent_agrees;
using corpus::tangent_agrees_on_each;
using namespace corpus_primal;
namespace ad = corpus_ad;

TEST(CorpusTemplates, PolynomialOnTheScalarType) {
  EXPECT_TRUE(tangent_agrees(
      {{-2.0, 2.0}, {-2.0, 2.0}}, 1, [](const auto* x, auto* y) { y[0] = template_polynomial(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::template_polynomial::template_polynomial_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusTemplates, ArrayParametersOfTheScalarType) {
  EXPECT_TRUE(tangent_agrees(
      {{-2.0, 2.0}, {-2.0, 2.0}, {-3.0, 3.0}}, 2, [](const auto* x, auto* y) { template_rotation(x, x[2], y); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::template_rotation::template_rotation_d(x, xd, x[2], xd + 2 * nb, y, yd, nb);
      }));
}

TEST(CorpusTemplates, DoubleConstantsInsideATemplate) {
  EXPECT_TRUE(tangent_agrees(
      {{-2.0, 2.0}}, 1, [](const auto* x, auto* y) { y[0] = template_with_double_constant(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::template_with_double_constant::template_with_double_constant_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusTemplates, TemplateCallingATemplate) {
  EXPECT_TRUE(tangent_agrees(
      {{-0.8, 2.0}}, 1, [](const auto* x, auto* y) { y[0] = template_calling_template(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::template_calling_template::template_calling_template_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusTemplates, StdMinInALoop) {
  // The minimum is a[1] or a[3], never near a tie.
  const std::vector<std::vector<Interval>> domains = {{{1.0, 2.0}, {-1.0, -0.5}, {0.0, 0.5}, {0.6, 1.0}},
                                                      {{1.0, 2.0}, {-1.0, -0.5}, {0.0, 0.5}, {-2.0, -1.5}}};
  EXPECT_TRUE(tangent_agrees_on_each(
      domains, 1, [](const auto* x, auto* y) { y[0] = template_loop_min(x); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::template_loop_min::template_loop_min_d(x, xd, yd, nb);
      }));
}

TEST(CorpusTemplates, ReferenceAndPointerOutputs) {
  EXPECT_TRUE(tangent_agrees(
      {{-2.0, 2.0}}, 2, [](const auto* x, auto* y) { template_reference_output(x[0], y[0], y + 1); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        ad::template_reference_output::template_reference_output_d(x[0], xd, y[0], yd, y + 1, yd + nb, nb);
      }));
}

TEST(CorpusTemplates, LocalArrayOfTheScalarType) {
  EXPECT_TRUE(tangent_agrees(
      {{-2.0, 2.0}}, 1, [](const auto* x, auto* y) { y[0] = template_local_array(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::template_local_array::template_local_array_d(x[0], xd, yd, nb);
      }));
}

}  // namespace
