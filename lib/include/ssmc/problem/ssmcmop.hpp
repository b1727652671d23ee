#pragma once
// The SSMCMOP (Eqs. 13-14) of one scenario realisation as a generic multi-objective problem
// (docs/model.md). Clairvoyant: vessel tracks, satellite positions and every channel draw of the
// realisation of `seed` are known, so C6 and C7 use the realised channels. Exact gradients by
// forward-mode automatic differentiation (Eigen AutoDiff) through the same link-budget code the
// environment runs, plus the analytic propulsion power (smooth at hover in V²).
//
// Decision vector (4 T U numbers): for slot t = 1..T, for UAV u: x_m, y_m, z_m, power_dbm, at
// index 4 (U (t-1) + u). Bounds: the region (C1-C3) and [P_min, P_max] (C4); the power is on the
// UAV's dBm scale, whose floor P_min means the jammer is off (0 W, uav_power.hpp).
// Objectives (minimised): { -f1, f2 }, f1 the mean secrecy rate (bit/s/Hz), f2 the mean UAV
// energy per slot (J, all UAVs together).
// Inequalities g <= 0, in this order, each scaled to O(1):
//   T U horizontal speed  (Δx² + Δy²) / (v_h,max Δt)² - 1
//   T U vertical speed    Δz² / (v_v,max Δt)² - 1
//   U   C5                Σ_t P_U Δt / E_0 - 1
//   T A C6                (I_A,dBm - I_0,dBm) / 10 dB
//   T E C7                (I_E,dBm - I_0,dBm) / 10 dB   (I_0 less the back-off, if any)
// (I in dBm of the interference plus 1e-6 of the limit, so that a silent UAV keeps C6/C7 finite.)
// The inequality Jacobian is sparse by slot (inequality_jacobian_pattern), and so is the Hessian
// of the Lagrangian (lagrangian_hessian_pattern).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ssmc/link_budget.hpp"
#include "ssmc/problem/problem.hpp"
#include "ssmc/realisation.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::problem {

struct SsmcmopSlot {
  double secrecy_rate_bps_hz = 0.0;
  double energy_j = 0.0;  // all UAVs, per-slot form of docs/model.md
  std::vector<double> c6_margin_db, c7_margin_db;
};

class Ssmcmop {
 public:
  Ssmcmop(const Scenario& scenario, std::uint64_t seed);
  // `interference_backoff_db` tightens C6/C7 to I_0 - back-off: a planner on a forecast keeps
  // that margin so that the realised fading violates them only at a chance level.
  Ssmcmop(const Scenario& scenario, Realisation realisation, double interference_backoff_db = 0.0);

  std::string name() const { return "ssmcmop"; }
  std::size_t dimension() const { return 4 * slots_ * uavs_; }
  std::size_t objective_count() const { return 2; }
  std::size_t inequality_count() const;
  Bounds bounds() const;
  Evaluation evaluate(std::span<const double> x) const;
  EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const;
  // The slot structure of the inequalities: a speed row of slot t depends on the positions of
  // slots t-1 and t, C5 on the UAV's powers, a C6/C7 row of slot t on the 4U variables of slot t
  // (for T = 40, U = A = E = 1: 597 of 25 760 entries).
  JacobianPattern inequality_jacobian_pattern() const;
  // The Hessian of  w_0 (-f1) + w_1 f2 + sum_j l_j g_j  (objectives and g as above), exact:
  // nested AutoDiff through the link budget of each slot, the analytic propulsion power and the
  // quadratic motion constraints. Its pattern is the slot structure: the 4U variables of a slot
  // together, and each UAV's x, y, z with those of the slot before (for T = 40, U = 1:
  // 40 x 10 + 39 x 5 = 595 entries of the lower triangle).
  HessianPattern lagrangian_hessian_pattern() const;
  std::vector<double> lagrangian_hessian(std::span<const double> x,
                                         std::span<const double> objective_weights,
                                         std::span<const double> multipliers) const;

  double f1(std::span<const double> x) const { return -evaluate(x).objectives[0]; }
  double f2(std::span<const double> x) const { return evaluate(x).objectives[1]; }
  std::vector<SsmcmopSlot> slots(std::span<const double> x) const;

  // Stay at the start; power at the realised C6/C7 bound, within [P_min, P_max].
  std::vector<double> hover_decision() const;
  // Highest power (dBm) that keeps C6 and C7 at slot t for the given UAV positions (one UAV
  // transmitting, the others silent at P_min), clipped to [P_min, P_max].
  double power_bound_dbm(std::size_t t, std::size_t uav, const Eigen::Vector3d& position) const;

  static std::size_t index(std::size_t slot, std::size_t uav, std::size_t uav_count) {
    return 4 * (uav_count * (slot - 1) + uav);
  }

  const Scenario& scenario() const { return scenario_; }
  const Realisation& realisation() const { return realisation_; }

 private:
  EvaluationWithGradient evaluate_with_gradient_impl(std::span<const double> x,
                                                     bool gradient) const;
  // The two halves of it, each writing its rows of `out` (and their Jacobians when `gradient`):
  // f2 (Eq. 11 per slot, averaged) with the speed limits C2/C3 and the transmit energy C5; f1
  // (Eq. 10, averaged) with the interference limits C6/C7 of each slot.
  void add_motion_terms(std::span<const double> x, std::span<const SsmcmopSlot> per_slot,
                        bool gradient, EvaluationWithGradient& out) const;
  void add_radio_terms(std::span<const double> x, std::span<const SsmcmopSlot> per_slot,
                       bool gradient, EvaluationWithGradient& out) const;

  Scenario scenario_;
  Realisation realisation_;
  double backoff_db_ = 0.0;
  LinkConstants links_;
  double floor_w_;  // added to the interference of C6/C7 (see the .cpp)
  std::size_t slots_, uavs_;
};

}  // namespace ssmc::problem
