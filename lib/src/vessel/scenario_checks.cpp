#include "ssmc/vessel/scenario_checks.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "ssmc/vessel/sea_state.hpp"
#include "ssmc/vessel/vessel_model.hpp"

namespace ssmc::vessel {

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw ScenarioError(message);
}

// Work of one episode. A vessel track takes slot_count x ceil(slot_s / vessel_substep_s) RK4
// sub-steps and the wind gust is sampled every wind_gust_step_s over the episode; 1e7 of either is
// about ten seconds (or 80 MB of gust samples) per vessel, far beyond any sensible resolution of a
// 2-m hull or of a gust with a time constant of seconds.
constexpr double kMaxEpisodeSubsteps = 1e7;
constexpr double kMaxGustSamples = 1e7;

double substeps_per_slot(const TimeParameters& t) {
  return std::ceil(t.slot_s / t.vessel_substep_s - 1e-9);  // as simulate_track (track.cpp)
}

void check_episode_work(const Scenario& s) {
  const double slots = static_cast<double>(s.time.slot_count);
  const double substeps = slots * substeps_per_slot(s.time);
  require(substeps <= kMaxEpisodeSubsteps,
          fmt::format("time.vessel_substep_s = {}: with time.slot_s = {} and time.slot_count = {} "
                      "an episode takes {:.4g} RK4 sub-steps per vessel, more than the limit 1e7; "
                      "use vessel_substep_s >= {:.4g}",
                      s.time.vessel_substep_s, s.time.slot_s, s.time.slot_count, substeps,
                      slots * s.time.slot_s / kMaxEpisodeSubsteps));
  if (!s.sea.wind_enabled) return;
  const double episode_s = slots * s.time.slot_s;
  const double samples = std::ceil(episode_s / s.sea.wind_gust_step_s) + 2.0;  // as SeaState
  require(
      samples <= kMaxGustSamples,
      fmt::format("sea.wind_gust_step_s = {}: an episode of {} s (time.slot_count x "
                  "time.slot_s) takes {:.4g} gust samples per vessel, more than the limit 1e7; "
                  "use wind_gust_step_s >= {:.4g}",
                  s.sea.wind_gust_step_s, episode_s, samples, episode_s / (kMaxGustSamples - 2.0)));
}

// Steady speed where linear + quadratic damping balance a load F: d1 v + d2 v^2 = F.
double balance_speed(double d1, double d2, double load) {
  return d2 > 0.0 ? 2.0 * load / (d1 + std::sqrt(d1 * d1 + 4.0 * d2 * load)) : load / d1;
}

// The wave components SeaState draws (sea_state.cpp): bin i of the JONSWAP spectrum, [low, high]
// in rad/s, and its amplitude sqrt(2 S Δω) by Simpson's rule on 8 panels. Empty without waves.
struct WaveBin {
  double low, high, amplitude;
};

std::vector<WaveBin> wave_bins(const Scenario& s) {
  const vessel::SeaStateParameters& sea = s.sea;
  std::vector<WaveBin> bins;
  if (!sea.waves_enabled || !(sea.significant_wave_height > 0.0)) return bins;
  const double wp = 2.0 * std::numbers::pi / sea.peak_period;
  const auto count = static_cast<std::size_t>(sea.wave_component_count);
  const double low = sea.wave_frequency_min_factor * wp;
  const double width =
      (sea.wave_frequency_max_factor - sea.wave_frequency_min_factor) * wp / double(count);
  constexpr int panels = 8;
  for (std::size_t i = 0; i < count; ++i) {
    const double a = low + double(i) * width;
    double area = 0.0;
    for (int j = 0; j <= panels; ++j) {
      const double weight = (j == 0 || j == panels) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
      area += weight * vessel::jonswap_spectrum(a + j * width / panels, sea.significant_wave_height,
                                                sea.peak_period, sea.peak_enhancement);
    }
    bins.push_back({a, a + width, std::sqrt(2.0 * area * width / panels / 3.0)});
  }
  return bins;
}

// One rotational degree of freedom of the hull, linearised: M x'' + D x' + K x = moment.
struct Dof {
  const char* name;
  double mass;            // inertia + added inertia
  double linear_damping;  // D
  double stiffness;       // K = m g GM
};

