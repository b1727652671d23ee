#include "ssmc/drl/fused_sac_heads.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ssmc/drl/tanh_gaussian.hpp"

namespace ssmc::drl {

namespace {

// log(1 + e^z) without overflow; torch's softplus (threshold 20) returns z itself above 20, which
// agrees with this to float precision.
double fused_softplus(double z) {
  return z > 0.0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z));
}

}  // namespace

void FusedSacHeads::bind(MlpImpl& actor, EnsembleCriticImpl& q, VectorCriticImpl& value,
                         VectorCriticImpl& value_target) {
  actor_ = FusedMlp::of(actor);
  value_ = FusedMlp::of(value.body());
  value_target_ = FusedMlp::of(value_target.body());
  q_.clear();
  for (int k = 0; k < int(q.members()); ++k) q_.push_back(FusedMlp::of_member(q, k));
  features_ = actor_.input_size();
  actions_ = actor_.output_size() / 2;
  objectives_ = value_.output_size();
  if (q_.empty() || q_.front().input_size() != features_ + actions_ ||
      value_.input_size() != features_ || q_.front().output_size() != objectives_)
    throw std::invalid_argument(fmt::format(
        "FusedSacHeads: actor {} -> {}, Q {} -> {}, V {} -> {}: the Q's must take the actor's "
        "input and action, and Q and V give one output per objective",
        features_, 2 * actions_, q_.empty() ? 0 : q_.front().input_size(),
        q_.empty() ? 0 : q_.front().output_size(), value_.input_size(), objectives_));
  q_pi_.resize(q_.size());
}

FusedSacHeads::ActorResult FusedSacHeads::actor_gradients(const FusedSacBatch& batch,
                                                          double alpha) {
  const int rows = batch.rows, x_size = features_, a_size = actions_, m_size = objectives_;
  const int q_size = x_size + a_size;
  const double inv_rows = 1.0 / double(rows);
  const double log_prob_constant = 0.5 * std::log(2.0 * std::numbers::pi) + 2.0 * std::numbers::ln2;
  auto weight = [&](int r, int m) {
    return double(batch.weights[batch.per_row_weights ? r * m_size + m : m]);
  };

  // Policy: u = mu + sigma noise, a = tanh(u), log pi (tanh_gaussian.cpp), and [x, a] for the Q's.
  const float* out = actor_.forward(batch.x, rows);  // [rows, 2A]: mean, raw log sigma
  q_input_.resize(std::size_t(rows) * q_size);
  log_prob_.assign(std::size_t(rows), 0.0f);
  std::vector<float>& sigma_noise = actor_grad_;  // reused below for the actor's output gradient
  sigma_noise.resize(std::size_t(rows) * 2 * a_size);
  ActorResult result;
  for (int r = 0; r < rows; ++r) {
    std::copy_n(batch.x + std::size_t(r) * x_size, x_size,
                q_input_.data() + std::size_t(r) * q_size);
    double log_prob = 0.0;
    for (int j = 0; j < a_size; ++j) {
      const double mean = out[r * 2 * a_size + j];
      const double log_std =
          std::clamp(double(out[r * 2 * a_size + a_size + j]), log_std_min, log_std_max);
      const double noise = batch.noise[r * a_size + j];
      const double sigma = std::exp(log_std);
      const double u = mean + sigma * noise;
      q_input_[std::size_t(r) * q_size + x_size + j] = float(std::tanh(u));
      log_prob +=
          -0.5 * noise * noise - log_prob_constant - log_std + 2.0 * (u + fused_softplus(-2.0 * u));
      sigma_noise[std::size_t(r) * 2 * a_size + j] = float(sigma * noise);
    }
    log_prob_[std::size_t(r)] = float(log_prob);
  }

  // Frozen critics at the policy's actions; the scalarised minimum picks a member per row.
  std::vector<int> chosen(std::size_t(rows), 0);
  std::vector<double> q_min(std::size_t(rows), 0.0);
  for (std::size_t k = 0; k < q_.size(); ++k) {
    const float* q = q_[k].forward(q_input_.data(), rows);
    q_pi_[k].assign(q, q + std::size_t(rows) * m_size);
    for (int r = 0; r < rows; ++r) {
      double s = 0.0;
      for (int m = 0; m < m_size; ++m) s += weight(r, m) * double(q[r * m_size + m]);
      if (k == 0 || s < q_min[std::size_t(r)]) {
        q_min[std::size_t(r)] = s;
        chosen[std::size_t(r)] = int(k);
      }
    }
  }
  for (int r = 0; r < rows; ++r) {
    result.loss += (alpha * double(log_prob_[std::size_t(r)]) - q_min[std::size_t(r)]) * inv_rows;
    result.log_prob_mean += double(log_prob_[std::size_t(r)]) * inv_rows;
    result.q_min_mean += q_min[std::size_t(r)] * inv_rows;
  }

  // dL/da through the chosen member of each row (each member kept its own activations): dL/dQ_k,m =
  // -tau_m / rows there, 0 elsewhere.
  action_grad_.assign(std::size_t(rows) * a_size, 0.0f);
  input_grad_.resize(std::size_t(rows) * q_size);
  output_grad_.resize(std::size_t(rows) * m_size);
  for (std::size_t k = 0; k < q_.size(); ++k) {
    for (int r = 0; r < rows; ++r)
      for (int m = 0; m < m_size; ++m)
        output_grad_[std::size_t(r) * m_size + m] =
            chosen[std::size_t(r)] == int(k) ? float(-weight(r, m) * inv_rows) : 0.0f;
    q_[k].backward(output_grad_.data(), false, input_grad_.data());
    for (int r = 0; r < rows; ++r)
      for (int j = 0; j < a_size; ++j)
        action_grad_[std::size_t(r) * a_size + j] +=
            input_grad_[std::size_t(r) * q_size + x_size + j];
  }

  // Back to the actor's outputs: u (mean) and the clamped log sigma.
  const double alpha_per_row = alpha * inv_rows;
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < a_size; ++j) {
      const double a = q_input_[std::size_t(r) * q_size + x_size + j];
      const double g_u = double(action_grad_[std::size_t(r) * a_size + j]) * (1.0 - a * a) +
                         alpha_per_row * 2.0 * a;
      const double raw = out[r * 2 * a_size + a_size + j];
      const bool inside = raw >= log_std_min && raw <= log_std_max;
      float& g_mean = actor_grad_[std::size_t(r) * 2 * a_size + j];
      float& g_log_std = actor_grad_[std::size_t(r) * 2 * a_size + a_size + j];
      const double sn = g_mean;  // sigma * noise, stored above in this slot
      g_mean = float(g_u);
      g_log_std = inside ? float(g_u * sn - alpha_per_row) : 0.0f;
    }
  actor_.backward(actor_grad_.data(), true, nullptr);
  return result;
}

