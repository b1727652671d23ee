#include "ssmc/pareto/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace ssmc::pareto {

namespace {

void check_sample(std::span<const double> values, const char* what) {
  if (values.empty()) throw std::invalid_argument(std::string(what) + ": empty sample");
  for (double v : values) {
    if (std::isnan(v)) throw std::invalid_argument(std::string(what) + ": sample holds NaN");
  }
}

bool has_ties(std::span<const double> x, std::span<const double> y) {
  std::vector<double> all(x.begin(), x.end());
  all.insert(all.end(), y.begin(), y.end());
  std::sort(all.begin(), all.end());
  return std::adjacent_find(all.begin(), all.end()) != all.end();
}

// P(U <= u) under H0 for sample sizes m, n without ties, by the recursion of Mann & Whitney 1947:
// p_{m,n}(u) = m/(m+n) p_{m-1,n}(u-n) + n/(m+n) p_{m,n-1}(u), run over m with a row over n.
double exact_cdf(std::size_t m, std::size_t n, std::size_t u) {
  // row[j] holds the distribution of U for sizes (i, j) over 0..i*j
  std::vector<std::vector<double>> row(n + 1), next(n + 1);
  for (std::size_t j = 0; j <= n; ++j) row[j] = {1.0};  // i = 0: U = 0 surely
  for (std::size_t i = 1; i <= m; ++i) {
    next[0] = {1.0};
    for (std::size_t j = 1; j <= n; ++j) {
      std::vector<double> dist(i * j + 1, 0.0);
      const double a = static_cast<double>(i) / static_cast<double>(i + j);
      const double b = static_cast<double>(j) / static_cast<double>(i + j);
      // from (i-1, j) shifted by j: the new largest x-value is above all j y-values
      for (std::size_t k = 0; k < row[j].size(); ++k) dist[k + j] += a * row[j][k];
      for (std::size_t k = 0; k < next[j - 1].size(); ++k) dist[k] += b * next[j - 1][k];
      next[j] = std::move(dist);
    }
    std::swap(row, next);
  }
  const std::vector<double>& dist = row[n];
  double cdf = 0.0;
  for (std::size_t k = 0; k <= std::min(u, dist.size() - 1); ++k) cdf += dist[k];
  return cdf;
}

}  // namespace

double quantile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of an empty sample");
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument("quantile p = " + std::to_string(p) + "; it must lie in [0, 1]");
  }
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = h - static_cast<double>(lo);
  if (frac == 0.0 || sorted[lo] == sorted[hi])
    return sorted[lo];  // also keeps inf out of inf - inf
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}

Summary summarise(std::span<const double> values) {
  check_sample(values, "summarise");
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  Summary s;
  s.count = sorted.size();
  s.median = quantile_sorted(sorted, 0.5);
  s.q1 = quantile_sorted(sorted, 0.25);
  s.q3 = quantile_sorted(sorted, 0.75);
  s.iqr = s.q3 == s.q1 ? 0.0 : s.q3 - s.q1;
  s.min = sorted.front();
  s.max = sorted.back();
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(s.count);
  if (s.count < 2) {
    s.std = std::numeric_limits<double>::quiet_NaN();
  } else if (s.min == s.max) {
    s.std = 0.0;  // equal values, infinite ones included
  } else {
    double sum = 0.0;
    for (double v : sorted) sum += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(sum / static_cast<double>(s.count - 1));
  }
  return s;
}

double confidence_half_width_95(double std, std::size_t n) {
  if (n < 2 || std::isnan(std)) return std::numeric_limits<double>::quiet_NaN();
  const boost::math::students_t t(static_cast<double>(n - 1));
  return boost::math::quantile(boost::math::complement(t, 0.025)) * std /
         std::sqrt(static_cast<double>(n));
}

MeanInterval mean_interval_95(std::span<const double> values) {
  std::vector<double> present;
  for (double v : values)
    if (!std::isnan(v)) present.push_back(v);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (present.empty()) return {0, nan, nan};
  const Summary s = summarise(present);
  return {s.count, s.mean, confidence_half_width_95(s.std, s.count)};
}

