#pragma once
// Fully connected network with ReLU hidden layers and a linear output, the body of every actor and
// critic (paper Section V-A: two hidden layers, ReLU).
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace ssmc::drl {

struct MlpOptions {
  std::int64_t input_size = 0;
  std::vector<std::int64_t> hidden_sizes = {128, 128};
  std::int64_t output_size = 0;
  // Scale of the last layer's initial weights (small values give near-zero initial outputs, e.g.
  // 3e-3 for actor means as in Lillicrap et al. 2016); 0 keeps PyTorch's default initialisation.
  double output_init_scale = 0.0;
};

class MlpImpl : public torch::nn::Module {
 public:
  explicit MlpImpl(const MlpOptions& options);
  torch::Tensor forward(torch::Tensor input);
  const MlpOptions& options() const { return options_; }
  const std::vector<torch::nn::Linear>& layers() const { return layers_; }

 private:
  MlpOptions options_;
  std::vector<torch::nn::Linear> layers_;
};
TORCH_MODULE(Mlp);

std::vector<std::int64_t> hidden_sizes(std::int64_t width, std::int64_t depth);

}  // namespace ssmc::drl
