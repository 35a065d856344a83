// Turns the code frontier-ad generated from a mechanism file into a MechanismModel.
//
// Included only by the entry files that add_workspace_mechanism() writes, one per mechanism, each of which
// passes the generated functions as generic lambdas: the same template is then called with T = double and
// T = Taylor, and with or without the parameter array, whichever the residual declares.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "frontier/mechanism_model.hpp"
#include "frontier/taylor.hpp"

namespace frontier {

/// `tangent` calls ResidualW_d of the augmented system, `primal` calls ResidualW(u, v, RW[, p]); `sizes` is
/// the generated ResidualW_sizes: u, v, RW and the parameter array when there is one.
template <class Tangent, class Primal, std::size_t N>
MechanismModel make_mechanism_model(std::string name, std::string source, MechanismSpec spec,
                                    const int (&sizes)[N], bool wrt_outputs, Tangent tangent, Primal primal) {
  static_assert(N == 3 || N == 4, "a residual ResidualW(u, v, RW) or ResidualW(u, v, RW, p)");
  MechanismModel::Sizes s;
  s.outputs = sizes[0];
  s.inputs = sizes[1];
  s.equations = sizes[2];
  s.parameters = N == 4 ? sizes[3] : 0;
  constexpr bool kHasParameters = N == 4;
  const int nu = s.outputs, nv = s.inputs, ne = s.equations;
  const int directions = wrt_outputs ? nu : nv;

  // R(U) = (RW, RWtXid, nXi) with the seed matrix the identity: RWtXid[j] = ((R_v)^T ξ)_j.
  auto boundary = [=](const auto* U, const double* p, auto* R) {
    using T = std::remove_const_t<std::remove_pointer_t<decltype(U)>>;
    std::vector<T> seed(static_cast<std::size_t>(directions * directions), T(0.0));
    for (int k = 0; k < directions; ++k) seed[static_cast<std::size_t>(k * directions + k)] = T(1.0);
    std::vector<T> rw(static_cast<std::size_t>(ne)), rwd(static_cast<std::size_t>(ne * directions));
    std::vector<T> rwtxid(static_cast<std::size_t>(directions));
    T rwtxi(0.0), nxi(0.0);
    const T* u = U;
    const T* v = U + nu;
    const T* xi = U + nu + nv;
    if constexpr (kHasParameters) {
      std::vector<T> pt(p, p + s.parameters);
      tangent(u, v, seed.data(), xi, rw.data(), rwd.data(), rwtxi, rwtxid.data(), nxi, pt.data(), directions);
    } else {
      tangent(u, v, seed.data(), xi, rw.data(), rwd.data(), rwtxi, rwtxid.data(), nxi, directions);
    }
    for (int i = 0; i < ne; ++i) R[i] = rw[static_cast<std::size_t>(i)];
    for (int j = 0; j < directions; ++j) R[ne + j] = rwtxid[static_cast<std::size_t>(j)];
    R[ne + directions] = nxi;
  };
  auto loop = [primal](const double* u, const double* v, const double* p, double* RW) {
    if constexpr (kHasParameters) {
      primal(u, v, RW, p);
    } else {
      (void)p;
      primal(u, v, RW);
    }
  };
  return MechanismModel(
      std::move(name), std::move(source), std::move(spec), s, wrt_outputs,
      [boundary](const double* U, const double* p, double* R) { boundary(U, p, R); },
      [boundary](const Taylor* U, const double* p, Taylor* R) { boundary(U, p, R); }, loop);
}

}  // namespace frontier
