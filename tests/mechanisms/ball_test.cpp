// The ball of mechanisms/ball.cpp as a surface: a solid whose volume, 4 pi l^3 / 3, and slices, discs of
// area pi (l^2 - z^2), are known in closed form, and whose poles are points where the slices become too
// small to trace: the volume's caps are extrapolated there, and its slices have no breakpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "frontier/volume_sensitivity.hpp"
#include "frontier/workspace_surface.hpp"

namespace {

// The slice areas are traced to about 1e-10 (the curves solve their systems to the tolerance, times the
// perimeter), and their integral over the extent of 3 to about 1e-9: beyond what the quadrature's
// estimate knows of. Issue 18 asks for 1e-6 relative.
constexpr double kAreaError = 1e-9;
constexpr double kVolumeTolerance = 1e-6;

TEST(BallSurface, VolumeIsFourThirdsPiLCubedWithBothCapsExtrapolatedToThePoles) {
  const frontier::MechanismModel& ball = frontier::find_mechanism("ball");
  const double l = ball.spec().parameters.at(0).value;
  const frontier::WorkspaceSurface s = frontier::compute_surface(ball, frontier::BoundaryRequest{}, 12);
  for (const std::string& f : s.failures) ADD_FAILURE() << f;
  const double exact = 4 * M_PI * l * l * l / 3;
  EXPECT_NEAR(s.volume, exact, kVolumeTolerance * exact);
  EXPECT_LE(std::abs(s.volume - exact), s.volume_error + kAreaError);
  EXPECT_TRUE(s.breakpoints.empty());
  // The caps: the extent ends where the slices are ten probes across, d = 1.9e-3 inside the poles, and
  // what lies beyond (about pi l d^2 at each, 3.3e-5 together, more than the tolerance) is in the volume,
  // with no note that it is not.
  EXPECT_GT(s.placement.lo, -l);
  EXPECT_LT(s.placement.hi, l);
  for (const std::string& note : s.notes) EXPECT_EQ(note.find("the volume's cap"), std::string::npos) << note;
  // The mesh is inside the ball: its chords and strips cut off volume.
  EXPECT_TRUE(s.check.closed_manifold());
  EXPECT_LT(s.mesh_volume, s.volume);
  // dV/dl = 4 pi l^2: dA/dl = 2 pi l on every slice, the caps' share extrapolated out to the poles too.
  const frontier::VolumeSensitivities d = frontier::volume_sensitivities(ball, s);
  ASSERT_EQ(d.d_volume.size(), 1u);
  EXPECT_NEAR(d.d_volume[0], 4 * M_PI * l * l, kVolumeTolerance * 4 * M_PI * l * l);
  EXPECT_LE(std::abs(d.d_volume[0] - 4 * M_PI * l * l), d.error[0] + kAreaError);
}

// The mesh's rings: points on the traced slice circles, as many as the tolerance needs. On a circle of
// radius r the farthest point of an arc of angle d from its chord is r (1 - cos(d / 2)) away: the largest
// angular gap between a level's vertices gives the mesh's distance from that level's circle in closed form.
struct RingGaps {
  double off_circle = 0;  // the largest | |P| - r(z) | of a vertex
  double chord = 0;       // the largest distance from a circle to its ring's edges
  std::size_t vertices = 0;
};

RingGaps ring_gaps(const frontier::WorkspaceSurface& s, double l) {
  RingGaps gaps;
  gaps.vertices = s.outer.vertices.size();
  for (const double z : s.placement.levels) {
    const double r = std::sqrt(l * l - z * z);
    std::vector<double> angles;
    for (const Eigen::Vector3d& P : s.outer.vertices) {
      if (P.z() != z) continue;
      gaps.off_circle = std::max(gaps.off_circle, std::abs(P.head<2>().norm() - r));
      angles.push_back(std::atan2(P.y(), P.x()));
    }
    if (angles.size() < 3) continue;  // an apex
    std::sort(angles.begin(), angles.end());
    double widest = angles.front() + 2 * M_PI - angles.back();
    for (std::size_t i = 0; i + 1 < angles.size(); ++i) widest = std::max(widest, angles[i + 1] - angles[i]);
    gaps.chord = std::max(gaps.chord, r * (1 - std::cos(widest / 2)));
  }
  return gaps;
}

TEST(BallSurface, MeshIsWithinItsToleranceOfTheSliceCirclesWithPointsAsTheToleranceNeeds) {
  const frontier::MechanismModel& ball = frontier::find_mechanism("ball");
  const double l = ball.spec().parameters.at(0).value;
  frontier::SurfaceOptions options;
  options.mesh_tolerance = 1e-4;
  const frontier::WorkspaceSurface s =
      frontier::compute_surface(ball, frontier::BoundaryRequest{}, 6, nullptr, options);
  ASSERT_TRUE(s.failures.empty());
  EXPECT_TRUE(s.check.closed_manifold());
  EXPECT_EQ(s.mesh_tolerance, options.mesh_tolerance);
  const RingGaps gaps = ring_gaps(s, l);
  EXPECT_LT(gaps.off_circle, kAreaError);  // the vertices are points of the traced curves
  EXPECT_LE(gaps.chord, options.mesh_tolerance);
  EXPECT_LE(s.mesh_error, options.mesh_tolerance);
  EXPECT_GE(s.mesh_error, gaps.chord - kAreaError);  // the reported distance is at least the one seen
  // A chord of length h is kappa h^2 / 8 from its arc: 16 times finer needs 4 times the points.
  options.mesh_tolerance /= 16;
  const frontier::WorkspaceSurface finer =
      frontier::compute_surface(ball, frontier::BoundaryRequest{}, 6, nullptr, options);
  const RingGaps finer_gaps = ring_gaps(finer, l);
  EXPECT_LE(finer_gaps.chord, options.mesh_tolerance);
  EXPECT_LE(finer.mesh_error, options.mesh_tolerance);
  const double ratio = static_cast<double>(finer_gaps.vertices) / static_cast<double>(gaps.vertices);
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
  // The enclosed volume comes closer to the ball's with finer rings (the strips between levels stay).
  EXPECT_LT(s.mesh_volume, finer.mesh_volume);
}

}  // namespace
