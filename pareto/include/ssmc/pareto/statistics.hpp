#pragma once
// Statistics of an indicator across seeds: summaries, the Student-t interval of a mean, the
// Mann-Whitney U (Wilcoxon rank-sum) test, the Vargha-Delaney A12 effect size, and rank_groups(),
// which applies them per (scenario, solver).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace ssmc::pareto {

// Linear-interpolation sample quantile of sorted values (Hyndman & Fan 1996 type 7, the default of
// R and NumPy). Throws on empty input or p outside [0, 1].
double quantile_sorted(std::span<const double> sorted, double p);

struct Summary {
  std::size_t count = 0;
  double median = 0.0;
  double q1 = 0.0;   // 25 % quantile (type 7)
  double q3 = 0.0;   // 75 % quantile (type 7)
  double iqr = 0.0;  // q3 - q1
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1); NaN for a single value
  double min = 0.0;
  double max = 0.0;
};
// Throws on empty input or NaN values (infinite values are allowed and propagate).
Summary summarise(std::span<const double> values);

// Half-width of the two-sided 95 % Student-t confidence interval of a mean of n values with sample
// standard deviation `std`: t(0.975, n - 1) std / sqrt(n). NaN for n < 2 or a NaN std. The one
// interval of the report tables, the notebooks and the scripts (bound as ssmc.pareto).
double confidence_half_width_95(double std, std::size_t n);

struct MeanInterval {
  std::size_t count = 0;    // the values that are not NaN
  double mean = 0.0;        // NaN without a value
  double half_width = 0.0;  // confidence_half_width_95; NaN for fewer than 2 values
};
// The mean of the values that are not NaN (a missing run's metric) with its 95 % half-width, as
// summarise() and confidence_half_width_95 give them.
MeanInterval mean_interval_95(std::span<const double> values);

// Mid-ranks (1-based, ties share the average rank).
std::vector<double> mid_ranks(std::span<const double> values);

enum class UTestMethod {
  automatic,   // exact when there are no ties and both samples have at most 50 values
  exact,       // exact null distribution by the Mann-Whitney recursion; throws when there are ties
  asymptotic,  // normal approximation with tie correction and continuity correction
};

struct UTestResult {
  double u1 = 0.0;       // U of the first sample: #(x > y) + 0.5 #(x == y)
  double u2 = 0.0;       // n1 n2 - u1
  double z = 0.0;        // standardised statistic of the asymptotic method (0 for exact)
  double p_value = 1.0;  // two-sided
  bool exact = false;
};

// Mann & Whitney 1947 two-sided test of H0: P(X > Y) = P(Y > X). The asymptotic variance uses the
// tie correction n1 n2 / 12 ((n + 1) - sum(t^3 - t) / (n (n - 1))) and a continuity correction of
// 0.5, as scipy.stats.mannwhitneyu does; the normal tail comes from Boost.Math. Throws on empty
// samples or NaN values.
UTestResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                           UTestMethod method = UTestMethod::automatic);

// Vargha & Delaney 2000 A12 = P(X > Y) + 0.5 P(X = Y): 0.5 is no effect; 0.56, 0.64 and 0.71 are
// their small, medium and large thresholds. Throws on empty samples.
double vargha_delaney_a12(std::span<const double> x, std::span<const double> y);

// One value of an indicator for one run (seed) of a solver on a scenario.
struct IndicatorSample {
  std::string scenario;
  std::string solver;
  double value = 0.0;
};

// Statistics of one (scenario, solver) group across its runs.
struct GroupStatistics {
  std::string scenario;
  std::string solver;
  Summary summary;
  std::size_t rank = 0;  // 1 = best median in the scenario (ties: mean; equal groups share a rank)
  bool best = false;     // the group the others are tested against (the first of rank 1)
  double p_value = 0.0;  // two-sided Mann-Whitney U against the best group; NaN for the best
  double a12 = 0.5;  // P(a run of this group is better than a run of the best); 0.5 for the best
};

// Groups `samples` by (scenario, solver), summarises each group, ranks the groups within each
// scenario and tests each against the scenario's best. `higher_is_better`: true for hypervolume,
// false for IGD+, IGD, GD and epsilon. Result ordered by scenario (first appearance), then rank.
// Throws on NaN values or no samples.
std::vector<GroupStatistics> rank_groups(std::span<const IndicatorSample> samples,
                                         bool higher_is_better);

}  // namespace ssmc::pareto
