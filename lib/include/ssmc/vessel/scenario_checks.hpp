#pragma once
// Cross-field rules of the vessel simulation (docs/vessel.md), the part of validate(Scenario) that
// needs the hull model: each refuses, at check time, a scenario whose episode would not finish —
// too much work, an unstable integration, a capsize.
#include "ssmc/scenario.hpp"

namespace ssmc::vessel {

// Throws ScenarioError naming the keys and the rule, in this order: the work of one episode (RK4
// sub-steps and wind gust samples), the RK4 stability of the vessel sub-step over the hull's modes,
// a growing heave, roll or pitch mode (a capsize), and the heel the waves can force.
void check_vessel_simulation(const Scenario& scenario);

}  // namespace ssmc::vessel
