// The area's sensitivities to the design, from the boundary's normal velocity, against what does not use
// them: the closed form of the 2R arm's area, and central differences of the area itself.
#include "frontier/area_sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace {

using frontier::WorkspaceBoundary;

// The area of `base` with one parameter overridden.
double area_at(const frontier::MechanismModel& m, frontier::BoundaryRequest base, const std::string& name,
               double value) {
  base.parameters = {{name, value}};
  const WorkspaceBoundary b = frontier::compute_boundary(m, base);
  EXPECT_TRUE(b.failure.empty()) << b.failure;
  return b.planar ? b.planar->area : std::numeric_limits<double>::quiet_NaN();
}

// The 2R arm's area (b1 - a1) l1 l2 (cos a2 - cos b2) is linear in each length: dA/dl_i = A / l_i.
TEST(AreaSensitivity, TwoLinkArmHasTheDerivativesOfItsClosedForm) {
  const auto& m = frontier::find_mechanism("rr");
  const WorkspaceBoundary b = frontier::compute_boundary(m, {});
  ASSERT_TRUE(b.planar.has_value());
  const double area = M_PI * 0.6 * std::sqrt(3.0);
  const std::vector<double> d = frontier::area_sensitivities(m, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0], area / 1.0, 1e-6 * area);
  EXPECT_NEAR(d[1], area / 0.6, 1e-6 * area);
}

// Central differences of the area with steps h = 1e-3 l: their error is O(h^2) times the third derivative,
// below 1e-6 relative, far above the area's own 1e-11.
void expect_matches_differences(const std::string& name, const frontier::BoundaryRequest& base = {}) {
  const auto& m = frontier::find_mechanism(name);
  const WorkspaceBoundary b = frontier::compute_boundary(m, base);
  ASSERT_TRUE(b.planar.has_value());
  const std::vector<double> d = frontier::area_sensitivities(m, b);
  ASSERT_EQ(d.size(), m.spec().parameters.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    const frontier::Parameter& p = m.spec().parameters[k];
    const double h = 1e-3 * std::max(1.0, std::fabs(p.value));
    const double difference =
        (area_at(m, base, p.name, p.value + h) - area_at(m, base, p.name, p.value - h)) / (2 * h);
    EXPECT_NEAR(d[k], difference, 1e-6 * (std::fabs(difference) + b.planar->area)) << name << " " << p.name;
  }
}

TEST(AreaSensitivity, RrrMatchesCentralDifferencesOfTheArea) { expect_matches_differences("rrr"); }

TEST(AreaSensitivity, FiveBarMatchesCentralDifferencesOfTheArea) { expect_matches_differences("fivebar"); }

// A slice of a spatial workspace: the area in its plane, whose boundary lies on pinned branches in part.
TEST(AreaSensitivity, OrthoglideSliceMatchesCentralDifferencesOfItsArea) {
  frontier::BoundaryRequest request;
  request.slice = frontier::z_slice(0.4);
  expect_matches_differences("orthoglide", request);
}

}  // namespace
