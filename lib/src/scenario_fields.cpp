#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario_sections.hpp"
#include "ssmc/option_reader.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/toml_limits.hpp"

// The scenario's field table: every field's key, range and doc (describe()), the defaults, the
// sections, and setting one field by its dotted key.
namespace ssmc {

// Ranges of the fields. Every number is finite. Besides the physical reason each doc gives, the
// bounds keep every product the models form inside the range of a double: along any link budget
// the dB quantities below (with shadowing of up to 30 dB x 12 deviations and W <= 10 over the
// distances of a scene) add to at most about ±1900 dB, inside the ±3080 dB a double holds, so no
// received power overflows to inf, or underflows to 0 W while the jammer is on.
namespace {
// The scene frame is the flat tangent plane at the reference point: within 100 km the Earth's
// curvature drops by less than 0.8 km.
constexpr double kSceneExtent_m = 1e5;
// Transmit, noise and limit powers: -200 dBm (1e-23 W, below thermal noise in 1 mHz) to 100 dBm
// (10 MW, above any transmitter).
constexpr double kPowerMin_dbm = -200.0, kPowerMax_dbm = 100.0;
// Antenna gains: -100 to 100 dBi (the largest dishes reach about 90 dBi).
constexpr double kGainMin_dbi = -100.0, kGainMax_dbi = 100.0;
// Path-loss constants of Eqs. 5-6: -100 to 300 dB.
constexpr double kPathLossMin_db = -100.0, kPathLossMax_db = 300.0;
// Path-loss exponents: measured channels lie in 1.5-6; above 10, d^W of Eqs. 5-6 over the
// distances of a scene leaves the range of a double and the distributions the policies use
// (their mean and spread) are undefined.
constexpr double kPathLossExponentMax = 10.0;
}  // namespace

void TimeParameters::describe(FieldList& f) {
  f.integer("slot_count", slot_count, "T, number of time slots per episode (Table II)", 1, 100000)
      .real("slot_s", slot_s,
            "slot length Δt in s (docs/model.md); 1 ms (the channels are drawn anew each slot, "
            "block fading needs slots longer than their coherence time) to 1 h",
            1e-3, 3600.0)
      .positive("vessel_substep_s", vessel_substep_s,
                "RK4 step of the vessel dynamics inside a slot, s (docs/vessel.md); at most "
                "slot_s, at most 1e7 sub-steps per episode, and inside RK4's stability region "
                "for the vessel's damping and restoring rates (h λ <= 2.6)");
}

void RegionParameters::describe(FieldList& f) {
  f.real("x_min_m", x_min_m, "C1 lower bound, north, m (|x| <= 100 km, the flat scene frame)",
         -kSceneExtent_m, kSceneExtent_m)
      .real("x_max_m", x_max_m, "C1 upper bound, m; at least 1 m above x_min_m", -kSceneExtent_m,
            kSceneExtent_m)
      .real("y_min_m", y_min_m, "C2 lower bound, east, m", -kSceneExtent_m, kSceneExtent_m)
      .real("y_max_m", y_max_m, "C2 upper bound, m; at least 1 m above y_min_m", -kSceneExtent_m,
            kSceneExtent_m)
      .real("z_min_m", z_min_m,
            "C3 minimum UAV altitude above the sea, m (Table II); at least 1 m, Eq. 6 is a "
            "far-field model",
            1.0, 1e4)
      .real("z_max_m", z_max_m,
            "C3 maximum UAV altitude, m (Table II); rotary-wing ceilings "
            "lie below 10 km",
            1.0, 1e4)
      .real("reference_latitude_deg", reference_latitude_deg,
            "latitude of the scene origin on the sea surface (docs/model.md)", -89.0, 89.0)
      .real("reference_longitude_deg", reference_longitude_deg, "longitude of the scene origin",
            -180.0, 360.0);
}

void EarthParameters::describe(FieldList& f) {
  f.real("radius_m", radius_m,
         "R_E, spherical Earth radius (Table II); 1000 to 100 000 km (the Moon to Jupiter)", 1e6,
         1e8)
      .real("gravitational_parameter_m3ps2", gravitational_parameter_m3ps2,
            "μ, m^3/s^2; 1e10 to 1e18 (the Moon's is 4.9e12, Jupiter's 1.3e17)", 1e10, 1e18)
      .real("rotation_rate_radps", rotation_rate_radps,
            "ω_E, rad/s; at most 1e-3 (a day of 1.7 h; Jupiter turns at 1.76e-4) and below the "
            "break-up rate sqrt(μ / R_E^3)",
            0.0, 1e-3)
      .flag("rotation", rotation, "rotate the Earth under the orbit (docs/model.md, default on)");
}

void OrbitGeometry::describe(FieldList& f) {
  f.real("min_elevation_deg", min_elevation_deg,
         "the satellite stays above this elevation for the whole episode (docs/model.md)", 0.0,
         89.0)
      .flag("auto_epoch", auto_epoch,
            "place the Earth's rotation angle at t = 0 so the orbit plane passes over the area")
      .real("greenwich_angle_deg", greenwich_angle_deg,
            "Earth rotation angle at t = 0 when auto_epoch = false", -360.0, 360.0);
}

void SatelliteParameters::describe(FieldList& f) {
  f.real("altitude_m", altitude_m,
         "H_S, circular orbit altitude (Table II); 100 km (below it an orbit decays within days) "
         "to 100 000 km",
         1e5, 1e8)
      .real("inclination_deg", inclination_deg, "β, inclination (Table II)", 0.0, 180.0)
      .real("raan_deg", raan_deg, "Ω, right ascension of the ascending node (Table II)", -360.0,
            360.0)
      .real("transmit_power_dbm", transmit_power_dbm, "P_S (Table II)", kPowerMin_dbm,
            kPowerMax_dbm)
      .real("antenna_gain_dbi", antenna_gain_dbi, "G_S (Table II)", kGainMin_dbi, kGainMax_dbi);
}

void UavStart::describe(FieldList& f) {
  f.flag("random_start", random_start, "draw the start uniformly in the region at each reset")
      .real("x_m", x_m, "start north when random_start = false, m", -kSceneExtent_m, kSceneExtent_m)
      .real("y_m", y_m, "start east, m", -kSceneExtent_m, kSceneExtent_m)
      .real("z_m", z_m, "start altitude, m", 1.0, 1e4);
}

void UavParameters::describe(FieldList& f) {
  f.real("mass_kg", mass_kg,
         "m_U (Table II); 1 g to 10 t (the heaviest rotary-wing UAVs weigh about 1.5 t)", 1e-3, 1e4)
      .real("gravity_mps2", gravity_mps2, "g, m/s^2; 0.1 to 100", 0.1, 100.0)
      .positive("max_horizontal_speed_mps", max_horizontal_speed_mps,
                "bound of the horizontal displacement per slot / Δt (docs/model.md); at most "
                "100 m/s, above the fastest helicopters",
                100.0)
      .positive("max_vertical_speed_mps", max_vertical_speed_mps,
                "vertical speed bound, m/s; at most 100", 100.0)
      .real("power_min_dbm", power_min_dbm,
            "P_min, bottom of the dBm power scale of C4; the jammer is off there when "
            "power_off_at_min (default P_max - 60 dB, docs/model.md)",
            kPowerMin_dbm, kPowerMax_dbm)
      .real("power_max_dbm", power_max_dbm, "P_max, C4 (Table II)", kPowerMin_dbm, kPowerMax_dbm)
      .flag("power_off_at_min", power_off_at_min,
            "P_min means 0 W: the UAV may stop jamming (the paper's P_U in {0, P_max}); false: an "
            "always-on jammer transmitting at least P_min")
      .positive("energy_budget_j", energy_budget_j,
                "E_0, C5: sum of P_U Δt (Table II); at most 1e10 J (2.8 MWh)", 1e10)
      .real("antenna_gain_dbi", antenna_gain_dbi, "G_U (Table II)", kGainMin_dbi, kGainMax_dbi);
}

void PropulsionParameters::describe(FieldList& f) {
  f.positive("blade_profile_power_w", blade_profile_power_w,
             "P_B (Zeng et al. 2019, Table I); at most 1 MW", 1e6)
      .positive("induced_power_w", induced_power_w, "P_I (Zeng et al. 2019); at most 1 MW", 1e6)
      .real("tip_speed_mps", tip_speed_mps,
            "v_tip, rotor blade tip speed; 1 to 400 m/s (tips stay below Mach 1.2)", 1.0, 400.0)
      .real("induced_velocity_mps", induced_velocity_mps,
            "v_i, mean rotor induced velocity in hover; 0.1 to 100 m/s: with V <= 100 m/s, "
            "V^2 / (2 v_i^2) stays below 5e5 and the induced-power root of Eq. 11 keeps its "
            "digits",
            0.1, 100.0)
      .real("fuselage_drag_ratio", fuselage_drag_ratio, "r_a (d_0 in Zeng et al.); at most 10", 0.0,
            10.0)
      .real("rotor_solidity", rotor_solidity, "s_r, blade area over disc area, at most 1", 0.0, 1.0)
      .real("rotor_disc_area_m2", rotor_disc_area_m2, "a_r, m^2; at most 1000", 0.0, 1e3)
      .positive("air_density_kgpm3", air_density_kgpm3, "ρ, kg/m^3; at most 100", 100.0);
}

void RadioParameters::describe(FieldList& f) {
  f.real("noise_dbm", noise_dbm, "σ², noise power at every receiver (Table II)", kPowerMin_dbm,
         kPowerMax_dbm)
      .real("interference_limit_dbm", interference_limit_dbm, "I_0 of C6 and C7 (Table II)",
            kPowerMin_dbm, kPowerMax_dbm)
      .real("vessel_satellite_gain_dbi", vessel_satellite_gain_dbi, "G_{S,S} (Table II)",
            kGainMin_dbi, kGainMax_dbi)
      .real("eve_jamming_gain_dbi", eve_jamming_gain_dbi,
            "G_{U,E}, Eve's gain toward the UAV (Table II)", kGainMin_dbi, kGainMax_dbi)
      .real("chance_violation_share", chance_violation_share,
            "α: a point is feasible when region, speed, C4 and C5 hold in every slot and at most "
            "this share of its slots violates C6 or C7 (the chance level of the greedy policy's "
            "bound; docs/model.md, \"One feasibility rule\")",
            0.0, 1.0);
}

void JammingParameters::describe(FieldList& f) {
  f.flag("alice_cancels", alice_cancels,
         "Alice knows the jamming sequence and removes it: her rate (Eq. 8) carries no UAV "
         "interference, C6 still limits it; false = Eq. 8 as printed (docs/model.md)");
}

void S2vChannelParameters::describe(FieldList& f) {
  f.real("path_loss_constant_db", path_loss_constant_db, "C_S of Eq. 5 (Table II)", kPathLossMin_db,
         kPathLossMax_db)
      .positive("path_loss_exponent", path_loss_exponent,
                "W_S of Eq. 5 (Table II); at most 10 (measured channels: 1.5-6)",
                kPathLossExponentMax)
      .real("shadowing_std_db", shadowing_std_db, "σ_XS of δ_SV (docs/model.md)", 0.0, 30.0)
      .real("rician_factor", rician_factor, "F_S, linear (Table II); at most 1e6 (60 dB)", 0.0,
            1e6);
}

void U2vChannelParameters::describe(FieldList& f) {
  f.real("path_loss_constant_db", path_loss_constant_db, "C_U of Eq. 6 (Table II)", kPathLossMin_db,
         kPathLossMax_db)
      .positive("path_loss_exponent", path_loss_exponent,
                "W_U of Eq. 6 (Table II); at most 10 (measured channels: 1.5-6)",
                kPathLossExponentMax)
      .real("reference_distance_m", reference_distance_m,
            "d_c of Eq. 6 (Table II); 1 mm to 1000 km, so d_c^W_U stays inside a double", 1e-3, 1e6)
      .real("shadowing_std_db", shadowing_std_db, "σ_XU of δ_UV (docs/model.md)", 0.0, 30.0)
      .real("rician_factor", rician_factor, "Rician K of ς, linear (docs/model.md); at most 1e6",
            0.0, 1e6);
}

void RewardParameters::describe(FieldList& f) {
  f.real("secrecy_scale", secrecy_scale, "μ1 of Eq. 18; at most 1e6", 0.0, 1e6)
      .real("energy_scale", energy_scale, "μ2 of Eq. 18; at most 1e6", 0.0, 1e6)
      .real("c6_penalty", c6_penalty, "W_1 when C6 is violated (<= 1)", 0.0, 1.0)
      .real("c7_penalty", c7_penalty, "W_2 when C7 is violated (<= 1)", 0.0, 1.0)
      .real("out_of_region_secrecy_factor", out_of_region_secrecy_factor, "ϱ1 when k[t] = 0 (<= 1)",
            0.0, 1.0)
      .real("out_of_region_energy_factor", out_of_region_energy_factor,
            "ϱ2 when k[t] = 0 (>= 1, at most 1e6)", 1.0, 1e6)
      .real("out_of_region_ramp", out_of_region_ramp,
            "overshoot / largest move per slot at which ϱ1, ϱ2 apply in full, in proportion "
            "below; 0 = any clipped move (docs/model.md literal); docs/environment.md",
            0.0, 1.0)
      .flag("paper_literal", paper_literal,
            "Eq. 18 exactly as printed (a violation can raise the energy reward); docs/model.md")
      .real("discount", discount,
            "γ the deep-RL agents learn with (Table II: 0.9; 0.95 by default, docs/drl.md)", 0.0,
            1.0);
}

void StateParameters::describe(FieldList& f) {
  f.flag("uav_velocity", uav_velocity,
         "the UAV's velocity over the last slot in the state (Eq. 11's kinetic term depends on "
         "it); false = Eq. 16 exactly");
}

void VesselSpec::describe(FieldList& f) {
  f.real("start_x_m", start_x_m, "start north, m", -kSceneExtent_m, kSceneExtent_m)
      .real("start_y_m", start_y_m, "start east, m", -kSceneExtent_m, kSceneExtent_m)
      .reals("route_x_m", route_x_m, "waypoints after the start, north, m", -kSceneExtent_m,
             kSceneExtent_m)
      .reals("route_y_m", route_y_m, "waypoints after the start, east, m", -kSceneExtent_m,
             kSceneExtent_m)
      .real("start_jitter_m", start_jitter_m,
            "std of the start point per episode, m; at most 10 km", 0.0, 1e4)
      .real("heading_jitter_deg", heading_jitter_deg,
            "std of a rotation of the route about the start per episode, deg", 0.0, 180.0);
}

Scenario default_scenario() {
  Scenario s;
  VesselSpec alice;
  alice.start_x_m = 20.0;
  alice.start_y_m = 60.0;
  alice.route_x_m = {70.0};
  alice.route_y_m = {60.0};
  VesselSpec eve;
  eve.start_x_m = 55.0;
  eve.start_y_m = 25.0;
  eve.route_x_m = {55.0};
  eve.route_y_m = {75.0};
  s.alices = {alice};
  s.eves = {eve};
  return s;
}

namespace scenario_detail {

std::vector<SectionRef> single_sections(Scenario& s) {
  return {{"time", fields_of(s.time)},
          {"region", fields_of(s.region)},
          {"earth", fields_of(s.earth)},
          {"orbit", fields_of(s.orbit)},
          {"uav_model", fields_of(s.uav)},
          {"propulsion", fields_of(s.propulsion)},
          {"radio", fields_of(s.radio)},
          {"jamming", fields_of(s.jamming)},
          {"channel_s2v", fields_of(s.s2v)},
          {"channel_u2v", fields_of(s.u2v)},
          {"reward", fields_of(s.reward)},
          {"state", fields_of(s.state)},
          {"vessel_model", fields_of(s.vessel_model)},
          {"route_controller", fields_of(s.route_controller)},
          {"sea", fields_of(s.sea)}};
}

const char* const kSectionDocs[][2] = {
    {"time", "Time slots (Table II)"},
    {"region", "Flight region C1-C3 in the scene frame: x north, y east, z up (m)"},
    {"earth", "Spherical Earth (docs/model.md)"},
    {"orbit", "Orbit geometry shared by all satellites"},
    {"uav_model", "UAV limits, C4, C5 and antenna"},
    {"propulsion", "Rotary-wing propulsion power, Eq. 11 (Zeng, Xu, Zhang 2019, Table I)"},
    {"radio", "Receivers, noise and interference limit"},
    {"jamming", "Whose rate the UAV's jamming enters (docs/model.md)"},
    {"channel_s2v", "Satellite-to-vessel channel, Eqs. 4-5"},
    {"channel_u2v", "UAV-to-vessel channel, Eqs. 6-7"},
    {"reward", "MDP reward, Eq. 18 (docs/model.md)"},
    {"state", "MDP state beyond Eq. 16 (docs/environment.md)"},
    {"vessel_model", "Vessel 6-DOF model, Eqs. 2-3 (docs/vessel.md)"},
    {"route_controller", "Vessel route following (docs/vessel.md)"},
    {"sea", "Wind, current and waves per episode (docs/vessel.md)"},
    {"satellite", "One [[satellite]] per LEO satellite, Eq. 1 (Table II)"},
    {"uav", "One [[uav]] per UAV"},
    {"alice", "One [[alice]] per legitimate vessel (docs/vessel.md)"},
    {"eve", "One [[eve]] per eavesdropping vessel (docs/vessel.md)"},
};

std::string section_doc(const std::string& name) {
  for (const auto& d : kSectionDocs)
    if (name == d[0]) return d[1];
  return {};
}

}  // namespace scenario_detail

void set_scenario_field(Scenario& scenario, const std::string& key, const nlohmann::json& value,
                        const std::string& source) {
  Scenario s = scenario;  // `scenario` changes only once the whole of it is valid
  auto refuse = [&](const std::string& rule) {
    throw ScenarioError(fmt::format("{}: {}: {}", source, key_in_message(key), rule));
  };
  std::vector<std::string> path;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    path.push_back(key.substr(start, dot == std::string::npos ? dot : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  auto sections = scenario_detail::single_sections(s);
  if (path.size() == 1) {
    if (key != "name")
      refuse(
          "not a field of the scenario; a key is name or section.field (e.g. "
          "uav_model.power_max_dbm)");
    if (!value.is_string()) refuse("expected a string");
    s.name = value.get<std::string>();
  } else {
    const auto section = std::find_if(sections.begin(), sections.end(),
                                      [&](const auto& r) { return r.name == path.front(); });
    if (section == sections.end()) {
      std::vector<std::string> names;
      for (const auto& r : sections) names.push_back(r.name);
      refuse(fmt::format("unknown section; the sections with fields one can set are {}",
                         fmt::join(names, ", ")));
    }
    const FieldList* fields = &section->fields;
    std::string where = section->name;
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      const FieldSection* sub = fields->section(path[k]);
      if (!sub)
        refuse(fmt::format("unknown key; known keys of [{}] are {}", where,
                           fmt::join(fields->keys(), ", ")));
      fields = sub->fields.get();
      where += "." + path[k];
    }
    if (!fields->field(path.back()))
      refuse(fmt::format("unknown key; known keys of [{}] are {}", where,
                         fmt::join(fields->keys(), ", ")));
    // { path[1]: ... { path.back(): value } }, read as every JSON input is (option_reader.hpp).
    nlohmann::json nested = value;
    for (std::size_t k = path.size(); k-- > 1;)
      nested = nlohmann::json{{path[k], std::move(nested)}};
    read_fields(nested, section->fields, section->name, source);
  }
  try {
    validate(s);
  } catch (const ScenarioError& e) {
    throw ScenarioError(fmt::format("{}: {}", source, e.what()));
  }
  scenario = std::move(s);
}

}  // namespace ssmc
