#pragma once
// The smooth penalty contact of the paper (eqs. 3-4), on the ground line y = 0 of the slope frame.
//
//   normal:      fn(gn) = f0 log2(1 + 2^(-kappa gn / f0))     (N; gn = gap in m, > 0 apart)
//   tangential:  ft = mu fn gamma(Vt),  gamma(V) = -tanh(V / vhat)
//
// softplus2 is evaluated as max(z, 0) + log2(1 + 2^-|z|), so any gap — a metre of penetration
// included — gives a finite force and finite derivatives.

#include "stride/ad/scalar_math.hpp"

namespace stride::problem {

struct ContactParams {
  double f0 = 20.0;    // N: normal force at zero gap
  double kappa = 1e4;  // N/m: stiffness as the penetration grows
  double mu = 1.0;     // friction coefficient
  double vhat = 5e-3;  // m/s: sliding speed at which |ft| reaches tanh(1) = 76 % of mu fn
  bool operator==(const ContactParams&) const = default;
};

template <class T, class P>
T normal_force(const T& gap, const P& f0, const P& kappa) {
  using stride::ad::softplus2;
  const T z = -(kappa * gap) / f0;
  return f0 * softplus2(z);
}

/// gamma(V) = -tanh(V / vhat).
template <class T, class P>
T friction_gamma(const T& slip_velocity, const P& vhat) {
  using std::tanh;
  const T v = slip_velocity / vhat;
  return -tanh(v);
}

template <class T, class P>
T friction_force(const T& fn, const T& slip_velocity, const P& mu, const P& vhat) {
  return mu * fn * friction_gamma(slip_velocity, vhat);
}

}  // namespace stride::problem
