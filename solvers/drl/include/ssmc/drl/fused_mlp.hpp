#pragma once
// An MLP's forward and backward pass written out as BLAS products (cblas_sgemm of the same
// libblas.so.3 LibTorch calls) over the memory in which LibTorch keeps the network's parameters
// and gradients. At SAC's sizes (2 x 128, batch 128) LibTorch's per-operation dispatch,
// allocations and autograd bookkeeping cost more than the products themselves (docs/drl.md);
// here a layer is one product forward and two backward, into buffers kept between steps.
//
// The network is not copied: a FusedMlp holds pointers into the parameter tensors (and their
// gradients, the views of FlatParameters), so it must be bound again (of() / of_member()) when
// those tensors may have moved; binding is a few pointer reads. ReLU between layers, none after
// the last, as Mlp and EnsembleCritic.
#include <cstddef>
#include <vector>

#include "ssmc/drl/ensemble_critic.hpp"
#include "ssmc/drl/mlp.hpp"

namespace ssmc::drl {

struct DenseLayer {
  const float* weight = nullptr;
  float* weight_grad = nullptr;  // null: the layer's parameters get no gradient (a target net)
  const float* bias = nullptr;
  float* bias_grad = nullptr;
  int in = 0, out = 0;
  // torch::nn::Linear stores its weight [out, in] (y = x W^T + b); an ensemble member [in, out]
  // (y = x W + b).
  bool out_major = true;
};

// y [rows, out] = x [rows, in] op(W) + b, row-major.
void dense_forward(const DenseLayer& layer, const float* x, int rows, float* y);
// For dL/dy [rows, out]: adds dL/dW and dL/db into the layer's gradient memory (when it has one
// and `parameter_gradients`) and, when x_grad is not null, writes (or with accumulate, adds)
// dL/dx [rows, in].
void dense_backward(const DenseLayer& layer, const float* x, const float* y_grad, int rows,
                    bool parameter_gradients, float* x_grad, bool accumulate = false);
// The layer of a torch::nn::Linear (weight [out, in]); its gradients where LibTorch keeps them.
DenseLayer dense_layer_of(const torch::nn::Linear& linear);

class FusedMlp {
 public:
  FusedMlp() = default;
  explicit FusedMlp(std::vector<DenseLayer> layers);
  // The Linear layers of `mlp`, in order.
  static FusedMlp of(MlpImpl& mlp);
  // Member `member` of the ensemble's stacked layers.
  static FusedMlp of_member(EnsembleCriticImpl& ensemble, int member);

  int input_size() const { return layers_.front().in; }
  int output_size() const { return layers_.back().out; }

  // y = f(x) for x [rows, in], row-major; returns y [rows, out]. Keeps x's address and the
  // activations for backward(): x must stay alive and unchanged until then.
  const float* forward(const float* x, int rows);
  // For dL/dy [rows, out] of the last forward(): adds dL/dW and dL/db into the gradient memory
  // when `parameter_gradients`, and writes dL/dx [rows, in] into `input_grad` when not null.
  void backward(const float* output_grad, bool parameter_gradients, float* input_grad);

 private:
  std::vector<DenseLayer> layers_;
  std::vector<std::vector<float>> activations_;  // layer k's output (after the ReLU if hidden)
  std::vector<float> grad_, grad_next_;
  const float* input_ = nullptr;
  int rows_ = 0;
};

}  // namespace ssmc::drl
