#include "ssmc/vessel/vessel_parameters.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace ssmc::vessel {

void VesselParameters::describe(ssmc::FieldList& f) {
  f.positive("mass", mass, "rigid-body mass incl. payload (kg)")
      .positive("inertia_roll", inertia_roll, "roll moment of inertia about the CG (kg m^2)")
      .positive("inertia_pitch", inertia_pitch, "pitch moment of inertia about the CG (kg m^2)")
      .positive("inertia_yaw", inertia_yaw, "yaw moment of inertia about the CG (kg m^2)")
      .real("added_mass_surge", added_mass_surge, "added mass -X_udot (kg)", 0.0)
      .real("added_mass_sway", added_mass_sway, "added mass -Y_vdot (kg)", 0.0)
      .real("added_mass_heave", added_mass_heave, "added mass -Z_wdot (kg)", 0.0)
      .real("added_inertia_roll", added_inertia_roll, "added inertia -K_pdot (kg m^2)", 0.0)
      .real("added_inertia_pitch", added_inertia_pitch, "added inertia -M_qdot (kg m^2)", 0.0)
      .real("added_inertia_yaw", added_inertia_yaw, "added inertia -N_rdot (kg m^2)", 0.0)
      .real("damping_surge", damping_surge, "linear damping -X_u (N s/m)", 0.0)
      .real("damping_sway", damping_sway, "linear damping -Y_v (N s/m)", 0.0)
      .real("damping_heave", damping_heave, "linear damping -Z_w (N s/m)", 0.0)
      .real("damping_roll", damping_roll, "linear damping -K_p (N m s/rad)", 0.0)
      .real("damping_pitch", damping_pitch, "linear damping -M_q (N m s/rad)", 0.0)
      .real("damping_yaw", damping_yaw, "linear damping -N_r (N m s/rad)", 0.0)
      .real("damping_surge_quadratic", damping_surge_quadratic,
            "quadratic damping -X_|u|u (N s^2/m^2)", 0.0)
      .real("damping_sway_quadratic", damping_sway_quadratic,
            "quadratic damping -Y_|v|v (N s^2/m^2)", 0.0)
      .real("damping_heave_quadratic", damping_heave_quadratic,
            "quadratic damping -Z_|w|w (N s^2/m^2)", 0.0)
      .real("damping_roll_quadratic", damping_roll_quadratic,
            "quadratic damping -K_|p|p (N m s^2/rad^2)", 0.0)
      .real("damping_pitch_quadratic", damping_pitch_quadratic,
            "quadratic damping -M_|q|q (N m s^2/rad^2)", 0.0)
      .real("damping_yaw_quadratic", damping_yaw_quadratic,
            "quadratic damping -N_|r|r (N m s^2/rad^2)", 0.0)
      .positive("heave_stiffness", heave_stiffness, "heave restoring G33 = rho g A_wp (N/m)")
      .positive("metacentric_height_roll", metacentric_height_roll,
                "transverse metacentric height GM_T (m)")
      .positive("metacentric_height_pitch", metacentric_height_pitch,
                "longitudinal metacentric height GM_L (m)")
      .positive("length", length, "length overall (m)")
      .positive("beam", beam, "beam overall (m)")
      .positive("draft", draft, "draft, depth of wave-load attenuation (m)")
      .positive("water_density", water_density, "sea-water density (kg/m^3)")
      .positive("gravity", gravity, "acceleration of gravity (m/s^2)")
      .real("frontal_windage_area", frontal_windage_area,
            "frontal projected area above water A_Fw (m^2)", 0.0)
      .real("lateral_windage_area", lateral_windage_area,
            "lateral projected area above water A_Lw (m^2)", 0.0)
      .real("wind_coefficient_surge", wind_coefficient_surge, "c_x in C_X = -c_x cos(gamma)", 0.0,
            2.0)
      .real("wind_coefficient_sway", wind_coefficient_sway, "c_y in C_Y = c_y sin(gamma)", 0.0, 2.0)
      .real("wind_coefficient_yaw", wind_coefficient_yaw, "c_n in C_N = c_n sin(2 gamma)", 0.0,
            1.0);
}

