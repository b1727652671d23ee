#include "ssmc/env/ssmc_env.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "ssmc/uav_energy.hpp"
#include "ssmc/uav_power.hpp"
#include "ssmc/units.hpp"

namespace ssmc::env {

namespace {
// Observation scales (docs/environment.md).
constexpr double kVesselSpeedScale_mps = 2.0;
constexpr double kAngularRateScale_radps = 1.0;
constexpr double kSatelliteScale_m = 2.0e6;
constexpr double kPi = std::numbers::pi;
}  // namespace

SsmcEnv::SsmcEnv(Scenario scenario)
    : factory_(std::move(scenario)),
      links_(factory_.scenario()),
      observation_size_(
          12 * (factory_.scenario().alices.size() + factory_.scenario().eves.size()) +
          (factory_.scenario().state.uav_velocity ? 7 : 4) * factory_.scenario().uavs.size() + 3) {}

std::vector<double> SsmcEnv::reset(std::uint64_t seed) {
  realisation_ = factory_.make(seed);
  const Scenario& s = scenario();
  slot_ = 0;
  started_ = true;
  uav_position_ = realisation_.uav_start;
  uav_power_dbm_.assign(uav_count(), s.uav.power_min_dbm);
  previous_move_m_.assign(uav_count(), Eigen::Vector3d::Zero());
  transmit_energy_j_.assign(uav_count(), 0.0);
  return observation();
}

std::vector<double> SsmcEnv::observation() const {
  const Scenario& s = scenario();
  const auto& reg = s.region;
  const double cx = 0.5 * (reg.x_min_m + reg.x_max_m), hx = 0.5 * (reg.x_max_m - reg.x_min_m);
  const double cy = 0.5 * (reg.y_min_m + reg.y_max_m), hy = 0.5 * (reg.y_max_m - reg.y_min_m);
  const double cz = 0.5 * (reg.z_min_m + reg.z_max_m),
               hz = std::max(0.5 * (reg.z_max_m - reg.z_min_m), 1.0);
  const double cp = 0.5 * (s.uav.power_min_dbm + s.uav.power_max_dbm),
               hp = std::max(0.5 * (s.uav.power_max_dbm - s.uav.power_min_dbm), 1.0);
  std::vector<double> obs;
  obs.reserve(observation_size_);
  auto add_vessel = [&](const vessel::VesselState& v) {
    obs.push_back((v.eta[0] - cx) / hx);
    obs.push_back((v.eta[1] - cy) / hy);
    obs.push_back(v.eta[2]);
    for (int k = 3; k < 6; ++k) obs.push_back(std::remainder(v.eta[k], 2.0 * kPi) / kPi);
    for (int k = 0; k < 3; ++k) obs.push_back(v.nu[k] / kVesselSpeedScale_mps);
    for (int k = 3; k < 6; ++k) obs.push_back(v.nu[k] / kAngularRateScale_radps);
  };
  for (const auto& track : realisation_.alice_track) add_vessel(track[slot_]);
  for (const auto& track : realisation_.eve_track) add_vessel(track[slot_]);
  for (std::size_t u = 0; u < uav_count(); ++u) {
    obs.push_back((uav_power_dbm_[u] - cp) / hp);
    obs.push_back((uav_position_[u].x() - cx) / hx);
    obs.push_back((uav_position_[u].y() - cy) / hy);
    obs.push_back((uav_position_[u].z() - cz) / hz);
    if (s.state.uav_velocity) {
      const Eigen::Vector3d velocity_mps = previous_move_m_[u] / s.time.slot_s;
      obs.push_back(velocity_mps.x() / s.uav.max_horizontal_speed_mps);
      obs.push_back(velocity_mps.y() / s.uav.max_horizontal_speed_mps);
      obs.push_back(velocity_mps.z() / s.uav.max_vertical_speed_mps);
    }
  }
  const Eigen::Vector3d sat = realisation_.serving_satellite_position(slot_);
  for (int k = 0; k < 3; ++k) obs.push_back(sat(k) / kSatelliteScale_m);
  return obs;
}

UavCommand SsmcEnv::decode(std::span<const double> a) const {
  const Scenario& s = scenario();
  const double h = s.uav.max_horizontal_speed_mps * s.time.slot_s;
  UavCommand c;
  const double ax = std::clamp(a[0], -1.0, 1.0), ay = std::clamp(a[1], -1.0, 1.0);
  const double az = std::clamp(a[2], -1.0, 1.0), ap = std::clamp(a[3], -1.0, 1.0);
  const double norm = std::hypot(ax, ay);
  const double shrink = norm > 1.0 ? 1.0 / norm : 1.0;  // onto the disc of the speed limit
  c.displacement_m = {ax * shrink * h, ay * shrink * h,
                      az * s.uav.max_vertical_speed_mps * s.time.slot_s};
  c.power_dbm =
      s.uav.power_min_dbm + 0.5 * (ap + 1.0) * (s.uav.power_max_dbm - s.uav.power_min_dbm);
  return c;
}

std::array<double, 4> SsmcEnv::encode(const UavCommand& c) const {
  const Scenario& s = scenario();
  const double h = s.uav.max_horizontal_speed_mps * s.time.slot_s;
  const double v = s.uav.max_vertical_speed_mps * s.time.slot_s;
  const double span = s.uav.power_max_dbm - s.uav.power_min_dbm;
  const double p = span > 0.0 ? 2.0 * (c.power_dbm - s.uav.power_min_dbm) / span - 1.0 : 0.0;
  return {std::clamp(c.displacement_m.x() / h, -1.0, 1.0),
          std::clamp(c.displacement_m.y() / h, -1.0, 1.0),
          std::clamp(c.displacement_m.z() / v, -1.0, 1.0), std::clamp(p, -1.0, 1.0)};
}

void SsmcEnv::check_started(const char* caller) const {
  if (!started_) throw std::invalid_argument(std::string(caller) + ": call reset(seed) first");
}

void SsmcEnv::check_action(const char* caller, std::span<const double> action) const {
  if (action.size() != action_size())
    throw std::invalid_argument(std::string(caller) + ": action has " +
                                std::to_string(action.size()) +
                                " entries, expected 4 per UAV = " + std::to_string(action_size()));
  for (std::size_t k = 0; k < action.size(); ++k)
    if (!std::isfinite(action[k]))
      throw std::invalid_argument(std::string(caller) + ": action[" + std::to_string(k) +
                                  "] is not finite; actions must lie in [-1, 1]");
}

std::vector<double> SsmcEnv::keep_in_region(std::span<const double> action) const {
  check_started("SsmcEnv::keep_in_region");
  check_action("SsmcEnv::keep_in_region", action);
  // Far below a metre, far above the rounding of decode(encode(d)).
  constexpr double kInside_m = 1e-6;
  const auto& reg = scenario().region;
  const Eigen::Vector3d low(reg.x_min_m, reg.y_min_m, reg.z_min_m);
  const Eigen::Vector3d high(reg.x_max_m, reg.y_max_m, reg.z_max_m);
  std::vector<double> out(action.begin(), action.end());
  for (std::size_t u = 0; u < uav_count(); ++u) {
    const std::span<const double> block = action.subspan(4 * u, 4);
    UavCommand c = decode(block);
    const Eigen::Vector3d here = uav_position_[u];
    const Eigen::Vector3d wanted = here + c.displacement_m;
    if ((wanted.array() >= low.array()).all() && (wanted.array() <= high.array()).all()) continue;
    Eigen::Vector3d target = wanted;
    for (int k = 0; k < 3; ++k) {
      const double margin = std::min(kInside_m, 0.5 * (high(k) - low(k)));
      if (wanted(k) < low(k)) target(k) = low(k) + margin;
      if (wanted(k) > high(k)) target(k) = high(k) - margin;
    }
    c.displacement_m = target - here;
    const std::array<double, 4> a = encode(c);
    for (int k = 0; k < 3; ++k) out[4 * u + k] = a[k];
  }
  return out;
}

double SsmcEnv::previous_forward_speed_mps(std::size_t uav) const {
  const Eigen::Vector3d& d = previous_move_m_[uav];
  return forward_speed_mps(SlotMotion{d.x(), d.y(), d.z()}, scenario().time.slot_s);
}

namespace {
// A NaN in a step is a bug or a scenario the validation let through; it is reported, naming the
// slot and the quantity, instead of being handed to a learner or written to a result. Checks only:
// nothing the step computes is changed. Infinite values are not refused here: an interference of
// -inf dBm (and a margin of +inf dB) is the jammer switched off.
void throw_if_nan(std::size_t slot, const char* quantity, std::span<const double> values) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (std::isnan(values[k]))
      throw std::runtime_error("SsmcEnv::step: slot " + std::to_string(slot) + ": " + quantity +
                               (values.size() > 1 ? " [" + std::to_string(k) + "]" : "") +
                               " is NaN");
}
void throw_if_nan(std::size_t slot, const char* quantity,
                  const std::vector<Eigen::Vector3d>& points) {
  for (std::size_t k = 0; k < points.size(); ++k)
    if (points[k].hasNaN())
      throw std::runtime_error("SsmcEnv::step: slot " + std::to_string(slot) + ": " + quantity +
                               " [" + std::to_string(k) + "] is NaN");
}

void check_no_nan(const SsmcStep& step) {
  const SlotInfo& i = step.info;
  const std::size_t t = i.slot;
  throw_if_nan(t, "UAV energy (J)", i.uav_energy_j);
  throw_if_nan(t, "UAV position", i.uav_position);
  throw_if_nan(t, "Alice position", i.alice_position);
  throw_if_nan(t, "Eve position", i.eve_position);
  const double satellite[] = {i.satellite_position.x(), i.satellite_position.y(),
                              i.satellite_position.z(), i.satellite_elevation_deg};
  throw_if_nan(t, "satellite position and elevation", satellite);
  throw_if_nan(t, "Alice rate (bit/s/Hz)", i.rate_alice_bps_hz);
  throw_if_nan(t, "Eve rate (bit/s/Hz)", i.rate_eve_bps_hz);
  throw_if_nan(t, "secrecy rate", std::span<const double>(&i.secrecy_rate_bps_hz, 1));
  throw_if_nan(t, "interference at Alice (dBm)", i.interference_alice_dbm);
  throw_if_nan(t, "interference at Eve (dBm)", i.interference_eve_dbm);
  throw_if_nan(t, "C5 margin (J)", i.c5_margin_j);
  throw_if_nan(t, "reward", step.reward);
  throw_if_nan(t, "observation", step.observation);
}
}  // namespace

