// What a design study measures of one design: the planar workspace's area (a boundary), or a spatial
// workspace's volume (its surface from z slices), each with its gradient in every parameter of the mechanism
// (area_sensitivity.hpp, volume_sensitivity.hpp). Sweeps and the optimiser share it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "frontier/mechanism_model.hpp"

namespace frontier::design {

enum class Measure { kArea, kVolume };

/// "area" or "volume", as the tables and documents name the measure.
std::string to_string(Measure measure);
/// The measure a mechanism has: an area for a planar workspace, a volume for a spatial one.
Measure measure_of(const MechanismModel& mechanism);

/// How a volume is computed: the surface's number of z levels.
struct MeasureOptions {
  int levels = 12;
};

struct Measured {
  double value;                  // NaN when there is none
  std::vector<double> gradient;  // d value / d p for every parameter of the mechanism, NaN when none
  std::string status = "ok";     // ok, incomplete (the figure is partial), error
  std::string message;           // why, when not ok
};

/// The measure of `mechanism` at `parameters` (the others keep their defaults), with its gradient. A design
/// that cannot be computed is a result with its status and message, never an exception.
Measured measure_design(const MechanismModel& mechanism, const std::map<std::string, double>& parameters,
                        Measure measure, const MeasureOptions& options = {});

}  // namespace frontier::design