// Largest heel (and heel rate) the waves can force, linear and with every wave component in
// phase: the wave moment of component i is k K slope_i (sea_state.cpp, Froude-Krylov), slope_i =
// a_i k_i exp(-k_i draft), and the linear response is |H(ω)| = 1 / sqrt((1 - r^2)^2 + (2 ζ r)^2),
// r = ω / ω_n, ζ = D / (2 sqrt(M K)) from the linear damping alone. The sum over components, each
// at the worst frequency of its bin, bounds the steady heel for any phases.
struct Heel {
  double angle_rad = 0.0, rate_radps = 0.0;
};

Heel wave_heel(const Scenario& s, const Dof& d) {
  const double wn = std::sqrt(d.stiffness / d.mass);
  const double zeta = d.linear_damping / (2.0 * std::sqrt(d.mass * d.stiffness));
  const double g = s.vessel_model.gravity, draft = s.vessel_model.draft;
  auto response = [&](double w) {
    const double r = w / wn;
    return 1.0 / std::sqrt((1.0 - r * r) * (1.0 - r * r) + (2.0 * zeta * r) * (2.0 * zeta * r));
  };
  const double resonance = 2.0 * zeta * zeta < 1.0 ? wn * std::sqrt(1.0 - 2.0 * zeta * zeta) : 0.0;
  Heel heel;
  for (const WaveBin& b : wave_bins(s)) {
    double worst = 0.0;
    auto at = [&](double w) {
      const double k = w * w / g;
      worst = std::max(worst, b.amplitude * k * std::exp(-k * draft) * response(w));
    };
    for (int j = 0; j <= 16; ++j) at(b.low + j * (b.high - b.low) / 16.0);
    if (resonance > b.low && resonance < b.high) at(resonance);
    heel.angle_rad += worst;
    heel.rate_radps += worst * b.high;
  }
  heel.angle_rad *= s.sea.wave_force_coefficient;
  heel.rate_radps *= s.sea.wave_force_coefficient;
  return heel;
}

// What an episode's vessel can reach (docs/vessel.md), speeds relative to the water:
//   held: the surge speed where damping balances the largest thrust plus the wind's push, plus
//     the largest current;
//   fastest: the held speed or the cruise speed the vessel starts with (realisation.cpp; it
//     decays to the held speed), plus the largest current;
//   waves: the orbital speed of the waves, all components in phase (sum of a_i ω_i, scaled by
//     the wave_force_coefficient): the heave speed the waves drive; the wave loads drive the sway
//     at most at m / (m + A_22) of it;
//   drift: the sway speed where damping balances the wind's side force, plus the largest current,
//     and at least a tenth of the fastest surge speed, the drift angle of about 6 degrees of a
//     turning hull (Fossen 2021, §12.1);
//   yaw rate: where damping balances the largest yaw moment plus the wind's, plus the added-mass
//     (Munk) moment (A_22 - A_11) u v at the fastest surge speed and the drift (Fossen 2021, §6.3),
//     which turns a fast hull whatever its autopilot does;
//   roll and pitch: the wave heel (wave_heel) plus the static heel of the Munk moments
//     (A_33 - A_22) v w and (A_11 - A_33) u w over the restoring, at the heave speed of the waves;
//     their rates are the heel times the highest wave frequency, at least the yaw rate.
// The wind is its mean plus 3 gust deviations, relative to the vessel; its loads are those of
// sea_state.cpp (|τ_N| <= c_N V^2 since |2 u v| <= V^2).
struct Envelope {
  double held, fastest, waves, drift, sway, yaw_rate;
  Heel roll, pitch;
  double wind_speed;             // relative to the hull
  double wind_surge, wind_sway;  // c V^2 coefficients of the wind loads, N s^2 / m^2
};

constexpr double kTurnDriftShare = 0.1;

