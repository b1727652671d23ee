#pragma once
// Standard multi-objective test problems for solver tests, with exact gradients.
//   ZDT1-3: Zitzler, Deb, Thiele, "Comparison of multiobjective evolutionary algorithms: empirical
//           results", Evolutionary Computation 8(2), 2000. Two objectives, x in [0,1]^n.
//   DTLZ2:  Deb, Thiele, Laumanns, Zitzler, "Scalable test problems for evolutionary multiobjective
//           optimization", 2005. M objectives, x in [0,1]^n, true front on the unit sphere.
#include <cstddef>
#include <span>
#include <string>

#include "ssmc/problem/problem.hpp"

namespace ssmc::problem {

class Zdt {
 public:
  // id in {1, 2, 3}; dimension >= 2. Throws std::invalid_argument otherwise.
  explicit Zdt(int id, std::size_t dimension = 30);
  std::string name() const { return "zdt" + std::to_string(id_); }
  std::size_t dimension() const { return dimension_; }
  std::size_t objective_count() const { return 2; }
  std::size_t inequality_count() const { return 0; }
  Bounds bounds() const;
  Evaluation evaluate(std::span<const double> x) const;
  EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const;
  // A point of the true Pareto front for f1 in [0, 1] (for ZDT3, f1 within its disconnected parts).
  double true_front_f2(double f1) const;

 private:
  int id_;
  std::size_t dimension_;
};

class Dtlz2 {
 public:
  // objective_count >= 2, dimension >= objective_count.
  Dtlz2(std::size_t objective_count = 3, std::size_t dimension = 12);
  std::string name() const { return "dtlz2"; }
  std::size_t dimension() const { return dimension_; }
  std::size_t objective_count() const { return objective_count_; }
  std::size_t inequality_count() const { return 0; }
  Bounds bounds() const;
  Evaluation evaluate(std::span<const double> x) const;
  EvaluationWithGradient evaluate_with_gradient(std::span<const double> x) const;

 private:
  std::size_t objective_count_;
  std::size_t dimension_;
};

}  // namespace ssmc::problem
