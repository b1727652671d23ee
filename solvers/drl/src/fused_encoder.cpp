#include "ssmc/drl/fused_encoder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ssmc::drl {

namespace {

constexpr float layer_norm_eps = 1e-5f;  // LibTorch's LayerNorm default

const torch::Tensor& encoder_tensor(const torch::OrderedDict<std::string, torch::Tensor>& named,
                                    const std::string& name) {
  const torch::Tensor* t = named.find(name);
  if (t == nullptr || !t->is_contiguous() || t->scalar_type() != torch::kFloat32)
    throw std::invalid_argument("FusedEncoder: the encoder has no contiguous float32 " + name);
  return *t;
}

float* encoder_gradient(const torch::Tensor& t) {
  return t.grad().defined() ? t.grad().data_ptr<float>() : nullptr;
}

}  // namespace

void FusedEncoder::bind(TransformerEncoderImpl& encoder) {
  const auto& o = encoder.options();
  window_ = int(o.window);
  model_dim_ = int(o.model_dim);
  heads_ = int(o.heads);
  token_size_ = int(o.token_size);
  expansion_ = int(o.ff_expansion);
  const auto named = encoder.named_parameters();
  auto linear = [&](const std::string& name) {
    const torch::Tensor& w = encoder_tensor(named, name + ".weight");
    const torch::Tensor& b = encoder_tensor(named, name + ".bias");
    return DenseLayer{w.data_ptr<float>(),
                      encoder_gradient(w),
                      b.data_ptr<float>(),
                      encoder_gradient(b),
                      int(w.size(1)),
                      int(w.size(0)),
                      true};
  };
  auto norm = [&](const std::string& name) {
    const torch::Tensor& w = encoder_tensor(named, name + ".weight");
    const torch::Tensor& b = encoder_tensor(named, name + ".bias");
    return Norm{w.data_ptr<float>(), b.data_ptr<float>(), encoder_gradient(w), encoder_gradient(b)};
  };
  embed_ = linear("embed");
  query_ = linear("query");
  key_value_ = linear("key_value");
  out_ = linear("out");
  ff1_ = linear("ff1");
  ff2_ = linear("ff2");
  norm1_ = norm("norm1");
  norm2_ = norm("norm2");
  positions_ = encoder_tensor(encoder.named_buffers(), "positions").data_ptr<float>();
}

void FusedEncoder::norm_forward(const Norm& norm, const float* u, float* n, float* inv_sigma,
                                float* z) const {
  const int d = model_dim_;
  for (int r = 0; r < rows_; ++r) {
    const float* ur = u + std::size_t(r) * d;
    double mean = 0.0, var = 0.0;
    for (int c = 0; c < d; ++c) mean += ur[c];
    mean /= d;
    for (int c = 0; c < d; ++c) var += (ur[c] - mean) * (ur[c] - mean);
    var /= d;  // biased, as LibTorch's LayerNorm
    const float s = float(1.0 / std::sqrt(var + layer_norm_eps));
    inv_sigma[r] = s;
    for (int c = 0; c < d; ++c) {
      const float v = float(ur[c] - mean) * s;
      n[std::size_t(r) * d + c] = v;
      z[std::size_t(r) * d + c] = v * norm.gain[c] + norm.shift[c];
    }
  }
}

void FusedEncoder::norm_backward(const Norm& norm, const float* n, const float* inv_sigma,
                                 const float* dz, float* du) const {
  const int d = model_dim_;
  for (int r = 0; r < rows_; ++r) {
    const float* nr = n + std::size_t(r) * d;
    const float* dzr = dz + std::size_t(r) * d;
    double mean_dn = 0.0, mean_dn_n = 0.0;
    for (int c = 0; c < d; ++c) {
      const double dn = double(dzr[c]) * norm.gain[c];
      mean_dn += dn;
      mean_dn_n += dn * nr[c];
      if (norm.gain_grad) {
        norm.gain_grad[c] += dzr[c] * nr[c];
        norm.shift_grad[c] += dzr[c];
      }
    }
    mean_dn /= d;
    mean_dn_n /= d;
    for (int c = 0; c < d; ++c)
      du[std::size_t(r) * d + c] =
          float((double(dzr[c]) * norm.gain[c] - mean_dn - nr[c] * mean_dn_n) * inv_sigma[r]);
  }
}

