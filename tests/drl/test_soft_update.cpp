#include "ssmc/drl/flat_parameters.hpp"
#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/soft_update.hpp"
// Catch last: LibTorch may pull in glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

using namespace ssmc::drl;

TEST_CASE("soft update is kappa * source + (1 - kappa) * target", "[drl][soft_update]") {
  torch::manual_seed(3);
  Mlp source(MlpOptions{3, {4}, 2});
  Mlp target(MlpOptions{3, {4}, 2});
  FlatParameters source_flat({source->parameters()}), target_flat({target->parameters()});
  std::vector<torch::Tensor> before;
  for (const auto& p : target->parameters()) before.push_back(p.detach().clone());
  soft_update(target_flat.data(), source_flat.data(), 0.005);
  const auto tp = target->parameters();
  const auto sp = source->parameters();
  for (std::size_t k = 0; k < tp.size(); ++k) {
    const torch::Tensor expected = 0.005 * sp[k].detach() + 0.995 * before[k];
    CHECK(torch::allclose(tp[k].detach(), expected, 1e-6, 1e-7));
  }
  hard_update(*target, *source);
  for (std::size_t k = 0; k < tp.size(); ++k) CHECK(torch::equal(tp[k], sp[k]));
}

TEST_CASE("soft update of mismatched networks throws", "[drl][soft_update]") {
  Mlp a(MlpOptions{3, {4}, 2});
  Mlp b(MlpOptions{3, {5}, 2});
  FlatParameters fa({a->parameters()}), fb({b->parameters()});
  CHECK_THROWS_AS(soft_update(fa.data(), fb.data(), 0.5), std::invalid_argument);
  CHECK_THROWS_AS(soft_update(fa.data(), fa.data(), 0.0), std::invalid_argument);
  CHECK_THROWS_AS(soft_update(fa.data(), fa.data(), 1.5), std::invalid_argument);
  CHECK_THROWS_AS(hard_update(*a, *b), std::invalid_argument);
}
