#pragma once
// Parameters of the vessel movement model (paper Eqs. 2-3, docs/vessel.md): the 6-DOF hull, the
// route-following autopilot that produces tau_th, and the stochastic sea (wind, current, waves).
//
// Defaults describe ONE published vessel, the Maritime Robotics Otter USV (L = 2.0 m, B = 1.08 m,
// 55 kg hull + 25 kg payload) as modelled by T. I. Fossen, Handbook of Marine Craft Hydrodynamics
// and Motion Control, 2nd ed., Wiley 2021, and in his MSS toolbox (VESSELS/otter.m, revision
// 2024-02-03) and Python Vehicle Simulator (vehicles/otter.py). Our model is written about the
// centre of gravity with diagonal mass and damping matrices (the paper places the body frame {f}
// at the CG); docs/vessel.md derives every number below from Fossen's data and says what the
// diagonal simplification drops.
#include <cstdint>

#include "ssmc/parameter_table.hpp"

namespace ssmc::vessel {

struct VesselParameters {
  // Rigid body (Fossen: m = 55 kg hull, mp = 25 kg payload; inertia about the combined CG from his
  // radii of gyration R44 = 0.4 B, R55 = R66 = 0.25 L by the parallel-axis theorem).
  double mass = 80.0;
  double inertia_roll = 11.8031;
  double inertia_pitch = 14.8162;
  double inertia_yaw = 13.2773;

  // Added mass (Fossen's "best practice" values: Söding's formula in surge, 1.5 m / 1.0 m in
  // sway / heave, 0.2 / 0.8 / 1.7 times his I_xx / I_yy / I_zz about the hull origin).
  double added_mass_surge = 5.2815;
  double added_mass_sway = 82.5;
  double added_mass_heave = 55.0;
  double added_inertia_roll = 3.3358;
  double added_inertia_pitch = 16.9636;
  double added_inertia_yaw = 25.1427;

  // Linear damping (Fossen's recipe: surge from 24.4 kgf bollard pull at U_max = 6 kn, sway and
  // yaw from time constants T_sway = T_yaw = 1 s, heave/roll/pitch from relative damping
  // 0.3/0.2/0.4 at the natural frequencies of this model).
  double damping_surge = 77.5544;
  double damping_sway = 162.5;
  double damping_heave = 605.404;
  double damping_roll = 48.4039;
  double damping_pitch = 222.850;
  double damping_yaw = 38.4201;

  // Quadratic damping |nu_r| nu_r (sway and yaw: Fossen's cross-flow drag integrals with the
  // Hoerner coefficient for one pontoon, plus his nonlinear yaw term 10 |N_r| |r| r; the Otter
  // model has none in surge, heave, roll, pitch).
  double damping_surge_quadratic = 0.0;
  double damping_sway_quadratic = 200.837;
  double damping_heave_quadratic = 0.0;
  double damping_roll_quadratic = 0.0;
  double damping_pitch_quadratic = 0.0;
  double damping_yaw_quadratic = 434.410;

  // Restoring (Fossen's hydrostatics of the two pontoons: G33 = rho g 2 A_wp, GM_T, GM_L).
  double heave_stiffness = 7541.44;
  double metacentric_height_roll = 1.23250;
  double metacentric_height_pitch = 3.11126;

  // Geometry and constants. The hydrostatics above are given as coefficients; beam and
  // water_density enter the check that the hull can float at its draft (validate(): m / rho must
  // fit in L B T).
  double length = 2.0;
  double beam = 1.08;
  double draft = 0.195122;
  double water_density = 1025.0;
  double gravity = 9.81;

  // Windage (our estimate from the published 2.00 x 1.08 x 1.065 m envelope, ~0.3 m mean height
  // above water) and Fossen's (2021, §10.1) cosine/sine wind-coefficient approximation.
  double frontal_windage_area = 0.32;
  double lateral_windage_area = 0.60;
  double wind_coefficient_surge = 0.5;
  double wind_coefficient_sway = 0.7;
  double wind_coefficient_yaw = 0.08;

  void describe(ssmc::FieldList& fields);
  // Cross-field rules; throws ssmc::ScenarioError naming keys, values and the rule.
  void validate() const;
};

struct RouteControllerParameters {
  double cruise_speed = 1.0;       // survey work (docs/vessel.md)
  double acceptance_radius = 4.0;  // two hull lengths, a common rule of thumb (Fossen 2021 Ch. 12)
  // Integral line-of-sight guidance (Børhaug, Pavlov, Pettersen 2008; Fossen 2021 Ch. 12).
  double lookahead_distance = 5.0;
  double cross_track_integral_gain = 0.2;
  // Heading PID by pole placement on (M66, D66) with omega_n = 1.2 rad/s, zeta = 0.8 and
  // K_i = omega_n / 10 K_p: the values of Fossen's Otter heading autopilot (otter.py).
  double heading_kp = 55.325;
  double heading_kd = 35.346;
  double heading_ki = 6.639;
  // Surge-speed PI (plus damping feed-forward) by pole placement on (M11, D11), omega_n = 1 rad/s,
  // zeta = 1.
  double speed_kp = 93.01;
  double speed_ki = 85.28;
  // Actuator limits of the Otter's two propellers: 24.4 kgf ahead, 13.6 kgf astern in total,
  // lever arm 0.395 m each (Fossen's otter.m).
  double max_surge_thrust = 239.364;
  double min_surge_thrust = -133.416;
  double max_yaw_moment = 73.625;

  void describe(ssmc::FieldList& fields);
  void validate() const;
};

struct SeaStateParameters {
  // Ocean current: constant per episode, speed uniform in [min, max], direction uniform in 360°.
  bool current_enabled = true;
  double current_speed_min = 0.0;
  double current_speed_max = 0.3;

  // Wind: mean speed along a direction uniform in 360°, plus a first-order Gauss-Markov gust
  // dV/dt = -V/T + w of stationary standard deviation gust_std, sampled on a fixed time grid.
  bool wind_enabled = true;
  double air_density = 1.225;
  double wind_mean_speed = 5.0;
  double wind_gust_time_constant = 10.0;
  double wind_gust_std = 1.0;
  double wind_gust_step_s = 0.5;

  // Waves: long-crested JONSWAP sea travelling with the wind, as a sum of sinusoids with random
  // phases (DNV-RP-C205 §3.5.5 for the spectrum).
  bool waves_enabled = true;
  double significant_wave_height = 0.5;
  double peak_period = 4.0;
  double peak_enhancement = 3.3;
  std::int64_t wave_component_count = 16;
  double wave_frequency_min_factor = 0.5;  // lowest component frequency / peak frequency
  double wave_frequency_max_factor = 3.0;  // highest component frequency / peak frequency
  // Scales the long-wave Froude-Krylov loads (hydrostatic pressure of the undisturbed wave over
  // the hull, attenuated with depth at the draft): 1 is the full small-body estimate, 0 no load.
  double wave_force_coefficient = 1.0;

  void describe(ssmc::FieldList& fields);
  void validate() const;
};

}  // namespace ssmc::vessel