std::vector<double> SsmcEnv::move_uavs(std::span<const double> action, SlotInfo& info) {
  const Scenario& s = scenario();
  const auto& reg = s.region;
  const std::size_t nu = uav_count();
  std::vector<double> power_w(nu);
  for (std::size_t u = 0; u < nu; ++u) {
    const UavCommand c = decode(action.subspan(4 * u, 4));
    const Eigen::Vector3d wanted = uav_position_[u] + c.displacement_m;
    const Eigen::Vector3d clipped(std::clamp(wanted.x(), reg.x_min_m, reg.x_max_m),
                                  std::clamp(wanted.y(), reg.y_min_m, reg.y_max_m),
                                  std::clamp(wanted.z(), reg.z_min_m, reg.z_max_m));
    const Eigen::Vector3d overshoot = (clipped - wanted).cwiseAbs();
    const bool outside = overshoot.maxCoeff() > 0.0;
    if (outside) {
      const double ramp = s.reward.out_of_region_ramp;
      const double horizontal = s.uav.max_horizontal_speed_mps * s.time.slot_s;
      const double vertical = s.uav.max_vertical_speed_mps * s.time.slot_s;
      const double share = std::max(
          {overshoot.x() / horizontal, overshoot.y() / horizontal, overshoot.z() / vertical});
      info.out_of_region_severity =
          std::max(info.out_of_region_severity,
                   ramp > 0.0 && !s.reward.paper_literal ? std::min(1.0, share / ramp) : 1.0);
    }
    const Eigen::Vector3d d = clipped - uav_position_[u];
    const SlotMotion motion{d.x(), d.y(), d.z()};
    const double energy =
        slot_energy_j(s.propulsion, s.uav, s.time.slot_s, motion, previous_forward_speed_mps(u));
    previous_move_m_[u] = d;
    uav_position_[u] = clipped;
    uav_power_dbm_[u] = c.power_dbm;
    power_w[u] = uav_transmit_power_w(s.uav, c.power_dbm);
    transmit_energy_j_[u] += power_w[u] * s.time.slot_s;

    info.uav_position.push_back(clipped);
    info.uav_power_dbm.push_back(c.power_dbm);
    info.uav_energy_j.push_back(energy);
    info.uav_horizontal_speed_mps.push_back(std::hypot(d.x(), d.y()) / s.time.slot_s);
    info.uav_vertical_speed_mps.push_back(std::abs(d.z()) / s.time.slot_s);
    info.uav_out_of_region.push_back(outside);
    info.c5_margin_j.push_back(s.uav.energy_budget_j - transmit_energy_j_[u]);
    info.c5_violated = info.c5_violated || info.c5_margin_j.back() < 0.0;
    info.out_of_region = info.out_of_region || outside;
    info.energy_j += energy;
  }
  return power_w;
}

