// Design sweeps: the workspace of a mechanism over a grid of its parameters, each design an independent
// boundary computation, run on every core. `frontier sweep` writes the table (sweep.csv) and its figure.
#pragma once

#include <string>
#include <vector>

#include "design/design_measure.hpp"
#include "frontier/mechanism_model.hpp"

namespace frontier::design {

/// One parameter of the grid: its name and its values (one value fixes it).
struct Axis {
  std::string name;
  std::vector<double> values;
};

/// "P=V" (one value) or "P=LO:HI:N" (N >= 1 evenly spaced values, both ends included). Throws
/// std::invalid_argument with what is wrong.
Axis parse_axis(const std::string& text);

/// Which part of a grid to compute: the designs i with i % count == index (0-based). "I/K" on the command
/// line names the I-th of K parts, 1-based, so that a job array's task ids can be used as they are.
struct Shard {
  int index = 0, count = 1;
};
Shard parse_shard(const std::string& text);

/// The result of one design.
struct Design {
  std::size_t id = 0;            // in the full grid, first axis fastest
  std::vector<double> values;    // of the axes, in order
  double value = 0;              // the area or the volume; NaN when there is none
  std::vector<double> gradient;  // d value / d p for every parameter of the mechanism
  std::string status = "ok";     // ok, incomplete (the figure is partial), error
  std::string message;           // why, when not ok
  double seconds = 0;
};

/// Computes the designs of `shard` of the grid `axes` (parameters not named keep their defaults) on `jobs`
/// threads; the result is in design order whatever `jobs` is. Each design is its `measure` with its
/// gradient (measure_design); a design that fails is a row with its status and message, never a lost
/// sweep.
std::vector<Design> run_sweep(const MechanismModel& mechanism, const std::vector<Axis>& axes, Shard shard,
                              int jobs, Measure measure = Measure::kArea, const MeasureOptions& options = {});

/// sweep.csv: one column per axis, the measure (area or volume), one d_M_d_P column per parameter, status,
/// seconds, message.
std::string sweep_csv(const MechanismModel& mechanism, const std::vector<Axis>& axes,
                      const std::vector<Design>& designs, Measure measure = Measure::kArea,
                      bool header = true);

/// sweep.svg: the measure against the one axis with several values, or a colour map over the first two
/// such axes; empty when no axis varies.
std::string sweep_svg(const std::string& mechanism, const std::vector<Axis>& axes,
                      const std::vector<Design>& designs, Measure measure = Measure::kArea);

}  // namespace frontier::design
