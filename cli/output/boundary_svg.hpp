// The figures of traced curves, drawn from the JSON documents that boundary_json() writes, so that a figure
// shows exactly what the files hold.
//   boundary.svg (boundary_svg): one workspace boundary or slice, in the spirit of the paper's Fig. 2: the
//     reachable region shaded, the outer boundary bold, interior barriers thin, bifurcation points numbered,
//     axes with units.
//   slices.svg (slices_svg): every slice of a family on one plane, each level in its own colour, like the
//     paper's Fig. 3(a); z-slices are seen from above in (x, y), phi-slices in their own (r, z).
//   singularities.svg (singularities_svg): the serial and the parallel singularity curves of a planar
//     mechanism on one figure, with the workspace they bound.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace frontier::output {

std::string boundary_svg(const nlohmann::json& doc);
/// `docs`: one boundary document per slice of the same family.
std::string slices_svg(const std::vector<nlohmann::json>& docs);
/// Either document may be null (a kind that was not traced).
std::string singularities_svg(const nlohmann::json& serial, const nlohmann::json& parallel);

}  // namespace frontier::output
