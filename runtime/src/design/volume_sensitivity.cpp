// volume_sensitivities: the slices' area sensitivities integrated over z (volume_sensitivity.hpp).
#include "frontier/volume_sensitivity.hpp"

#include <fmt/format.h>

#include <chrono>
#include <map>
#include <stdexcept>

#include "frontier/area_sensitivity.hpp"
#include "frontier/seconds_since.hpp"

namespace frontier {

VolumeSensitivities volume_sensitivities(const MechanismModel& mechanism, const WorkspaceSurface& surface) {
  if (surface.quadrature.panels.empty())
    throw std::invalid_argument("volume_sensitivities: the surface has no volume");
  const auto t0 = std::chrono::steady_clock::now();
  VolumeSensitivities out;
  std::map<double, std::vector<double>> at;  // dA/dp of each slice the rule visits, computed once
  auto of_slice = [&](double z) -> const std::vector<double>& {
    auto it = at.find(z);
    if (it != at.end()) return it->second;
    const WorkspaceBoundary& slice = surface.slices.at(z);
    std::vector<double> d(mechanism.spec().parameters.size(), 0.0);
    if (slice.planar) {
      d = area_sensitivities(mechanism, slice);
    } else {
      out.notes.push_back(
          fmt::format("z = {:.9g}: the slice has no region; its d area / d p is taken as 0", z));
    }
    return at.emplace(z, std::move(d)).first->second;
  };
  for (std::size_t k = 0; k < mechanism.spec().parameters.size(); ++k) {
    const Integral i = integrate_like([&](double z) { return of_slice(z)[k]; }, surface.quadrature);
    out.d_volume.push_back(i.value);
    out.error.push_back(i.error);
  }
  out.seconds = seconds_since(t0);
  return out;
}

}  // namespace frontier
