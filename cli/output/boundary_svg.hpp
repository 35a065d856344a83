// boundary.svg, drawn from the boundary.json document, in the spirit of the paper's Fig. 2: the reachable
// region shaded, the outer boundary bold, interior barriers thin, bifurcation points numbered, axes with
// units. Drawing from the document means the figure shows exactly what the file holds.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace frontier::output {

std::string boundary_svg(const nlohmann::json& doc);

}  // namespace frontier::output