void VesselParameters::validate() const {
  // Every degree of freedom needs some damping: without it the steady surge speed is undefined and
  // the free oscillations never decay.
  const std::array<std::pair<const char*, double>, 6> linear{{{"damping_surge", damping_surge},
                                                              {"damping_sway", damping_sway},
                                                              {"damping_heave", damping_heave},
                                                              {"damping_roll", damping_roll},
                                                              {"damping_pitch", damping_pitch},
                                                              {"damping_yaw", damping_yaw}}};
  const std::array<double, 6> quadratic{damping_surge_quadratic, damping_sway_quadratic,
                                        damping_heave_quadratic, damping_roll_quadratic,
                                        damping_pitch_quadratic, damping_yaw_quadratic};
  for (std::size_t i = 0; i < 6; ++i)
    if (!(linear[i].second + quadratic[i] > 0.0))
      throw ssmc::ScenarioError(fmt::format(
          "vessel_model.{} = {} and vessel_model.{}_quadratic = {}: at least one must be > 0",
          linear[i].first, linear[i].second, linear[i].first, quadratic[i]));
  if (!(draft < length))
    throw ssmc::ScenarioError(fmt::format(
        "vessel_model.draft = {} and vessel_model.length = {}: draft must be smaller than length",
        draft, length));
  // Archimedes: the hull floats at `draft` by displacing its mass of water, m / rho, and no hull
  // of this length, beam and draft displaces more than the box L B T around it (block
  // coefficient C_b <= 1). The Otter's defaults give C_b = 0.185 (its two pontoons).
  const double displaced_m3 = mass / water_density;
  const double box_m3 = length * beam * draft;
  if (!(displaced_m3 <= box_m3))
    throw ssmc::ScenarioError(fmt::format(
        "vessel_model.mass = {} with vessel_model.water_density = {} displaces {:.4g} m^3, more "
        "than the box vessel_model.length x beam x draft = {} x {} x {} = {:.4g} m^3: a hull "
        "cannot float at that draft (block coefficient above 1); use a lighter hull, denser water "
        "or larger dimensions",
        mass, water_density, displaced_m3, length, beam, draft, box_m3));
}

void RouteControllerParameters::describe(ssmc::FieldList& f) {
  f.positive("cruise_speed", cruise_speed, "commanded surge speed over ground (m/s)", 10.0)
      .positive("acceptance_radius", acceptance_radius,
                "switch to the next waypoint inside this distance (m)")
      .positive("lookahead_distance", lookahead_distance, "line-of-sight lookahead Delta (m)")
      .real("cross_track_integral_gain", cross_track_integral_gain,
            "integral LOS gain kappa (-), 0 gives plain LOS", 0.0, 10.0)
      .real("heading_kp", heading_kp, "heading proportional gain (N m/rad)", 0.0)
      .real("heading_kd", heading_kd, "heading derivative gain on yaw rate (N m s/rad)", 0.0)
      .real("heading_ki", heading_ki, "heading integral gain (N m/(rad s))", 0.0)
      .real("speed_kp", speed_kp, "surge-speed proportional gain (N s/m)", 0.0)
      .real("speed_ki", speed_ki, "surge-speed integral gain (N/m)", 0.0)
      .positive("max_surge_thrust", max_surge_thrust, "largest forward thrust (N)")
      .real("min_surge_thrust", min_surge_thrust, "most negative (astern) thrust (N)",
            -FieldList::inf, 0.0)
      .positive("max_yaw_moment", max_yaw_moment, "largest yaw moment magnitude (N m)");
}