const float* FusedEncoder::forward(const float* tokens, const bool* padding, int rows) {
  const int k = window_, d = model_dim_, h = heads_, dh = d / h, f = expansion_ * d;
  const std::size_t bk = std::size_t(rows) * k, bd = std::size_t(rows) * d;
  rows_ = rows;
  tokens_ = tokens;
  padding_ = padding;
  x_.resize(bk * d);
  last_.resize(bd);
  q_.resize(bd);
  kv_.resize(bk * 2 * d);
  attention_.resize(std::size_t(rows) * h * k);
  heads_out_.resize(bd);
  o_.resize(bd);
  n1_.resize(bd);
  inv_sigma1_.resize(std::size_t(rows));
  y_.resize(bd);
  f_.resize(std::size_t(rows) * f);
  g_.resize(bd);
  n2_.resize(bd);
  inv_sigma2_.resize(std::size_t(rows));
  z_.resize(bd);

  dense_forward(embed_, tokens, int(bk), x_.data());  // [B*K, d]
  for (std::size_t i = 0; i < bk; ++i)
    for (int c = 0; c < d; ++c) x_[i * d + c] += positions_[(i % k) * d + c];
  for (int r = 0; r < rows; ++r)
    std::copy_n(x_.data() + (std::size_t(r) * k + k - 1) * d, d, last_.data() + std::size_t(r) * d);
  dense_forward(query_, last_.data(), rows, q_.data());
  dense_forward(key_value_, x_.data(), int(bk), kv_.data());  // [B*K, 2d]: keys, then values

  const float scale = 1.0f / std::sqrt(float(dh));
  for (int r = 0; r < rows; ++r)
    for (int head = 0; head < h; ++head) {
      float* a = attention_.data() + (std::size_t(r) * h + head) * k;
      const float* qh = q_.data() + std::size_t(r) * d + head * dh;
      float top = -std::numeric_limits<float>::infinity();
      for (int j = 0; j < k; ++j) {
        if (padding[std::size_t(r) * k + j]) {
          a[j] = -std::numeric_limits<float>::infinity();
          continue;
        }
        const float* key = kv_.data() + (std::size_t(r) * k + j) * 2 * d + head * dh;
        float s = 0.0f;
        for (int e = 0; e < dh; ++e) s += qh[e] * key[e];
        a[j] = s * scale;
        top = std::max(top, a[j]);
      }
      float sum = 0.0f;
      for (int j = 0; j < k; ++j) sum += (a[j] = std::exp(a[j] - top));  // exp(-inf) = 0
      float* out = heads_out_.data() + std::size_t(r) * d + head * dh;
      std::fill_n(out, dh, 0.0f);
      for (int j = 0; j < k; ++j) {
        a[j] /= sum;
        const float* value = kv_.data() + (std::size_t(r) * k + j) * 2 * d + d + head * dh;
        for (int e = 0; e < dh; ++e) out[e] += a[j] * value[e];
      }
    }
  dense_forward(out_, heads_out_.data(), rows, o_.data());
  for (std::size_t i = 0; i < bd; ++i) o_[i] += last_[i];  // u1 = l + o, kept in o_
  norm_forward(norm1_, o_.data(), n1_.data(), inv_sigma1_.data(), y_.data());
  dense_forward(ff1_, y_.data(), rows, f_.data());
  for (float& v : f_) v = std::max(v, 0.0f);
  dense_forward(ff2_, f_.data(), rows, g_.data());
  for (std::size_t i = 0; i < bd; ++i) g_[i] += y_[i];  // u2 = y + ff(y), kept in g_
  norm_forward(norm2_, g_.data(), n2_.data(), inv_sigma2_.data(), z_.data());
  return z_.data();
}

