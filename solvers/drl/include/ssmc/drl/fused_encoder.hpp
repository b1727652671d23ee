#pragma once
// TransSAC's last-token encoder (transformer_encoder.hpp, Eqs. 25-28) forward and backward by hand
// over BLAS, on the memory LibTorch keeps its parameters and gradients in, as FusedMlp does for
// the heads. With the heads fused the encoder's autograd was most of a TransSAC step, nearly all
// of it LibTorch's per-operation cost (docs/drl.md). The same function as TransformerEncoder to
// float rounding (tests/drl/test_fused_sac_heads.cpp):
//   x = tokens We^T + be + E_pos; l = x_K                                   (embedding, Eq. 25)
//   q = l Wq^T + bq; [k v] = x Wkv^T + bkv; per head a = softmax(q k^T / sqrt(d_h)) over the
//   unpadded positions; o = concat_h (a v) Wo^T + bo                          (Eqs. 26-27)
//   y = LN1(l + o); z = LN2(y + W2 relu(W1 y + b1) + b2)                      (Eq. 28, post-norm)
// Backward: the layer norms' dz -> du = (g dz - mean(g dz) - n mean(g dz n)) / sigma, the
// softmax's ds = a (da - sum_j a_j da_j), and the products' transposes.
#include <vector>

#include "ssmc/drl/fused_mlp.hpp"
#include "ssmc/drl/transformer_encoder.hpp"

namespace ssmc::drl {

class FusedEncoder {
 public:
  // Points at the encoder's parameters (and gradients, where it has them); cheap, call per step.
  void bind(TransformerEncoderImpl& encoder);

  // tokens [rows, K, token_size] row-major, padding [rows, K] (true: padded; the last position
  // never); returns the last token's encoding [rows, d_model]. Keeps what backward() needs: the
  // tokens must stay alive and unchanged until then.
  const float* forward(const float* tokens, const bool* padding, int rows);
  // Adds dL/d(parameters) for dL/d(encoding) [rows, d_model] of the last forward().
  void backward(const float* encoding_grad);

 private:
  struct Norm {
    const float* gain = nullptr;
    const float* shift = nullptr;
    float* gain_grad = nullptr;
    float* shift_grad = nullptr;
  };
  // z = LN(u) row by row, keeping the standardised n and 1/sigma.
  void norm_forward(const Norm& norm, const float* u, float* n, float* inv_sigma, float* z) const;
  // du from dz, adding the gain's and the shift's gradients.
  void norm_backward(const Norm& norm, const float* n, const float* inv_sigma, const float* dz,
                     float* du) const;

  DenseLayer embed_, query_, key_value_, out_, ff1_, ff2_;
  Norm norm1_, norm2_;
  const float* positions_ = nullptr;
  int window_ = 0, model_dim_ = 0, heads_ = 0, token_size_ = 0, expansion_ = 0;

  // The last forward's values, [rows, ...].
  int rows_ = 0;
  const float* tokens_ = nullptr;
  const bool* padding_ = nullptr;
  std::vector<float> x_, last_, q_, kv_, attention_, heads_out_, o_, n1_, inv_sigma1_, y_, f_, g_,
      n2_, inv_sigma2_, z_;
  // Backward scratch.
  std::vector<float> du2_, dy_, df_, du1_, dheads_, dq_, dkv_, dx_, dlast_, work_;
};

}  // namespace ssmc::drl