Envelope vessel_envelope(const Scenario& s) {
  const vessel::VesselParameters& v = s.vessel_model;
  const vessel::RouteControllerParameters& c = s.route_controller;
  const vessel::SeaStateParameters& sea = s.sea;
  Envelope e;
  const double wind = sea.wind_enabled ? sea.wind_mean_speed + 3.0 * sea.wind_gust_std : 0.0;
  const double q = 0.5 * sea.air_density;
  e.wind_surge = q * v.wind_coefficient_surge * v.frontal_windage_area;
  e.wind_sway = q * v.wind_coefficient_sway * v.lateral_windage_area;
  const double wind_n = q * v.wind_coefficient_yaw * v.lateral_windage_area * v.length;
  const double current = sea.current_enabled ? sea.current_speed_max : 0.0;
  const double surge =
      balance_speed(v.damping_surge, v.damping_surge_quadratic,
                    std::max(c.max_surge_thrust, -c.min_surge_thrust) + e.wind_surge * wind * wind);
  e.held = surge + current;
  e.fastest = std::max(surge, c.cruise_speed) + current;
  const double relative_wind = (wind + e.fastest) * (wind + e.fastest);
  e.waves = 0.0;
  for (const WaveBin& b : wave_bins(s)) e.waves += b.amplitude * b.high;
  e.waves *= sea.wave_force_coefficient;
  e.drift = std::max(
      balance_speed(v.damping_sway, v.damping_sway_quadratic, e.wind_sway * relative_wind) +
          current,
      kTurnDriftShare * e.fastest);
  e.sway = e.drift + e.waves * v.mass / (v.mass + v.added_mass_sway);
  const double munk = std::abs(v.added_mass_sway - v.added_mass_surge) * e.fastest * e.drift;
  e.yaw_rate = balance_speed(v.damping_yaw, v.damping_yaw_quadratic,
                             c.max_yaw_moment + wind_n * relative_wind + munk);
  e.wind_speed = wind + e.fastest + e.sway;

  const double mg = v.mass * v.gravity;
  const Dof roll{"roll", v.inertia_roll + v.added_inertia_roll, v.damping_roll,
                 mg * v.metacentric_height_roll};
  const Dof pitch{"pitch", v.inertia_pitch + v.added_inertia_pitch, v.damping_pitch,
                  mg * v.metacentric_height_pitch};
  double highest = 0.0;
  for (const WaveBin& b : wave_bins(s)) highest = std::max(highest, b.high);
  e.roll = wave_heel(s, roll);
  e.pitch = wave_heel(s, pitch);
  const double munk_roll =
      std::abs(v.added_mass_heave - v.added_mass_sway) * e.sway * e.waves / roll.stiffness;
  const double munk_pitch =
      std::abs(v.added_mass_surge - v.added_mass_heave) * e.fastest * e.waves / pitch.stiffness;
  e.roll.angle_rad += munk_roll;
  e.roll.rate_radps = std::max(e.roll.rate_radps + munk_roll * highest, e.yaw_rate);
  e.pitch.angle_rad += munk_pitch;
  e.pitch.rate_radps = std::max(e.pitch.rate_radps + munk_pitch * highest, e.yaw_rate);
  return e;
}

// RK4 is stable for h λ inside its stability region: on the real axis up to 2.785, on the
// imaginary axis up to 2.828, and the whole left half-disc of radius 2.6 (Hairer & Wanner,
// Solving ODEs II, §IV.2). The sub-step must keep h |λ| <= 2.6 for every eigenvalue λ of the
// hull's equations of motion (vessel_model.cpp: damping, restoring, Coriolis and centripetal
// couplings), linearised at rest, at the fastest surge speed, and at the speeds and rates of the
// vessel's envelope in every degree of freedom. For one degree of freedom with linear damping d
// over the mass m this is the familiar h d / m <= 2.6 (the real-axis limit is 2.785); the
// quadratic damping adds 2 d2 |v| at the speed v.
constexpr double kRk4HalfDiscRadius = 2.6;

const char* const kStateNames[12] = {"north",       "east",      "down",        "roll angle",
                                     "pitch angle", "yaw angle", "surge speed", "sway speed",
                                     "heave speed", "roll rate", "pitch rate",  "yaw rate"};
const char* const kStateKeys[6] = {
    "damping_surge(_quadratic), mass, added_mass_surge",
    "damping_sway(_quadratic), mass, added_mass_sway",
    "damping_heave(_quadratic), heave_stiffness, mass, added_mass_heave",
    "damping_roll(_quadratic), metacentric_height_roll, inertia_roll, added_inertia_roll",
    "damping_pitch(_quadratic), metacentric_height_pitch, inertia_pitch, added_inertia_pitch",
    "damping_yaw(_quadratic), inertia_yaw, added_inertia_yaw"};

