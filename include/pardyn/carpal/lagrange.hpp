#pragma once
// Lagrange's equations in the input joint angles (the source's Eqs. 5.8-5.10):
//   tau_i = d/dt (dL/dthd_i) - dL/dth_i,  L = T - V  (carpal/energy.hpp).
// The source differentiates the energies by hand (Eqs. 5.12-5.25); here the same
// derivatives are taken exactly by dual numbers: with the outer infinitesimal along the
// motion (th + e1 thd, thd + e1 thdd) and the inner one along thd_i, the e1 e2 coefficient
// of L is d/dt dL/dthd_i. Valid for the tool-mass model and for the full model alike.
#include "pardyn/carpal/dual.hpp"
#include "pardyn/carpal/energy.hpp"

namespace pardyn {
namespace carpal {

template <class S>
void lagrange(const CarpalModel<S>& m, const Vec3<S>& th, const Vec3<S>& thd, const Vec3<S>& thdd,
              Vec3<S>& tau) noexcept {
  using D1 = Dual<S>;
  using D2 = Dual<D1>;
  for (int i = 0; i < 3; ++i) {
    Vec3<D2> q2, qd2;
    Vec3<D1> q1, qd1;
    for (int j = 0; j < 3; ++j) {
      const S unit = i == j ? S(1) : S(0);
      q2(j) = D2(D1(th(j), S(0)), D1(thd(j), S(0)));
      qd2(j) = D2(D1(thd(j), unit), D1(thdd(j), S(0)));
      q1(j) = D1(th(j), unit);
      qd1(j) = D1(thd(j), S(0));
    }
    const Energy<D2> E2 = energy<D2>(m, q2, qd2);
    const Energy<D1> E1 = energy<D1>(m, q1, qd1);
    const S ddt_dL_dthd = (E2.kinetic - E2.potential).d.d;
    const S dL_dth = (E1.kinetic - E1.potential).d;
    tau(i) = ddt_dL_dthd - dL_dth;
  }
}

}  // namespace carpal
}  // namespace pardyn