std::vector<double> mid_ranks(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  std::size_t i = 0;
  while (i < order.size()) {
    std::size_t j = i + 1;
    while (j < order.size() && values[order[j]] == values[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1..j
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = rank;
    i = j;
  }
  return ranks;
}

UTestResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                           UTestMethod method) {
  check_sample(x, "mann_whitney_u (first sample)");
  check_sample(y, "mann_whitney_u (second sample)");
  const std::size_t n1 = x.size();
  const std::size_t n2 = y.size();
  std::vector<double> all(x.begin(), x.end());
  all.insert(all.end(), y.begin(), y.end());
  const std::vector<double> ranks = mid_ranks(all);
  const double r1 =
      std::accumulate(ranks.begin(), ranks.begin() + static_cast<std::ptrdiff_t>(n1), 0.0);
  UTestResult result;
  const double nn = static_cast<double>(n1) * static_cast<double>(n2);
  result.u1 = r1 - static_cast<double>(n1) * static_cast<double>(n1 + 1) / 2.0;
  result.u2 = nn - result.u1;

  const bool ties = has_ties(x, y);
  bool exact = false;
  switch (method) {
    case UTestMethod::automatic:
      exact = !ties && n1 <= 50 && n2 <= 50;
      break;
    case UTestMethod::exact:
      if (ties) {
        throw std::invalid_argument(
            "mann_whitney_u: the exact method needs samples without ties; use asymptotic");
      }
      exact = true;
      break;
    case UTestMethod::asymptotic:
      exact = false;
      break;
  }
  result.exact = exact;
  if (exact) {
    const double u_min = std::min(result.u1, result.u2);
    const double p = 2.0 * exact_cdf(n1, n2, static_cast<std::size_t>(std::llround(u_min)));
    result.p_value = std::min(1.0, p);
    return result;
  }
  const double n = static_cast<double>(n1 + n2);
  double tie_term = 0.0;
  {
    std::vector<double> sorted = all;
    std::sort(sorted.begin(), sorted.end());
    std::size_t i = 0;
    while (i < sorted.size()) {
      std::size_t j = i + 1;
      while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
      const double t = static_cast<double>(j - i);
      tie_term += t * t * t - t;
      i = j;
    }
  }
  const double variance = nn / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
  if (!(variance > 0.0)) {  // every value tied: no evidence either way
    result.p_value = 1.0;
    return result;
  }
  const double mean = nn / 2.0;
  const double deviation = std::max(0.0, std::abs(result.u1 - mean) - 0.5);
  result.z = deviation / std::sqrt(variance);
  const boost::math::normal_distribution<double> normal(0.0, 1.0);
  result.p_value = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, result.z)));
  return result;
}

double vargha_delaney_a12(std::span<const double> x, std::span<const double> y) {
  check_sample(x, "vargha_delaney_a12 (first sample)");
  check_sample(y, "vargha_delaney_a12 (second sample)");
  double wins = 0.0;
  for (double a : x) {
    for (double b : y) wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
  }
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

std::vector<GroupStatistics> rank_groups(std::span<const IndicatorSample> samples,
                                         bool higher_is_better) {
  if (samples.empty()) throw std::invalid_argument("rank_groups: no samples");
  std::vector<std::string> scenarios;
  std::map<std::string, std::vector<std::string>> solvers;  // per scenario, first appearance
  std::map<std::pair<std::string, std::string>, std::vector<double>> values;
  for (const IndicatorSample& s : samples) {
    if (solvers.find(s.scenario) == solvers.end()) scenarios.push_back(s.scenario);
    auto& list = solvers[s.scenario];
    auto& group = values[{s.scenario, s.solver}];
    if (group.empty()) list.push_back(s.solver);
    group.push_back(s.value);
  }
  const double sign = higher_is_better ? 1.0 : -1.0;
  auto better = [sign](const GroupStatistics& a, const GroupStatistics& b) {
    if (a.summary.median != b.summary.median) {
      return sign * a.summary.median > sign * b.summary.median;
    }
    return sign * a.summary.mean > sign * b.summary.mean;
  };
  std::vector<GroupStatistics> out;
  for (const std::string& scenario : scenarios) {
    std::vector<GroupStatistics> groups;
    for (const std::string& solver : solvers[scenario]) {
      GroupStatistics g;
      g.scenario = scenario;
      g.solver = solver;
      g.summary = summarise(values[{scenario, solver}]);
      groups.push_back(std::move(g));
    }
    std::stable_sort(groups.begin(), groups.end(), better);
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const bool tied = k > 0 && !better(groups[k - 1], groups[k]);
      groups[k].rank = tied ? groups[k - 1].rank : k + 1;
    }
    const std::vector<double>& best = values[{scenario, groups.front().solver}];
    for (std::size_t k = 0; k < groups.size(); ++k) {
      GroupStatistics& g = groups[k];
      g.best = k == 0;
      if (g.best) {
        g.p_value = std::numeric_limits<double>::quiet_NaN();
        g.a12 = 0.5;
        continue;
      }
      const std::vector<double>& mine = values[{scenario, g.solver}];
      g.p_value = mann_whitney_u(mine, best).p_value;
      g.a12 = higher_is_better ? vargha_delaney_a12(mine, best) : vargha_delaney_a12(best, mine);
    }
    out.insert(out.end(), groups.begin(), groups.end());
  }
  return out;
}

}  // namespace ssmc::pareto
