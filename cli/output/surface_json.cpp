// The JSON document of a surface.
#include "output/surface_json.hpp"

#include "version.hpp"

namespace frontier::output {

namespace {

using nlohmann::json;

json levels_json(const LevelPlacement& placement) {
  json levels = json::array();
  for (std::size_t i = 0; i < placement.levels.size(); ++i) {
    levels.push_back({{"z", placement.levels[i]},
                      {"loops", placement.summaries[i].loops},
                      {"area", placement.summaries[i].area}});
  }
  return levels;
}

json mesh_json(const MeshCheck& check) {
  return {{"vertices", check.vertices},
          {"triangles", check.triangles},
          {"closed_manifold", check.closed_manifold()},
          {"boundary_edges", check.boundary_edges},
          {"nonmanifold_edges", check.nonmanifold_edges},
          {"inconsistent_edges", check.inconsistent_edges}};
}

// The volume, how it was measured, and the meshes of the boundary surface.
void add_volume(json& doc, const WorkspaceSurface& surface) {
  doc["volume"] = surface.volume;
  doc["volume_error"] = surface.volume_error;
  json breakpoints = json::array();
  for (const auto& bracket : surface.breakpoints) breakpoints.push_back({bracket[0], bracket[1]});
  doc["volume_breakpoints"] = breakpoints;
  doc["volume_slices"] = surface.volume_slices;
  doc["seconds_volume"] = surface.seconds_volume;
  doc["mesh_volume"] = surface.mesh_volume;
  doc["mesh_error"] = surface.mesh_error;
  doc["mesh_tolerance"] = surface.mesh_tolerance;
  doc["outer"] = mesh_json(surface.check);
  doc["interior"] = {{"vertices", surface.interior.vertices.size()},
                     {"triangles", surface.interior.triangles.size()}};
}

void add_sensitivities(json& doc, const MechanismModel& mechanism, const VolumeSensitivities& d_volume) {
  json values = json::object(), errors = json::object();
  for (std::size_t k = 0; k < d_volume.d_volume.size(); ++k) {
    values[mechanism.spec().parameters[k].name] = d_volume.d_volume[k];
    errors[mechanism.spec().parameters[k].name] = d_volume.error[k];
  }
  doc["volume_sensitivities"] = values;
  doc["volume_sensitivity_errors"] = errors;
  doc["seconds_sensitivities"] = d_volume.seconds;
}

}  // namespace

json surface_json(const MechanismModel& mechanism, const WorkspaceSurface& surface, bool parallel,
                  const VolumeSensitivities& d_volume, const std::vector<std::string>& notes) {
  const LevelPlacement& placement = surface.placement;
  json doc = {{"frontier", cli::kVersion},
              {"mechanism", mechanism.name()},
              {"system", parallel ? "parallel" : "serial"},
              {"levels", levels_json(placement)},
              {"extent", {placement.lo, placement.hi}},
              {"seconds", surface.seconds},
              {"notes", notes}};
  if (parallel) {
    doc["sheets"] = mesh_json(surface.check);  // open sheets: boundary edges are expected
  } else {
    add_volume(doc, surface);
  }
  if (!d_volume.d_volume.empty()) add_sensitivities(doc, mechanism, d_volume);
  if (!surface.failures.empty()) doc["failures"] = surface.failures;
  return doc;
}

}  // namespace frontier::output
