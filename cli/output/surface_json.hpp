// surface.json: the levels, the mesh, the volume (with its sensitivities where they were asked for), the
// notes and the failures of `frontier surface`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "frontier/volume_sensitivity.hpp"
#include "frontier/workspace_surface.hpp"

namespace frontier::output {

/// `parallel`: a parallel-singularity surface, whose mesh is open sheets and which has no volume.
nlohmann::json surface_json(const MechanismModel& mechanism, const WorkspaceSurface& surface, bool parallel,
                            const VolumeSensitivities& d_volume, const std::vector<std::string>& notes);

}  // namespace frontier::output
