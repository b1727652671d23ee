#pragma once
// The radio part of one SSMCMOP slot (Eqs. 8-10 through evaluate_links, and the received
// interference of C6/C7 in dBm), templated on the scalar so that values, gradients (AutoDiff)
// and second derivatives (nested AutoDiff) all run the environment's own link budget.
#include <cmath>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "ssmc/link_budget.hpp"
#include "ssmc/realisation.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/uav_power.hpp"

namespace ssmc::problem::ssmcmop_detail {

using Ad = Eigen::AutoDiffScalar<Eigen::VectorXd>;
inline const double kLn10 = std::log(10.0);

template <class T>
T dbm_to_watt_smooth(const T& dbm) {
  using std::exp;
  return exp((dbm - T(30.0)) * T(kLn10 / 10.0));
}
template <class T>
T watt_to_dbm_smooth(const T& watt) {
  using std::log;
  return log(watt) * T(10.0 / kLn10) + T(30.0);
}

inline double value_of(double v) {
  return v;
}
// The value of an AutoDiff scalar, also of a nested one (second derivatives).
template <class Derivatives>
double value_of(const Eigen::AutoDiffScalar<Derivatives>& v) {
  return value_of(v.value());
}

// uav_transmit_power_w on the AutoDiff scalar: 0 W at the "off" floor of the scale.
template <class T>
T transmit_power_w(const UavParameters& uav, const T& dbm) {
  return jammer_off(uav, value_of(dbm)) ? T(0.0) : dbm_to_watt_smooth(dbm);
}

// C6/C7 are written in dB of the received interference; a silent UAV (0 W) would make that -inf
// with no gradient. Adding 1e-6 of the limit (60 dB below it) keeps the constraint finite and
// smooth and moves the limit by 4.3e-6 dB.
constexpr double kInterferenceFloorShare = 1e-6;

template <class T>
struct SlotRadio {
  T secrecy;
  std::vector<T> jamming_alice_dbm, jamming_eve_dbm;
};

template <class T>
SlotRadio<T> slot_radio(const Scenario& s, const LinkConstants& c, const Realisation& r,
                        double floor_w, std::size_t t,
                        const std::vector<Eigen::Matrix<T, 3, 1>>& position,
                        const std::vector<T>& power_dbm) {
  std::vector<T> power_w;
  for (const T& p : power_dbm) power_w.push_back(transmit_power_w(s.uav, p));
  const SlotLinks<T> links = evaluate_links(s, c, r, t, position, power_w);
  SlotRadio<T> out{links.secrecy_bps_hz, {}, {}};
  for (const T& j : links.jamming_alice_w)
    out.jamming_alice_dbm.push_back(watt_to_dbm_smooth(T(j + T(floor_w))));
  for (const T& j : links.jamming_eve_w)
    out.jamming_eve_dbm.push_back(watt_to_dbm_smooth(T(j + T(floor_w))));
  return out;
}

}  // namespace ssmc::problem::ssmcmop_detail
