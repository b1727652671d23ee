// The exact Hessian of the SSMCMOP's Lagrangian (docs/solvers.md, "Exact Hessian"). With it
// Ipopt takes Newton steps instead of limited-memory quasi-Newton ones, which on this problem
// needed hundreds to thousands of iterations per point of a front.
//
// The Lagrangian  w_0 (-f1/T-mean) + w_1 f2 + sum_j l_j g_j  splits by slot:
//   * the secrecy rate (Eqs. 8-10) and the C6/C7 interference of slot t depend only on the 4U
//     variables of slot t: their second derivatives come from nested forward AutoDiff through the
//     same link budget the environment runs;
//   * the propulsion energy of slot t (Eq. 11 in V², docs/model.md) and the speed constraints
//     C1-C2 depend on the displacement d_t = p_t - p_{t-1}: a term q(d_t) has the Hessian H_q on
//     (p_t, p_t) and (p_{t-1}, p_{t-1}) and -H_q between them;
//   * the kinetic energy telescopes to ½ m |d_T|²/Δt² and the potential energy is linear in z_T;
//   * C5 is a sum of one-variable terms in the powers.
#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/uav_energy.hpp"
#include "ssmc/uav_power.hpp"
#include "ssmcmop_radio.hpp"

namespace ssmc::problem {

namespace {

// Second-order forward mode: an AutoDiff scalar whose derivatives are AutoDiff scalars. The
// derivative vectors have a fixed capacity (no heap allocation per operation, which made half of
// an Ipopt iteration with heap-sized vectors) when the slot has at most kStackVariables of them.
constexpr int kStackVariables = 16;  // 4 UAVs
template <int Capacity>
using Gradient = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, Capacity, 1>;
template <int Capacity>
using Ad1 = Eigen::AutoDiffScalar<Gradient<Capacity>>;
template <int Capacity>
using Ad2 = Eigen::AutoDiffScalar<Eigen::Matrix<Ad1<Capacity>, Eigen::Dynamic, 1, 0, Capacity, 1>>;

// Variable `index` of `count`: value x, gradient e_index at both levels.
template <int Capacity>
Ad2<Capacity> second_order_variable(double x, int count, int index) {
  Eigen::Matrix<Ad1<Capacity>, Eigen::Dynamic, 1, 0, Capacity, 1> direction(count);
  for (int k = 0; k < count; ++k)
    direction(k) = Ad1<Capacity>(k == index ? 1.0 : 0.0, Gradient<Capacity>::Zero(count));
  return {Ad1<Capacity>(x, count, index), direction};
}

// d²y / dv_a dv_b, zero where AutoDiff kept no derivative (a constant branch).
template <int Capacity>
double second_derivative(const Ad2<Capacity>& y, int a, int b) {
  if (y.derivatives().size() <= a) return 0.0;
  const auto& row = y.derivatives()(a).derivatives();
  return row.size() > b ? row(b) : 0.0;
}

template <int Capacity>
double first_derivative(const Ad2<Capacity>& y, int a) {
  return y.derivatives().size() > a ? y.derivatives()(a).value() : 0.0;
}

// Positions of the pattern's entries: per slot t the lower triangle of its 4U x 4U block, then
// (t >= 2) per UAV the coupling of (x, y, z)_t with (x, y, z)_{t-1}: xx, xy, yx, yy, zz.
class HessianLayout {
 public:
  HessianLayout(std::size_t slots, std::size_t uavs)
      : local_(4 * uavs), block_(local_ * (local_ + 1) / 2), coupling_(5 * uavs), slots_(slots) {}

  std::size_t local() const { return local_; }
  std::size_t size() const { return slots_ * block_ + (slots_ - 1) * coupling_; }
  // Slot t (1-based), local variables a, b of the slot (either order).
  std::size_t slot(std::size_t t, std::size_t a, std::size_t b) const {
    if (a < b) std::swap(a, b);
    return start(t) + a * (a + 1) / 2 + b;
  }
  // Slot t >= 2, UAV u, one of the five couplings.
  std::size_t coupling(std::size_t t, std::size_t u, std::size_t k) const {
    return start(t) + block_ + 5 * u + k;
  }

