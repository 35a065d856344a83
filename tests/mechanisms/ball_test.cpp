// The ball of mechanisms/ball.cpp as a surface: a solid whose volume, 4 pi l^3 / 3, and slices, discs of
// area pi (l^2 - z^2), are known in closed form, and whose poles are points where the slices become too
// small to trace: the volume's caps are extrapolated there, and its slices have no breakpoint.
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