// Jacobian of the hull's state derivative (vessel_model.cpp) at body velocities `nu`, at the
// origin with level attitude, without loads, by central differences.
Eigen::Matrix<double, 12, 12> hull_jacobian(const vessel::VesselModel& model,
                                            const std::array<double, 6>& nu) {
  vessel::FlatState x{}, f_plus{}, f_minus{};
  for (std::size_t i = 0; i < 6; ++i) x[6 + i] = nu[i];
  const vessel::Vector6 tau{};
  const std::array<double, 2> current{0.0, 0.0};  // the current is in the relative speed
  Eigen::Matrix<double, 12, 12> jacobian;
  for (int j = 0; j < 12; ++j) {
    const double step = 1e-6 * std::max(1.0, std::abs(x[j]));
    vessel::FlatState xp = x, xm = x;
    xp[j] += step;
    xm[j] -= step;
    model.derivative(xp, tau, current, f_plus);
    model.derivative(xm, tau, current, f_minus);
    for (int i = 0; i < 12; ++i) jacobian(i, j) = (f_plus[i] - f_minus[i]) / (2.0 * step);
  }
  return jacobian;
}

// The modes (eigenvalues, and the state each mostly moves: its largest eigenvector component) of
// the hull linearised at rest, at the surge speed `surge`, and at that surge speed with the other
// speeds and rates given. Throws when the linearisation is not finite.
struct HullModes {
  std::string where;
  std::array<std::complex<double>, 12> rate;
  std::array<int, 12> part;
};

std::array<HullModes, 3> hull_modes(const vessel::VesselModel& model, double surge, double sway,
                                    double heave, double roll, double pitch, double yaw) {
  const double u = surge;
  const std::array<std::array<double, 6>, 3> states{
      {{0, 0, 0, 0, 0, 0}, {u, 0, 0, 0, 0, 0}, {u, sway, heave, roll, pitch, yaw}}};
  std::array<HullModes, 3> out;
  out[0].where = "at rest";
  out[1].where = fmt::format("at the surge speed {:.3g} m/s", u);
  out[2].where = fmt::format(
      "at the speeds (surge, sway, heave) = ({:.3g}, {:.3g}, {:.3g}) m/s and rates (roll, pitch, "
      "yaw) = ({:.3g}, {:.3g}, {:.3g}) rad/s",
      u, sway, heave, roll, pitch, yaw);
  for (std::size_t n = 0; n < states.size(); ++n) {
    const Eigen::Matrix<double, 12, 12> jacobian = hull_jacobian(model, states[n]);
    Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> solver;
    if (jacobian.allFinite()) solver.compute(jacobian);
    if (!jacobian.allFinite() || solver.info() != Eigen::Success)
      throw ScenarioError(fmt::format(
          "vessel_model: the hull's equations of motion linearised {} are not finite (a mass, "
          "damping or restoring coefficient of vessel_model is too large or too small for a "
          "double)",
          out[n].where));
    for (int k = 0; k < 12; ++k) {
      out[n].rate[k] = solver.eigenvalues()[k];
      solver.eigenvectors().col(k).cwiseAbs().maxCoeff(&out[n].part[k]);
    }
  }
  return out;
}

