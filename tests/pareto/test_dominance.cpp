#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "random_fronts.hpp"
#include "ssmc/pareto/dominance.hpp"
#include "ssmc/pareto/hypervolume.hpp"
#include "ssmc/pareto/indicators.hpp"

using namespace ssmc::pareto;
using namespace ssmc::pareto::testing;

namespace {
std::vector<std::size_t> brute_force_non_dominated(const PointSet& p) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool dominated = false;
    for (std::size_t k = 0; k < p.size() && !dominated; ++k) dominated = dominates(p[k], p[i]);
    if (!dominated) kept.push_back(i);
  }
  return kept;
}

// Rounds coordinates to a coarse grid so that ties and duplicates occur.
PointSet coarse(const PointSet& p) {
  PointSet out(p.dimension());
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<double> row(p[i].begin(), p[i].end());
    for (auto& x : row) x = std::round(x * 8.0) / 8.0;
    out.push_back(row);
  }
  return out;
}
}  // namespace

TEST_CASE("Dominance follows the direction of each objective", "[pareto][dominance]") {
  const std::vector<Direction> ssmc = {Direction::maximise, Direction::minimise};
  // more secrecy for less energy dominates
  CHECK(dominates(std::vector<double>{3.0, 100.0}, std::vector<double>{2.0, 120.0}, ssmc));
  CHECK_FALSE(dominates(std::vector<double>{2.0, 120.0}, std::vector<double>{3.0, 100.0}, ssmc));
  CHECK_FALSE(dominates(std::vector<double>{3.0, 130.0}, std::vector<double>{2.0, 120.0}, ssmc));
  CHECK_FALSE(dominates(std::vector<double>{3.0, 100.0}, std::vector<double>{3.0, 100.0}, ssmc));
  CHECK(dominates(std::vector<double>{3.0, 99.0}, std::vector<double>{3.0, 100.0}, ssmc));
  CHECK_THROWS_AS(dominates(std::vector<double>{1.0}, std::vector<double>{1.0, 2.0}, ssmc),
                  std::invalid_argument);
  CHECK(dominates(std::vector<double>{1, 2}, std::vector<double>{2, 2}));
  CHECK(weakly_dominates(std::vector<double>{2, 2}, std::vector<double>{2, 2}));
}

TEST_CASE("Non-dominated filters agree with brute force, ties and duplicates included",
          "[pareto][dominance]") {
  for (std::size_t d : {1u, 2u, 3u, 4u, 5u}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      INFO("dimension " << d << ", seed " << seed);
      const PointSet cloud = coarse(random_cloud(d, 300, seed));
      CHECK(non_dominated_indices(cloud) == brute_force_non_dominated(cloud));
      const PointSet front = coarse(random_front(d, 200, seed, 100));
      CHECK(non_dominated_indices(front) == brute_force_non_dominated(front));
    }
  }
  const PointSet p = PointSet::from_rows({{1, 3}, {2, 2}, {1, 3}, {3, 1}, {2, 3}, {3, 3}});
  CHECK(non_dominated_indices_2d(p) == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK_THROWS_AS(non_dominated_indices_2d(PointSet(3)), std::invalid_argument);
}

TEST_CASE(
    "Non-dominated sorting gives fronts in which each point is dominated only by earlier "
    "fronts",
    "[pareto][dominance]") {
  for (std::size_t d : {2u, 3u, 5u}) {
    const PointSet cloud = coarse(random_cloud(d, 250, 40 + d));
    const auto fronts = non_dominated_sort(cloud);
    std::vector<std::size_t> rank(cloud.size(), 0);
    std::size_t total = 0;
    for (std::size_t k = 0; k < fronts.size(); ++k) {
      for (std::size_t i : fronts[k]) rank[i] = k;
      total += fronts[k].size();
    }
    REQUIRE(total == cloud.size());
    CHECK(fronts.front() == brute_force_non_dominated(cloud));
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      bool dominated_by_previous = rank[i] == 0;
      for (std::size_t j = 0; j < cloud.size(); ++j) {
        if (dominates(cloud[j], cloud[i])) {
          CHECK(rank[j] < rank[i]);
          if (rank[j] + 1 == rank[i]) dominated_by_previous = true;
        }
      }
      CHECK(dominated_by_previous);
    }
  }
}

TEST_CASE("Crowding distance: Deb et al. 2002 normalised neighbour gaps", "[pareto][dominance]") {
  const PointSet p = PointSet::from_rows({{0, 4}, {1, 2}, {2, 1}, {4, 0}});
  const auto d = crowding_distance(p);
  CHECK(std::isinf(d[0]));
  CHECK(d[1] == Approx(0.5 + 0.75));
  CHECK(d[2] == Approx(0.75 + 0.5));
  CHECK(std::isinf(d[3]));
  const auto two = crowding_distance(PointSet::from_rows({{0, 1}, {1, 0}}));
  CHECK((std::isinf(two[0]) && std::isinf(two[1])));
}

