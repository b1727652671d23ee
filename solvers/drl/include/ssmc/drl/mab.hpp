#pragma once
// The MAB weight scheme of TransSAC (paper Algorithm 3, Eq. 29; docs/model.md): each arm is a
// weight vector, chosen epsilon-greedily once per training episode, and each arm's estimate is the
// incremental mean of its utilities, R_n(a) = R_o(a) + (R - R_o(a)) / N(a).
// The utility of an episode must not depend on the arm's own weight (scoring an arm with its own
// scalarisation would reward whichever weight inflates the number), so it is the episode's mean
// reward per step scalarised with fixed reference weights, by default (0.5, 0.5).
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <vector>

#include "ssmc/random.hpp"

namespace ssmc::drl {

class MabWeightScheme {
 public:
  // Throws std::invalid_argument for no arms, an arm off the simplex, arms of unequal length,
  // epsilon outside [0, 1] or reference weights of another length or off the simplex.
  MabWeightScheme(std::vector<std::vector<double>> arms, double epsilon,
                  std::vector<double> reference_weights);
  // Two objectives: arm k is (tau_1[k], 1 - tau_1[k]).
  static MabWeightScheme for_two_objectives(const std::vector<double>& tau_1, double epsilon,
                                            std::vector<double> reference_weights);

  // Epsilon-greedy: with probability epsilon a uniformly random arm, else the arm with the largest
  // estimate (ties broken uniformly at random).
  std::size_t select(Rng& rng) const;
  // The arm with the largest estimate among those pulled at least once (arm 0 when none was).
  std::size_t greedy_arm() const;
  // Eq. 29: N(a) += 1, then the incremental mean.
  void update(std::size_t arm, double utility);

  // Mean reward per step scalarised with the reference weights.
  double utility(std::span<const double> episode_reward_sum, std::size_t episode_steps) const;

  const std::vector<double>& arm(std::size_t k) const { return arms_.at(k); }
  const std::vector<double>& estimates() const { return estimates_; }
  const std::vector<std::uint64_t>& counts() const { return counts_; }
  double epsilon() const { return epsilon_; }

  void write(std::ostream& out) const;
  void read(std::istream& in);  // throws std::invalid_argument when the arm count differs

 private:
  std::vector<std::vector<double>> arms_;
  double epsilon_;
  std::vector<double> reference_;
  std::vector<double> estimates_;
  std::vector<std::uint64_t> counts_;
};

}  // namespace ssmc::drl
