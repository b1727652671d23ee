// The fused SAC heads and encoder (fused_sac_heads.hpp, fused_encoder.hpp) against LibTorch's
// autograd: two agents built alike, one with fused_heads on and one off, take the same gradient
// step on the same batch and noise; their actor and critic gradients (V, encoder, Q) and losses
// must agree to float rounding, and stay together over further steps. Also a single FusedMlp and
// the encoder's forward against LibTorch.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "ssmc/drl/fused_encoder.hpp"
#include "ssmc/drl/fused_mlp.hpp"
#include "ssmc/drl/sac.hpp"
#include "ssmc/random.hpp"

using namespace ssmc::drl;

namespace {

constexpr std::size_t observation_size = 6, action_size = 2, reward_size = 2;

AgentConfig config_for(const std::string& algorithm, bool fused, bool conditioned) {
  AgentConfig c;
  c.algorithm = algorithm;
  c.seed = 11;
  c.warmup_steps = 0;
  c.batch_size = 64;
  c.replay_capacity = 1000;
  c.transsac.window = 3;
  c.transsac.model_dim = 16;
  c.transsac.heads = 4;
  c.hidden_width = 32;
  c.weight_conditioned = conditioned;
  c.mab = false;
  c.sac.fused_heads = fused;
  return c;
}

void fill(Agent& agent) {
  ssmc::Rng rng(5);
  auto vec = [&](std::size_t n, double scale) {
    std::vector<double> v(n);
    for (double& x : v) x = scale * rng.uniform(-1.0, 1.0);
    return v;
  };
  for (std::size_t k = 0; k < 300; ++k) {
    if (k % 20 == 0) agent.begin_episode(k, true);
    agent.observe(Transition{vec(observation_size, 3.0), vec(action_size, 1.0),
                             vec(reward_size, 1.0), vec(observation_size, 3.0), k % 37 == 5,
                             k % 20 == 19});
    if (k % 20 == 19) agent.end_episode(std::vector<double>(reward_size, 0.0));
  }
}

// max |a - b| relative to the largest entry of b (at least 1).
double relative_gap(const torch::Tensor& a, const torch::Tensor& b) {
  const double scale = std::max(1.0, b.abs().max().item<double>());
  return (a - b).abs().max().item<double>() / scale;
}

void compare(const std::string& algorithm, bool conditioned) {
  INFO(algorithm << (conditioned ? ", weight-conditioned" : ""));
  SacAgent fused(config_for(algorithm, true, conditioned), observation_size, action_size,
                 reward_size, algorithm == "transsac");
  SacAgent autograd(config_for(algorithm, false, conditioned), observation_size, action_size,
                    reward_size, algorithm == "transsac");
  fill(fused);
  fill(autograd);
  for (int step = 0; step < 5; ++step) {
    INFO("gradient step " << step);
    const auto a = fused.gradient_step();
    const auto b = autograd.gradient_step();
    // The first step's gradients come from identical parameters: float rounding only. Later ones
    // from parameters that have drifted apart by rounding through Adam.
    const double tolerance = step == 0 ? 1e-6 : 1e-5;
    CHECK(relative_gap(fused.actor_gradient(), autograd.actor_gradient()) < tolerance);
    CHECK(relative_gap(fused.critic_gradient(), autograd.critic_gradient()) < tolerance);
    for (std::size_t i : {0, 1, 4})  // critic loss, actor loss, mean min-Q
      CHECK(a[i] == Approx(b[i]).epsilon(1e-5).margin(1e-6));
    CHECK(a[3] == Approx(b[3]).epsilon(1e-6));  // alpha
  }
}

}  // namespace

TEST_CASE("fused SAC heads give LibTorch autograd's gradients", "[fused]") {
  compare("sac", false);
  compare("sac", true);
}

TEST_CASE("fused TransSAC heads and encoder give LibTorch autograd's gradients", "[fused]") {
  compare("transsac", false);
  compare("transsac", true);
}

TEST_CASE("a FusedMlp's forward and backward equal autograd's", "[fused]") {
  torch::manual_seed(3);
  Mlp mlp(MlpOptions{5, {7, 9}, 3});
  for (auto& p : mlp->parameters()) p.mutable_grad() = torch::zeros_like(p);
  const torch::Tensor x = torch::randn({4, 5}).requires_grad_(true);
  const torch::Tensor upstream = torch::randn({4, 3});
  const torch::Tensor y = mlp->forward(x);
  (y * upstream).sum().backward();

  std::vector<torch::Tensor> expected;
  for (auto& p : mlp->parameters()) {
    expected.push_back(p.grad().clone());
    p.mutable_grad().zero_();
  }
  FusedMlp fused = FusedMlp::of(*mlp);
  const torch::Tensor x_values = x.detach().contiguous();
  const float* out = fused.forward(x_values.data_ptr<float>(), 4);
  const torch::Tensor fused_y = torch::from_blob(const_cast<float*>(out), {4, 3}).clone();
  CHECK(relative_gap(fused_y, y.detach()) < 1e-6);
  torch::Tensor input_grad = torch::zeros({4, 5});
  fused.backward(upstream.contiguous().data_ptr<float>(), true, input_grad.data_ptr<float>());
  CHECK(relative_gap(input_grad, x.grad()) < 1e-6);
  const auto parameters = mlp->parameters();
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    INFO("parameter " << k);
    CHECK(relative_gap(parameters[k].grad(), expected[k]) < 1e-6);
  }
}

TEST_CASE("the fused encoder's encoding equals TransformerEncoder's, padded rows too", "[fused]") {
  torch::manual_seed(4);
  TransformerEncoder encoder(TransformerEncoderOptions{5, 16, 4, 2, 3, 10000.0});
  const torch::Tensor tokens = torch::randn({6, 3, 5});
  torch::Tensor padding = torch::zeros({6, 3}, torch::kBool);
  padding[1][0] = true;  // a window one step into the episode
  padding[2][0] = true;
  padding[2][1] = true;  // the first step: only the last token
  torch::NoGradGuard no_grad;
  const torch::Tensor expected = encoder->forward(tokens, padding);
  FusedEncoder fused;
  fused.bind(*encoder);
  const float* z = fused.forward(tokens.contiguous().data_ptr<float>(),
                                 padding.contiguous().data_ptr<bool>(), 6);
  CHECK(relative_gap(torch::from_blob(const_cast<float*>(z), {6, 16}).clone(), expected) < 1e-6);
}
