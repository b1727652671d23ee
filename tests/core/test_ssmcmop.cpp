#include <catch2/catch.hpp>
#include <cmath>

#include "ssmc/episode.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/replay.hpp"
#include "ssmc/trajectory_io.hpp"

using ssmc::problem::Problem;
using ssmc::problem::Ssmcmop;

TEST_CASE("SSMCMOP: sizes, bounds and the generic wrapper", "[ssmcmop]") {
  const Problem p(Ssmcmop(ssmc::default_scenario(), 1));
  CHECK(p.dimension() == 160);
  CHECK(p.objective_count() == 2);
  CHECK(p.inequality_count() == 40 + 40 + 1 + 40 + 40);
  CHECK(p.has_gradient());
  CHECK(p.bounds().lower[2] == 50.0);
  CHECK(p.bounds().upper[3] == 20.0);
}

TEST_CASE("SSMCMOP agrees with the environment on the played trajectory", "[ssmcmop][env]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  for (const char* policy : {"greedy", "random", "hover"}) {
    const auto e = ssmc::run_policy_episode(s, policy, 7);
    if (e.out_of_region_slots > 0) continue;  // clipping changes the played moves
    const Ssmcmop p(s, 7);
    INFO(policy);
    CHECK(p.f1(e.decision_vector) == Approx(e.f1_secrecy_bps_hz).epsilon(1e-10));
    CHECK(p.f2(e.decision_vector) == Approx(e.f2_energy_j).epsilon(1e-10));
    const auto v = p.evaluate(e.decision_vector);
    std::size_t c7 = 0;
    for (std::size_t t = 0; t < 40; ++t) c7 += v.inequalities[121 + t] > 0.0;
    CHECK(c7 == e.c7_violations);
  }
}

TEST_CASE("SSMCMOP gradient matches central finite differences at random points", "[ssmcmop]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  const Problem p(Ssmcmop(s, 3));
  ssmc::Rng rng(21);
  const auto& b = p.bounds();
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<double> x(p.dimension());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = rng.uniform(b.lower[i] + 1.0, b.upper[i] - 1.0);
    const auto exact = p.evaluate_with_gradient(x);
    Eigen::MatrixXd stacked(exact.objective_jacobian.rows() + exact.inequality_jacobian.rows(),
                            p.dimension());
    stacked << exact.objective_jacobian, exact.inequality_jacobian;
    const Eigen::MatrixXd numeric = ssmc::problem::finite_difference_jacobian(p, x, 1e-6);
    // Compare row by row relative to each row's scale (the [.]^+ kink is measure-zero).
    for (Eigen::Index r = 0; r < stacked.rows(); ++r) {
      const double scale = 1.0 + numeric.row(r).cwiseAbs().maxCoeff();
      INFO("trial " << trial << " row " << r);
      REQUIRE((stacked.row(r) - numeric.row(r)).cwiseAbs().maxCoeff() < 1e-5 * scale);
    }
    // The values are those of evaluate().
    const auto value = p.evaluate(x);
    CHECK(value.objectives == exact.value.objectives);
  }
}

TEST_CASE("SSMCMOP gradient at hover is finite (smooth propulsion power in V²)", "[ssmcmop]") {
  const Ssmcmop p(ssmc::default_scenario(), 4);
  const auto x = p.hover_decision();
  const auto g = p.evaluate_with_gradient(x);
  CHECK(g.objective_jacobian.allFinite());
  CHECK(g.inequality_jacobian.allFinite());
  CHECK(p.f2(x) == Approx(168.4842).margin(1e-3));
}

