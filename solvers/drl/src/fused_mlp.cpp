#include "ssmc/drl/fused_mlp.hpp"

#include <cblas.h>
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace ssmc::drl {

namespace {

float* fused_gradient_of(const torch::Tensor& parameter, std::int64_t offset) {
  const torch::Tensor& grad = parameter.grad();
  return grad.defined() ? grad.data_ptr<float>() + offset : nullptr;
}

}  // namespace

void dense_forward(const DenseLayer& l, const float* x, int rows, float* y) {
  for (int r = 0; r < rows; ++r) std::copy_n(l.bias, l.out, y + std::size_t(r) * l.out);
  // y += x op(W): op(W) = W^T for a Linear [out, in], W for an ensemble member [in, out].
  cblas_sgemm(CblasRowMajor, CblasNoTrans, l.out_major ? CblasTrans : CblasNoTrans, rows, l.out,
              l.in, 1.0f, x, l.in, l.weight, l.out_major ? l.in : l.out, 1.0f, y, l.out);
}

void dense_backward(const DenseLayer& l, const float* x, const float* g, int rows,
                    bool parameter_gradients, float* x_grad, bool accumulate) {
  if (parameter_gradients && l.weight_grad) {
    if (l.out_major)  // dW [out, in] += g^T x
      cblas_sgemm(CblasRowMajor, CblasTrans, CblasNoTrans, l.out, l.in, rows, 1.0f, g, l.out, x,
                  l.in, 1.0f, l.weight_grad, l.in);
    else  // dW [in, out] += x^T g
      cblas_sgemm(CblasRowMajor, CblasTrans, CblasNoTrans, l.in, l.out, rows, 1.0f, x, l.in, g,
                  l.out, 1.0f, l.weight_grad, l.out);
    float* __restrict db = l.bias_grad;
    for (int r = 0; r < rows; ++r) {
      const float* __restrict row = g + std::size_t(r) * l.out;
      for (int j = 0; j < l.out; ++j) db[j] += row[j];
    }
  }
  // dL/dx = g op(W)^T.
  if (x_grad)
    cblas_sgemm(CblasRowMajor, CblasNoTrans, l.out_major ? CblasNoTrans : CblasTrans, rows, l.in,
                l.out, 1.0f, g, l.out, l.weight, l.out_major ? l.in : l.out,
                accumulate ? 1.0f : 0.0f, x_grad, l.in);
}

DenseLayer dense_layer_of(const torch::nn::Linear& linear) {
  const torch::Tensor& w = linear->weight;
  const torch::Tensor& b = linear->bias;
  if (!w.is_contiguous() || w.scalar_type() != torch::kFloat32)
    throw std::invalid_argument("FusedMlp: a Linear weight that is not contiguous float32");
  return DenseLayer{w.data_ptr<float>(),
                    fused_gradient_of(w, 0),
                    b.data_ptr<float>(),
                    fused_gradient_of(b, 0),
                    int(w.size(1)),
                    int(w.size(0)),
                    true};
}

FusedMlp::FusedMlp(std::vector<DenseLayer> layers) : layers_(std::move(layers)) {
  if (layers_.empty()) throw std::invalid_argument("FusedMlp: no layers");
  for (std::size_t k = 1; k < layers_.size(); ++k)
    if (layers_[k].in != layers_[k - 1].out)
      throw std::invalid_argument(
          fmt::format("FusedMlp: layer {} takes {} inputs, layer {} gives {}", k, layers_[k].in,
                      k - 1, layers_[k - 1].out));
  activations_.resize(layers_.size());
}

FusedMlp FusedMlp::of(MlpImpl& mlp) {
  std::vector<DenseLayer> layers;
  for (const torch::nn::Linear& linear : mlp.layers()) layers.push_back(dense_layer_of(linear));
  return FusedMlp(std::move(layers));
}

FusedMlp FusedMlp::of_member(EnsembleCriticImpl& ensemble, int member) {
  if (member < 0 || member >= ensemble.members())
    throw std::invalid_argument(
        fmt::format("FusedMlp: member {} of an ensemble of {}", member, ensemble.members()));
  std::vector<DenseLayer> layers;
  for (std::size_t k = 0; k < ensemble.layer_count(); ++k) {
    const torch::Tensor& w = ensemble.weight(k);  // [K, in, out]
    const torch::Tensor& b = ensemble.bias(k);    // [K, 1, out]
    if (!w.is_contiguous() || w.scalar_type() != torch::kFloat32)
      throw std::invalid_argument("FusedMlp: ensemble weights that are not contiguous float32");
    const auto in = w.size(1), out = w.size(2);
    const std::int64_t w_offset = member * in * out, b_offset = member * out;
    layers.push_back(DenseLayer{w.data_ptr<float>() + w_offset, fused_gradient_of(w, w_offset),
                                b.data_ptr<float>() + b_offset, fused_gradient_of(b, b_offset),
                                int(in), int(out), false});
  }
  return FusedMlp(std::move(layers));
}

const float* FusedMlp::forward(const float* x, int rows) {
  input_ = x;
  rows_ = rows;
  const float* in = x;
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    std::vector<float>& y = activations_[k];
    y.resize(std::size_t(rows) * std::size_t(layers_[k].out));
    dense_forward(layers_[k], in, rows, y.data());
    if (k + 1 < layers_.size())
      for (float& v : y) v = std::max(v, 0.0f);
    in = y.data();
  }
  return activations_.back().data();
}

void FusedMlp::backward(const float* output_grad, bool parameter_gradients, float* input_grad) {
  const int rows = rows_;
  const float* g = output_grad;  // dL/d(layer k's output before its ReLU), [rows, out]
  for (std::size_t k = layers_.size(); k-- > 0;) {
    const DenseLayer& l = layers_[k];
    const float* in = k == 0 ? input_ : activations_[k - 1].data();
    if (k == 0) {
      dense_backward(l, in, g, rows, parameter_gradients, input_grad);
      break;
    }
    grad_next_.resize(std::size_t(rows) * std::size_t(l.in));
    dense_backward(l, in, g, rows, parameter_gradients, grad_next_.data());
    // Through the previous layer's ReLU, branch-free so that it vectorises: about half the units
    // are off, at random.
    const float* __restrict active = activations_[k - 1].data();
    float* __restrict to = grad_next_.data();
    const std::size_t n = activations_[k - 1].size();
    for (std::size_t i = 0; i < n; ++i) to[i] = active[i] > 0.0f ? to[i] : 0.0f;
    grad_.swap(grad_next_);
    g = grad_.data();
  }
}

}  // namespace ssmc::drl
