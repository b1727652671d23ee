#pragma once
// The MDP of the paper (Eqs. 15-19, docs/model.md) as an ssmc::env::Environment.
//   State (Eq. 16): pose η and velocity ν of every Alice and Eve, P_U and position of every UAV,
//   position of the serving satellite — scaled as documented in docs/environment.md.
//   Action (Eq. 17): per UAV 4 numbers in [-1, 1]: displacement (x, y inside the disc of radius
//   v_h,max Δt; z within v_v,max Δt) and transmit power mapped linearly in dBm onto [P_min, P_max].
//   Moves that would leave the region are clipped to it and flagged (k[t] = 0).
//   Reward (Eq. 18): (μ1 W_c R_SEC, -μ2 E_U), penalties that never pay (docs/model.md).
//   The episode ends after T slots (truncated: the state carries no clock).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "ssmc/env/environment.hpp"
#include "ssmc/link_budget.hpp"
#include "ssmc/realisation.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::env {

// Every per-slot quantity of one step (the info record; one row of trajectory.csv).
struct SlotInfo {
  std::size_t slot = 0;  // t, 1..T
  double time_s = 0.0;
  std::vector<Eigen::Vector3d> uav_position;  // scene frame, after the move
  std::vector<double> uav_power_dbm;
  std::vector<double> uav_energy_j;  // E_U[t] per UAV
  std::vector<double> uav_horizontal_speed_mps, uav_vertical_speed_mps;
  std::vector<bool> uav_out_of_region;  // the move was clipped
  std::vector<Eigen::Vector3d> alice_position, eve_position;
  std::size_t serving_satellite = 0;
  Eigen::Vector3d satellite_position = Eigen::Vector3d::Zero();
  double satellite_elevation_deg = 0.0;
  std::vector<double> distance_satellite_alice_m, distance_satellite_eve_m;
  std::vector<double> distance_uav_alice_m, distance_uav_eve_m;  // [uav * vessels + vessel]
  std::vector<double> rate_alice_bps_hz, rate_eve_bps_hz;
  double secrecy_rate_bps_hz = 0.0;
  double energy_j = 0.0;  // sum over UAVs
  std::vector<double> interference_alice_dbm, interference_eve_dbm;
  std::vector<double> c6_margin_db, c7_margin_db;  // I_0 - interference (>= 0 satisfied)
  std::vector<double> c5_margin_j;                 // E_0 - sum of P_U Δt so far, per UAV
  bool c6_violated = false, c7_violated = false, c5_violated = false;
  bool out_of_region = false;  // k[t] = 0
  // Share of the region penalties applied, in [0, 1]: 1 when out_of_region and the reward's
  // out_of_region_ramp is 0, else the largest overshoot / (ramp x largest move), capped at 1.
  double out_of_region_severity = 0.0;
  std::array<double, 2> reward{0.0, 0.0};
  // C5, C6 or C7 violated, or a clipped move: the slots counted by the violation share.
  bool any_violation() const { return c5_violated || c6_violated || c7_violated || out_of_region; }
};

struct SsmcStep : StepResult {
  SlotInfo info;
};

// Eq. 18 for one slot whose constraints, region flags and energy are filled in: (μ1 W_c R_SEC,
// -μ2 E_U) with penalties that never pay (docs/model.md): factors < 1 on R1 and, on R2, a factor
// > 1 on |E| so that a negative slot energy (descent, braking) is not rewarded either.
std::array<double, 2> slot_reward(const RewardParameters& reward, const SlotInfo& info);

// A UAV command decoded from an action block.
struct UavCommand {
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();
  double power_dbm = 0.0;
};

class SsmcEnv {
 public:
  explicit SsmcEnv(Scenario scenario);

  std::size_t observation_size() const { return observation_size_; }
  std::size_t action_size() const { return 4 * uav_count(); }
  std::size_t reward_size() const { return 2; }
  std::size_t max_episode_steps() const { return scenario().slot_count(); }
  std::size_t uav_count() const { return scenario().uavs.size(); }

  std::vector<double> reset(std::uint64_t seed);
  // Throws std::invalid_argument on a wrong-sized or non-finite action, or after the episode ended.
  SsmcStep step(std::span<const double> action);

  UavCommand decode(std::span<const double> action_block) const;
  // Inverse of decode for a displacement inside the bounds (used by scripted policies).
  std::array<double, 4> encode(const UavCommand& command) const;
  // `action` with every UAV's move shortened so that it ends inside the flight region (C1-C3),
  // a hair inside a wall it would cross, so step() neither clips nor flags it (k[t] = 1). Moves
  // that stay inside and the power entries are returned unchanged. The scripted policies' moves
  // stay inside by construction; agents use this when `keep_in_region` is set. Throws as step()
  // does before the first reset and for a wrong-sized or non-finite action.
  std::vector<double> keep_in_region(std::span<const double> action) const;

  const Scenario& scenario() const { return factory_.scenario(); }
  const Realisation& realisation() const { return realisation_; }
  const LinkConstants& link_constants() const { return links_; }
  std::size_t slot() const { return slot_; }  // slots played so far
  const std::vector<Eigen::Vector3d>& uav_position() const { return uav_position_; }
  const std::vector<double>& uav_power_dbm() const { return uav_power_dbm_; }
  std::vector<double> observation() const;

 private:
  double previous_forward_speed_mps(std::size_t uav) const;
  // The parts of step(), in the order they run: every UAV's move clipped to the region (C1-C3),
  // its propulsion energy (Eq. 11) and transmit energy (C5), returning the transmit powers (W);
  // the vessels' and satellite's positions and the distances; the rates and C6/C7 margins.
  std::vector<double> move_uavs(std::span<const double> action, SlotInfo& info);
  void record_geometry(SlotInfo& info) const;
  void record_links(const SlotLinks<double>& links, SlotInfo& info) const;
  // Throw std::invalid_argument naming `caller`: before the first reset; for an action of the
  // wrong size or with a non-finite entry.
  void check_started(const char* caller) const;
  void check_action(const char* caller, std::span<const double> action) const;

  RealisationFactory factory_;
  LinkConstants links_;
  Realisation realisation_;
  std::size_t observation_size_;
  std::size_t slot_ = 0;
  bool started_ = false;
  std::vector<Eigen::Vector3d> uav_position_;
  std::vector<double> uav_power_dbm_, transmit_energy_j_;
  // Each UAV's move over the last slot (zero at reset): its velocity in the state and the
  // previous forward speed of Eq. 11's kinetic term.
  std::vector<Eigen::Vector3d> previous_move_m_;
};

static_assert(Environment<SsmcEnv>);

}  // namespace ssmc::env
