#include "ssmc/problem/ssmcmop.hpp"

#include <cmath>

#include "ssmc/power_bound.hpp"
#include "ssmc/uav_energy.hpp"
#include "ssmc/uav_power.hpp"
#include "ssmc/units.hpp"
#include "ssmcmop_radio.hpp"

namespace ssmc::problem {

using namespace ssmcmop_detail;

Ssmcmop::Ssmcmop(const Scenario& scenario, std::uint64_t seed)
    : Ssmcmop(scenario, RealisationFactory(scenario).make(seed)) {}

Ssmcmop::Ssmcmop(const Scenario& scenario, Realisation realisation, double interference_backoff_db)
    : scenario_(scenario),
      realisation_(std::move(realisation)),
      backoff_db_(interference_backoff_db),
      links_(scenario_),
      floor_w_(kInterferenceFloorShare *
               units::dbm_to_watt(scenario_.radio.interference_limit_dbm - backoff_db_)),
      slots_(scenario_.slot_count()),
      uavs_(scenario_.uavs.size()) {}

std::size_t Ssmcmop::inequality_count() const {
  return 2 * slots_ * uavs_ + uavs_ + slots_ * (scenario_.alices.size() + scenario_.eves.size());
}

JacobianPattern Ssmcmop::inequality_jacobian_pattern() const {
  JacobianPattern p;
  auto add = [&](std::size_t row, std::size_t col) {
    p.rows.push_back(row);
    p.cols.push_back(col);
  };
  const std::size_t na = scenario_.alices.size(), ne = scenario_.eves.size();
  const std::size_t speed_v0 = slots_ * uavs_, c5_0 = 2 * slots_ * uavs_;
  const std::size_t c6_0 = c5_0 + uavs_, c7_0 = c6_0 + slots_ * na;
  for (std::size_t t = 1; t <= slots_; ++t)
    for (std::size_t u = 0; u < uavs_; ++u) {
      const std::size_t i = index(t, u, uavs_), row = (t - 1) * uavs_ + u;
      add(row, i);
      add(row, i + 1);
      add(speed_v0 + row, i + 2);
      add(c5_0 + u, i + 3);
      if (t == 1) continue;
      const std::size_t j = index(t - 1, u, uavs_);
      add(row, j);
      add(row, j + 1);
      add(speed_v0 + row, j + 2);
    }
  for (std::size_t t = 1; t <= slots_; ++t)
    for (std::size_t u = 0; u < uavs_; ++u)
      for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t col = index(t, u, uavs_) + k;
        for (std::size_t v = 0; v < na; ++v) add(c6_0 + (t - 1) * na + v, col);
        for (std::size_t v = 0; v < ne; ++v) add(c7_0 + (t - 1) * ne + v, col);
      }
  return p;
}

Bounds Ssmcmop::bounds() const {
  const auto& reg = scenario_.region;
  Bounds b;
  for (std::size_t k = 0; k < slots_ * uavs_; ++k) {
    b.lower.insert(b.lower.end(),
                   {reg.x_min_m, reg.y_min_m, reg.z_min_m, scenario_.uav.power_min_dbm});
    b.upper.insert(b.upper.end(),
                   {reg.x_max_m, reg.y_max_m, reg.z_max_m, scenario_.uav.power_max_dbm});
  }
  return b;
}

std::vector<SsmcmopSlot> Ssmcmop::slots(std::span<const double> x) const {
  const Scenario& s = scenario_;
  std::vector<SsmcmopSlot> out;
  std::vector<double> previous_vf(uavs_, 0.0);
  for (std::size_t t = 1; t <= slots_; ++t) {
    std::vector<Eigen::Vector3d> pos;
    std::vector<double> p_dbm;
    SsmcmopSlot slot;
    for (std::size_t u = 0; u < uavs_; ++u) {
      const std::size_t i = index(t, u, uavs_);
      pos.emplace_back(x[i], x[i + 1], x[i + 2]);
      p_dbm.push_back(x[i + 3]);
      const Eigen::Vector3d before =
          t == 1 ? realisation_.uav_start[u]
                 : Eigen::Vector3d(x[index(t - 1, u, uavs_)], x[index(t - 1, u, uavs_) + 1],
                                   x[index(t - 1, u, uavs_) + 2]);
      const Eigen::Vector3d d = pos.back() - before;
      const SlotMotion motion{d.x(), d.y(), d.z()};
      slot.energy_j += slot_energy_j(s.propulsion, s.uav, s.time.slot_s, motion, previous_vf[u]);
      previous_vf[u] = forward_speed_mps(motion, s.time.slot_s);
    }
    const SlotRadio<double> radio = slot_radio(s, links_, realisation_, floor_w_, t, pos, p_dbm);
    slot.secrecy_rate_bps_hz = radio.secrecy;
    for (double j : radio.jamming_alice_dbm)
      slot.c6_margin_db.push_back(s.radio.interference_limit_dbm - j);
    for (double j : radio.jamming_eve_dbm)
      slot.c7_margin_db.push_back(s.radio.interference_limit_dbm - j);
    out.push_back(std::move(slot));
  }
  return out;
}

