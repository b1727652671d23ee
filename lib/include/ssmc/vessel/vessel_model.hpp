#pragma once
// The 6-DOF vessel model of paper Eqs. 2-3 in the notation of Fossen 2021 (Chs. 2, 3, 6, 10):
//   eta_dot = Gamma(Theta) nu                                   (Eq. 2, zyx Euler angles)
//   (M_RB + M_A) nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau_th + tau_wind + tau_wave
//                                                               (Eq. 3)
// with the current entering as relative velocity nu_r = nu - nu_c (the paper's tau_cur), where nu_c
// is the constant, irrotational NED current rotated into the body frame; then
// nu_dot = nu_r_dot + nu_c_dot with nu_c_dot = -omega x v_c (Fossen 2021 §10.3, as in his otter.m
// since 2023-10-14). The body origin is the CG (the paper's frame {f}), so
// M_RB = diag(m, m, m, Ix, Iy, Iz) and, with diagonal added mass M_A,
//   C(nu_r) nu_r = [ w x (M1 v_r) ; v_r x (A1 v_r) + w x (M2 w) ]
// (M1 = m + A1 the translational masses, A1 the translational added masses, M2 = I + A2 the
// rotational inertias, w = [p q r]); D is diagonal linear + quadratic; g(eta) holds the heave
// spring and the metacentric roll and pitch moments.
#include <array>

#include "ssmc/vessel/vessel_parameters.hpp"
#include "ssmc/vessel/vessel_state.hpp"

namespace ssmc::vessel {

// [eta, nu] as one flat vector for the ODE integrator.
using FlatState = std::array<double, 12>;

class VesselModel {
 public:
  // Checks every field range and the cross-field rules (throws ssmc::ScenarioError).
  explicit VesselModel(const VesselParameters& parameters);

  // Time derivative of the state for the given thrust and environment loads (body frame, N and
  // N m) and NED current [north, east] (m/s).
  VesselState derivative(const VesselState& state, const Vector6& tau_thrust,
                         const Vector6& tau_environment,
                         const std::array<double, 2>& current_ned) const;
  // The same on the flat state, with tau the total load; the integrator's right-hand side.
  void derivative(const FlatState& x, const Vector6& tau, const std::array<double, 2>& current_ned,
                  FlatState& dxdt) const;

  // Calm-water, no-current steady surge speed for a constant surge force: the root of
  // d_u u + d_uu |u| u = thrust_n (sway, heave and rotations stay zero, so C(nu) nu vanishes).
  double steady_surge_speed(double thrust_n) const;
  // Thrust that holds surge speed u in calm water (the inverse of steady_surge_speed).
  double surge_thrust_for_speed(double speed) const;

  // Undamped natural periods sqrt(M_ii / G_ii) * 2 pi of the restored degrees of freedom (s), and
  // the linear relative damping d_ii / (2 sqrt(M_ii G_ii)).
  double natural_period_heave() const;
  double natural_period_roll() const;
  double natural_period_pitch() const;
  double damping_ratio_roll() const;

  const VesselParameters& parameters() const { return parameters_; }

 private:
  VesselParameters parameters_;
  Vector6 mass_{};  // M_RB + M_A, diagonal
  Vector6 inverse_mass_{};
  Vector6 added_{};  // M_A, diagonal
  Vector6 linear_damping_{};
  Vector6 quadratic_damping_{};
  double roll_stiffness_ = 0;   // rho g nabla GM_T = m g GM_T at equilibrium
  double pitch_stiffness_ = 0;  // m g GM_L
};

}  // namespace ssmc::vessel