TEST_CASE("SSMCMOP: replaying a decision vector through the environment gives the same f1, f2",
          "[ssmcmop][env]") {
  const ssmc::Scenario s = ssmc::default_scenario();
  const Ssmcmop p(s, 9);
  const auto x = p.hover_decision();
  const auto e = ssmc::replay_decision(s, 9, x, "hover-bound");
  CHECK(e.f1_secrecy_bps_hz == Approx(p.f1(x)).epsilon(1e-9));
  CHECK(e.f2_energy_j == Approx(p.f2(x)).epsilon(1e-9));
  // The realised bound holds C6 and C7 exactly wherever it is above P_min.
  for (const auto& slot : e.slots)
    if (slot.uav_power_dbm[0] > s.uav.power_min_dbm + 1e-9) {
      CHECK(slot.c7_margin_db[0] >= -1e-9);
      CHECK(slot.c6_margin_db[0] >= -1e-9);
    }
}

namespace {
// Every entry outside the declared pattern is exactly zero in the dense Jacobian (AutoDiff) and in
// central finite differences, and every entry the pattern lists is nonzero at some point.
void check_pattern_covers_jacobian(const Problem& p, std::uint64_t rng_seed) {
  const auto& pattern = p.inequality_jacobian_pattern();
  Eigen::MatrixXi listed = Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(p.inequality_count()),
                                                 static_cast<Eigen::Index>(p.dimension()));
  for (std::size_t k = 0; k < pattern.size(); ++k)
    listed(static_cast<Eigen::Index>(pattern.rows[k]), static_cast<Eigen::Index>(pattern.cols[k])) =
        1;
  Eigen::MatrixXi seen_nonzero = Eigen::MatrixXi::Zero(listed.rows(), listed.cols());
  ssmc::Rng rng(rng_seed);
  const auto& b = p.bounds();
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> x(p.dimension());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = rng.uniform(b.lower[i] + 1.0, b.upper[i] - 1.0);
    const Eigen::MatrixXd J = p.evaluate_with_gradient(x).inequality_jacobian;
    const Eigen::MatrixXd numeric =
        ssmc::problem::finite_difference_jacobian(p, x, 1e-6)
            .bottomRows(static_cast<Eigen::Index>(p.inequality_count()));
    for (Eigen::Index r = 0; r < J.rows(); ++r)
      for (Eigen::Index c = 0; c < J.cols(); ++c) {
        if (listed(r, c) == 0) {
          INFO("entry (" << r << ", " << c << ") outside the pattern");
          REQUIRE(J(r, c) == 0.0);
          REQUIRE(std::abs(numeric(r, c)) < 1e-9);
        } else if (J(r, c) != 0.0) {
          seen_nonzero(r, c) = 1;
        }
      }
  }
  CHECK(seen_nonzero.sum() == listed.sum());
}
}  // namespace

TEST_CASE("SSMCMOP: the sparse inequality Jacobian pattern holds every nonzero", "[ssmcmop]") {
  const Problem p(Ssmcmop(ssmc::default_scenario(), 6));
  // The counts of the slot structure: 4 T - 2 horizontal-speed, 2 T - 1 vertical-speed, T C5,
  // 4 T C6 and 4 T C7 entries for T = 40, one UAV, Alice and Eve.
  CHECK(p.inequality_jacobian_pattern().size() == 158 + 79 + 40 + 160 + 160);
  check_pattern_covers_jacobian(p, 17);
}

TEST_CASE("problem: a pattern entry outside the Jacobian or listed twice is refused", "[problem]") {
  using ssmc::problem::check_pattern;
  using ssmc::problem::JacobianPattern;
  CHECK_THROWS_WITH(check_pattern(JacobianPattern{{0, 3}, {1, 0}}, 3, 2, "p"),
                    Catch::Contains("entry (3, 0) lies outside the 3 x 2 Jacobian"));
  CHECK_THROWS_WITH(check_pattern(JacobianPattern{{1, 1}, {0, 0}}, 3, 2, "p"),
                    Catch::Contains("entry (1, 0) is listed twice"));
  CHECK(ssmc::problem::dense_pattern(3, 2).size() == 6);
}