 private:
  std::size_t start(std::size_t t) const {
    return (t - 1) * block_ + (t >= 2 ? (t - 2) * coupling_ : 0);
  }
  std::size_t local_, block_, coupling_, slots_;
};

enum Coupling : std::size_t { kXX = 0, kXY = 1, kYX = 2, kYY = 3, kZZ = 4 };

// The radio terms of every slot, w_s R_sec + sum 0.1 l (I_dBm): one nested-AutoDiff pass over
// the slot's 4U variables.
template <int Capacity>
void add_radio_hessian(const Scenario& s, const LinkConstants& links,
                       const Realisation& realisation, double floor_w, const HessianLayout& layout,
                       std::size_t slots, std::size_t uavs, std::span<const double> x,
                       double w_secrecy, std::span<const double> multipliers,
                       std::vector<double>& h) {
  using Scalar = Ad2<Capacity>;
  const std::size_t na = s.alices.size(), ne = s.eves.size();
  const std::size_t c6_0 = 2 * slots * uavs + uavs, c7_0 = c6_0 + slots * na;
  const int local = static_cast<int>(layout.local());
  for (std::size_t t = 1; t <= slots; ++t) {
    std::vector<Eigen::Matrix<Scalar, 3, 1>> pos;
    std::vector<Scalar> p_dbm;
    for (std::size_t u = 0; u < uavs; ++u) {
      const std::size_t i = Ssmcmop::index(t, u, uavs);
      const int l = static_cast<int>(4 * u);
      pos.emplace_back(second_order_variable<Capacity>(x[i], local, l),
                       second_order_variable<Capacity>(x[i + 1], local, l + 1),
                       second_order_variable<Capacity>(x[i + 2], local, l + 2));
      p_dbm.push_back(second_order_variable<Capacity>(x[i + 3], local, l + 3));
    }
    const ssmcmop_detail::SlotRadio<Scalar> radio =
        ssmcmop_detail::slot_radio(s, links, realisation, floor_w, t, pos, p_dbm);
    Scalar y = radio.secrecy * w_secrecy;
    for (std::size_t v = 0; v < na; ++v)
      y += radio.jamming_alice_dbm[v] * (0.1 * multipliers[c6_0 + (t - 1) * na + v]);
    for (std::size_t v = 0; v < ne; ++v)
      y += radio.jamming_eve_dbm[v] * (0.1 * multipliers[c7_0 + (t - 1) * ne + v]);
    for (int a = 0; a < local; ++a)
      for (int b = 0; b <= a; ++b)
        h[layout.slot(t, static_cast<std::size_t>(a), static_cast<std::size_t>(b))] +=
            second_derivative(y, a, b);
  }
}

}  // namespace

HessianPattern Ssmcmop::lagrangian_hessian_pattern() const {
  const HessianLayout layout(slots_, uavs_);
  HessianPattern p;
  p.rows.resize(layout.size());
  p.cols.resize(layout.size());
  auto put = [&](std::size_t k, std::size_t row, std::size_t col) {
    p.rows[k] = row;
    p.cols[k] = col;
  };
  for (std::size_t t = 1; t <= slots_; ++t) {
    const std::size_t base = index(t, 0, uavs_);
    for (std::size_t a = 0; a < layout.local(); ++a)
      for (std::size_t b = 0; b <= a; ++b) put(layout.slot(t, a, b), base + a, base + b);
    if (t == 1) continue;
    for (std::size_t u = 0; u < uavs_; ++u) {
      const std::size_t i = index(t, u, uavs_), j = index(t - 1, u, uavs_);
      put(layout.coupling(t, u, kXX), i, j);
      put(layout.coupling(t, u, kXY), i, j + 1);
      put(layout.coupling(t, u, kYX), i + 1, j);
      put(layout.coupling(t, u, kYY), i + 1, j + 1);
      put(layout.coupling(t, u, kZZ), i + 2, j + 2);
    }
  }
  return p;
}

std::vector<double> Ssmcmop::lagrangian_hessian(std::span<const double> x,
                                                std::span<const double> objective_weights,
                                                std::span<const double> multipliers) const {
  using ssmcmop_detail::kLn10;
  const Scenario& s = scenario_;
  const HessianLayout layout(slots_, uavs_);
  std::vector<double> h(layout.size(), 0.0);
  const double dt = s.time.slot_s, T = static_cast<double>(slots_);
  const std::size_t speed_v0 = slots_ * uavs_, c5_0 = 2 * slots_ * uavs_;
  const double w_secrecy = -objective_weights[0] / T;  // objective 0 is -f1 (the slot mean)
  const double w_energy = objective_weights[1] / T;    // objective 1 is f2 (the slot mean)

  // A term q(d) of the horizontal displacement d = (x, y)_t - (x, y)_{t-1} with Hessian H, and
  // of the vertical one with second derivative hz (the start position is a constant).
  auto add_displacement = [&](std::size_t t, std::size_t u, const Eigen::Matrix2d& H, double hz) {
    const std::size_t l = 4 * u;
    for (std::size_t tt : {t, t - 1}) {
      if (tt == 0) continue;
      h[layout.slot(tt, l, l)] += H(0, 0);
      h[layout.slot(tt, l + 1, l)] += H(1, 0);
      h[layout.slot(tt, l + 1, l + 1)] += H(1, 1);
      h[layout.slot(tt, l + 2, l + 2)] += hz;
    }
    if (t == 1) return;
    h[layout.coupling(t, u, kXX)] -= H(0, 0);
    h[layout.coupling(t, u, kXY)] -= H(0, 1);
    h[layout.coupling(t, u, kYX)] -= H(1, 0);
    h[layout.coupling(t, u, kYY)] -= H(1, 1);
    h[layout.coupling(t, u, kZZ)] -= hz;
  };

  const double h2 = std::pow(s.uav.max_horizontal_speed_mps * dt, 2);
  const double v2 = std::pow(s.uav.max_vertical_speed_mps * dt, 2);
  const double e0 = s.uav.energy_budget_j;
  for (std::size_t t = 1; t <= slots_; ++t)
    for (std::size_t u = 0; u < uavs_; ++u) {
      const std::size_t i = index(t, u, uavs_);
      const Eigen::Vector3d before =
          t == 1 ? realisation_.uav_start[u]
                 : Eigen::Vector3d(x[index(t - 1, u, uavs_)], x[index(t - 1, u, uavs_) + 1],
                                   x[index(t - 1, u, uavs_) + 2]);
      const double dx = x[i] - before.x(), dy = x[i + 1] - before.y();
      const std::size_t row = (t - 1) * uavs_ + u;
      // C1-C2: (dx² + dy²)/h2 - 1 and dz²/v2 - 1.
      add_displacement(t, u, Eigen::Matrix2d::Identity() * (2.0 * multipliers[row] / h2),
                       2.0 * multipliers[speed_v0 + row] / v2);
      // Propulsion energy Δt P(V²), V² = |d|²/Δt²: P'' ∇V² ∇V²ᵀ + P' ∇²V².
      const Ad2<1> vh2 = second_order_variable<1>((dx * dx + dy * dy) / (dt * dt), 1, 0);
      const Ad2<1> power = propulsion_power_from_speed_squared_w(s.propulsion, vh2);
      const double dp = first_derivative(power, 0), ddp = second_derivative(power, 0, 0);
      const Eigen::Vector2d grad_v2(2.0 * dx / (dt * dt), 2.0 * dy / (dt * dt));
      Eigen::Matrix2d energy = dt * (ddp * grad_v2 * grad_v2.transpose() +
                                     dp * (2.0 / (dt * dt)) * Eigen::Matrix2d::Identity());
      double energy_z = 0.0;
      if (t == slots_) {  // the telescoped kinetic energy ½ m |d_T|²/Δt²
        const double k = s.uav.mass_kg / (dt * dt);
        energy += k * Eigen::Matrix2d::Identity();
        energy_z = k;
      }
      add_displacement(t, u, w_energy * energy, w_energy * energy_z);
      // C5: the transmit power (0 W at the floor) is exponential in the dBm variable.
      const double p_w = uav_transmit_power_w(s.uav, x[i + 3]);
      h[layout.slot(t, 4 * u + 3, 4 * u + 3)] +=
          multipliers[c5_0 + u] * p_w * (kLn10 / 10.0) * (kLn10 / 10.0) * dt / e0;
    }

  if (layout.local() <= static_cast<std::size_t>(kStackVariables)) {
    add_radio_hessian<kStackVariables>(s, links_, realisation_, floor_w_, layout, slots_, uavs_, x,
                                       w_secrecy, multipliers, h);
  } else {
    add_radio_hessian<Eigen::Dynamic>(s, links_, realisation_, floor_w_, layout, slots_, uavs_, x,
                                      w_secrecy, multipliers, h);
  }
  return h;
}

}  // namespace ssmc::problem
