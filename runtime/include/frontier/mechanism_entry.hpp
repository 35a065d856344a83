// Turns the code frontier-ad generated from a mechanism file into a MechanismModel.
//
// Included only by the entry files that add_workspace_mechanism() writes, one per mechanism, each of which
// passes the generated functions as generic lambdas: the same template is then called with T = double and
// T = Taylor, and with or without the parameter array, whichever the residual declares. A mechanism has a
// serial system (frontier-ad --augment --wrt v), a parallel one (--wrt u), or both; the one that was not
// generated is passed as nullptr.
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "frontier/jet.hpp"
#include "frontier/mechanism_model.hpp"
#include "frontier/taylor.hpp"

namespace frontier {

namespace detail {

/// n values of T, on the stack up to N: the boundary residual is evaluated hundreds of thousands of times
/// per graph (residual checks, Newton, inverse kinematics), and five heap vectors per call were a large
/// part of its cost.
template <class T, std::size_t N>
class LocalArray {
 public:
  LocalArray(std::size_t n, const T& value) {
    if (n > N) {
      heap_.assign(n, value);
      data_ = heap_.data();
    } else {
      std::fill(local_, local_ + n, value);
    }
  }
  LocalArray(const LocalArray&) = delete;
  LocalArray& operator=(const LocalArray&) = delete;
  T* data() { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }

