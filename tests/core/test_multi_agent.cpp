// Several UAVs and several eavesdroppers: jamming powers add, secrecy against the strongest Eve.
#include <catch2/catch.hpp>
#include <cmath>

#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/units.hpp"

namespace {
ssmc::Scenario two_uavs_two_eves(bool same_place) {
  ssmc::Scenario s = ssmc::default_scenario();
  ssmc::UavStart a;
  a.random_start = false;
  a.x_m = 40;
  a.y_m = 30;
  a.z_m = 60;
  ssmc::UavStart b = a;
  if (!same_place) b.x_m = 10;
  s.uavs = {a, b};
  ssmc::VesselSpec eve2;
  eve2.start_x_m = 10;
  eve2.start_y_m = 10;
  eve2.route_x_m = {70};
  eve2.route_y_m = {10};
  s.eves.push_back(eve2);
  return s;
}
}  // namespace

TEST_CASE("multi-UAV: one action block per UAV and the sizes follow the counts", "[env][multi]") {
  ssmc::env::SsmcEnv env(two_uavs_two_eves(false));
  CHECK(env.action_size() == 8);
  CHECK(env.observation_size() == 12 * 3 + 7 * 2 + 3);
  env.reset(1);
  const auto s = env.step(std::vector<double>{0.5, 0, 0, 0, -0.5, 0, 0, 0});
  CHECK(s.info.uav_position[0].x() == Approx(50.0));
  CHECK(s.info.uav_position[1].x() == Approx(0.0));
  CHECK(s.info.rate_eve_bps_hz.size() == 2);
  CHECK(s.info.c7_margin_db.size() == 2);
  CHECK(s.info.energy_j == Approx(s.info.uav_energy_j[0] + s.info.uav_energy_j[1]));
}

TEST_CASE("multi-UAV: jamming powers add", "[env][multi]") {
  // Two co-located UAVs at equal power: each vessel receives the sum of the two links (their fading
  // draws differ); silencing one (P_min is -100 dBm here) leaves the other's share.
  ssmc::Scenario s = two_uavs_two_eves(true);
  s.uav.power_min_dbm = -100.0;
  ssmc::env::SsmcEnv both(s), one(s);
  both.reset(5);
  one.reset(5);
  const auto sb = both.step(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1});
  const auto so = one.step(std::vector<double>{0, 0, 0, 1, 0, 0, 0, -1});
  const auto& r = both.realisation();
  const std::size_t ne = 2;
  for (std::size_t v = 0; v < ne; ++v) {
    const double d = (sb.info.uav_position[0] - sb.info.eve_position[v]).norm();
    const double g0 = ssmc::u2v_power_gain(s.u2v, d, r.u2v_eve[0][0 * ne + v]);
    const double g1 = ssmc::u2v_power_gain(s.u2v, d, r.u2v_eve[0][1 * ne + v]);
    const double k = ssmc::units::dbm_to_watt(20.0) * ssmc::units::db_to_linear(16.0);
    CHECK(ssmc::units::dbm_to_watt(sb.info.interference_eve_dbm[v]) == Approx(k * (g0 + g1)));
    CHECK(ssmc::units::dbm_to_watt(so.info.interference_eve_dbm[v]) ==
          Approx(k * g0 + ssmc::units::dbm_to_watt(-100.0) * ssmc::units::db_to_linear(16.0) * g1));
  }
}

TEST_CASE("multi-Eve: the secrecy rate is taken against the strongest eavesdropper",
          "[env][multi]") {
  ssmc::env::SsmcEnv env(two_uavs_two_eves(false));
  env.reset(2);
  ssmc::Rng rng(2);
  for (int t = 0; t < 40; ++t) {
    std::vector<double> a(8);
    for (double& x : a) x = rng.uniform(-1, 1);
    const auto s = env.step(a);
    const double strongest = std::max(s.info.rate_eve_bps_hz[0], s.info.rate_eve_bps_hz[1]);
    CHECK(s.info.secrecy_rate_bps_hz ==
          Approx(std::max(0.0, s.info.rate_alice_bps_hz[0] - strongest)).margin(1e-12));
  }
}

TEST_CASE("multi-UAV SSMCMOP: dimension 4TU and gradient consistent with values",
          "[ssmcmop][multi]") {
  const ssmc::problem::Problem p(ssmc::problem::Ssmcmop(two_uavs_two_eves(false), 3));
  CHECK(p.dimension() == 4 * 40 * 2);
  CHECK(p.inequality_count() == 2 * 40 * 2 + 2 + 40 * 1 + 40 * 2);
  ssmc::Rng rng(4);
  std::vector<double> x(p.dimension());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = rng.uniform(p.bounds().lower[i] + 1, p.bounds().upper[i] - 1);
  const auto exact = p.evaluate_with_gradient(x);
  const Eigen::MatrixXd numeric = ssmc::problem::finite_difference_jacobian(p, x, 1e-6);
  Eigen::MatrixXd stacked(numeric.rows(), numeric.cols());
  stacked << exact.objective_jacobian, exact.inequality_jacobian;
  for (Eigen::Index r = 0; r < stacked.rows(); ++r)
    REQUIRE((stacked.row(r) - numeric.row(r)).cwiseAbs().maxCoeff() <
            1e-5 * (1.0 + numeric.row(r).cwiseAbs().maxCoeff()));
}

TEST_CASE("multi-UAV SSMCMOP: the sparse Jacobian pattern covers the coupling of UAVs in a slot",
          "[ssmcmop][multi]") {
  const ssmc::problem::Problem p(ssmc::problem::Ssmcmop(two_uavs_two_eves(false), 3));
  const auto& pattern = p.inequality_jacobian_pattern();
  // Speeds and C5 per UAV as for one UAV (twice), C6 and C7 rows see both UAVs' 8 variables.
  CHECK(pattern.size() == 2 * (158 + 79 + 40) + 40 * 1 * 8 + 40 * 2 * 8);
  ssmc::Rng rng(5);
  std::vector<double> x(p.dimension());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = rng.uniform(p.bounds().lower[i] + 1, p.bounds().upper[i] - 1);
  Eigen::MatrixXd J = p.evaluate_with_gradient(x).inequality_jacobian;
  for (std::size_t k = 0; k < pattern.size(); ++k)
    J(static_cast<Eigen::Index>(pattern.rows[k]), static_cast<Eigen::Index>(pattern.cols[k])) = 0.0;
  CHECK(J.cwiseAbs().maxCoeff() == 0.0);
}
