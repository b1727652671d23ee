#include "ssmc/scenario.hpp"

#include "ssmc/option_reader.hpp"

#include "ssmc/hash.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "ssmc/detail/toml_fields.hpp"
#include "ssmc/orbit.hpp"
#include "ssmc/toml_limits.hpp"
#include "ssmc/vessel/sea_state.hpp"
#include "ssmc/vessel/vessel_model.hpp"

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

namespace {

// ----------------------------------------------------------------------------------------------
// Sections: name, whether an array of tables, and access to the describe() of each entry.
template <class T>
FieldList fields_of(T& t) {
  FieldList f;
  t.describe(f);
  return f;
}

struct SectionRef {
  std::string name;
  FieldList fields;
};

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

template <class T>
void apply_array(const toml::node& node, std::vector<T>& entries, const std::vector<T>& defaults,
                 const std::string& name, const detail::TomlDocument& doc) {
  const toml::array* array = node.as_array();
  if (array && array->empty())
    throw ScenarioError(fmt::format("{}: {} = []{}: at least one [[{}]] is required", doc.name,
                                    name, detail::toml_line_of(node), name));
  if (!array || !array->is_array_of_tables())
    throw ScenarioError(fmt::format("{}: {}{}: expected an array of tables ([[{}]])", doc.name,
                                    name, detail::toml_line_of(node), name));
  entries.clear();
  for (std::size_t k = 0; k < array->size(); ++k) {
    T entry = k < defaults.size() ? defaults[k] : T{};
    FieldList f;
    entry.describe(f);
    detail::apply_toml_fields(*array->get(k)->as_table(), f, fmt::format("{}[{}]", name, k), doc);
    entries.push_back(entry);
  }
}

// The shortest text that reads back as the same double. It is TOML integer syntax where the
// value is integral ("2"), except where a TOML integer would read back differently: -0 (the
// integer 0 is +0) and integers beyond 2^53 (refused by read_real), written as floats.
std::string format_real(double v) {
  std::string text = fmt::format("{}", v);
  const bool integer_syntax = text.find_first_not_of("-0123456789") == std::string::npos;
  const bool negative_zero = v == 0.0 && std::signbit(v);
  if (integer_syntax &&
      (negative_zero || std::abs(v) > static_cast<double>(detail::kExactIntegerLimit)))
    text += ".0";
  return text;
}

// A TOML basic string: quotes, backslashes and control characters escaped, so that any name
// reads back as written (TOML 1.0, "String").
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7F)
          out += fmt::format("\\u{:04X}", u);
        else
          out += c;
    }
  }
  return out + "\"";
}

void format_value(std::string& out, const FieldSpec& f) {
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, double>) {
          out += format_real(*target);
        } else if constexpr (std::is_same_v<T, bool>) {
          out += *target ? "true" : "false";
        } else if constexpr (std::is_integral_v<T>) {
          out += fmt::format("{}", *target);
        } else if constexpr (std::is_same_v<T, std::string>) {
          out += toml_string(*target);
        } else {
          std::vector<std::string> values;
          for (double v : *target) values.push_back(format_real(v));
          out += fmt::format("[{}]", fmt::join(values, ", "));
        }
      },
      f.target);
}

void emit_fields(std::string& out, const FieldList& fields, bool with_comments) {
  for (const auto& f : fields.fields()) {
    out += f.key + " = ";
    format_value(out, f);
    if (with_comments && !f.doc.empty()) out += "  # " + f.doc;
    out += "\n";
  }
}

void emit_section(std::string& out, const std::string& header, const std::string& name,
                  const FieldList& fields, bool with_comments) {
  out += "\n";
  if (with_comments && !section_doc(name).empty()) out += "# " + section_doc(name) + "\n";
  out += header + "\n";
  emit_fields(out, fields, with_comments);
}

template <class T>
void emit_array(std::string& out, const std::string& name, std::vector<T>& entries,
                bool with_comments) {
  bool first = true;
  for (auto& e : entries) {
    FieldList f;
    e.describe(f);
    emit_section(out, "[[" + name + "]]", first ? name : std::string{}, f, with_comments);
    first = false;
  }
}