Evaluation Ssmcmop::evaluate(std::span<const double> x) const {
  return evaluate_with_gradient_impl(x, false).value;
}

EvaluationWithGradient Ssmcmop::evaluate_with_gradient(std::span<const double> x) const {
  return evaluate_with_gradient_impl(x, true);
}

EvaluationWithGradient Ssmcmop::evaluate_with_gradient_impl(std::span<const double> x,
                                                            bool gradient) const {
  const std::size_t n = dimension();
  EvaluationWithGradient out;
  out.value.objectives.assign(2, 0.0);
  out.value.inequalities.assign(inequality_count(), 0.0);
  if (gradient) {
    out.objective_jacobian = Eigen::MatrixXd::Zero(2, static_cast<Eigen::Index>(n));
    out.inequality_jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(inequality_count()),
                                                    static_cast<Eigen::Index>(n));
  }
  const std::vector<SsmcmopSlot> per_slot = slots(x);
  add_motion_terms(x, per_slot, gradient, out);
  add_radio_terms(x, per_slot, gradient, out);
  return out;
}

void Ssmcmop::add_motion_terms(std::span<const double> x, std::span<const SsmcmopSlot> per_slot,
                               bool gradient, EvaluationWithGradient& out) const {
  const Scenario& s = scenario_;
  const double dt = s.time.slot_s;
  const double T = static_cast<double>(slots_);
  auto& g = out.value.inequalities;
  const std::size_t speed_h0 = 0, speed_v0 = slots_ * uavs_, c5_0 = 2 * slots_ * uavs_;
  const double h2 = std::pow(s.uav.max_horizontal_speed_mps * dt, 2);
  const double v2 = std::pow(s.uav.max_vertical_speed_mps * dt, 2);
  const double e0 = s.uav.energy_budget_j;
  // Objective f2 and the motion constraints.
  double f2 = 0.0;
  for (const auto& slot : per_slot) f2 += slot.energy_j;
  out.value.objectives[1] = f2 / T;
  for (std::size_t t = 1; t <= slots_; ++t) {
    for (std::size_t u = 0; u < uavs_; ++u) {
      const std::size_t i = index(t, u, uavs_);
      const bool first = (t == 1);
      const std::size_t j = first ? 0 : index(t - 1, u, uavs_);
      const Eigen::Vector3d before =
          first ? realisation_.uav_start[u] : Eigen::Vector3d(x[j], x[j + 1], x[j + 2]);
      const double dx = x[i] - before.x(), dy = x[i + 1] - before.y(), dz = x[i + 2] - before.z();
      const std::size_t row_h = speed_h0 + (t - 1) * uavs_ + u;
      const std::size_t row_v = speed_v0 + (t - 1) * uavs_ + u;
      g[row_h] = (dx * dx + dy * dy) / h2 - 1.0;
      g[row_v] = dz * dz / v2 - 1.0;
      const double p_w = uav_transmit_power_w(s.uav, x[i + 3]);
      g[c5_0 + u] += p_w * dt / e0;
      if (!gradient) continue;
      auto& J = out.inequality_jacobian;
      auto& F = out.objective_jacobian;
      J(row_h, i) = 2 * dx / h2;
      J(row_h, i + 1) = 2 * dy / h2;
      J(row_v, i + 2) = 2 * dz / v2;
      J(c5_0 + u, i + 3) = p_w * kLn10 / 10.0 * dt / e0;
      // d/dV² of the propulsion power, by AutoDiff in one variable.
      Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>> vh2((dx * dx + dy * dy) / (dt * dt), 1, 0);
      const double dp_dv2 =
          propulsion_power_from_speed_squared_w(s.propulsion, vh2).derivatives()(0);
      const double dE_ddx = dp_dv2 * dt * 2 * dx / (dt * dt) / T;
      const double dE_ddy = dp_dv2 * dt * 2 * dy / (dt * dt) / T;
      F(1, i) += dE_ddx;
      F(1, i + 1) += dE_ddy;
      if (!first) {
        J(row_h, j) = -2 * dx / h2;
        J(row_h, j + 1) = -2 * dy / h2;
        J(row_v, j + 2) = -2 * dz / v2;
        F(1, j) -= dE_ddx;
        F(1, j + 1) -= dE_ddy;
      }
      if (t == slots_) {
        // Kinetic energy telescopes to ½ m v_f[T]², potential to m g (z[T] - z[0]).
        const double m = s.uav.mass_kg;
        const double k = m / (dt * dt) / T;
        F(1, i) += k * dx;
        F(1, i + 1) += k * dy;
        F(1, i + 2) += k * dz + m * s.uav.gravity_mps2 / T;
        if (!first) {
          F(1, j) -= k * dx;
          F(1, j + 1) -= k * dy;
          F(1, j + 2) -= k * dz;
        }
      }
    }
  }
  for (std::size_t u = 0; u < uavs_; ++u) g[c5_0 + u] -= 1.0;
}

