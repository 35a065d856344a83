// boundary.json: everything `frontier boundary` computed, in the schema of docs/boundary-json.md.
#pragma once

#include <nlohmann/json.hpp>

#include "frontier/workspace_boundary.hpp"

namespace frontier::output {

/// Arclength spacing (times the scale) of the samples of every piece.
constexpr double kSampleSpacing = 0.01;

nlohmann::json boundary_json(const MechanismModel& mechanism, const WorkspaceBoundary& boundary);

/// branches.csv: branch, s, then every unknown, one row per sample.
std::string branches_csv(const MechanismModel& mechanism, const WorkspaceBoundary& boundary);

}  // namespace frontier::output
