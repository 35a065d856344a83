// One design's area or volume and its gradient, for sweeps and the optimiser (design_measure.hpp).
#include "design/design_measure.hpp"

#include <limits>

#include "frontier/area_sensitivity.hpp"
#include "frontier/volume_sensitivity.hpp"
#include "frontier/workspace_boundary.hpp"
#include "frontier/workspace_surface.hpp"

namespace frontier::design {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

void measure_area(const MechanismModel& mechanism, const BoundaryRequest& request, Measured& m) {
  const WorkspaceBoundary b = compute_boundary(mechanism, request);
  if (b.planar) {
    m.value = b.planar->area;
    m.gradient = area_sensitivities(mechanism, b);
  }
  if (!b.failure.empty()) {
    m.status = "incomplete";
    m.message = b.failure.substr(0, b.failure.find('\n'));
  } else if (!b.planar) {
    m.status = "incomplete";
    m.message = "no region was found";
  }
}

void measure_volume(const MechanismModel& mechanism, const BoundaryRequest& request,
                    const MeasureOptions& options, Measured& m) {
  const WorkspaceSurface s = compute_surface(mechanism, request, options.levels);
  if (!s.quadrature.panels.empty()) {
    m.value = s.volume;
    m.gradient = volume_sensitivities(mechanism, s).d_volume;
  }
  if (!s.failures.empty()) {
    m.status = "incomplete";
    m.message = s.failures.front();
  } else if (s.quadrature.panels.empty()) {
    m.status = "incomplete";
    m.message = "no volume was found";
  }
}

}  // namespace

std::string to_string(Measure measure) { return measure == Measure::kArea ? "area" : "volume"; }

Measure measure_of(const MechanismModel& mechanism) {
  return mechanism.sizes().outputs == 3 ? Measure::kVolume : Measure::kArea;
}

Measured measure_design(const MechanismModel& mechanism, const std::map<std::string, double>& parameters,
                        Measure measure, const MeasureOptions& options) {
  Measured m{kNone, std::vector<double>(mechanism.spec().parameters.size(), kNone), "ok", ""};
  BoundaryRequest request;
  request.parameters = parameters;
  try {
    if (measure == Measure::kArea) {
      measure_area(mechanism, request, m);
    } else {
      measure_volume(mechanism, request, options, m);
    }
  } catch (const std::exception& e) {
    m.status = "error";
    m.message = e.what();
  }
  return m;
}

}  // namespace frontier::design
