#include "ssmc/drl/mab.hpp"

#include <fmt/format.h>

#include <optional>
#include <stdexcept>

#include "ssmc/drl/detail/binary_io.hpp"
#include "ssmc/drl/scalarisation.hpp"

namespace ssmc::drl {

MabWeightScheme::MabWeightScheme(std::vector<std::vector<double>> arms, double epsilon,
                                 std::vector<double> reference_weights)
    : arms_(std::move(arms)), epsilon_(epsilon), reference_(std::move(reference_weights)) {
  if (arms_.empty()) throw std::invalid_argument("MAB: needs at least one arm");
  for (std::size_t k = 0; k < arms_.size(); ++k) {
    if (arms_[k].size() != arms_.front().size())
      throw std::invalid_argument(fmt::format("MAB: arm {} has {} weights, arm 0 has {}", k,
                                              arms_[k].size(), arms_.front().size()));
    check_weights(arms_[k], "mab arm");
  }
  if (!(epsilon >= 0.0 && epsilon <= 1.0))
    throw std::invalid_argument(fmt::format("MAB epsilon = {}: must lie in [0, 1]", epsilon));
  if (reference_.size() != arms_.front().size())
    throw std::invalid_argument(fmt::format("MAB reference weights have {} entries, arms have {}",
                                            reference_.size(), arms_.front().size()));
  check_weights(reference_, "bandit.reference_weights");
  estimates_.assign(arms_.size(), 0.0);
  counts_.assign(arms_.size(), 0);
}

MabWeightScheme MabWeightScheme::for_two_objectives(const std::vector<double>& tau_1,
                                                    double epsilon,
                                                    std::vector<double> reference_weights) {
  std::vector<std::vector<double>> arms;
  for (double t : tau_1) arms.push_back(two_objective_weights(t));
  return MabWeightScheme(std::move(arms), epsilon, std::move(reference_weights));
}

std::size_t MabWeightScheme::select(Rng& rng) const {
  if (rng.uniform() < epsilon_) return static_cast<std::size_t>(rng.below(arms_.size()));
  double best = estimates_[0];
  for (double e : estimates_) best = std::max(best, e);
  std::vector<std::size_t> ties;
  for (std::size_t k = 0; k < arms_.size(); ++k)
    if (estimates_[k] == best) ties.push_back(k);
  return ties[static_cast<std::size_t>(rng.below(ties.size()))];
}

std::size_t MabWeightScheme::greedy_arm() const {
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < arms_.size(); ++k)
    if (counts_[k] > 0 && (!best || estimates_[k] > estimates_[*best])) best = k;
  return best.value_or(0);
}

void MabWeightScheme::update(std::size_t arm, double utility) {
  if (arm >= arms_.size())
    throw std::invalid_argument(fmt::format("MAB: arm {} of {}", arm, arms_.size()));
  ++counts_[arm];
  estimates_[arm] += (utility - estimates_[arm]) / double(counts_[arm]);
}

double MabWeightScheme::utility(std::span<const double> episode_reward_sum,
                                std::size_t episode_steps) const {
  if (episode_steps == 0) throw std::invalid_argument("MAB utility of an episode with no steps");
  return scalarise(episode_reward_sum, reference_) / double(episode_steps);
}

void MabWeightScheme::write(std::ostream& out) const {
  detail::write_vector(out, estimates_);
  detail::write_vector(out, counts_);
}

void MabWeightScheme::read(std::istream& in) {
  const auto n = estimates_.size();
  try {
    detail::read_vector(in, estimates_);
    detail::read_vector(in, counts_);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(fmt::format("MAB state in checkpoint does not have {} arms", n));
  }
}

}  // namespace ssmc::drl