void require(bool ok, const std::string& message) {
  if (!ok) throw ScenarioError(message);
}

constexpr double kMinRegionWidth_m = 1.0;

// ----------------------------------------------------------------------------------------------
// Cross-field rules of the vessel simulation (docs/vessel.md). Each one refuses, at check time, a
// scenario whose episode would not finish: too much work, an unstable integration, a capsize.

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

// Each reset draws the satellite's initial argument uniformly over the intervals LeoOrbit finds
// from the elevation at the start, the middle and the end of the episode, and keeps the first of
// 64 draws that stays above the minimum elevation at 17 points of the episode (orbit.cpp). Where
// the elevation is not unimodal over an episode (a long episode, a fast-turning Earth) most of
// those intervals fail the 17-point test and a reset can fail. At least half of 128 arguments
// spread evenly over the intervals must pass it, so that 64 draws all fail with probability
// below 2^-64.
void check_pass_draw(const Scenario& s, const LeoOrbit& orbit, std::size_t k) {
  const auto& intervals = orbit.visible_intervals();
  double total = 0.0;
  for (const auto& [lo, hi] : intervals) total += hi - lo;
  if (intervals.empty() || !(total > 0.0)) return;  // no pass at all: refused below
  const double episode_s = static_cast<double>(s.time.slot_count) * s.time.slot_s;
  const double min_elevation = s.orbit.min_elevation_deg * std::numbers::pi / 180.0;
  constexpr int samples = 128, checks = 16;
  int passed = 0;
  for (int n = 0; n < samples; ++n) {
    double u = (n + 0.5) / samples * total, w0 = intervals.back().second;
    for (const auto& [lo, hi] : intervals) {
      if (u <= hi - lo) {
        w0 = lo + u;
        break;
      }
      u -= hi - lo;
    }
    bool visible = true;
    for (int c = 0; c <= checks && visible; ++c)
      visible = orbit.elevation_rad(w0, episode_s * c / checks) >= min_elevation;
    passed += visible ? 1 : 0;
  }
  require(2 * passed >= samples,
          fmt::format("satellite[{}] (altitude_m = {}): only {} of {} initial positions that see "
                      "the satellite above orbit.min_elevation_deg = {} at the start, middle and "
                      "end of the episode ({} s) keep it there throughout; at least half must, or "
                      "a reset may find no visible pass: shorten the episode (time.slot_count x "
                      "time.slot_s) or lower min_elevation_deg",
                      k, s.satellites[k].altitude_m, passed, samples, s.orbit.min_elevation_deg,
                      episode_s));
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

void validate(const Scenario& scenario_in) {
  Scenario s = scenario_in;  // describe() needs mutable access
  for (auto& section : single_sections(s)) check_field_ranges(section.fields, section.name);
  auto check_all = [](auto& list, const char* name) {
    for (std::size_t k = 0; k < list.size(); ++k)
      check_ranges(list[k], fmt::format("{}[{}]", name, k));
  };
  check_all(s.satellites, "satellite");
  check_all(s.uavs, "uav");
  check_all(s.alices, "alice");
  check_all(s.eves, "eve");

  const auto& r = s.region;
  require(r.x_max_m - r.x_min_m >= kMinRegionWidth_m,
          fmt::format("region.x_min_m = {} and region.x_max_m = {}: x_max_m must exceed x_min_m "
                      "by at least 1 m (the observation scales positions by the half width)",
                      r.x_min_m, r.x_max_m));
  require(r.y_max_m - r.y_min_m >= kMinRegionWidth_m,
          fmt::format("region.y_min_m = {} and region.y_max_m = {}: y_max_m must exceed y_min_m "
                      "by at least 1 m (the observation scales positions by the half width)",
                      r.y_min_m, r.y_max_m));
  require(r.z_min_m <= r.z_max_m,
          fmt::format("region.z_min_m = {} > region.z_max_m = {}: z_min_m must be <= z_max_m",
                      r.z_min_m, r.z_max_m));
  const double breakup_radps =
      std::sqrt(s.earth.gravitational_parameter_m3ps2 / std::pow(s.earth.radius_m, 3));
  require(s.earth.rotation_rate_radps <= breakup_radps,
          fmt::format("earth.rotation_rate_radps = {}: must be <= sqrt(gravitational_parameter / "
                      "radius^3) = {:.4g}, the rate at which the equator would be in orbit (the "
                      "Earth's is 7.29e-5, 6 % of its limit)",
                      s.earth.rotation_rate_radps, breakup_radps));
  require(s.uav.power_min_dbm <= s.uav.power_max_dbm,
          fmt::format("uav_model.power_min_dbm = {} > uav_model.power_max_dbm = {}: P_min must be "
                      "<= P_max",
                      s.uav.power_min_dbm, s.uav.power_max_dbm));
  require(!s.uav.power_off_at_min || s.uav.power_min_dbm < s.uav.power_max_dbm,
          fmt::format("uav_model.power_min_dbm = {} = uav_model.power_max_dbm: with "
                      "power_off_at_min the floor P_min means off, so P_min must be < P_max",
                      s.uav.power_min_dbm));
  require(s.time.vessel_substep_s <= s.time.slot_s,
          fmt::format("time.vessel_substep_s = {}: must be <= time.slot_s = {}",
                      s.time.vessel_substep_s, s.time.slot_s));
  require(!s.satellites.empty(), "satellite: at least one [[satellite]] is required");
  require(!s.uavs.empty(), "uav: at least one [[uav]] is required");
  require(!s.alices.empty(), "alice: at least one [[alice]] is required");
  require(!s.eves.empty(), "eve: at least one [[eve]] is required");
  for (std::size_t k = 0; k < s.uavs.size(); ++k) {
    const auto& u = s.uavs[k];
    if (u.random_start) continue;
    const bool inside = u.x_m >= r.x_min_m && u.x_m <= r.x_max_m && u.y_m >= r.y_min_m &&
                        u.y_m <= r.y_max_m && u.z_m >= r.z_min_m && u.z_m <= r.z_max_m;
    require(inside, fmt::format("uav[{}] start ({}, {}, {}) m: must lie inside the region "
                                "[{}, {}] x [{}, {}] x [{}, {}]",
                                k, u.x_m, u.y_m, u.z_m, r.x_min_m, r.x_max_m, r.y_min_m, r.y_max_m,
                                r.z_min_m, r.z_max_m));
  }
  auto check_routes = [&](const std::vector<VesselSpec>& list, const char* name) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto& v = list[k];
      require(v.route_x_m.size() == v.route_y_m.size(),
              fmt::format("{}[{}].route_x_m has {} waypoints, route_y_m has {}: the lengths must "
                          "match",
                          name, k, v.route_x_m.size(), v.route_y_m.size()));
      require(
          !v.route_x_m.empty(),
          fmt::format("{}[{}].route_x_m is empty: a route needs at least one waypoint", name, k));
    }
  };
  check_routes(s.alices, "alice");
  check_routes(s.eves, "eve");
  s.vessel_model.validate();
  s.route_controller.validate();
  s.sea.validate();
  check_episode_work(s);
  check_vessel_substep(s);
  check_wave_heel(s);
  for (std::size_t k = 0; k < s.satellites.size(); ++k) {
    const LeoOrbit orbit(s, k);
    check_pass_draw(s, orbit, k);
    if (!orbit.has_visible_pass()) {
      throw ScenarioError(fmt::format(
          "satellite[{}] (altitude_m = {}, inclination_deg = {}, raan_deg = {}): never above "
          "orbit.min_elevation_deg = {} from the service area (highest elevation {:.2f} deg over "
          "the episode); the satellite must be visible for the whole episode",
          k, s.satellites[k].altitude_m, s.satellites[k].inclination_deg, s.satellites[k].raan_deg,
          s.orbit.min_elevation_deg, orbit.best_elevation_deg()));
    }
  }
}

