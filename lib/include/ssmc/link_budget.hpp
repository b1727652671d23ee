#pragma once
// The radio part of one slot: given the UAVs' positions and powers, the realised channels of slot
// t give the jamming received at every vessel, the rates (Eqs. 8-9) and the secrecy rate (Eq. 10).
// Templated on the scalar so the SSMCMOP differentiates through exactly the code the environment
// runs. Jamming powers of several UAVs add; the secrecy rate of each Alice is taken against the
// strongest Eve, and the slot's secrecy rate is the mean over Alices (docs/model.md).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "ssmc/channel.hpp"
#include "ssmc/rates.hpp"
#include "ssmc/realisation.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/units.hpp"

namespace ssmc {

// Linear constants of a scenario's link budget.
struct LinkConstants {
  explicit LinkConstants(const Scenario& s);
  std::vector<double> satellite_eirp_rx_w;  // P_S G_S G_SS per satellite, W
  double noise_w;
  double uav_gain;              // G_U, linear
  double eve_jamming_gain;      // G_UE, linear
  double interference_limit_w;  // I_0
  bool alice_cancels_jamming;   // [jamming] alice_cancels
};

// The jamming that enters Alice's rate (Eq. 8) when `jamming_w` reaches her: all of it as printed,
// none when she removes the known sequence. C6 is checked on `jamming_w` either way.
template <class T>
T jamming_in_alice_rate(const LinkConstants& c, const T& jamming_w) {
  return c.alice_cancels_jamming ? T(0.0) : jamming_w;
}

template <class T>
struct SlotLinks {
  std::vector<double> signal_alice_w, signal_eve_w;  // satellite power received (no UAV influence)
  std::vector<T> jamming_alice_w, jamming_eve_w;     // interference received from all UAVs
  std::vector<T> rate_alice_bps_hz, rate_eve_bps_hz;
  T secrecy_bps_hz = T(0.0);
};

// Received satellite power at every vessel in slot t (1..T).
inline void satellite_signals(const Scenario& s, const LinkConstants& c, const Realisation& r,
                              std::size_t t, std::vector<double>& alice_w,
                              std::vector<double>& eve_w) {
  const std::size_t sat = r.serving_satellite[t];
  const Eigen::Vector3d& sp = r.satellite_position[sat][t];
  const double eirp = c.satellite_eirp_rx_w[sat];
  alice_w.resize(r.alice_track.size());
  eve_w.resize(r.eve_track.size());
  for (std::size_t v = 0; v < alice_w.size(); ++v)
    alice_w[v] =
        eirp * s2v_power_gain(s.s2v, (sp - r.alice_position(v, t)).norm(), r.s2v_alice[t - 1][v]);
  for (std::size_t v = 0; v < eve_w.size(); ++v)
    eve_w[v] =
        eirp * s2v_power_gain(s.s2v, (sp - r.eve_position(v, t)).norm(), r.s2v_eve[t - 1][v]);
}

template <class T>
T distance_m(const Eigen::Matrix<T, 3, 1>& a, const Eigen::Vector3d& b) {
  using std::sqrt;
  const T dx = a(0) - T(b.x()), dy = a(1) - T(b.y()), dz = a(2) - T(b.z());
  return sqrt(dx * dx + dy * dy + dz * dz);
}

// `uav_position[u]` in the scene frame, `uav_power_w[u]` in W.
template <class T>
SlotLinks<T> evaluate_links(const Scenario& s, const LinkConstants& c, const Realisation& r,
                            std::size_t t, const std::vector<Eigen::Matrix<T, 3, 1>>& uav_position,
                            const std::vector<T>& uav_power_w) {
  SlotLinks<T> out;
  satellite_signals(s, c, r, t, out.signal_alice_w, out.signal_eve_w);
  const std::size_t na = r.alice_track.size(), ne = r.eve_track.size();
  out.jamming_alice_w.assign(na, T(0.0));
  out.jamming_eve_w.assign(ne, T(0.0));
  for (std::size_t u = 0; u < uav_position.size(); ++u) {
    for (std::size_t v = 0; v < na; ++v)
      out.jamming_alice_w[v] +=
          uav_power_w[u] * T(c.uav_gain) *
          u2v_power_gain(s.u2v, distance_m(uav_position[u], r.alice_position(v, t)),
                         r.u2v_alice[t - 1][u * na + v]);
    for (std::size_t v = 0; v < ne; ++v)
      out.jamming_eve_w[v] +=
          uav_power_w[u] * T(c.uav_gain * c.eve_jamming_gain) *
          u2v_power_gain(s.u2v, distance_m(uav_position[u], r.eve_position(v, t)),
                         r.u2v_eve[t - 1][u * ne + v]);
  }
  T strongest_eve = T(0.0);
  for (std::size_t v = 0; v < ne; ++v) {
    out.rate_eve_bps_hz.push_back(
        rate_bps_hz(T(out.signal_eve_w[v]), out.jamming_eve_w[v], c.noise_w));
    if (v == 0 || out.rate_eve_bps_hz[v] > strongest_eve) strongest_eve = out.rate_eve_bps_hz[v];
  }
  for (std::size_t v = 0; v < na; ++v) {
    out.rate_alice_bps_hz.push_back(rate_bps_hz(
        T(out.signal_alice_w[v]), jamming_in_alice_rate(c, out.jamming_alice_w[v]), c.noise_w));
    out.secrecy_bps_hz += secrecy_rate_bps_hz(out.rate_alice_bps_hz[v], strongest_eve);
  }
  out.secrecy_bps_hz /= T(static_cast<double>(na));
  return out;
}

}  // namespace ssmc