void Ssmcmop::add_radio_terms(std::span<const double> x, std::span<const SsmcmopSlot> per_slot,
                              bool gradient, EvaluationWithGradient& out) const {
  const Scenario& s = scenario_;
  const double T = static_cast<double>(slots_);
  const std::size_t na = s.alices.size(), ne = s.eves.size();
  auto& g = out.value.inequalities;
  const std::size_t c6_0 = 2 * slots_ * uavs_ + uavs_, c7_0 = c6_0 + slots_ * na;
  // Objective f1 and C6/C7: AutoDiff over the 4U variables of each slot.
  double f1 = 0.0;
  for (std::size_t t = 1; t <= slots_; ++t) {
    std::vector<std::size_t> base;
    for (std::size_t u = 0; u < uavs_; ++u) base.push_back(index(t, u, uavs_));
    std::vector<double> jam_a(na), jam_e(ne);
    if (!gradient) {
      const SsmcmopSlot& slot = per_slot[t - 1];
      f1 += slot.secrecy_rate_bps_hz;
      for (std::size_t v = 0; v < na; ++v)
        jam_a[v] = s.radio.interference_limit_dbm - slot.c6_margin_db[v];
      for (std::size_t v = 0; v < ne; ++v)
        jam_e[v] = s.radio.interference_limit_dbm - slot.c7_margin_db[v];
    } else {
      const int local = static_cast<int>(4 * uavs_);
      std::vector<Eigen::Matrix<Ad, 3, 1>> pos;
      std::vector<Ad> p_dbm;
      for (std::size_t u = 0; u < uavs_; ++u) {
        const std::size_t i = base[u];
        const int l = static_cast<int>(4 * u);
        pos.emplace_back(Ad(x[i], local, l), Ad(x[i + 1], local, l + 1),
                         Ad(x[i + 2], local, l + 2));
        p_dbm.emplace_back(x[i + 3], local, l + 3);
      }
      const SlotRadio<Ad> radio = slot_radio(s, links_, realisation_, floor_w_, t, pos, p_dbm);
      f1 += radio.secrecy.value();
      auto scatter = [&](Eigen::MatrixXd& M, std::size_t row, const Ad& v, double scale) {
        if (v.derivatives().size() == 0) return;
        for (std::size_t u = 0; u < uavs_; ++u)
          for (int k = 0; k < 4; ++k)
            M(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(base[u] + k)) +=
                scale * v.derivatives()(static_cast<Eigen::Index>(4 * u + k));
      };
      scatter(out.objective_jacobian, 0, radio.secrecy, -1.0 / T);
      for (std::size_t v = 0; v < na; ++v) {
        jam_a[v] = radio.jamming_alice_dbm[v].value();
        scatter(out.inequality_jacobian, c6_0 + (t - 1) * na + v, radio.jamming_alice_dbm[v], 0.1);
      }
      for (std::size_t v = 0; v < ne; ++v) {
        jam_e[v] = radio.jamming_eve_dbm[v].value();
        scatter(out.inequality_jacobian, c7_0 + (t - 1) * ne + v, radio.jamming_eve_dbm[v], 0.1);
      }
    }
    const double limit_dbm = s.radio.interference_limit_dbm - backoff_db_;
    for (std::size_t v = 0; v < na; ++v) g[c6_0 + (t - 1) * na + v] = (jam_a[v] - limit_dbm) / 10.0;
    for (std::size_t v = 0; v < ne; ++v) g[c7_0 + (t - 1) * ne + v] = (jam_e[v] - limit_dbm) / 10.0;
  }
  out.value.objectives[0] = -f1 / T;
}

double Ssmcmop::power_bound_dbm(std::size_t t, std::size_t uav, const Eigen::Vector3d& p) const {
  const Scenario& s = scenario_;
  const std::size_t na = s.alices.size(), ne = s.eves.size();
  const double bound =
      interference_power_bound_dbm(s, na, ne, backoff_db_, [&](Victim victim, std::size_t v) {
        return victim == Victim::alice
                   ? u2v_power_gain(s.u2v, (p - realisation_.alice_position(v, t)).norm(),
                                    realisation_.u2v_alice[t - 1][uav * na + v])
                   : u2v_power_gain(s.u2v, (p - realisation_.eve_position(v, t)).norm(),
                                    realisation_.u2v_eve[t - 1][uav * ne + v]);
      });
  // A hair (1e-4 dB) inside the bound, so that the point stays feasible with the 1e-6 floor of
  // the interference (at most 4.3e-6 dB) added.
  return std::max(bound - 1e-4, s.uav.power_min_dbm);
}

std::vector<double> Ssmcmop::hover_decision() const {
  std::vector<double> x(dimension());
  for (std::size_t t = 1; t <= slots_; ++t)
    for (std::size_t u = 0; u < uavs_; ++u) {
      const std::size_t i = index(t, u, uavs_);
      const Eigen::Vector3d& p = realisation_.uav_start[u];
      x[i] = p.x();
      x[i + 1] = p.y();
      x[i + 2] = p.z();
      x[i + 3] = power_bound_dbm(t, u, p);
    }
  return x;
}

}  // namespace ssmc::problem