 private:
  T local_[N];
  std::vector<T> heap_;
  T* data_ = local_;
};

/// R(U) = (RW, RWtXid, nXi) of one augmented system, with the seed matrix the identity so that
/// RWtXid[j] = ((R_w)^T ξ)_j, w = v (serial) or u (parallel). The two generated signatures differ only in
/// where the seed goes: ResidualW_d(u, v, vd, Xi, ...) against ResidualW_d(u, ud, v, Xi, ...).
template <bool kParallel, bool kHasParameters, class Tangent>
MechanismModel::System augmented_system(const MechanismModel::Sizes& s, Tangent tangent) {
  const int nu = s.outputs, nv = s.inputs, ne = s.equations, np = s.parameters;
  const int directions = kParallel ? nu : nv;
  // U and p on the same scalar type T, or p on double (a constant of any T).
  auto evaluate = [=](const auto* U, const auto* p, auto* R) {
    using T = std::remove_const_t<std::remove_pointer_t<decltype(U)>>;
    LocalArray<T, 64> seed(static_cast<std::size_t>(directions * directions), T(0.0));
    for (int k = 0; k < directions; ++k) seed[static_cast<std::size_t>(k * directions + k)] = T(1.0);
    LocalArray<T, 16> rw(static_cast<std::size_t>(ne), T());
    LocalArray<T, 64> rwd(static_cast<std::size_t>(ne * directions), T());
    LocalArray<T, 16> rwtxid(static_cast<std::size_t>(directions), T());
    T rwtxi(0.0), nxi(0.0);
    const T* u = U;
    const T* v = U + nu;
    const T* xi = U + nu + nv;
    auto call = [&](auto&&... parameters) {
      if constexpr (kParallel) {
        tangent(u, seed.data(), v, xi, rw.data(), rwd.data(), rwtxi, rwtxid.data(), nxi, parameters...,
                directions);
      } else {
        tangent(u, v, seed.data(), xi, rw.data(), rwd.data(), rwtxi, rwtxid.data(), nxi, parameters...,
                directions);
      }
    };
    if constexpr (kHasParameters) {
      LocalArray<T, 16> pt(static_cast<std::size_t>(np), T());
      for (int i = 0; i < np; ++i) pt[static_cast<std::size_t>(i)] = T(p[i]);
      call(pt.data());
    } else {
      (void)p;
      call();
    }
    for (int i = 0; i < ne; ++i) R[i] = rw[static_cast<std::size_t>(i)];
    for (int j = 0; j < directions; ++j) R[ne + j] = rwtxid[static_cast<std::size_t>(j)];
    R[ne + directions] = nxi;
  };
  const int n = nu + nv + ne, m = ne + directions + 1;
  MechanismModel::JacobianBoundary jacobian = for_jet_size<MechanismModel::JacobianBoundary>(
      n, [evaluate, n, m](auto size) -> MechanismModel::JacobianBoundary {
        return [evaluate, n, m](const double* U, const double* p, double* R, double* J, int ld) {
          jet_jacobian<decltype(size)::value>([&](const auto* Uj, auto* Rj) { evaluate(Uj, p, Rj); }, n, m, U,
                                              R, J, ld);
        };
      });
  MechanismModel::ParameterJacobian parameter_jacobian;
  if constexpr (kHasParameters) {
    parameter_jacobian = for_jet_size<MechanismModel::ParameterJacobian>(
        np, [evaluate, n, m, np](auto size) -> MechanismModel::ParameterJacobian {
          return [evaluate, n, m, np](const double* U, const double* p, double* Rp, int ld) {
            using J = Jet<decltype(size)::value>;
            LocalArray<J, 64> Uj(static_cast<std::size_t>(n), J(0.0));
            for (int i = 0; i < n; ++i) Uj[static_cast<std::size_t>(i)] = J(U[i]);
            LocalArray<J, 16> pj(static_cast<std::size_t>(np), J(0.0));
            for (int k = 0; k < np; ++k) pj[static_cast<std::size_t>(k)] = J::input(p[k], k);
            LocalArray<J, 64> Rj(static_cast<std::size_t>(m), J(0.0));
            evaluate(Uj.data(), pj.data(), Rj.data());
            for (int i = 0; i < m; ++i)
              for (int k = 0; k < np; ++k) Rp[i + ld * k] = Rj[static_cast<std::size_t>(i)].derivative(k);
          };
        });
  }
  return MechanismModel::System{
      [evaluate](const double* U, const double* p, double* R) { evaluate(U, p, R); },
      [evaluate](const Taylor* U, const double* p, Taylor* R) { evaluate(U, p, R); }, std::move(jacobian),
      std::move(parameter_jacobian)};
}

/// RW and R_v from the serial system's generated tangent, on double: with the seed the identity, RWd is
/// R_v (row i, direction k at RWd[i * n_v + k]); ξ is not needed and is 0.
template <bool kHasParameters, class Tangent>
MechanismModel::LoopJacobian loop_jacobian(const MechanismModel::Sizes& s, Tangent tangent) {
  const int nv = s.inputs, ne = s.equations;
  return [=](const double* u, const double* v, const double* p, double* RW, double* Rv) {
    LocalArray<double, 64> seed(static_cast<std::size_t>(nv * nv), 0.0);
    for (int k = 0; k < nv; ++k) seed[static_cast<std::size_t>(k * nv + k)] = 1.0;
    LocalArray<double, 16> xi(static_cast<std::size_t>(ne), 0.0);
    LocalArray<double, 64> rwd(static_cast<std::size_t>(ne * nv), 0.0);
    LocalArray<double, 16> rwtxid(static_cast<std::size_t>(nv), 0.0);
    double rwtxi = 0.0, nxi = 0.0;
    if constexpr (kHasParameters) {
      tangent(u, v, seed.data(), xi.data(), RW, rwd.data(), rwtxi, rwtxid.data(), nxi, p, nv);
    } else {
      (void)p;
      tangent(u, v, seed.data(), xi.data(), RW, rwd.data(), rwtxi, rwtxid.data(), nxi, nv);
    }
    for (int i = 0; i < ne; ++i) {
      for (int k = 0; k < nv; ++k) Rv[i + ne * k] = rwd[static_cast<std::size_t>(i * nv + k)];
    }
  };
}

}  // namespace detail

/// `serial` and `parallel` call ResidualW_d of the augmented systems (or are nullptr when that system was
/// not generated), `primal` calls ResidualW(u, v, RW[, p]); `sizes` is the generated ResidualW_sizes: u, v,
/// RW and the parameter array when there is one.
template <class Serial, class Parallel, class Primal, std::size_t N>
MechanismModel make_mechanism_model(std::string name, std::string source, MechanismSpec spec,
                                    const int (&sizes)[N], Serial serial, Parallel parallel, Primal primal) {
  static_assert(N == 3 || N == 4, "a residual ResidualW(u, v, RW) or ResidualW(u, v, RW, p)");
  constexpr bool kHasParameters = N == 4;
  MechanismModel::Sizes s;
  s.outputs = sizes[0];
  s.inputs = sizes[1];
  s.equations = sizes[2];
  s.parameters = kHasParameters ? sizes[N - 1] : 0;
  MechanismModel::System serial_system, parallel_system;
  MechanismModel::LoopJacobian loop_jacobian;
  if constexpr (!std::is_same_v<Serial, std::nullptr_t>) {
    serial_system = detail::augmented_system<false, kHasParameters>(s, serial);
    loop_jacobian = detail::loop_jacobian<kHasParameters>(s, serial);
  }
  if constexpr (!std::is_same_v<Parallel, std::nullptr_t>) {
    parallel_system = detail::augmented_system<true, kHasParameters>(s, parallel);
  }
  auto loop = [primal](const double* u, const double* v, const double* p, double* RW) {
    if constexpr (kHasParameters) {
      primal(u, v, RW, p);
    } else {
      (void)p;
      primal(u, v, RW);
    }
  };
  return MechanismModel(std::move(name), std::move(source), std::move(spec), s, std::move(serial_system),
                        std::move(parallel_system), loop, std::move(loop_jacobian));
}

}  // namespace frontier
