// Steps 1 and 2 of the planar analysis: the curves' samples and scale, their polylines and their folds.
#include <stdexcept>
#include <string>

#include "planar/analysis.hpp"

namespace frontier::planar {
namespace {

const std::string kWhere = "analyse_planar_workspace: ";

bool positive(double x) { return x > 0 && std::isfinite(x); }

// A curve's functions, length and breaks as the analysis needs them: anything else is the caller's error.
void check_curve(const Track& track) {
  const PlanarCurve& curve = *track.curve;
  if (!curve.point || !curve.derivative) {
    throw std::invalid_argument(kWhere + track.name() + " has no point or no derivative function");
  }
  if (!positive(track.L)) {
    throw std::invalid_argument(kWhere + track.name() + " has length " + std::to_string(track.L) +
                                ", expected a positive finite length");
  }
  for (double b : curve.breaks) {
    if (!(b >= 0 && b <= track.L)) {
      throw std::invalid_argument(kWhere + track.name() + " has a break at " + number(b) + ", outside [0, " +
                                  number(track.L) + "]");
    }
  }
}

// The derivative must be the derivative of the points: compared with central differences at a few samples
// (a wrong derivative would make every area and normal wrong without any other sign).
void check_derivative(PlanarAnalysis& state, const Track& track) {
  const PlanarCurve& curve = *track.curve;
  for (int k = 1; k <= 3; ++k) {
    const double s = track.L * k / 4, h = 1e-6 * track.L;
    const Vec difference = (curve.point(s + h) - curve.point(s - h)) / (2 * h);
    const Vec given = curve.derivative(s);
    if ((difference - given).norm() > 1e-4 * std::max(given.norm(), 1e-3 * (track.box.extent() / track.L))) {
      state.out.notes.push_back(track.name() + ": the derivative at s = " + number(s) + " is " +
                                describe(given) + " but the points change at " + describe(difference));
      return;
    }
  }
}

}  // namespace

bool sample_curves(PlanarAnalysis& state, const std::vector<PlanarCurve>& curves) {
  state.tracks.resize(curves.size());
  const int n = state.options.samples_per_curve;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    Track& track = state.tracks[c];
    track.curve = &curves[c];
    track.index = static_cast<int>(c);
    track.L = curves[c].length;
    track.closed = curves[c].closed;
    check_curve(track);
    for (int i = 0; i <= n; ++i) {
      const double s = i == n ? track.L : track.L * i / n;
      const Vec p = curves[c].point(s);
      const Vec d = curves[c].derivative(s);
      if (!p.allFinite() || !d.allFinite()) {
        throw std::invalid_argument(kWhere + track.name() + " is not finite at s = " + number(s));
      }
      track.s.push_back(s);
      track.p.push_back(p);
      track.box.add(p);
      state.all.add(p);
    }
  }
  state.out.scale = state.scale = state.all.extent();
  if (!(state.scale > 0)) {
    state.out.notes.push_back("every curve is a single point (" + describe(state.all.lo) +
                              "): there is no region");
    return false;
  }
  state.join = state.options.join_tolerance * state.scale;
  state.centre = 0.5 * (state.all.lo + state.all.hi);
  return true;
}

void refine_curves(PlanarAnalysis& state) {
  const PlanarWorkspaceOptions& options = state.options;
  std::string points;  // the curves that are one point in the plane
  for (Track& track : state.tracks) {
    if (track.box.extent() <= options.degenerate_extent * state.scale) {
      track.degenerate = true;
      points += (points.empty() ? "" : ", ") + track.name() + " at " + describe(track.p.front());
      continue;
    }
    refine_polyline(track, options.flatness * state.scale, options.max_refinement);
    track.box = PlaneBox();
    for (const Vec& p : track.p) track.box.add(p);
    if (track.closed && (track.p.back() - track.p.front()).norm() > state.join) {
      state.out.notes.push_back(track.name() + " is marked closed but ends " +
                                number((track.p.back() - track.p.front()).norm()) +
                                " away from its start; the gap is bridged by a straight segment");
    }
    check_derivative(state, track);
    find_folds(track, options.fold_speed);
    track.cuts = track.folds;
  }
  if (!points.empty()) {
    state.out.notes.push_back(
        "skipped, as they stay at one point in the plane while only other unknowns move: " + points);
  }
}

}  // namespace frontier::planar