void FusedEncoder::backward(const float* dz) {
  const int rows = rows_, k = window_, d = model_dim_, h = heads_, dh = d / h, f = expansion_ * d;
  const std::size_t bk = std::size_t(rows) * k, bd = std::size_t(rows) * d;
  du2_.resize(bd);
  dy_.resize(bd);
  df_.resize(std::size_t(rows) * f);
  du1_.resize(bd);
  dheads_.resize(bd);
  dq_.resize(bd);
  dkv_.assign(bk * 2 * d, 0.0f);
  dx_.resize(bk * d);
  dlast_.resize(bd);

  norm_backward(norm2_, n2_.data(), inv_sigma2_.data(), dz, du2_.data());
  // u2 = y + ff2(relu(ff1(y))): dy = du2 + the feed-forward's input gradient.
  dense_backward(ff2_, f_.data(), du2_.data(), rows, true, df_.data());
  for (std::size_t i = 0; i < df_.size(); ++i) df_[i] = f_[i] > 0.0f ? df_[i] : 0.0f;
  std::copy(du2_.begin(), du2_.end(), dy_.begin());
  dense_backward(ff1_, y_.data(), df_.data(), rows, true, dy_.data(), /*accumulate=*/true);
  norm_backward(norm1_, n1_.data(), inv_sigma1_.data(), dy_.data(), du1_.data());
  // u1 = l + out(heads): dl = du1 + ..., d(heads) from the output projection.
  dense_backward(out_, heads_out_.data(), du1_.data(), rows, true, dheads_.data());
  std::copy(du1_.begin(), du1_.end(), dlast_.begin());

  const float scale = 1.0f / std::sqrt(float(dh));
  work_.resize(std::size_t(k));
  for (int r = 0; r < rows; ++r)
    for (int head = 0; head < h; ++head) {
      const float* a = attention_.data() + (std::size_t(r) * h + head) * k;
      const float* dout = dheads_.data() + std::size_t(r) * d + head * dh;
      const float* qh = q_.data() + std::size_t(r) * d + head * dh;
      float* dqh = dq_.data() + std::size_t(r) * d + head * dh;
      // da_j = dout . v_j, dv_j = a_j dout; ds = a (da - sum a da).
      float weighted = 0.0f;
      for (int j = 0; j < k; ++j) {
        const std::size_t row = (std::size_t(r) * k + j) * 2 * d;
        const float* value = kv_.data() + row + d + head * dh;
        float* dvalue = dkv_.data() + row + d + head * dh;
        float da = 0.0f;
        for (int e = 0; e < dh; ++e) {
          da += dout[e] * value[e];
          dvalue[e] += a[j] * dout[e];
        }
        work_[std::size_t(j)] = da;
        weighted += a[j] * da;
      }
      std::fill_n(dqh, dh, 0.0f);
      for (int j = 0; j < k; ++j) {
        const float ds = a[j] * (work_[std::size_t(j)] - weighted) * scale;
        if (ds == 0.0f) continue;  // padded positions have a = 0
        const std::size_t row = (std::size_t(r) * k + j) * 2 * d;
        const float* key = kv_.data() + row + head * dh;
        float* dkey = dkv_.data() + row + head * dh;
        for (int e = 0; e < dh; ++e) {
          dqh[e] += ds * key[e];
          dkey[e] += ds * qh[e];
        }
      }
    }
  dense_backward(query_, last_.data(), dq_.data(), rows, true, dlast_.data(), /*accumulate=*/true);
  dense_backward(key_value_, x_.data(), dkv_.data(), int(bk), true, dx_.data());
  for (int r = 0; r < rows; ++r) {
    float* to = dx_.data() + (std::size_t(r) * k + k - 1) * d;
    const float* from = dlast_.data() + std::size_t(r) * d;
    for (int c = 0; c < d; ++c) to[c] += from[c];
  }
  dense_backward(embed_, tokens_, dx_.data(), int(bk), true, nullptr);
}

}  // namespace ssmc::drl
