// The bundled robot descriptions, imported at build time by frontier-import, against the mechanism files
// written by hand for the same arms: the URDF of the paper's planar RRR (mechanisms/planar3r.urdf) and the
// URDF of the spatial elbow arm (mechanisms/yaw_elbow.urdf, its elbow axis through an rpy turn). Two routes
// to one boundary system: the areas agree to the traced curves' accuracy, about 1e-11 of the area.
#include <gtest/gtest.h>

#include <limits>

#include "frontier/mechanism_model.hpp"
#include "frontier/workspace_boundary.hpp"

namespace {

constexpr double kAreaTolerance = 1e-10;

double area(const std::string& name, const std::map<std::string, double>& parameters,
            std::optional<frontier::SlicePlane> slice = std::nullopt) {
  frontier::BoundaryRequest request;
  request.parameters = parameters;
  request.slice = std::move(slice);
  const frontier::WorkspaceBoundary b = frontier::compute_boundary(frontier::find_mechanism(name), request);
  EXPECT_TRUE(b.failure.empty()) << name << ": " << b.failure;
  EXPECT_TRUE(b.planar.has_value()) << name;
  return b.planar ? b.planar->area : std::numeric_limits<double>::quiet_NaN();
}

TEST(ImportedMechanisms, ThePlanar3rUrdfIsThePapersRrr) {
  const frontier::MechanismModel& urdf = frontier::find_mechanism("planar3r");
  EXPECT_EQ(urdf.spec().outputs, (std::vector<std::string>{"x", "y"}));  // z does not move: left out
  EXPECT_EQ(urdf.sizes().inputs, 3);
  EXPECT_NEAR(area("planar3r", {}), area("rrr", {}), kAreaTolerance * area("rrr", {}));
}

TEST(ImportedMechanisms, TheUrdfsLinkLengthsAreParameters) {
  const double rrr = area("rrr", {{"l1", 5.0}, {"l3", 1.2}});
  EXPECT_NEAR(area("planar3r", {{"joint2_x", 5.0}, {"tool_joint_x", 1.2}}), rrr, kAreaTolerance * rrr);
}

TEST(ImportedMechanisms, TheYawElbowUrdfHasTheElbowArmsSlices) {
  for (double z : {-0.4, 0.3, 0.9}) {
    const double elbow = area("elbow", {}, frontier::z_slice(z));
    EXPECT_NEAR(area("yaw_elbow", {}, frontier::z_slice(z)), elbow, kAreaTolerance * elbow) << "z = " << z;
  }
}

}  // namespace
