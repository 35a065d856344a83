// What a mechanism file declares besides its residual: names, joint ranges, parameters and a start point.
//
// A file in mechanisms/ holds two things: `ResidualW(u, v, RW[, p])`, the loop-closure equations that
// frontier-ad turns into the boundary system, and `frontier::MechanismSpec describe()`, everything else the
// runtime and the CLI need. This header is plain data on purpose: frontier-ad parses the whole file, and it
// should not have to parse Eigen or the runtime to do so.
//
// Joint ranges are built into the inputs v by the smooth map  θ = c + r sin v  (c the middle of the range,
// r its half-width): every real v is admissible, a joint at a limit is where dθ/dv = 0, and v ↦ π - v gives
// the same configuration, so one period v ∈ [-π/2, π/2] covers every θ once. The residual applies the map
// itself; the declaration here must say the same, since it is what recognises two branches as one.
#pragma once

#include <string>
#include <vector>

namespace frontier {

struct Joint {
  std::string name;
  double lower = 0.0, upper = 0.0;  // the range of θ
  bool limited = true;              // false: a joint that turns freely, θ = v
  std::string unit = "rad";
};

/// A joint whose coordinate is kept in [lower, upper] by θ = (lower + upper)/2 + (upper - lower)/2 · sin v.
inline Joint limited_joint(std::string name, double lower, double upper, std::string unit = "rad") {
  return Joint{std::move(name), lower, upper, true, std::move(unit)};
}

/// A revolute joint without limits, θ = v.
inline Joint free_joint(std::string name) { return Joint{std::move(name), 0.0, 0.0, false, "rad"}; }

/// A design parameter, passed to ResidualW as p[i] in declaration order; the CLI can override it by name.
struct Parameter {
  std::string name;
  double value = 0.0;
  std::string description;
};

struct MechanismSpec {
  std::string description;           // one line
  std::vector<std::string> outputs;  // names of u, e.g. {"x", "y"}
  std::string output_unit = "m";
  std::vector<Joint> joints;  // one per v, in order
  std::vector<Parameter> parameters;
  /// A point (u, v, ξ) of the boundary system; empty: one is found from samples of the joint space.
  std::vector<double> start;
  int order = 20;            // Taylor order of the patches
  double tolerance = 1e-10;  // |R|∞ along every patch, times the workspace scale
};

}  // namespace frontier