void SsmcEnv::record_geometry(SlotInfo& info) const {
  const std::size_t t = info.slot;
  const std::size_t na = realisation_.alice_track.size(), ne = realisation_.eve_track.size();
  info.serving_satellite = realisation_.serving_satellite[t];
  info.satellite_position = realisation_.serving_satellite_position(t);
  info.satellite_elevation_deg =
      units::rad_to_deg(std::asin(info.satellite_position.z() / info.satellite_position.norm()));
  for (std::size_t v = 0; v < na; ++v) {
    info.alice_position.push_back(realisation_.alice_position(v, t));
    info.distance_satellite_alice_m.push_back(
        (info.satellite_position - info.alice_position.back()).norm());
  }
  for (std::size_t v = 0; v < ne; ++v) {
    info.eve_position.push_back(realisation_.eve_position(v, t));
    info.distance_satellite_eve_m.push_back(
        (info.satellite_position - info.eve_position.back()).norm());
  }
  for (std::size_t u = 0; u < uav_count(); ++u) {
    for (std::size_t v = 0; v < na; ++v)
      info.distance_uav_alice_m.push_back((uav_position_[u] - info.alice_position[v]).norm());
    for (std::size_t v = 0; v < ne; ++v)
      info.distance_uav_eve_m.push_back((uav_position_[u] - info.eve_position[v]).norm());
  }
}

