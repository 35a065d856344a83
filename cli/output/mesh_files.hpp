// The files of a surface: ASCII PLY and Wavefront OBJ meshes, and a shaded SVG view of the outer surface and
// the interior sheets together.
#pragma once

#include <Eigen/Core>
#include <string>

#include "frontier/surface_mesh.hpp"

namespace frontier::output {

/// ASCII PLY (a comment line, vertices as doubles, faces as vertex_indices lists).
std::string to_ply(const SurfaceMesh& mesh,
                   const std::string& comment = "Frontier workspace boundary surface");
/// Wavefront OBJ (1-based faces).
std::string to_obj(const SurfaceMesh& mesh,
                   const std::string& comment = "Frontier workspace boundary surface");

struct SvgView {
  double azimuth_deg = -60;                                // the viewer's direction around z, from +x
  double elevation_deg = 25;                               // above the (x, y) plane
  Eigen::Vector3d light = Eigen::Vector3d(0.4, 0.3, 1.0);  // towards the light, in the viewer's frame
                                                           // (x right, y up, z towards the viewer)
  int width = 800, height = 640;
  double outer_opacity = 0.7;     // the outer surface is see-through so that interior sheets show
  double interior_opacity = 0.9;  // interior sheets are lit on both sides
  std::string title;
};

/// A shaded orthographic view: every triangle of both meshes one <polygon>, drawn back to front (painter's
/// algorithm on the centroid depth), Lambert shading plus ambient light; the outer surface in blues, interior
/// sheets in oranges; axes along the bounding box edges labelled x, y, z with their ranges.
std::string surface_svg(const SurfaceMesh& outer, const SurfaceMesh& interior, const SvgView& view = {});

}  // namespace frontier::output