namespace {
// Gradient of  w . f + l . g  from the exact Jacobians.
Eigen::VectorXd lagrangian_gradient(const Problem& p, const std::vector<double>& x,
                                    const Eigen::VectorXd& w, const Eigen::VectorXd& l) {
  const auto e = p.evaluate_with_gradient(x);
  return e.objective_jacobian.transpose() * w + e.inequality_jacobian.transpose() * l;
}
}  // namespace

TEST_CASE("SSMCMOP: the Lagrangian Hessian equals differences of the exact gradient",
          "[ssmcmop][hessian]") {
  const Problem p(Ssmcmop(ssmc::default_scenario(), 6));
  REQUIRE(p.has_hessian());
  // The slot structure: a 4 x 4 lower triangle per slot and five couplings per later slot.
  const auto& pattern = p.lagrangian_hessian_pattern();
  CHECK(pattern.size() == 40 * 10 + 39 * 5);
  ssmc::Rng rng(29);
  const auto& b = p.bounds();
  const auto n = static_cast<Eigen::Index>(p.dimension());
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> x(p.dimension());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = rng.uniform(b.lower[i] + 1.0, b.upper[i] - 1.0);
    Eigen::VectorXd w(2), l(static_cast<Eigen::Index>(p.inequality_count()));
    for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = rng.uniform(0.1, 1.0);
    for (Eigen::Index i = 0; i < l.size(); ++i) l(i) = rng.uniform(0.0, 2.0);
    const std::vector<double> values =
        p.lagrangian_hessian(x, std::vector<double>(w.data(), w.data() + 2),
                             std::vector<double>(l.data(), l.data() + l.size()));
    Eigen::MatrixXd exact = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXi listed = Eigen::MatrixXi::Zero(n, n);
    for (std::size_t k = 0; k < pattern.size(); ++k) {
      const auto r = static_cast<Eigen::Index>(pattern.rows[k]);
      const auto c = static_cast<Eigen::Index>(pattern.cols[k]);
      exact(r, c) = exact(c, r) = values[k];
      listed(r, c) = listed(c, r) = 1;
    }
    Eigen::MatrixXd numeric(n, n);
    std::vector<double> probe = x;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      const double h = 1e-5 * std::max(1.0, std::abs(x[ju]));
      probe[ju] = x[ju] + h;
      const Eigen::VectorXd plus = lagrangian_gradient(p, probe, w, l);
      probe[ju] = x[ju] - h;
      const Eigen::VectorXd minus = lagrangian_gradient(p, probe, w, l);
      probe[ju] = x[ju];
      numeric.col(j) = (plus - minus) / (2.0 * h);
    }
    for (Eigen::Index r = 0; r < n; ++r) {
      const double scale = 1.0 + numeric.row(r).cwiseAbs().maxCoeff();
      for (Eigen::Index c = 0; c < n; ++c) {
        INFO("trial " << trial << " entry (" << r << ", " << c << ") listed " << listed(r, c)
                      << ": exact " << exact(r, c) << ", differences " << numeric(r, c));
        REQUIRE(std::abs(exact(r, c) - numeric(r, c)) < 1e-5 * scale);
      }
    }
  }
}

TEST_CASE("problem: a Hessian pattern entry above the diagonal is refused", "[problem]") {
  using ssmc::problem::check_hessian_pattern;
  using ssmc::problem::HessianPattern;
  CHECK_THROWS_WITH(check_hessian_pattern(HessianPattern{{0, 1}, {1, 0}}, 2, "p"),
                    Catch::Contains("entry (0, 1) lies above the diagonal"));
  CHECK_THROWS_WITH(check_hessian_pattern(HessianPattern{{2}, {0}}, 2, "p"),
                    Catch::Contains("lies outside the 2 x 2 Hessian"));
  CHECK_NOTHROW(check_hessian_pattern(HessianPattern{{0, 1, 1}, {0, 0, 1}}, 2, "p"));
}
