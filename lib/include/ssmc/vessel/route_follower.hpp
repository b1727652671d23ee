#pragma once
// Waypoint route following that produces tau_th of paper Eq. 3 (docs/vessel.md):
//   guidance: integral line-of-sight (ILOS) on the leg from the previous waypoint (the start
//     position for the first leg) to the active one (Børhaug, Pavlov, Pettersen 2008; Fossen 2021
//     Ch. 12): psi_d = pi_p - atan((y_e + kappa y_int) / Delta),
//     y_int_dot = Delta y_e / (Delta^2 + (y_e + kappa y_int)^2); the integral absorbs the crab
//     angle a cross current needs.
//   switching: to the next waypoint inside the acceptance radius, or once the along-track distance
//     passes the leg's end; after the last waypoint the vessel keeps following the extension of the
//     last leg at cruise speed.
//   heading: PID, N = -K_p ssa(psi - psi_d) - K_d r - K_i int ssa(psi - psi_d).
//   speed: PI on surge speed over ground plus the calm-water damping feed-forward.
//   Both saturate at the actuator limits; integrators stop while their output is saturated
//   (conditional integration, no wind-up). The commands are held over each control period dt.
#include <cstddef>
#include <vector>

#include "ssmc/vessel/vessel_parameters.hpp"
#include "ssmc/vessel/vessel_state.hpp"

namespace ssmc::vessel {

struct Waypoint {
  double north_m = 0;
  double east_m = 0;
};

// Smallest signed angle, in [-pi, pi).
double smallest_signed_angle(double angle);

class RouteFollower {
 public:
  // Validates the controller parameters and needs a non-empty route (std::invalid_argument).
  RouteFollower(const RouteControllerParameters& controller, const VesselParameters& vessel,
                std::vector<Waypoint> route, const VesselState& initial);

  // Thrust and moment [X 0 0 0 0 N] for the next control period of dt seconds; advances the
  // waypoint index and the integrators.
  Vector6 command(const double* eta, const double* nu, double dt);
  Vector6 command(const VesselState& state, double dt) {
    return command(state.eta.data(), state.nu.data(), dt);
  }

  bool finished() const { return active_ >= route_.size(); }
  // Signed distance from the current leg (positive to starboard of the leg direction) (m).
  double cross_track_error(double north_m, double east_m) const;

 private:
  void advance_waypoints(double north_m, double east_m);
  void set_leg(Waypoint start, Waypoint end);

  RouteControllerParameters controller_;
  double surge_damping_ = 0, surge_damping_quadratic_ = 0;
  std::vector<Waypoint> route_;
  std::size_t active_ = 0;
  Waypoint leg_start_, leg_end_;
  // Leg geometry, computed once per leg: path angle pi_p, its unit vector and the leg length.
  double leg_angle_ = 0, leg_cos_ = 1, leg_sin_ = 0, leg_length_ = 0;
  double cross_track_integral_ = 0;
  double heading_integral_ = 0;
  double speed_integral_ = 0;
};

}  // namespace ssmc::vessel
