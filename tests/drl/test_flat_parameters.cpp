#include "ssmc/drl/flat_parameters.hpp"
#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/scalar_adam.hpp"
#include "ssmc/drl/soft_update.hpp"
// Catch last: LibTorch may pull in glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

using namespace ssmc::drl;

namespace {
// Loss of a fixed batch through `net`.
torch::Tensor loss_of(Mlp& net, std::int64_t seed) {
  torch::manual_seed(seed);
  const torch::Tensor x = torch::randn({16, 3});
  return net->forward(x).pow(2).sum();
}
}  // namespace

TEST_CASE("flat parameters keep values and give the same Adam steps as per-tensor Adam",
          "[drl][flat_parameters]") {
  torch::manual_seed(5);
  Mlp a(MlpOptions{3, {8, 8}, 2});
  Mlp b(MlpOptions{3, {8, 8}, 2});
  for (std::size_t k = 0; k < a->parameters().size(); ++k) {
    torch::NoGradGuard no_grad;
    b->parameters()[k].copy_(a->parameters()[k]);
  }
  std::vector<torch::Tensor> before;
  for (const auto& p : b->parameters()) before.push_back(p.detach().clone());
  FlatParameters flat({b->parameters()});
  for (std::size_t k = 0; k < before.size(); ++k)
    CHECK(torch::equal(b->parameters()[k], before[k]));
  std::int64_t n = 0;
  for (const auto& p : b->parameters()) n += p.numel();
  CHECK(flat.numel() == n);

  torch::optim::Adam per_tensor(a->parameters(), torch::optim::AdamOptions(1e-2));
  torch::optim::Adam flat_adam(std::vector<torch::Tensor>{flat.leaf()},
                               torch::optim::AdamOptions(1e-2));
  for (int step = 0; step < 5; ++step) {
    per_tensor.zero_grad();
    loss_of(a, step).backward();
    per_tensor.step();
    flat.zero_grad();
    loss_of(b, step).backward();
    // The gradients landed in the flat buffer, in the parameters' own views.
    CHECK(flat.gradient().abs().sum().item<double>() > 0.0);
    flat_adam.step();
  }
  for (std::size_t k = 0; k < before.size(); ++k)
    CHECK(torch::allclose(a->parameters()[k], b->parameters()[k], 1e-5, 1e-6));
}

TEST_CASE("soft update of a range of groups", "[drl][flat_parameters]") {
  torch::manual_seed(6);
  Mlp s1(MlpOptions{2, {4}, 1}), s2(MlpOptions{2, {3}, 1});
  Mlp t1(MlpOptions{2, {4}, 1});
  FlatParameters source({s1->parameters(), s2->parameters()});
  FlatParameters target({t1->parameters()});
  std::vector<torch::Tensor> t_before, s_values;
  for (const auto& p : t1->parameters()) t_before.push_back(p.detach().clone());
  for (const auto& p : s1->parameters()) s_values.push_back(p.detach().clone());
  const torch::Tensor first = source.groups(0, 0);
  CHECK(first.numel() == target.numel());
  soft_update(target.data(), first, 0.25);
  for (std::size_t k = 0; k < t_before.size(); ++k)
    CHECK(
        torch::allclose(t1->parameters()[k], 0.25 * s_values[k] + 0.75 * t_before[k], 1e-6, 1e-7));
  CHECK(source.groups(0, 1).numel() == source.numel());
  CHECK_THROWS_AS(source.groups(1, 2), std::invalid_argument);
}

TEST_CASE("scalar Adam takes torch::optim::Adam's steps", "[drl][flat_parameters]") {
  torch::Tensor p = torch::full({1}, 0.3, torch::kFloat64).requires_grad_(true);
  torch::optim::Adam reference(std::vector<torch::Tensor>{p}, torch::optim::AdamOptions(3e-3));
  ScalarAdam adam;
  adam.learning_rate = 3e-3;
  double q = 0.3;
  for (int step = 0; step < 20; ++step) {
    const double g = std::sin(0.7 * step) + 0.5;  // any gradient sequence
    reference.zero_grad();
    (p * g).sum().backward();
    reference.step();
    adam.step(q, g);
    CHECK(q == Approx(p.item<double>()).epsilon(1e-12));
  }
  CHECK(adam.steps == 20);
}
