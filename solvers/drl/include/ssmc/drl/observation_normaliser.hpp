#pragma once
// Running observation normalisation (Welford's online mean/variance), clipped to +-clip standard
// deviations, as in OpenAI baselines' VecNormalize. Statistics are updated only from training
// transitions and frozen in evaluation, and they are part of the checkpoint.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <vector>

#include <torch/torch.h>

namespace ssmc::drl {

class ObservationNormaliser {
 public:
  explicit ObservationNormaliser(std::size_t size, bool enabled = true, double clip = 10.0);

  void update(std::span<const double> observation);
  // (x - mean) / sqrt(var + 1e-8), clipped; identity when disabled.
  std::vector<float> normalise(std::span<const double> observation) const;
  // Same on a float32 tensor [..., size].
  torch::Tensor normalise(const torch::Tensor& observation) const;

  std::size_t size() const { return mean_.size(); }
  std::uint64_t count() const { return count_; }
  bool enabled() const { return enabled_; }
  std::vector<double> mean() const { return mean_; }
  std::vector<double> variance() const;
  double clip() const { return clip_; }
  // The float32 mean and 1/sqrt(var + 1e-8) that normalise(tensor) applies.
  const torch::Tensor& mean_tensor() const { return mean_tensor_; }
  const torch::Tensor& inverse_std_tensor() const { return inv_std_tensor_; }

  void write(std::ostream& out) const;
  void read(std::istream& in);  // throws std::invalid_argument when the size differs

 private:
  void refresh_tensors();
  bool enabled_;
  double clip_;
  std::uint64_t count_ = 0;
  std::vector<double> mean_, m2_;
  torch::Tensor mean_tensor_, inv_std_tensor_;
};

}  // namespace ssmc::drl
