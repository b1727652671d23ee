#pragma once
// Satellite-to-vessel (S2V, Eqs. 4-5) and UAV-to-vessel (U2V, Eqs. 6-7) channels (docs/model.md).
// Templated on the scalar so that the SSMCMOP can differentiate through them (Eigen AutoDiff).
//   S2V: h = 10^(-PL_SV/20) (sqrt(F/(1+F)) + sqrt(1/(1+F)) M),  M ~ CN(0, 1),
//        PL_SV = C_S + 10 W_S log10(d_SV) + δ_SV,  δ_SV ~ N(0, σ_XS²)   (d in m)
//   U2V: h = ς² 10^(-PL_UV/10),  PL_UV = C_U + 10 W_U log10(d_UV / d_c) + δ_UV,
//        ς the amplitude of a Rician variable with factor K and E[ς²] = 1.
#include <cmath>
#include <complex>
#include <type_traits>

#include "ssmc/random.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/units.hpp"

namespace ssmc {

// The random part of one S2V link in one slot.
struct S2vDraw {
  double shadowing_db = 0.0;             // δ_SV
  std::complex<double> scattered{0, 0};  // M_SV ~ CN(0, 1)
};

// The random part of one U2V link in one slot.
struct U2vDraw {
  double shadowing_db = 0.0;  // δ_UV
  double fading_power = 1.0;  // ς², E = 1
};

inline S2vDraw draw_s2v(Rng& rng, const S2vChannelParameters& p) {
  S2vDraw d;
  d.shadowing_db = p.shadowing_std_db * rng.normal();
  const double re = rng.normal(), im = rng.normal();
  d.scattered = {re / std::sqrt(2.0), im / std::sqrt(2.0)};
  return d;
}

inline U2vDraw draw_u2v(Rng& rng, const U2vChannelParameters& p) {
  U2vDraw d;
  d.shadowing_db = p.shadowing_std_db * rng.normal();
  const double k = p.rician_factor;
  const double re = rng.normal() / std::sqrt(2.0), im = rng.normal() / std::sqrt(2.0);
  const std::complex<double> amplitude =
      std::sqrt(k / (1.0 + k)) + std::sqrt(1.0 / (1.0 + k)) * std::complex<double>(re, im);
  d.fading_power = std::norm(amplitude);
  return d;
}

// Eq. 5.
template <class T>
T s2v_path_loss_db(const S2vChannelParameters& p, const T& distance_m, double shadowing_db) {
  using std::log10;
  return T(p.path_loss_constant_db) + T(10.0 * p.path_loss_exponent) * log10(distance_m) +
         T(shadowing_db);
}

// |M-dependent Rician factor of Eq. 4|²: |sqrt(F/(1+F)) + sqrt(1/(1+F)) M|², mean 1.
inline double s2v_small_scale_power(const S2vChannelParameters& p, const S2vDraw& draw) {
  const double f = p.rician_factor;
  return std::norm(std::sqrt(f / (1.0 + f)) + std::sqrt(1.0 / (1.0 + f)) * draw.scattered);
}

// |h_SV|², Eq. 4 (a linear power gain).
template <class T>
T s2v_power_gain(const S2vChannelParameters& p, const T& distance_m, const S2vDraw& draw) {
  return units::path_loss_db_to_power_gain(s2v_path_loss_db(p, distance_m, draw.shadowing_db)) *
         T(s2v_small_scale_power(p, draw));
}

// Eq. 6.
template <class T>
T u2v_path_loss_db(const U2vChannelParameters& p, const T& distance_m, double shadowing_db) {
  using std::log10;
  return T(p.path_loss_constant_db) +
         T(10.0 * p.path_loss_exponent) * log10(distance_m / T(p.reference_distance_m)) +
         T(shadowing_db);
}

// x^y with a double exponent for a double or a (possibly nested) Eigen AutoDiff scalar: the
// derivative y x^(y-1) at every level, as Eigen's own pow does for one level (nested levels are
// the SSMCMOP's second derivatives, where Eigen's pow would need pow of two AutoDiff scalars).
template <class T>
T pow_real_exponent(const T& x, double y) {
  if constexpr (std::is_floating_point_v<T>) {
    return std::pow(x, y);
  } else {
    return T(pow_real_exponent(x.value(), y),
             x.derivatives() * (y * pow_real_exponent(x.value(), y - 1.0)));
  }
}

// h_UV of Eq. 7: ς² 10^(-PL_UV/10), written as c · d^(-W_U) with c = ς² 10^(-(C_U+δ)/10) d_c^W_U
// so that only pow(d, double) touches the (possibly AutoDiff) distance.
template <class T>
T u2v_power_gain(const U2vChannelParameters& p, const T& distance_m, const U2vDraw& draw) {
  const double scale = draw.fading_power *
                       std::pow(10.0, -(p.path_loss_constant_db + draw.shadowing_db) / 10.0) *
                       std::pow(p.reference_distance_m, p.path_loss_exponent);
  return T(scale) * pow_real_exponent(distance_m, -p.path_loss_exponent);
}

}  // namespace ssmc
