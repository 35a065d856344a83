// Solids of revolution as surfaces: the torus of mechanisms/torus.cpp and the spatial elbow arm of
// mechanisms/elbow.cpp. Their volumes are known in closed form (2 pi^2 a b^2; Pappus for the arm), and at
// their top and bottom the slices stay wide while they thin out to nothing, like the square root of the
// distance to the rim (the torus, the arm's top) or linearly (the arm's bottom corner): the volume's
// end panels must integrate both to issue 18's 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "frontier/volume_sensitivity.hpp"
#include "frontier/workspace_surface.hpp"

namespace {

constexpr double kVolumeTolerance = 1e-6;  // relative, issue 18
// The slice areas are traced to about 1e-10 (the curves solve their systems to the tolerance, times the
// perimeter); what the quadrature's own estimate cannot know of.
constexpr double kAreaError = 1e-9;

double parameter(const frontier::MechanismModel& m, const std::string& name) {
  for (const frontier::Parameter& p : m.spec().parameters)
    if (p.name == name) return p.value;
  throw std::invalid_argument(name);
}

void expect_volume(const frontier::WorkspaceSurface& s, double exact) {
  for (const std::string& f : s.failures) ADD_FAILURE() << f;
  EXPECT_NEAR(s.volume, exact, kVolumeTolerance * exact);
  EXPECT_LE(std::abs(s.volume - exact), s.volume_error + kAreaError);
  // Closed, its rings within the mesh tolerance of the loops, also where an annulus is thinner than that
  // tolerance (the torus at its rims).
  EXPECT_TRUE(s.check.closed_manifold());
  EXPECT_LE(s.mesh_error, s.mesh_tolerance);
}

// The volume's sensitivities to 1e-6 relative (the design loop's gradient), the error within the
// estimate given beside them; each slice's dA/dp is good to about 1e-9.
void expect_sensitivities(const frontier::VolumeSensitivities& d, const std::vector<double>& exact) {
  ASSERT_EQ(d.d_volume.size(), exact.size());
  for (std::size_t k = 0; k < exact.size(); ++k) {
    EXPECT_NEAR(d.d_volume[k], exact[k], kVolumeTolerance * std::abs(exact[k])) << "parameter " << k;
    EXPECT_LE(std::abs(d.d_volume[k] - exact[k]), d.error[k] + 1e-9 * std::abs(exact[k]))
        << "parameter " << k;
  }
  EXPECT_TRUE(d.notes.empty());
}

TEST(TorusSurface, VolumeAndItsSensitivitiesAreThoseOfTwoPiSquaredABSquared) {
  const frontier::MechanismModel& torus = frontier::find_mechanism("torus");
  const double a = parameter(torus, "a"), b = parameter(torus, "b");
  const frontier::WorkspaceSurface s = frontier::compute_surface(torus, frontier::BoundaryRequest{}, 12);
  expect_volume(s, 2 * M_PI * M_PI * a * b * b);
  // dV/da = 2 pi^2 b^2 and dV/db = 4 pi^2 a b, from the slices' dA/dp, which grows like the inverse
  // square root of the distance to the rims.
  expect_sensitivities(frontier::volume_sensitivities(torus, s),
                       {2 * M_PI * M_PI * b * b, 4 * M_PI * M_PI * a * b});
  // Every level's slice is the annulus between the radii a -+ sqrt(b^2 - z^2).
  for (const double z : s.placement.levels) {
    const frontier::WorkspaceBoundary& slice = s.slices.at(z);
    ASSERT_TRUE(slice.planar) << "z = " << z;
    const double exact = 4 * M_PI * a * std::sqrt(std::max(0.0, b * b - z * z));
    EXPECT_NEAR(slice.planar->area, exact, kAreaError * exact + 1e-12) << "z = " << z;
  }
}

// The volume's slices of a panel are traced on several threads and taken in in their order: the surface is
// the same to the bit whatever the number of threads.
TEST(TorusSurface, IsTheSameOnTwoThreadsAsOnOne) {
  const frontier::MechanismModel& torus = frontier::find_mechanism("torus");
  const frontier::WorkspaceSurface one = frontier::compute_surface(torus, frontier::BoundaryRequest{}, 6);
  const frontier::WorkspaceSurface two =
      frontier::compute_surface(torus, frontier::BoundaryRequest{}, 6, nullptr, {1e-6, 2});
  EXPECT_EQ(one.volume, two.volume);
  EXPECT_EQ(one.volume_error, two.volume_error);
  EXPECT_EQ(one.notes, two.notes);
  ASSERT_EQ(one.slices.size(), two.slices.size());
  for (auto a = one.slices.begin(), b = two.slices.begin(); a != one.slices.end(); ++a, ++b) {
    EXPECT_EQ(a->first, b->first);
    EXPECT_EQ(a->second.patches, b->second.patches) << "z = " << a->first;
  }
  EXPECT_EQ(one.outer.vertices, two.outer.vertices);
}

// The arm's planar region is the image of the joint box under (shoulder, elbow) -> (r, h), one to one for
// an elbow in (0, pi) (|P| fixes the elbow, then the direction the shoulder), with Jacobian l1 l2 sin(elbow):
// its first moment about the axis is the integral of r l1 l2 sin(elbow) over the box, in closed form.
double elbow_volume(double l1, double l2, double s0, double s1, double e0, double e1) {
  // integral over the shoulder of r = l1 cos s + l2 cos(s + e), then over the elbow with l1 l2 sin e.
  auto sin_sin = [](double k, double t) { return 0.5 * t * std::cos(k) - 0.25 * std::sin(k + 2 * t); };
  const double first = l1 * (std::sin(s1) - std::sin(s0)) * (std::cos(e0) - std::cos(e1));
  const double second = (sin_sin(s1, e1) - sin_sin(s1, e0)) - (sin_sin(s0, e1) - sin_sin(s0, e0));
  return 2 * M_PI * l1 * l2 * (first + l2 * second);
}

TEST(ElbowSurface, VolumeAndItsSensitivitiesAreTwoPiTimesThePlanarRegionsFirstMoment) {
  const frontier::MechanismModel& elbow = frontier::find_mechanism("elbow");
  const double l1 = parameter(elbow, "l1"), l2 = parameter(elbow, "l2");
  const auto& joints = elbow.spec().joints;
  const frontier::WorkspaceSurface s = frontier::compute_surface(elbow, frontier::BoundaryRequest{}, 12);
  expect_volume(s, elbow_volume(l1, l2, joints[1].lower, joints[1].upper, joints[2].lower, joints[2].upper));
  // Against central differences of the closed form: dA/dp jumps where A' does, at the level circles.
  auto volume = [&](double a, double b) {
    return elbow_volume(a, b, joints[1].lower, joints[1].upper, joints[2].lower, joints[2].upper);
  };
  const double h = 1e-5;
  expect_sensitivities(frontier::volume_sensitivities(elbow, s),
                       {(volume(l1 + h, l2) - volume(l1 - h, l2)) / (2 * h),
                        (volume(l1, l2 + h) - volume(l1, l2 - h)) / (2 * h)});
}

}  // namespace
