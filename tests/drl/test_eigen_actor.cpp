// The Eigen copy of a deterministic actor against the LibTorch modules it copies: the same
// decision to float rounding, with and without the TransSAC encoder, full and padded windows,
// with and without normalisation and weight conditioning.
#include <deque>
#include <vector>

#include "ssmc/drl/eigen_actor.hpp"
#include "ssmc/random.hpp"
// Catch last: LibTorch may pull in glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

using namespace ssmc::drl;

namespace {

constexpr std::int64_t kObservation = 5, kAction = 2, kWindow = 4;

// The agent's own LibTorch path (SacAgent::act_features, features, the actor and tanh).
std::vector<double> libtorch_decision(const ObservationNormaliser& normaliser,
                                      TransformerEncoderImpl* encoder, MlpImpl& actor,
                                      const std::deque<std::vector<double>>& window,
                                      const std::vector<double>& condition) {
  torch::NoGradGuard no_grad;
  torch::Tensor x;
  if (encoder != nullptr) {
    torch::Tensor tokens = torch::zeros({1, kWindow, kObservation + kAction});
    torch::Tensor padding = torch::ones({1, kWindow}, torch::kBool);
    const auto offset = kWindow - static_cast<std::int64_t>(window.size());
    for (std::size_t j = 0; j < window.size(); ++j) {
      for (std::int64_t c = 0; c < kObservation + kAction; ++c)
        tokens[0][offset + std::int64_t(j)][c] = static_cast<float>(window[j][std::size_t(c)]);
      padding[0][offset + std::int64_t(j)] = false;
    }
    tokens = torch::cat({normaliser.normalise(tokens.narrow(-1, 0, kObservation)),
                         tokens.narrow(-1, kObservation, kAction)},
                        -1);
    x = encoder->forward(tokens, padding);
  } else {
    std::vector<float> obs(window.front().begin(), window.front().end());
    x = normaliser.normalise(torch::from_blob(obs.data(), {1, kObservation}).clone());
  }
  if (!condition.empty()) {
    std::vector<float> w(condition.begin(), condition.end());
    x = torch::cat({x, torch::from_blob(w.data(), {1, std::int64_t(w.size())}).clone()}, -1);
  }
  const torch::Tensor a = torch::tanh(actor.forward(x).chunk(2, -1)[0])[0];
  return {a.data_ptr<float>(), a.data_ptr<float>() + a.numel()};
}

std::vector<double> token(ssmc::Rng& rng) {
  std::vector<double> t(kObservation + kAction);
  for (std::size_t c = 0; c < t.size(); ++c)
    t[c] = c < std::size_t(kObservation) ? rng.uniform(-40.0, 60.0) : rng.uniform(-1.0, 1.0);
  return t;
}

}  // namespace

TEST_CASE("the Eigen actor decides as the LibTorch modules it copies", "[drl][eigen_actor]") {
  const bool transformer = GENERATE(true, false);
  const bool normalise = GENERATE(true, false);
  const std::size_t weights = GENERATE(0u, 2u);
  INFO("transformer " << transformer << ", normalise " << normalise << ", weights " << weights);
  torch::manual_seed(11);
  TransformerEncoder encoder(TransformerEncoderOptions{kObservation + kAction, 16, 4, 4, kWindow});
  const std::int64_t features = (transformer ? 16 : kObservation) + std::int64_t(weights);
  Mlp actor(MlpOptions{features, {32, 32}, 2 * kAction});
  ObservationNormaliser normaliser(kObservation, normalise);
  ssmc::Rng rng(23);
  for (int i = 0; i < 50; ++i) {
    const std::vector<double> t = token(rng);
    normaliser.update(std::vector<double>(t.begin(), t.begin() + kObservation));
  }
  EigenActor copy;
  copy.capture(normaliser, transformer ? encoder.get() : nullptr, *actor, kObservation, kAction);
  // The window overload with an encoder, the observation overload without.
  auto decide = [&](const std::deque<std::vector<double>>& window,
                    const std::vector<double>& condition) {
    return transformer ? copy.decide(window, condition)
                       : copy.decide(std::span<const double>(window.front()), condition);
  };
  std::vector<double> condition;
  for (std::size_t k = 0; k < weights; ++k) condition.push_back(k == 0 ? 0.3 : 0.7);
  for (std::size_t length = 1; length <= (transformer ? std::size_t(kWindow) : 1); ++length) {
    std::deque<std::vector<double>> window;
    for (std::size_t j = 0; j < length; ++j) {
      std::vector<double> t = token(rng);
      if (!transformer) t.resize(kObservation);
      window.push_back(t);
    }
    const std::vector<double> reference = libtorch_decision(
        normaliser, transformer ? encoder.get() : nullptr, *actor, window, condition);
    const std::vector<double> eigen = decide(window, condition);
    REQUIRE(eigen.size() == reference.size());
    for (std::size_t i = 0; i < eigen.size(); ++i) {
      INFO("window " << length << ", action " << i);
      CHECK(eigen[i] == Approx(reference[i]).margin(1e-5));
    }
  }
  // Capture again after the modules change: the copy follows them.
  {
    torch::NoGradGuard no_grad;
    for (auto& p : actor->parameters()) p.mul_(1.5);
  }
  std::deque<std::vector<double>> window{token(rng)};
  if (!transformer) window.front().resize(kObservation);
  const std::vector<double> stale = decide(window, condition);
  copy.capture(normaliser, transformer ? encoder.get() : nullptr, *actor, kObservation, kAction);
  const std::vector<double> fresh = decide(window, condition);
  const std::vector<double> reference = libtorch_decision(
      normaliser, transformer ? encoder.get() : nullptr, *actor, window, condition);
  CHECK(fresh[0] == Approx(reference[0]).margin(1e-5));
  CHECK(stale[0] != Approx(reference[0]).margin(1e-5));
}
