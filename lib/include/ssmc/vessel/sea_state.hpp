#pragma once
// One episode's sea: the stochastic wind, current and wave loads of paper Eq. 3 (docs/vessel.md).
//   Current: constant NED vector, speed uniform in [min, max], direction uniform in 360 degrees;
//            it enters the model as relative velocity (VesselModel), so it has no load here.
//   Wind:    V(t) = mean + gust(t) along a direction uniform in 360 degrees; the gust is the
//            first-order Gauss-Markov process dV/dt = -V/T + w sampled exactly on a grid of step
//            wind_gust_step_s (V_{k+1} = a V_k + sigma sqrt(1 - a^2) n_k, a = exp(-step/T),
//            stationary start) and linearly interpolated, so tau_wind is a function of t alone.
//            Loads: Fossen 2021 §10.1 with C_X = -c_x cos(gamma), C_Y = c_y sin(gamma),
//            C_N = c_n sin(2 gamma) of the relative wind angle gamma.
//   Waves:   long-crested JONSWAP sea travelling with the wind, zeta = sum a_i cos(theta_i),
//            theta_i = omega_i t - k_i (x cos beta + y sin beta) + eps_i, deep water k = omega^2/g,
//            one component per equal-width frequency bin at a uniform random frequency inside the
//            bin, amplitude sqrt(2 * integral of S over the bin), random phase. Loads: the
//            long-wave (small-body) Froude-Krylov estimate, each component attenuated by
//            exp(-k T) at the draft T: heave -G33 zeta, roll -G44 dzeta/dy_b, pitch
//            +G55 dzeta/dx_b, surge/sway -m g dzeta/dx_b, dzeta/dy_b (the hull is pushed down the
//            local slope), all times wave_force_coefficient.
// The realisation takes ONE 64-bit draw from the caller's Rng and derives its current, wind and
// wave streams from it, so switching one effect off never changes the others' numbers.
#include <array>
#include <vector>

#include "ssmc/random.hpp"
#include "ssmc/vessel/vessel_parameters.hpp"
#include "ssmc/vessel/vessel_state.hpp"

namespace ssmc::vessel {

// JONSWAP spectral density S(omega) (m^2 s/rad) after DNV-RP-C205 (2010) §3.5.5:
// S = A_g (5/16) Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4) gamma^exp(-(w-wp)^2 / (2 s^2 wp^2)),
// A_g = 1 - 0.287 ln(gamma), s = 0.07 below and 0.09 above the peak wp = 2 pi / Tp.
double jonswap_spectrum(double omega, double significant_height, double peak_period,
                        double peak_enhancement);

struct WaveComponent {
  double amplitude = 0;    // a_i (m)
  double frequency = 0;    // omega_i (rad/s)
  double wavenumber = 0;   // k_i (rad/m)
  double phase = 0;        // eps_i (rad)
  double attenuation = 0;  // exp(-k_i T) at the draft
};

class SeaState {
 public:
  // Draws the realisation of one episode of duration_s seconds (validates `sea`).
  SeaState(const SeaStateParameters& sea, const VesselParameters& vessel, ssmc::Rng& rng,
           double duration_s);

  std::array<double, 2> current_ned() const { return current_ned_; }
  // Toward which the wind blows (and the waves run), from north (rad).
  double wind_direction() const { return wind_direction_; }
  double wind_speed(double t) const;                                 // mean + gust (m/s)
  double wave_elevation(double t, double north, double east) const;  // zeta, up positive (m)
  const std::vector<WaveComponent>& wave_components() const { return waves_; }
  double duration() const { return duration_; }

  // Body-frame loads [X Y Z K M N] at time t in [0, duration] for the vessel state.
  Vector6 tau_wind(double t, const VesselState& state) const;
  Vector6 tau_wave(double t, const VesselState& state) const;
  Vector6 tau_wind(double t, const double* eta, const double* nu) const;
  Vector6 tau_wave(double t, const double* eta) const;

 private:
  void check_time(double t) const;

  SeaStateParameters sea_;
  double duration_ = 0;
  std::array<double, 2> current_ned_{};
  double wind_direction_ = 0;
  double direction_cos_ = 1, direction_sin_ = 0;
  std::vector<double> gust_;  // gust samples at k * wind_gust_step_s
  std::vector<WaveComponent> waves_;
  // The same components as separate arrays for the hot loop of tau_wave: omega_i, k_i, eps_i,
  // a_i e^(-k_i T) and a_i k_i e^(-k_i T).
  std::vector<double> wave_frequency_, wave_number_, wave_phase_, wave_height_, wave_slope_;
  // Vessel constants the loads need.
  double mass_gravity_ = 0, heave_stiffness_ = 0, roll_stiffness_ = 0, pitch_stiffness_ = 0;
  double wind_x_ = 0, wind_y_ = 0, wind_n_ = 0;  // 0.5 rho_a c A (L) of the three wind loads
};

}  // namespace ssmc::vessel