double FusedSacHeads::critic_gradients(const FusedSacBatch& batch, double alpha, double discount,
                                       float* x_grad) {
  const int rows = batch.rows, x_size = features_, a_size = actions_, m_size = objectives_;
  const int q_size = x_size + a_size;
  const double inv_rows = 1.0 / double(rows);
  double loss = 0.0;

  // Targets: v = min_k Q_k(x, a~pi) - alpha log pi (per objective), q = r + gamma (1 - d) V-hat.
  std::vector<float> v_target(std::size_t(rows) * m_size), q_target(std::size_t(rows) * m_size);
  for (int r = 0; r < rows; ++r)
    for (int m = 0; m < m_size; ++m) {
      const std::size_t i = std::size_t(r) * m_size + m;
      float low = q_pi_[0][i];
      for (std::size_t k = 1; k < q_.size(); ++k) low = std::min(low, q_pi_[k][i]);
      v_target[i] = float(double(low) - alpha * double(log_prob_[std::size_t(r)]));
    }
  const float* v_next = value_target_.forward(batch.x_next, rows);
  for (int r = 0; r < rows; ++r)
    for (int m = 0; m < m_size; ++m) {
      const std::size_t i = std::size_t(r) * m_size + m;
      q_target[i] = float(double(batch.reward[i]) +
                          discount * (1.0 - double(batch.terminated[r])) * double(v_next[i]));
    }

  if (x_grad) std::fill_n(x_grad, std::size_t(rows) * x_size, 0.0f);
  for (int r = 0; r < rows; ++r) {
    std::copy_n(batch.x + std::size_t(r) * x_size, x_size,
                q_input_.data() + std::size_t(r) * q_size);
    std::copy_n(batch.action + std::size_t(r) * a_size, a_size,
                q_input_.data() + std::size_t(r) * q_size + x_size);
  }
  auto squared_error = [&](FusedMlp& net, const float* input, const std::vector<float>& target,
                           float* grad_of_input) {
    const float* y = net.forward(input, rows);
    for (std::size_t i = 0; i < target.size(); ++i) {
      const double e = double(y[i]) - double(target[i]);
      loss += 0.5 * e * e * inv_rows;
      output_grad_[i] = float(e * inv_rows);
    }
    net.backward(output_grad_.data(), true, grad_of_input);
  };
  for (FusedMlp& q : q_) {
    squared_error(q, q_input_.data(), q_target, x_grad ? input_grad_.data() : nullptr);
    if (x_grad)
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < x_size; ++c)
          x_grad[std::size_t(r) * x_size + c] += input_grad_[std::size_t(r) * q_size + c];
  }
  std::vector<float> v_input_grad(x_grad ? std::size_t(rows) * x_size : 0);
  squared_error(value_, batch.x, v_target, x_grad ? v_input_grad.data() : nullptr);
  if (x_grad)
    for (std::size_t i = 0; i < v_input_grad.size(); ++i) x_grad[i] += v_input_grad[i];
  return loss;
}

}  // namespace ssmc::drl
