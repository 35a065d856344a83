// The slice-area integration rule on areas with closed-form integrals, one for each thing it must handle: a
// smooth panel, square-root ends (a torus's rim), an interior kink (a breakpoint, split at or bracketed),
// and a pole beyond the last computable slice (a sphere's, a cone's). Each case also shows what the rule
// would get without its treatment, so that the treatment is what the test checks.
#include "frontier/slice_volume.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using frontier::integrate_panel;
using frontier::integrate_slice_areas;
using frontier::PanelEnd;
using frontier::VolumePanel;

// K15 is exact to degree 22 and converges geometrically on analytic areas: the results are rounding.
constexpr double kRounding = 1e-13;

TEST(SliceVolume, SmoothPanelToRoundingWithAnEstimateThatCoversTheError) {
  const auto r = integrate_panel([](double z) { return std::exp(z); }, {0, 1});
  EXPECT_NEAR(r.value, std::exp(1.0) - 1, kRounding);
  EXPECT_EQ(r.nodes.size(), 15u);
  EXPECT_LE(std::abs(r.value - (std::exp(1.0) - 1)), r.error + kRounding);
  EXPECT_LT(r.error, 1e-8);  // |K15 - G7|: G7 is good to ~1e-10 on e^z over [0, 1]
}

// A torus of radii R and r about the z axis: A(z) = 4 pi R sqrt(r^2 - z^2), V = 2 pi^2 R r^2.
TEST(SliceVolume, SquareRootEndsOfATorusWithTheSubstitution) {
  const double R = 2, r = 0.5, exact = 2 * M_PI * M_PI * R * r * r;
  auto area = [&](double z) { return 4 * M_PI * R * std::sqrt(std::max(0.0, r * r - z * z)); };
  const auto with = integrate_panel(area, {-r, r, PanelEnd::kRoot, PanelEnd::kRoot});
  EXPECT_NEAR(with.value, exact, 1e-9 * exact);
  EXPECT_LE(std::abs(with.value - exact), with.error + kRounding);
  // Without it, K15 converges like n^-3 on the square roots: some 1e-4 off.
  const auto without = integrate_panel(area, {-r, r});
  EXPECT_GT(std::abs(without.value - exact), 1e-6 * exact);
  // One root end: the top half of the torus, from its equator.
  const auto half = integrate_panel(area, {0, r, PanelEnd::kSmooth, PanelEnd::kRoot});
  EXPECT_NEAR(half.value, exact / 2, 1e-9 * exact);
}

// A(z) = pi (1 - z^2) below 0 and pi (1 - z^3) above: continuous with its first derivative, A'' jumps by
// 2 pi at 0, as where the Orthoglide's sphere gives way to its cylinders.
double kinked(double z) { return z < 0 ? M_PI * (1 - z * z) : M_PI * (1 - z * z * z); }
const double kKinkedExact = M_PI * (2.0 / 3) + M_PI * (1 - 0.25);

TEST(SliceVolume, InteriorKinkSplitAtItOrBracketedIsIntegratedToItsBracket) {
  const auto split = integrate_slice_areas(kinked, {{-1, 0}, {0, 1}});
  EXPECT_NEAR(split.volume, kKinkedExact, kRounding);
  EXPECT_EQ(split.evaluations, 30);
  // A bracket [-d, d] around it: the trapezoid over the gap, its error within the bound reported.
  const double d = 1e-4;
  const auto bracketed = integrate_slice_areas(kinked, {{-1, -d}, {d, 1}});
  EXPECT_LE(std::abs(bracketed.volume - kKinkedExact), bracketed.error);
  EXPECT_NEAR(bracketed.volume, kKinkedExact, 1e-10);
  // Across the kink, one panel: K15 no better than the trapezoid's order there, and its estimate says so.
  const auto across = integrate_slice_areas(kinked, {{-1, 1}});
  EXPECT_GT(std::abs(across.volume - kKinkedExact), 1e-6);
  EXPECT_GT(across.error, 1e-6);
}

