#include "ssmc/drl/eigen_actor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ssmc::drl {

namespace eigen_actor_detail {

Eigen::MatrixXf to_matrix(const torch::Tensor& tensor) {
  const torch::Tensor t = tensor.detach().to(torch::kFloat32).contiguous();
  const auto rows = t.dim() == 1 ? 1 : t.size(0);
  const auto cols = t.dim() == 1 ? t.size(0) : t.size(1);
  return Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      t.data_ptr<float>(), rows, cols);
}

Eigen::VectorXf to_vector(const torch::Tensor& tensor) {
  const torch::Tensor t = tensor.detach().to(torch::kFloat32).contiguous();
  return Eigen::Map<const Eigen::VectorXf>(t.data_ptr<float>(), t.numel());
}

const torch::Tensor& named(const torch::OrderedDict<std::string, torch::Tensor>& tensors,
                           const std::string& key) {
  const torch::Tensor* found = tensors.find(key);
  if (found == nullptr)
    throw std::logic_error(fmt::format("EigenActor: module has no parameter '{}'", key));
  return *found;
}

}  // namespace eigen_actor_detail

void EigenActor::capture(const ObservationNormaliser& normaliser, TransformerEncoderImpl* encoder,
                         MlpImpl& actor, std::size_t observation_size, std::size_t action_size) {
  using namespace eigen_actor_detail;
  observation_size_ = observation_size;
  action_size_ = action_size;
  normalise_ = normaliser.enabled();
  clip_ = static_cast<float>(normaliser.clip());
  mean_ = to_vector(normaliser.mean_tensor());
  inverse_std_ = to_vector(normaliser.inverse_std_tensor());
  window_ = 0;
  if (encoder != nullptr) {
    const auto& o = encoder->options();
    window_ = o.window;
    heads_ = o.heads;
    model_dim_ = o.model_dim;
    const auto p = encoder->named_parameters();
    auto linear = [&](const std::string& name) {
      return Linear{to_matrix(named(p, name + ".weight")), to_vector(named(p, name + ".bias"))};
    };
    auto norm = [&](const std::string& name) {
      return Norm{to_vector(named(p, name + ".weight")), to_vector(named(p, name + ".bias"))};
    };
    embed_ = linear("embed");
    query_ = linear("query");
    key_value_ = linear("key_value");
    out_ = linear("out");
    ff1_ = linear("ff1");
    ff2_ = linear("ff2");
    norm1_ = norm("norm1");
    norm2_ = norm("norm2");
    positions_ = to_matrix(named(encoder->named_buffers(), "positions"));
    tokens_.resize(window_, static_cast<Eigen::Index>(observation_size + action_size));
    padded_.assign(static_cast<std::size_t>(window_), true);
  }
  layers_.clear();
  const auto p = actor.named_parameters();
  for (std::size_t k = 0; p.find("linear" + std::to_string(k) + ".weight") != nullptr; ++k) {
    const std::string name = "linear" + std::to_string(k);
    layers_.push_back({to_matrix(named(p, name + ".weight")), to_vector(named(p, name + ".bias"))});
  }
  if (layers_.empty()) throw std::logic_error("EigenActor: the actor has no linear layers");
  features_.resize(layers_.front().weight.cols());
}

template <class V>
void EigenActor::normalise(V&& v) const {
  if (!normalise_) return;
  for (Eigen::Index c = 0; c < static_cast<Eigen::Index>(observation_size_); ++c)
    v(c) = std::clamp((v(c) - mean_(c)) * inverse_std_(c), -clip_, clip_);
}

void EigenActor::layer_norm(const Norm& norm, Vector& x) {
  // LibTorch's LayerNorm: biased variance, eps 1e-5.
  const float mean = x.mean();
  const float variance = (x.array() - mean).square().mean();
  x = ((x.array() - mean) / std::sqrt(variance + 1e-5f)) * norm.gain.array() + norm.bias.array();
}

