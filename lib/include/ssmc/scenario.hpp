#pragma once
// One scenario: every number of the paper's Table II and of docs/model.md, with its default and
// source. File format: TOML (docs/scenario.md). Units are SI unless the key names them (dBm, dBi,
// dB, deg). Counts of satellites, UAVs, legitimate vessels (Alice) and eavesdroppers (Eve) are the
// lengths of the [[satellite]], [[uav]], [[alice]] and [[eve]] arrays (default one each).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "ssmc/parameter_table.hpp"
#include "ssmc/vessel/vessel_parameters.hpp"

namespace ssmc {

struct TimeParameters {
  std::int64_t slot_count = 40;   // T (Table II)
  double slot_s = 1.0;            // Δt (docs/model.md)
  double vessel_substep_s = 0.1;  // RK4 step inside each slot (docs/vessel.md)
  void describe(FieldList& f);
};

struct RegionParameters {
  // C1-C3 (docs/model.md) in the scene frame: x north, y east, z up (altitude above the sea),
  // metres.
  double x_min_m = 0.0, x_max_m = 80.0;
  double y_min_m = 0.0, y_max_m = 80.0;
  double z_min_m = 50.0, z_max_m = 70.0;  // Table II
  double reference_latitude_deg = 30.0;   // service-area reference point (docs/model.md)
  double reference_longitude_deg = 122.0;
  void describe(FieldList& f);
};

struct EarthParameters {
  double radius_m = 6371e3;                               // R_E (Table II)
  double gravitational_parameter_m3ps2 = 3.986004418e14;  // μ (docs/model.md)
  double rotation_rate_radps = 7.2921150e-5;              // ω_E
  bool rotation = true;  // Earth rotation in the scene frame (default on)
  void describe(FieldList& f);
};

struct OrbitGeometry {
  double min_elevation_deg =
      30.0;  // satellite stays above this for the whole episode (docs/model.md)
  // The episode epoch: with auto_epoch the Earth's rotation angle at t = 0 is placed so that the
  // orbit plane passes over the service area (the pass of the day); otherwise greenwich_angle_deg.
  bool auto_epoch = true;
  double greenwich_angle_deg = 0.0;
  void describe(FieldList& f);
};

struct SatelliteParameters {
  double altitude_m = 900e3;          // H_S (Table II)
  double inclination_deg = 80.0;      // β (Table II)
  double raan_deg = 70.0;             // Ω (Table II)
  double transmit_power_dbm = 49.03;  // P_S (Table II)
  double antenna_gain_dbi = 52.0;     // G_S (Table II)
  void describe(FieldList& f);
};

struct UavStart {
  bool random_start = true;  // uniform in the region at each reset (paper §VI-A)
  double x_m = 40.0, y_m = 40.0, z_m = 60.0;
  void describe(FieldList& f);
};

struct UavParameters {
  double mass_kg = 2.0;  // m_U (Table II)
  double gravity_mps2 = 9.81;
  double max_horizontal_speed_mps = 20.0;  // docs/model.md
  double max_vertical_speed_mps = 5.0;
  // C4: the dBm scale of P_U; with power_off_at_min its floor P_min means 0 W (uav_power.hpp).
  double power_min_dbm = -40.0;
  double power_max_dbm = 20.0;
  bool power_off_at_min = true;
  double energy_budget_j = 500.0;  // E_0, C5 (Table II)
  double antenna_gain_dbi = 8.0;   // G_U (Table II)
  void describe(FieldList& f);
};

// Rotary-wing propulsion power, Eq. 11 in Zeng, Xu, Zhang (IEEE TWC 2019) form, their Table I.
struct PropulsionParameters {
  double blade_profile_power_w = 79.8563;  // P_B
  double induced_power_w = 88.6279;        // P_I
  double tip_speed_mps = 120.0;            // v_tip
  double induced_velocity_mps = 4.03;      // v_i (mean rotor induced velocity in hover)
  double fuselage_drag_ratio = 0.6;        // r_a (d_0 in Zeng)
  double rotor_solidity = 0.05;            // s_r
  double rotor_disc_area_m2 = 0.503;       // a_r
  double air_density_kgpm3 = 1.225;        // ρ
  void describe(FieldList& f);
};

struct RadioParameters {
  double noise_dbm = -107.0;                // σ² (Table II)
  double interference_limit_dbm = -74.0;    // I_0, C6/C7 (Table II)
  double vessel_satellite_gain_dbi = 30.0;  // G_{S,S} (Table II)
  double eve_jamming_gain_dbi = 8.0;        // G_{U,E} (Table II "G_E")
  // α of the feasibility rule (feasibility.hpp): the largest share of slots in which C6 or C7 may
  // be violated by a feasible point.
  double chance_violation_share = 0.05;
  void describe(FieldList& f);
};

struct S2vChannelParameters {           // Eqs. 4-5
  double path_loss_constant_db = 46.4;  // C_S
  double path_loss_exponent = 2.0;      // W_S
  double shadowing_std_db = 1.0;        // σ_XS (docs/model.md)
  double rician_factor = 31.3;          // F_S, linear
  void describe(FieldList& f);
};

struct U2vChannelParameters {            // Eqs. 6-7
  double path_loss_constant_db = 116.7;  // C_U
  double path_loss_exponent = 1.5;       // W_U
  double reference_distance_m = 2600.0;  // d_c
  double shadowing_std_db = 3.0;         // σ_XU
  double rician_factor = 10.0;           // K of ς, linear
  void describe(FieldList& f);
};

struct RewardParameters {                     // Eq. 18, docs/model.md
  double secrecy_scale = 0.1;                 // μ1
  double energy_scale = 1.0 / 170.0;          // μ2
  double c6_penalty = 0.1;                    // W_1 when C6 is violated
  double c7_penalty = 0.1;                    // W_2 when C7 is violated
  double out_of_region_secrecy_factor = 0.1;  // ϱ1 when k[t] = 0
  double out_of_region_energy_factor = 10.0;  // ϱ2 when k[t] = 0
  // Grading of ϱ1, ϱ2 by how far a clipped move pushed outside (docs/environment.md): the
  // factors apply in full when the overshoot reaches this share of the largest move per slot on
  // its axis, in proportion below it. 0 (and paper_literal): any clipped move gets them in full
  // (docs/model.md).
  double out_of_region_ramp = 0.0;
  // Eq. 18 as printed multiplies both terms by the penalties, so a violation can *raise* the
  // energy reward. Off by default (docs/model.md); on reproduces the paper literally.
  bool paper_literal = false;
  // γ of Eq. 19, the discount the deep-RL agents learn with. Table II (and docs/model.md) give 0.9;
  // over a 40-slot episode that made SAC and TransSAC short-sighted, 0.95 did better at 50 000
  // steps (docs/drl.md, "On the ssmc environment"). Evaluations report undiscounted returns.
  double discount = 0.95;
  void describe(FieldList& f);
};

// Whose rate the UAV's jamming enters (docs/model.md, "Two readings of the jamming").
struct JammingParameters {
  // false (the paper as printed): Alice's rate of Eq. 8 counts the UAV's interference like Eve's.
  // true: Alice knows the jamming sequence and subtracts it, so her rate carries no UAV
  // interference; C6 still limits the interference that reaches her.
  bool alice_cancels = false;
  void describe(FieldList& f);
};

// What the MDP state holds beyond Eq. 16 (docs/model.md, docs/environment.md).
struct StateParameters {
  // The UAV's velocity over the last slot. Eq. 11's kinetic term makes a slot's energy depend on
  // the previous slot's speed, which Eq. 16's state (UAV position only) does not contain; with it
  // the reward is a function of (state, action). Off reproduces Eq. 16 exactly.
  bool uav_velocity = true;
  void describe(FieldList& f);
};

// One vessel: start point and route in the scene frame; route perturbed per episode.
struct VesselSpec {
  double start_x_m = 0.0, start_y_m = 0.0;
  std::vector<double> route_x_m, route_y_m;  // waypoints after the start
  double start_jitter_m = 2.0;               // std of the start point per episode
  double heading_jitter_deg = 10.0;          // std of a rotation of the route about the start
  void describe(FieldList& f);
};

struct Scenario {
  std::string name = "default";
  TimeParameters time;
  RegionParameters region;
  EarthParameters earth;
  OrbitGeometry orbit;
  std::vector<SatelliteParameters> satellites{SatelliteParameters{}};
  UavParameters uav;
  std::vector<UavStart> uavs{UavStart{}};
  PropulsionParameters propulsion;
  RadioParameters radio;
  JammingParameters jamming;
  S2vChannelParameters s2v;
  U2vChannelParameters u2v;
  RewardParameters reward;
  StateParameters state;
  std::vector<VesselSpec> alices;
  std::vector<VesselSpec> eves;
  vessel::VesselParameters vessel_model;
  vessel::RouteControllerParameters route_controller;
  vessel::SeaStateParameters sea;