// Kinks that no slice's shape shows (a solid of revolution whose limits meet in level circles: each slice
// the same circles, only the rate at which their radii change jumps): A(z) = 3 + |z - c1| + |z - c2| / 2,
// both kinks inside one panel and off its nodes. Halving alone converges like the trapezoid there; the
// kink search brackets each and integrates the smooth parts between.
TEST(SliceVolume, KinksInsideAPanelAreFoundAndBracketed) {
  const double c1 = -0.41, c2 = 0.5317;
  auto area = [&](double z) { return 3 + std::abs(z - c1) + 0.5 * std::abs(z - c2); };
  auto primitive = [](double z, double c) { return 0.5 * (z - c) * std::abs(z - c); };
  const double exact =
      6 + primitive(1, c1) - primitive(-1, c1) + 0.5 * (primitive(1, c2) - primitive(-1, c2));
  const double width = 1e-4;
  const auto halved = integrate_slice_areas(area, {{-1, 1}}, 1e-10, 8);
  EXPECT_GT(std::abs(halved.volume - exact), 1e-8);
  const auto found = integrate_slice_areas(area, {{-1, 1}}, 1e-10, 8, width);
  EXPECT_NEAR(found.volume, exact, 1e-9);
  EXPECT_LE(std::abs(found.volume - exact), found.error + kRounding);
  // Each kink lies in a gap between two panels, no wider than asked.
  for (const double c : {c1, c2}) {
    bool bracketed = false;
    for (std::size_t k = 0; k + 1 < found.panels.size(); ++k) {
      const double lo = found.panels[k].panel.b, hi = found.panels[k + 1].panel.a;
      bracketed = bracketed || (lo < c && c < hi && hi - lo < 2 * width);
    }
    EXPECT_TRUE(bracketed) << "kink at " << c;
  }
  // Fewer evaluations than halving spent for a worse answer.
  EXPECT_LT(found.evaluations, halved.evaluations);
}

// The lower half of the unit sphere, its slices computable only down to z = -0.99: the cap below is the
// continued area's integral to its root, the pole at z = -1.
TEST(SliceVolume, CapBeyondTheLastSliceExtrapolatedToThePole) {
  auto sphere = [](double z) { return M_PI * (1 - z * z); };
  const auto r = integrate_panel(sphere, {-0.99, 0, PanelEnd::kExtrapolate, PanelEnd::kSmooth});
  EXPECT_NEAR(r.pole_a, -1, 1e-12);
  EXPECT_NEAR(r.value, 2 * M_PI / 3, kRounding);
  EXPECT_GT(r.cap_a, 0);
  // Not a polynomial: A(z) = (1 + z) e^z from its pole at -1, integral 1 / e over [-1, 0].
  auto curved = [](double z) { return (1 + z) * std::exp(z); };
  const auto e = integrate_panel(curved, {-0.995, 0, PanelEnd::kExtrapolate, PanelEnd::kSmooth});
  EXPECT_NEAR(e.pole_a, -1, 1e-10);
  EXPECT_NEAR(e.value, 1 / std::exp(1.0), 1e-12);
  EXPECT_LE(std::abs(e.value - 1 / std::exp(1.0)), e.error + kRounding);
  // A cone's tip, A = pi (1 + z)^2: a double root, which the continued area touches without crossing (but
  // for rounding), so that no pole is found: the error estimate then takes the end slice's area times the
  // panel's width, which holds the cap.
  auto cone = [](double z) { return M_PI * (1 + z) * (1 + z); };
  const auto k = integrate_panel(cone, {-0.99, 0, PanelEnd::kExtrapolate, PanelEnd::kSmooth});
  EXPECT_LE(std::abs(k.value - M_PI / 3), k.error + 1e-9);
}

// One slice traced wrongly though complete (the Orthoglide has one at z = 0.1465, 7.7e-5 low): K15 and G7
// weigh its node differently, the estimate shows it, and halving the panel moves the nodes off it.
TEST(SliceVolume, AWrongAreaAtOneNodeIsSeenAndHalvingThePanelLeavesIt) {
  const double bad = integrate_panel([](double) { return 1.0; }, {0, 1}).nodes[4];  // a Kronrod-only node
  auto area = [&](double z) { return std::exp(z) + (z == bad ? 1e-4 : 0.0); };
  const double exact = std::exp(1.0) - 1;
  const auto once = integrate_slice_areas(area, {{0, 1}});
  EXPECT_GT(std::abs(once.volume - exact), 1e-6);
  EXPECT_LE(std::abs(once.volume - exact), once.error);
  const auto halved = integrate_slice_areas(area, {{0, 1}}, 1e-9, 2);
  EXPECT_EQ(halved.panels.size(), 2u);
  EXPECT_NEAR(halved.volume, exact, kRounding);
}

}  // namespace
