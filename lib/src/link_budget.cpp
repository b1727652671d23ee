#include "ssmc/link_budget.hpp"

namespace ssmc {

LinkConstants::LinkConstants(const Scenario& s)
    : noise_w(units::dbm_to_watt(s.radio.noise_dbm)),
      uav_gain(units::db_to_linear(s.uav.antenna_gain_dbi)),
      eve_jamming_gain(units::db_to_linear(s.radio.eve_jamming_gain_dbi)),
      interference_limit_w(units::dbm_to_watt(s.radio.interference_limit_dbm)),
      alice_cancels_jamming(s.jamming.alice_cancels) {
  for (const auto& sat : s.satellites)
    satellite_eirp_rx_w.push_back(units::dbm_to_watt(sat.transmit_power_dbm) *
                                  units::db_to_linear(sat.antenna_gain_dbi) *
                                  units::db_to_linear(s.radio.vessel_satellite_gain_dbi));
}

}  // namespace ssmc