// NaN compares false with every number: non_dominated_indices({nan, 1}, {1, 2}) dropped the finite
// point (and kept it with the rows swapped), generational_distance gave inf and spacing nan, and a
// finite reference far from the points gave an infinite hypervolume. Every entry point refuses a
// point that is not finite, naming the point and the objective, and a result that overflows.
TEST_CASE("Non-finite points are refused by every entry point, naming point and objective",
          "[pareto][dominance]") {
  using Catch::Contains;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double inf = std::numeric_limits<double>::infinity();
  const PointSet with_nan = PointSet::from_rows({{1, 2}, {nan, 1}});
  const PointSet with_inf = PointSet::from_rows({{1, 2}, {2, -inf}});
  const PointSet finite = PointSet::from_rows({{0, 1}, {1, 0}});
  const auto nan_at_1_0 = Contains("point 1, objective 0 is nan; every objective must be finite");
  CHECK_THROWS_WITH(non_dominated_indices(with_nan),
                    Contains("non_dominated_indices") && nan_at_1_0);
  CHECK_THROWS_WITH(non_dominated_indices(PointSet::from_rows({{nan, 1}, {1, 2}})),
                    Contains("point 0, objective 0 is nan"));
  CHECK_THROWS_WITH(non_dominated_indices(with_inf), Contains("point 1, objective 1 is -inf"));
  CHECK_THROWS_WITH(non_dominated_indices_2d(with_nan), nan_at_1_0);
  CHECK_THROWS_WITH(non_dominated_indices(PointSet::from_rows({{1, 2, nan}, {0, 0, 0}})),
                    Contains("point 0, objective 2 is nan"));
  CHECK_THROWS_WITH(non_dominated_indices(PointSet::from_rows({{1, 2, 3, inf}})),
                    Contains("point 0, objective 3 is inf"));
  CHECK_THROWS_WITH(non_dominated_sort(with_nan), Contains("non_dominated_sort") && nan_at_1_0);
  CHECK_THROWS_WITH(crowding_distance(with_nan), Contains("crowding_distance") && nan_at_1_0);
  CHECK_THROWS_WITH(hypervolume(with_nan, std::vector<double>{4, 4}),
                    Contains("hypervolume") && nan_at_1_0);
  CHECK_THROWS_WITH(hypervolume(with_inf, std::vector<double>{4, 4}),
                    Contains("point 1, objective 1 is -inf"));
  CHECK_THROWS_WITH(exclusive_contributions(with_nan, std::vector<double>{4, 4}), nan_at_1_0);
  CHECK_THROWS_WITH(generational_distance(with_nan, finite),
                    Contains("generational_distance: approximation: point 1, objective 0 is nan"));
  CHECK_THROWS_WITH(inverted_generational_distance(finite, with_nan),
                    Contains("inverted_generational_distance: reference: point 1"));
  CHECK_THROWS_WITH(inverted_generational_distance_plus(with_inf, finite), Contains("is -inf"));
  CHECK_THROWS_WITH(additive_epsilon(finite, with_inf), Contains("additive_epsilon: reference"));
  CHECK_THROWS_WITH(spacing(with_nan), Contains("spacing") && nan_at_1_0);
  CHECK_THROWS_WITH(coverage(with_nan, finite), Contains("coverage: A") && nan_at_1_0);
  CHECK_THROWS_WITH(coverage(finite, with_inf), Contains("coverage: B"));
}

TEST_CASE("A hypervolume or indicator that overflows a double is refused, not inf",
          "[pareto][hypervolume]") {
  using Catch::Contains;
  const auto overflow = Contains("the hypervolume overflows a double");
  const PointSet two = PointSet::from_rows({{1, 2}, {2, 1}});
  CHECK_THROWS_WITH(hypervolume(two, std::vector<double>{3, 1.797e308}), overflow);
  CHECK_THROWS_WITH(hypervolume(two, std::vector<double>{1.7e308, 1.7e308}), overflow);
  CHECK_THROWS_WITH(hypervolume(PointSet::from_rows({{-1.7e308}}), std::vector<double>{1.7e308}),
                    overflow);
  CHECK_THROWS_WITH(
      hypervolume(PointSet::from_rows({{1, 1, 1}}), std::vector<double>{1e200, 1e200, 2}),
      overflow);
  CHECK_THROWS_WITH(hypervolume(PointSet::from_rows({{1, 1, 1, 1}, {0, 2, 0, 2}}),
                                std::vector<double>{1e200, 1e200, 3, 3}),
                    overflow);
  CHECK_THROWS_WITH(exclusive_contributions(two, std::vector<double>{1.7e308, 1.7e308}), overflow);
  CHECK_THROWS_WITH(exclusive_contributions(PointSet::from_rows({{1, 1, 1}, {0, 2, 0}}),
                                            std::vector<double>{1e200, 1e200, 3}),
                    overflow);
  // Huge but finite results are still given, unchanged.
  CHECK(hypervolume(two, std::vector<double>{3, 1e300}) == 2e300);
  const std::vector<double> c = exclusive_contributions(two, std::vector<double>{3, 1e300});
  CHECK(c[0] == 1e300);
  CHECK(c[1] == 1.0);
  // Points so far apart that the squared distances overflow.
  const PointSet far = PointSet::from_rows({{1e200, 0}, {-1e200, 0}});
  const PointSet origin = PointSet::from_rows({{-1e200, 0}});
  CHECK_THROWS_WITH(generational_distance(far, origin),
                    Contains("generational_distance: the result overflows a double"));
  CHECK_THROWS_WITH(spacing(PointSet::from_rows({{1.7e308, 0}, {-1.7e308, 0}, {0, 0}})),
                    Contains("spacing: the result overflows"));
}