void check_vessel_substep(const Scenario& s) {
  const double h = s.time.slot_s / substeps_per_slot(s.time);
  const vessel::VesselModel model(s.vessel_model);
  const Envelope e = vessel_envelope(s);
  // The wind load is evaluated once per sub-step and held (track.cpp): for its dependence on the
  // relative speed, 2 c V at most, that is an explicit Euler step, stable for h 2 c V / M <= 2.
  const double mass_surge = s.vessel_model.mass + s.vessel_model.added_mass_surge;
  const double mass_sway = s.vessel_model.mass + s.vessel_model.added_mass_sway;
  for (const auto& [key, rate] :
       {std::pair{"frontal_windage_area", 2.0 * e.wind_surge * e.wind_speed / mass_surge},
        std::pair{"lateral_windage_area", 2.0 * e.wind_sway * e.wind_speed / mass_sway}})
    if (!(h * rate <= 2.0))
      throw ScenarioError(fmt::format(
          "vessel_model.{}: the wind load on the hull changes with its speed at {:.4g} 1/s (at a "
          "relative wind of {:.3g} m/s); held over the vessel sub-step h = {:.4g} s "
          "(time.vessel_substep_s = {}) that is unstable (h x rate = {:.4g} > 2): use "
          "time.vessel_substep_s <= {:.4g} or a smaller windage area",
          key, rate, e.wind_speed, h, s.time.vessel_substep_s, h * rate, 2.0 / rate));
  for (const HullModes& modes : hull_modes(model, e.fastest, e.sway, e.waves, e.roll.rate_radps,
                                           e.pitch.rate_radps, e.yaw_rate)) {
    double fastest = 0.0;
    int part = 0;
    for (int k = 0; k < 12; ++k) {
      if (std::abs(modes.rate[k]) > fastest) {
        fastest = std::abs(modes.rate[k]);
        part = modes.part[k];
      }
    }
    if (!(h * fastest <= kRk4HalfDiscRadius))
      throw ScenarioError(fmt::format(
          "vessel_model: the hull linearised {} has a mode of rate {:.4g} 1/s, mostly in the {} "
          "(vessel_model.{}, and the added masses that couple it to the other motions); with "
          "the vessel sub-step h = {:.4g} s (time.vessel_substep_s = {}), h x rate = {:.4g} is "
          "outside RK4's stability region (<= 2.6): use time.vessel_substep_s <= {:.4g}, or "
          "change those parameters",
          modes.where, fastest, kStateNames[part], kStateKeys[part % 6], h, s.time.vessel_substep_s,
          h * fastest, kRk4HalfDiscRadius / fastest));
  }
  // A growing mode in heave, roll or pitch at the speeds the vessel holds is a hull that capsizes
  // whatever the sub-step: the added-mass (Munk) moments of the motion overcome its restoring and
  // damping (Fossen 2021, §6.3). Growing modes in the horizontal plane are course instability,
  // which the heading autopilot holds; the faster start at the cruise speed decays.
  for (const HullModes& modes : hull_modes(model, e.held, e.sway, e.waves, e.roll.rate_radps,
                                           e.pitch.rate_radps, e.yaw_rate)) {
    for (int k = 0; k < 12; ++k) {
      const int dof = modes.part[k] % 6;
      const double growth = modes.rate[k].real();
      if (dof >= 2 && dof <= 4 && growth > 1e-9 * (1.0 + std::abs(modes.rate[k])))
        throw ScenarioError(fmt::format(
            "vessel_model: the hull linearised {} has a growing mode (rate {:.4g} 1/s), mostly "
            "in the {}: the added-mass moments of the motion overcome the restoring and damping "
            "(vessel_model.{}) and the vessel would capsize; use more restoring or damping, or "
            "added masses closer to each other",
            modes.where, growth, kStateNames[modes.part[k]], kStateKeys[dof]));
    }
  }
}

// Half the capsize angle (simulate_track refuses 60 degrees) is left to the start-up transient,
// the softening sin(φ) restoring and the couplings the linear heel bound leaves out.
constexpr double kMaxWaveHeel_rad = std::numbers::pi / 6.0;

void check_wave_heel(const Scenario& s) {
  const vessel::SeaStateParameters& sea = s.sea;
  if (!sea.waves_enabled || !(sea.significant_wave_height > 0.0) ||
      !(sea.wave_force_coefficient > 0.0))
    return;
  const Envelope e = vessel_envelope(s);
  for (const auto& [name, heel] : {std::pair{"roll", e.roll}, std::pair{"pitch", e.pitch}}) {
    if (!(heel.angle_rad <= kMaxWaveHeel_rad))
      throw ScenarioError(fmt::format(
          "sea.significant_wave_height = {} (peak_period = {}, wave_force_coefficient = {}): the "
          "waves can force a {} of {:.1f} degrees (linear, every wave component in phase, with "
          "the linear damping vessel_model.damping_{} and the added-mass moments of the heave), "
          "more than 30 degrees, half the capsize angle of 60: use lower or longer waves, or more "
          "{} damping or restoring",
          sea.significant_wave_height, sea.peak_period, sea.wave_force_coefficient, name,
          heel.angle_rad * 180.0 / std::numbers::pi, name, name));
  }
}

}  // namespace

void check_vessel_simulation(const Scenario& scenario) {
  check_episode_work(scenario);
  check_vessel_substep(scenario);
  check_wave_heel(scenario);
}

}  // namespace ssmc::vessel