void apply_toml(Scenario& s, const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(checked_toml(text, source), source);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(fmt::format("{}: line {}: not valid TOML: {}", source,
                                    e.source().begin.line, e.description()));
  }
  const detail::TomlDocument doc{source, text};
  const Scenario before = s;
  auto sections = single_sections(s);
  for (auto&& [key_view, node] : root) {
    const std::string key(key_view.str());
    if (key == "name") {
      if (!node.is_string())
        throw ScenarioError(
            fmt::format("{}: name{}: expected a string", source, detail::toml_line_of(node)));
      s.name = *node.value<std::string>();
      continue;
    }
    if (key == "satellite") {
      apply_array(node, s.satellites, before.satellites, key, doc);
      continue;
    }
    if (key == "uav") {
      apply_array(node, s.uavs, before.uavs, key, doc);
      continue;
    }
    if (key == "alice") {
      apply_array(node, s.alices, before.alices, key, doc);
      continue;
    }
    if (key == "eve") {
      apply_array(node, s.eves, before.eves, key, doc);
      continue;
    }
    auto it = std::find_if(sections.begin(), sections.end(),
                           [&](const SectionRef& r) { return r.name == key; });
    if (it == sections.end()) {
      std::vector<std::string> known{"name", "satellite", "uav", "alice", "eve"};
      for (const auto& sec : sections) known.push_back(sec.name);
      throw ScenarioError(fmt::format("{}: {}{}: unknown section; known sections are {}", source,
                                      shown_in_message(key), detail::toml_line_of(node),
                                      fmt::join(known, ", ")));
    }
    if (!node.is_table())
      throw ScenarioError(fmt::format("{}: {}{}: expected a table ([{}])", source, key,
                                      detail::toml_line_of(node), key));
    detail::apply_toml_fields(*node.as_table(), it->fields, key, doc);
  }
  try {
    validate(s);
  } catch (const ScenarioError& e) {
    throw ScenarioError(fmt::format("{}: {}", source, e.what()));
  }
}

