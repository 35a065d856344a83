// The sensitivities of a spatial workspace's volume to the mechanism's parameters, from its slices.
//
// V(p) is the integral over z of the slice areas A(z; p), between ends that move with p; but A vanishes at
// the ends (a pole, where the slices shrink to a point, or a rim, where they thin out to nothing), so
// dV/dp = the integral of dA/dp over z. Each slice's dA/dp is its boundary's normal velocity integrated
// along its loops (area_sensitivity.hpp), and the integral over z is taken by the rule that gave the
// volume (integrate_like): its panels, nodes, caps and gaps, on the slices the volume already computed.
// Near a rim dA/dp grows like the inverse square root of the distance (the rim moves with p), which the
// rim's substitution z = end -+ h s^2 makes smooth, as it makes A smooth.
#pragma once

#include <string>
#include <vector>

#include "frontier/workspace_surface.hpp"

namespace frontier {

struct VolumeSensitivities {
  std::vector<double> d_volume, error;  // per parameter, in declaration order
  std::vector<std::string> notes;       // slices of the rule without a region (their dA/dp taken as 0)
  double seconds = 0;
};

/// dV/dp_k for every parameter of `mechanism`, for a surface computed by compute_surface (serial, with a
/// volume); throws std::invalid_argument for one without.
VolumeSensitivities volume_sensitivities(const MechanismModel& mechanism, const WorkspaceSurface& surface);

}  // namespace frontier