void EigenActor::encode() {
  const Eigen::Index k = window_, d = model_dim_, dh = d / heads_;
  embedded_ = (tokens_ * embed_.weight.transpose()).rowwise() + embed_.bias.transpose();
  embedded_ += positions_;
  const Vector last = embedded_.row(k - 1).transpose();
  const Vector q = query_.weight * last + query_.bias;
  key_value_rows_ =
      (embedded_ * key_value_.weight.transpose()).rowwise() + key_value_.bias.transpose();
  heads_out_.resize(d);
  scores_.resize(k);
  const float scale = std::sqrt(static_cast<float>(dh));
  for (Eigen::Index h = 0; h < heads_; ++h) {
    for (Eigen::Index j = 0; j < k; ++j)
      scores_(j) =
          padded_[static_cast<std::size_t>(j)]
              ? -std::numeric_limits<float>::infinity()
              : q.segment(h * dh, dh).dot(key_value_rows_.row(j).segment(h * dh, dh)) / scale;
    const float top = scores_.maxCoeff();
    scores_ = (scores_.array() - top).exp();
    scores_ /= scores_.sum();
    heads_out_.segment(h * dh, dh) =
        key_value_rows_.middleCols(d + h * dh, dh).transpose() * scores_;
  }
  y_ = last + out_.weight * heads_out_ + out_.bias;
  layer_norm(norm1_, y_);
  ff_ = (ff1_.weight * y_ + ff1_.bias).cwiseMax(0.0f);
  y_ += ff2_.weight * ff_ + ff2_.bias;
  layer_norm(norm2_, y_);
  features_.head(d) = y_;
}

std::vector<double> EigenActor::decide(const std::deque<std::vector<double>>& window,
                                       std::span<const double> condition) {
  if (!captured()) throw std::logic_error("EigenActor::decide before capture");
  if (window_ == 0)
    throw std::invalid_argument("EigenActor: an actor without encoder decides on one observation");
  if (window.empty() || window.size() > static_cast<std::size_t>(window_))
    throw std::invalid_argument(
        fmt::format("EigenActor: {} tokens for a window of {}", window.size(), window_));
  const auto width = static_cast<Eigen::Index>(observation_size_ + action_size_);
  // Right-aligned as in the agent's act_features: the padded positions come first, as zeros
  // normalised like any token (they are masked out of the attention).
  const auto offset = static_cast<std::size_t>(window_) - window.size();
  tokens_.setZero();
  for (std::size_t j = 0; j < static_cast<std::size_t>(window_); ++j) {
    padded_[j] = j < offset;
    auto row = tokens_.row(static_cast<Eigen::Index>(j));
    if (!padded_[j])
      for (Eigen::Index c = 0; c < width; ++c)
        row(c) = static_cast<float>(window[j - offset][static_cast<std::size_t>(c)]);
    normalise(row);
  }
  encode();
  return act(model_dim_, condition);
}

std::vector<double> EigenActor::decide(std::span<const double> observation,
                                       std::span<const double> condition) {
  if (!captured()) throw std::logic_error("EigenActor::decide before capture");
  if (window_ > 0 || observation.size() != observation_size_)
    throw std::invalid_argument(
        fmt::format("EigenActor: an observation of {} entries for an actor {} encoder on {}",
                    observation.size(), window_ > 0 ? "with an" : "without", observation_size_));
  for (std::size_t c = 0; c < observation_size_; ++c)
    features_(static_cast<Eigen::Index>(c)) = static_cast<float>(observation[c]);
  normalise(features_);
  return act(static_cast<Eigen::Index>(observation_size_), condition);
}

std::vector<double> EigenActor::act(Eigen::Index feature_size, std::span<const double> condition) {
  if (feature_size + static_cast<Eigen::Index>(condition.size()) != features_.size())
    throw std::invalid_argument(fmt::format("EigenActor: {} features and {} weights for {} inputs",
                                            feature_size, condition.size(), features_.size()));
  for (std::size_t i = 0; i < condition.size(); ++i)
    features_(feature_size + static_cast<Eigen::Index>(i)) = static_cast<float>(condition[i]);
  const Vector* x = &features_;
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    Vector& into = k % 2 == 0 ? hidden_a_ : hidden_b_;
    into.noalias() = layers_[k].weight * *x;
    into += layers_[k].bias;
    if (k + 1 < layers_.size()) into = into.cwiseMax(0.0f);
    x = &into;
  }
  std::vector<double> action(action_size_);
  for (std::size_t i = 0; i < action_size_; ++i)
    action[i] = static_cast<double>(std::tanh((*x)(static_cast<Eigen::Index>(i))));
  return action;
}

}  // namespace ssmc::drl