Scenario parse_scenario(const std::string& toml_text, const std::string& source_name) {
  Scenario s = default_scenario();
  apply_toml(s, toml_text, source_name);
  return s;
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(fmt::format("{}: cannot open the scenario file", path.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_scenario(buffer.str(), path.string());
}

Scenario load_scenario_or_default(const std::filesystem::path& path) {
  return path.empty() ? default_scenario() : load_scenario(path);
}

std::string to_toml(const Scenario& scenario, bool with_comments) {
  Scenario s = scenario;
  std::string out;
  if (with_comments)
    out +=
        "# ssmc scenario. Units are SI unless the key names them (dBm, dBi, dB, deg).\n"
        "# Every key is optional: a missing key keeps the default shown here.\n";
  out += fmt::format("name = {}\n", toml_string(s.name));
  for (auto& section : single_sections(s))
    emit_section(out, "[" + section.name + "]", section.name, section.fields, with_comments);
  emit_array(out, "satellite", s.satellites, with_comments);
  emit_array(out, "uav", s.uavs, with_comments);
  emit_array(out, "alice", s.alices, with_comments);
  emit_array(out, "eve", s.eves, with_comments);
  return out;
}

std::string scenario_options_markdown(const Scenario& scenario) {
  Scenario s = scenario;
  std::string out;
  for (auto& section : single_sections(s))
    out += fmt::format("### `[{}]`\n\n{}.\n\n{}\n", section.name, section_doc(section.name),
                       fields_markdown(section.fields, section.name));
  const auto array = [&](const std::string& name, auto& entries) {
    if (entries.empty()) return;
    FieldList fields = fields_of(entries.front());
    out += fmt::format("### `[[{}]]`\n\n{}; the defaults of the first entry.\n\n{}\n", name,
                       section_doc(name), fields_markdown(fields, name));
  };
  array("satellite", s.satellites);
  array("uav", s.uavs);
  array("alice", s.alices);
  array("eve", s.eves);
  return out;
}

std::string scenario_hash(const Scenario& scenario) {
  return fnv1a64_hex(to_toml(scenario, false));
}

}  // namespace ssmc
