#pragma once
// The C6/C7 power bound, written once for every gain source: the highest transmit power (dBm) of
// one UAV at which the interference it causes stays at I_0 less a back-off at every Alice (C6) and
// every Eve (C7, through the Eve's jamming gain G_{U,E}), the other UAVs silent. The gain source
// gives the linear U2V power gain of Eqs. 6-7 from the UAV to a vessel: the expected channel for a
// policy, which acts before the slot's draws are known (policies.cpp), or the realised draws for
// the clairvoyant SSMCMOP (problem/ssmcmop.cpp).
#include <algorithm>
#include <cstddef>

#include "ssmc/scenario.hpp"
#include "ssmc/units.hpp"

namespace ssmc {

enum class Victim { alice, eve };

// At most P_max, not clipped below: it may fall below P_min. `gain(Victim, v)` is the linear U2V
// power gain from the UAV to Alice or Eve number v; `alices` and `eves` count them.
template <class GainSource>
double interference_power_bound_dbm(const Scenario& s, std::size_t alices, std::size_t eves,
                                    double backoff_db, GainSource&& gain) {
  double bound = s.uav.power_max_dbm;
  const double limit_dbm = s.radio.interference_limit_dbm - backoff_db - s.uav.antenna_gain_dbi;
  for (std::size_t v = 0; v < alices; ++v)
    bound = std::min(bound, limit_dbm - units::linear_to_db(gain(Victim::alice, v)));
  for (std::size_t v = 0; v < eves; ++v)
    bound = std::min(bound, limit_dbm - s.radio.eve_jamming_gain_dbi -
                                units::linear_to_db(gain(Victim::eve, v)));
  return bound;
}

}  // namespace ssmc
