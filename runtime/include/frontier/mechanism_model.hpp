// A mechanism ready for the engine: its declaration (mechanism.hpp) checked against the code frontier-ad
// generated from its residual, with the boundary system as a Residual on U = (u, v, ξ), the map from U to
// its physical identity, the box of one period of v, and its loop equations for inverse kinematics.
//
// The boundary system is the paper's eq. (6): RW(u, v) = 0, (R_v)^T ξ = 0, ξ·ξ - 1 = 0, with n_u + n_v + n_e
// unknowns and n_e + n_v + 1 equations, so its solution set has dimension n_u - 1: curves for a planar
// workspace, surfaces for a spatial one. With WRT u it is the same construction with R_u, whose solutions
// are the parallel singularities.
//
// A mechanism file becomes one of these through `make_mechanism_model` (mechanism_entry.hpp), called from the
// code that add_workspace_mechanism() writes; every declaration is checked there, before anything runs.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "frontier/branch.hpp"
#include "frontier/mechanism.hpp"
#include "frontier/residual.hpp"

namespace frontier {

/// A mechanism whose declarations are inconsistent, or a request it cannot answer (an unknown parameter).
class MechanismError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MechanismModel {
 public:
  /// The boundary system evaluated on double and on Taylor, with the parameters given.
  using DoubleBoundary = std::function<void(const double* U, const double* p, double* R)>;
  using TaylorBoundary = std::function<void(const Taylor* U, const double* p, Taylor* R)>;
  using Loop = std::function<void(const double* u, const double* v, const double* p, double* RW)>;

  struct Sizes {
    int outputs = 0, inputs = 0, equations = 0, parameters = 0;
  };

  /// Checks `spec` against the generated sizes; throws MechanismError saying what is inconsistent.
  MechanismModel(std::string name, std::string source, MechanismSpec spec, Sizes sizes, bool wrt_outputs,
                 DoubleBoundary boundary, TaylorBoundary boundary_series, Loop loop);

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const MechanismSpec& spec() const { return spec_; }
  const Sizes& sizes() const { return sizes_; }
  /// True for the parallel-singularity variant (WRT u).
  bool wrt_outputs() const { return wrt_outputs_; }
  /// n_u + n_v + n_e: the size of U = (u, v, ξ).
  int unknowns() const { return sizes_.outputs + sizes_.inputs + sizes_.equations; }

  /// The default parameter values with `overrides` (name -> value) applied; throws MechanismError for an
  /// unknown name or a value that is not finite.
  std::vector<double> parameters(const std::map<std::string, double>& overrides = {}) const;

  /// A linear equation a·u = c on the outputs, which cuts a spatial workspace into curves (a slice).
  struct Slice {
    Eigen::VectorXd a;
    double c = 0.0;
  };
  /// The boundary system for these parameter values, with the slice equations appended. The result must be
  /// curves: a planar workspace takes no slice, a spatial one takes one; anything else is a MechanismError.
  Residual boundary(const std::vector<double>& parameters, const std::vector<Slice>& slices = {}) const;
  /// RW(u, v) for these parameter values: the mechanism's own equations, for inverse kinematics.
  std::function<void(const double* u, const double* v, double* RW)> loop(
      const std::vector<double>& parameters) const;

  /// The physical identity of U: joint coordinates θ(v) (cos and sin for a free joint), u, and ξ up to its
  /// sign (the products ξ_i ξ_j).
  Eigen::VectorXd identity(const Eigen::VectorXd& U) const;
  /// Joint coordinates θ(v).
  Eigen::VectorXd joint_coordinates(const Eigen::VectorXd& v) const;
  /// One period of every limited v, [-π/2, π/2] widened by `margin` so that branches cross the limits
  /// before they end; u and ξ unbounded.
  Box box(double margin = 0.05) const;

  /// The declared start point, checked: throws MechanismError when it does not solve the boundary system to
  /// `tolerance`, naming the worst equation.
  Eigen::VectorXd checked_start(const std::vector<double>& parameters, double tolerance) const;
  /// Names of the unknowns (x, y, v:theta1, ..., xi1, ...) and of the equations, for messages and files.
  std::vector<std::string> unknown_names() const;
  std::vector<std::string> equation_names() const;

 private:
  std::string name_, source_;
  MechanismSpec spec_;
  Sizes sizes_;
  bool wrt_outputs_;
  DoubleBoundary boundary_;
  TaylorBoundary boundary_series_;
  Loop loop_;
};

// The registry is written by add_workspace_mechanism() (cmake/FrontierMechanisms.cmake) and lives in the
// library frontier::mechanisms, which a program links to have these two.

/// Every mechanism compiled into this program (mechanisms/*.cpp), sorted by name. Throws MechanismError
/// when a mechanism's declarations are inconsistent.
const std::vector<MechanismModel>& registered_mechanisms();
/// The mechanism called `name`; throws MechanismError listing the known names when there is none.
const MechanismModel& find_mechanism(const std::string& name);

}  // namespace frontier
