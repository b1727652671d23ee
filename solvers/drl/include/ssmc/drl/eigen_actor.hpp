#pragma once
// A deterministic decision, tanh of the actor's mean, computed with Eigen on a copy of the
// agent's LibTorch modules: the observation normaliser, the TransSAC encoder's last-token pass
// (Eqs. 25-28, one layer, post-norm) and the actor MLP. Through LibTorch the same decision is
// about 45 dispatched operations, each allocating its result; here it is a few small
// matrix-vector products on buffers sized once (docs/drl.md, "Decision latency"). The arithmetic
// is LibTorch's in float32, so decisions agree to float rounding (tests/drl/test_eigen_actor.cpp).
//
// The copy is taken by capture(); the agent takes it again whenever its parameters or normaliser
// statistics have changed since.
#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <span>
#include <vector>

#include "ssmc/drl/mlp.hpp"
#include "ssmc/drl/observation_normaliser.hpp"
#include "ssmc/drl/transformer_encoder.hpp"

namespace ssmc::drl {

class EigenActor {
 public:
  // `encoder` is nullptr for a plain SAC actor on the normalised observation.
  void capture(const ObservationNormaliser& normaliser, TransformerEncoderImpl* encoder,
               MlpImpl& actor, std::size_t observation_size, std::size_t action_size);
  bool captured() const { return !layers_.empty(); }

  // With an encoder: `window` holds the tokens (observation, previous action), oldest first, at
  // most K of them. `condition`: the weights appended to the features of a weight-conditioned
  // actor, else empty. Returns tanh of the mean, in [-1, 1]^action_size.
  std::vector<double> decide(const std::deque<std::vector<double>>& window,
                             std::span<const double> condition);
  // Without an encoder: on the observation itself.
  std::vector<double> decide(std::span<const double> observation,
                             std::span<const double> condition);

 private:
  using Matrix = Eigen::MatrixXf;
  using Vector = Eigen::VectorXf;
  struct Linear {
    Matrix weight;  // out x in
    Vector bias;
  };
  struct Norm {
    Vector gain, bias;
  };
  // The observation part (first observation_size entries) of `v`, in place.
  template <class V>
  void normalise(V&& v) const;
  void encode();  // tokens_ -> features_ (first model_dim entries)
  std::vector<double> act(Eigen::Index feature_size, std::span<const double> condition);
  static void layer_norm(const Norm& norm, Vector& x);

  std::size_t observation_size_ = 0, action_size_ = 0;
  bool normalise_ = false;
  float clip_ = 0.0f;
  Vector mean_, inverse_std_;
  // Encoder (empty when there is none).
  std::int64_t window_ = 0, heads_ = 0, model_dim_ = 0;
  Linear embed_, query_, key_value_, out_, ff1_, ff2_;
  Norm norm1_, norm2_;
  Matrix positions_;  // K x d
  // Actor MLP.
  std::vector<Linear> layers_;
  // Buffers of one decision.
  Matrix tokens_, embedded_, key_value_rows_;
  std::vector<bool> padded_;
  Vector features_, hidden_a_, hidden_b_, scores_, heads_out_, y_, ff_;
};

}  // namespace ssmc::drl