void RouteControllerParameters::validate() const {
  if (!(heading_kp > 0.0))
    throw ssmc::ScenarioError(fmt::format(
        "route_controller.heading_kp = {}: must be > 0, otherwise the vessel cannot hold a heading",
        heading_kp));
  if (!(speed_kp > 0.0 || speed_ki > 0.0))
    throw ssmc::ScenarioError(
        fmt::format("route_controller.speed_kp = {} and route_controller.speed_ki = {}: at least "
                    "one must be > 0",
                    speed_kp, speed_ki));
  if (!(acceptance_radius < lookahead_distance * 4.0))
    throw ssmc::ScenarioError(fmt::format(
        "route_controller.acceptance_radius = {} and route_controller.lookahead_distance = {}: the "
        "acceptance "
        "radius must be below 4 lookahead distances, or waypoints are skipped before the vessel "
        "turns toward them",
        acceptance_radius, lookahead_distance));
}

void SeaStateParameters::describe(ssmc::FieldList& f) {
  f.flag("current_enabled", current_enabled, "apply an ocean current")
      .real("current_speed_min", current_speed_min, "lowest current speed drawn (m/s)", 0.0, 3.0)
      .real("current_speed_max", current_speed_max, "highest current speed drawn (m/s)", 0.0, 3.0)
      .flag("wind_enabled", wind_enabled, "apply wind loads")
      .positive("air_density", air_density, "air density (kg/m^3)")
      .real("wind_mean_speed", wind_mean_speed, "mean wind speed (m/s)", 0.0, 40.0)
      .positive("wind_gust_time_constant", wind_gust_time_constant,
                "Gauss-Markov gust time constant T (s)")
      .real("wind_gust_std", wind_gust_std, "stationary gust standard deviation (m/s)", 0.0, 20.0)
      .positive("wind_gust_step_s", wind_gust_step_s, "time step of the gust samples (s)", 60.0)
      .flag("waves_enabled", waves_enabled, "apply first-order wave loads")
      .real("significant_wave_height", significant_wave_height, "JONSWAP H_s (m)", 0.0, 5.0)
      .positive("peak_period", peak_period, "JONSWAP peak period T_p (s)", 30.0)
      .real("peak_enhancement", peak_enhancement, "JONSWAP peak enhancement gamma (-)", 1.0, 7.0)
      .integer("wave_component_count", wave_component_count, "number of sinusoids", 1, 512)
      .positive("wave_frequency_min_factor", wave_frequency_min_factor,
                "lowest component frequency over the peak frequency (-), below the highest", 20.0)
      .positive("wave_frequency_max_factor", wave_frequency_max_factor,
                "highest component frequency over the peak frequency (-)", 20.0)
      .real("wave_force_coefficient", wave_force_coefficient,
            "scale of the Froude-Krylov wave loads (-)", 0.0, 2.0);
}

void SeaStateParameters::validate() const {
  if (!(current_speed_min <= current_speed_max))
    throw ssmc::ScenarioError(fmt::format(
        "sea.current_speed_min = {} and sea.current_speed_max = {}: min must not exceed max",
        current_speed_min, current_speed_max));
  if (!(wave_frequency_min_factor < wave_frequency_max_factor))
    throw ssmc::ScenarioError(fmt::format(
        "sea.wave_frequency_min_factor = {} and sea.wave_frequency_max_factor = {}: min must be "
        "below max",
        wave_frequency_min_factor, wave_frequency_max_factor));
  // A sea steeper than H/lambda = 1/7 breaks (Michell's limit); for the significant height against
  // the peak wavelength g Tp^2 / (2 pi) we keep well inside it.
  const double peak_wavelength = 9.81 * peak_period * peak_period / (2.0 * std::numbers::pi);
  if (waves_enabled && !(significant_wave_height <= peak_wavelength / 7.0))
    throw ssmc::ScenarioError(fmt::format(
        "sea.significant_wave_height = {} and sea.peak_period = {}: H_s must not exceed the "
        "breaking limit lambda_p / 7 = {:.3f} m",
        significant_wave_height, peak_period, peak_wavelength / 7.0));
  if (wind_enabled && !(wind_gust_step_s <= wind_gust_time_constant))
    throw ssmc::ScenarioError(fmt::format(
        "sea.wind_gust_step_s = {} and sea.wind_gust_time_constant = {}: the sampling step must "
        "not exceed the gust time constant",
        wind_gust_step_s, wind_gust_time_constant));
}

}  // namespace ssmc::vessel
