// The boundary surface of a spatial workspace (three outputs), assembled from z-slices: the levels placed
// where the surface needs them (surface_mesh.hpp, place_levels_report), each slice traced as a complete
// boundary graph (workspace_boundary.hpp), its outer loops lofted into a triangle mesh and its interior
// barriers into open sheets, and the volume: the integral of the slice areas over z, panel by panel between
// the levels where the slices change their shape (slice_volume.hpp), beside the volume the mesh encloses.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "frontier/slice_volume.hpp"
#include "frontier/surface_mesh.hpp"
#include "frontier/workspace_boundary.hpp"

namespace frontier {

/// A slice's region as 3-D contours on its plane z = level: the outer loops, as polygons on the traced
/// curves with every edge within `mesh_tolerance` (> 0) of its arc (loop_polygon.hpp; `placed` is set and
/// `loop_error` is their largest distance), and the interior pieces.
SliceContours slice_contours(const WorkspaceBoundary& slice, double mesh_tolerance);
/// A slice of a singularity surface (request.kind parallel) as 3-D open pieces: every traced curve, with the
/// stretches that retrace one already taken (the same points in another assembly, or in the mirror of a
/// joint's values beyond its limit) left out.
SliceContours singularity_contours(const WorkspaceBoundary& slice);

struct WorkspaceSurface {
  LevelPlacement placement;                    // the levels used, their summaries and the extent
  std::map<double, WorkspaceBoundary> slices;  // every slice computed, the placement's probes included
  SurfaceMesh outer;                           // the lofted outer boundary (none for a singularity surface)
  SurfaceMesh interior;                        // the lofted interior barriers, or singularity sheets
  MeshCheck check;                             // of `outer`, or of the singularity sheets
  // The volume: the slice areas integrated over z between breakpoints (slice_volume.hpp), and its error
  // estimate; the brackets [z0, z1] of the breakpoints, where the slices' loops or corners change in
  // number; the slices computed for it beyond the placement's.
  double volume = 0, volume_error = 0;
  SliceVolume quadrature;  // the rule behind `volume`: its final panels (integrate_like)
  std::vector<std::array<double, 2>> breakpoints;
  int volume_slices = 0;
  double seconds_volume = 0;  // of those slices and the integration, within `seconds`
  double mesh_volume = 0;     // enclosed by `outer`
  // The outer mesh's largest distance from the traced loops of its levels (each loop point against the mesh
  // edge that stands for it), and the tolerance its rings were placed to.
  double mesh_error = 0, mesh_tolerance = 0;
  std::vector<std::string> failures;  // slices that did not complete, with their reason
  std::vector<std::string> notes;     // from the placement and the lofts
  double seconds = 0;                 // wall time of the whole computation
};

struct SurfaceOptions {
  double extent_tolerance = 1e-6;  // x the extent's length: how far its ends are bisected
  int jobs = 1;                    // slices traced at once
  // The largest distance from a traced loop of a level to the outer mesh, in the outputs' unit: the rings'
  // vertices are placed on the loops by curvature to meet it (loop_polygon.hpp). 0: kMeshTolerance times
  // the largest slice's scale.
  double mesh_tolerance = 0;
};
/// The default mesh tolerance, times the largest slice's scale: about what 64 points a loop gave before.
constexpr double kMeshTolerance = 1e-3;

/// The boundary surface of `mechanism` (three outputs, else MechanismError) from `count` z levels, each
/// slice computed with `request` (its `slice` is set per level). The sampled range of z from random joint
/// configurations is the first guess of the extent; the placement widens it and bisects its ends to
/// `extent_tolerance` times its length. A slice whose traced curves are less than a tenth of the scale
/// across (ten probes of the branch switching) is taken as empty (SliceSummary::too_small): where the
/// slices shrink to a point, at a pole of the shape, the surface is capped at the last level above that
/// size, and each end so capped is noted with a bound on what the cap leaves out; such a slice inside the
/// extent is left out of the levels (noted). `progress`, when given, hears of every slice as it is done. A
/// loop of a slice with an area below 1e-6 times the scale squared is a sliver of the region's assembly and
/// is left out (noted). With request.kind parallel, the parallel-singularity surface instead: each slice's
/// curves (singularity_contours) lofted into open sheets (`interior`), no outer boundary and no volume; a
/// slice that has curves counts as non-empty for the placement.
///
/// The volume (serial only): each of the placement's levels inside the extent whose slice completed and is
/// at least 0.3 times the scale across gets a shape, its loop count and the number of corners along its
/// loops (where two arcs of 5e-3 times the scale or more meet with tangents more than 5e-3 rad apart); a
/// level whose shape differs from both its neighbours' while they agree is an outlier; where consecutive
/// levels differ in shape, the change is bisected to 1e-4 of the extent, and the extent is cut there into
/// panels (slice_volume.hpp). An end capped for small slices is extrapolated to its pole (the pole is
/// checked against the slices beyond: it must lie past the last one with curves and before the first empty
/// one, else the old bound is added to the error and noted); another end is integrated with the square-root
/// substitution. Where the estimate exceeds 2.5e-7 of the volume, the worst panel is split, eight times at
/// most: at a kink of the areas its nodes show (bracketed to 1e-4 of the extent, like a breakpoint), else in
/// the middle.
/// A slice at a node that does not complete is a failure. The nodes of a panel are traced together on `jobs`
/// threads (request.progress is then not called for them); the result is the same whatever `jobs` is.
/// Throws std::invalid_argument for a negative or non-finite mesh tolerance.
WorkspaceSurface compute_surface(
    const MechanismModel& mechanism, const BoundaryRequest& request, int count,
    const std::function<void(const WorkspaceBoundary&, const SliceSummary&)>& progress = nullptr,
    const SurfaceOptions& options = {});

}  // namespace frontier