  std::size_t slot_count() const { return static_cast<std::size_t>(time.slot_count); }
};

Scenario default_scenario();  // Table II + docs/model.md, Alice at (20, 60), Eve at (55, 25)

// Throws ScenarioError (one line naming the key, the value and the rule) on any violation,
// including a satellite that is never above the minimum elevation from the service area.
void validate(const Scenario& scenario);

// The largest scenario file read, 4 MiB: the commented defaults take 12 KiB, and a bound keeps a
// wrong path (a log, an image, /dev/zero) from being read whole before it is refused.
inline constexpr std::size_t scenario_file_max_bytes = std::size_t{4} << 20;

// Reading refuses unknown keys, wrong types and out-of-range values (ScenarioError, with the file
// name and line), and a path that is not a readable regular file of at most
// scenario_file_max_bytes (a directory, a device, a read error). Missing keys keep their defaults.
Scenario load_scenario(const std::filesystem::path& path);
// The `--scenario` of the command-line tools: the default scenario for an empty path, else the
// file.
Scenario load_scenario_or_default(const std::filesystem::path& path);
Scenario parse_scenario(const std::string& toml_text, const std::string& source_name = "<string>");
// Applies a TOML text onto an existing scenario (overrides of experiment grids), then validates.
void apply_toml(Scenario& scenario, const std::string& toml_text, const std::string& source_name);
// Sets one field by its dotted key ("uav_model.power_max_dbm", or "name") to a value, typed
// through the field table of its section with the reader's conversions and rules (a finite number,
// an integer, the range), then validates, as apply_toml does: a study's grid point without a round
// trip through TOML text. A key that names no field of a [section] (the arrays of tables
// [[satellite]], [[uav]], [[alice]] and [[eve]] included) is refused with one ScenarioError that
// names it. Messages start with `source_name`; on an error `scenario` is left as it was.
void set_scenario_field(Scenario& scenario, const std::string& key, const nlohmann::json& value,
                        const std::string& source_name);
// Commented TOML of every field (the output of `ssmc scenario defaults`).
std::string to_toml(const Scenario& scenario, bool with_comments = true);
// Every section's fields with the scenario's values as defaults, their ranges and docs, as
// Markdown tables (`ssmc options scenario`, docs/options.md).
std::string scenario_options_markdown(const Scenario& scenario);
// Hash of the canonical TOML (16 hex digits): identifies a scenario in result stores.
std::string scenario_hash(const Scenario& scenario);

}  // namespace ssmc