void SsmcEnv::record_links(const SlotLinks<double>& links, SlotInfo& info) const {
  const double limit_dbm = scenario().radio.interference_limit_dbm;
  info.rate_alice_bps_hz = links.rate_alice_bps_hz;
  info.rate_eve_bps_hz = links.rate_eve_bps_hz;
  info.secrecy_rate_bps_hz = links.secrecy_bps_hz;
  for (double jamming_w : links.jamming_alice_w) {
    info.interference_alice_dbm.push_back(units::watt_to_dbm(jamming_w));
    info.c6_margin_db.push_back(limit_dbm - info.interference_alice_dbm.back());
    info.c6_violated = info.c6_violated || info.c6_margin_db.back() < 0.0;
  }
  for (double jamming_w : links.jamming_eve_w) {
    info.interference_eve_dbm.push_back(units::watt_to_dbm(jamming_w));
    info.c7_margin_db.push_back(limit_dbm - info.interference_eve_dbm.back());
    info.c7_violated = info.c7_violated || info.c7_margin_db.back() < 0.0;
  }
}

std::array<double, 2> slot_reward(const RewardParameters& rw, const SlotInfo& info) {
  const double w_c =
      (info.c6_violated ? rw.c6_penalty : 1.0) * (info.c7_violated ? rw.c7_penalty : 1.0);
  const double severity = info.out_of_region_severity;
  const double k_secrecy = 1.0 - (1.0 - rw.out_of_region_secrecy_factor) * severity;
  const double k_energy = 1.0 + (rw.out_of_region_energy_factor - 1.0) * severity;
  const double r1 = rw.secrecy_scale * w_c * k_secrecy * info.secrecy_rate_bps_hz;
  if (rw.paper_literal) return {r1, -rw.energy_scale * w_c * k_energy * info.energy_j};
  const double factor = k_energy / std::max(w_c, 1e-12);
  return {r1, -rw.energy_scale * (info.energy_j + (factor - 1.0) * std::abs(info.energy_j))};
}

SsmcStep SsmcEnv::step(std::span<const double> action) {
  check_started("SsmcEnv::step");
  const Scenario& s = scenario();
  const std::size_t T = s.slot_count();
  if (slot_ >= T)
    throw std::invalid_argument("SsmcEnv::step: the episode ended after " + std::to_string(T) +
                                " slots; call reset(seed)");
  check_action("SsmcEnv::step", action);
  const std::size_t t = ++slot_;
  SsmcStep out;
  SlotInfo& info = out.info;
  info.slot = t;
  info.time_s = static_cast<double>(t) * s.time.slot_s;
  const std::vector<double> power_w = move_uavs(action, info);
  record_geometry(info);
  record_links(evaluate_links(s, links_, realisation_, t, uav_position_, power_w), info);
  info.reward = slot_reward(s.reward, info);
  out.observation = observation();
  out.reward = {info.reward[0], info.reward[1]};
  out.terminated = false;
  out.truncated = (t == T);
  check_no_nan(out);
  return out;
}

}  // namespace ssmc::env
