#include "ssmc/drl/observation_normaliser.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ssmc/drl/detail/binary_io.hpp"

namespace ssmc::drl {

ObservationNormaliser::ObservationNormaliser(std::size_t size, bool enabled, double clip)
    : enabled_(enabled), clip_(clip), mean_(size, 0.0), m2_(size, 0.0) {
  if (size == 0) throw std::invalid_argument("ObservationNormaliser: size must be > 0");
  if (!(clip > 0.0))
    throw std::invalid_argument(fmt::format("ObservationNormaliser: clip = {}: must be > 0", clip));
  refresh_tensors();
}

void ObservationNormaliser::update(std::span<const double> x) {
  if (!enabled_) return;
  if (x.size() != mean_.size())
    throw std::invalid_argument(
        fmt::format("observation has {} entries, expected {}", x.size(), mean_.size()));
  ++count_;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double delta = x[i] - mean_[i];
    mean_[i] += delta / double(count_);
    m2_[i] += delta * (x[i] - mean_[i]);
  }
  refresh_tensors();
}

std::vector<double> ObservationNormaliser::variance() const {
  std::vector<double> v(mean_.size(), 1.0);
  if (count_ >= 2)
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = m2_[i] / double(count_);
  return v;
}

void ObservationNormaliser::refresh_tensors() {
  const auto n = static_cast<std::int64_t>(mean_.size());
  std::vector<float> mean(mean_.size(), 0.0f), inv_std(mean_.size(), 1.0f);
  if (enabled_) {
    const std::vector<double> var = variance();
    for (std::size_t i = 0; i < mean_.size(); ++i) {
      mean[i] = static_cast<float>(mean_[i]);
      inv_std[i] = static_cast<float>(1.0 / std::sqrt(var[i] + 1e-8));
    }
  }
  mean_tensor_ = torch::from_blob(mean.data(), {n}).clone();
  inv_std_tensor_ = torch::from_blob(inv_std.data(), {n}).clone();
}

std::vector<float> ObservationNormaliser::normalise(std::span<const double> x) const {
  if (x.size() != mean_.size())
    throw std::invalid_argument(
        fmt::format("observation has {} entries, expected {}", x.size(), mean_.size()));
  std::vector<float> out(x.size());
  if (!enabled_) {
    std::transform(x.begin(), x.end(), out.begin(), [](double v) { return float(v); });
    return out;
  }
  const std::vector<double> var = variance();
  for (std::size_t i = 0; i < x.size(); ++i)
    out[i] = float(std::clamp((x[i] - mean_[i]) / std::sqrt(var[i] + 1e-8), -clip_, clip_));
  return out;
}

torch::Tensor ObservationNormaliser::normalise(const torch::Tensor& x) const {
  if (!enabled_) return x;
  return ((x - mean_tensor_) * inv_std_tensor_).clamp(-clip_, clip_);
}

void ObservationNormaliser::write(std::ostream& out) const {
  detail::write_value<std::uint64_t>(out, mean_.size());
  detail::write_value<std::uint8_t>(out, enabled_ ? 1 : 0);
  detail::write_value(out, clip_);
  detail::write_value(out, count_);
  detail::write_vector(out, mean_);
  detail::write_vector(out, m2_);
}

void ObservationNormaliser::read(std::istream& in) {
  const auto size = detail::read_value<std::uint64_t>(in);
  if (size != mean_.size())
    throw std::invalid_argument(
        fmt::format("observation normaliser in checkpoint has size {}, this agent's has {}", size,
                    mean_.size()));
  enabled_ = detail::read_value<std::uint8_t>(in) != 0;
  clip_ = detail::read_value<double>(in);
  count_ = detail::read_value<std::uint64_t>(in);
  detail::read_vector(in, mean_);
  detail::read_vector(in, m2_);
  // The hashes catch damage on disk; these catch values no update could have produced.
  if (!(std::isfinite(clip_) && clip_ > 0.0))
    throw std::invalid_argument(fmt::format(
        "observation normaliser in checkpoint: clip = {} must be finite and > 0", clip_));
  if (mean_.size() != size || m2_.size() != size)
    throw std::invalid_argument(fmt::format(
        "observation normaliser in checkpoint: {} means and {} squared sums for {} inputs",
        mean_.size(), m2_.size(), size));
  for (std::size_t i = 0; i < size; ++i) {
    if (!std::isfinite(mean_[i]))
      throw std::invalid_argument(fmt::format(
          "observation normaliser in checkpoint: mean[{}] = {} must be finite", i, mean_[i]));
    if (!(std::isfinite(m2_[i]) && m2_[i] >= 0.0))
      throw std::invalid_argument(
          fmt::format("observation normaliser in checkpoint: squared sum[{}] = {} must be finite "
                      "and >= 0 (a variance)",
                      i, m2_[i]));
    if (count_ == 0 && (mean_[i] != 0.0 || m2_[i] != 0.0))
      throw std::invalid_argument(fmt::format(
          "observation normaliser in checkpoint: count 0 with mean[{}] = {}, squared sum {}", i,
          mean_[i], m2_[i]));
  }
  refresh_tensors();
}

}  // namespace ssmc::drl
