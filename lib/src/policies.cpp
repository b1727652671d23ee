#include "ssmc/policies.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>

#include "ssmc/power_bound.hpp"
#include "ssmc/uav_energy.hpp"
#include "ssmc/uav_power.hpp"
#include "ssmc/units.hpp"

namespace ssmc {

namespace {

// Expected U2V gain: no shadowing, E[ς²] = 1.
double expected_u2v_gain(const Scenario& s, double distance_m) {
  return u2v_power_gain(s.u2v, distance_m, U2vDraw{0.0, 1.0});
}

// Expected secrecy rate at the current slot's vessel positions when UAV `uav` is at `position`
// with power `power_dbm` and the others keep their positions and powers.
double expected_secrecy(const env::SsmcEnv& env, std::size_t uav, const Eigen::Vector3d& position,
                        double power_dbm) {
  const Scenario& s = env.scenario();
  const Realisation& r = env.realisation();
  const LinkConstants& c = env.link_constants();
  const std::size_t k = env.slot();
  const Eigen::Vector3d& sat = r.serving_satellite_position(k);
  const double eirp = c.satellite_eirp_rx_w[r.serving_satellite[k]];
  auto jamming_at = [&](const Eigen::Vector3d& vessel, double gain) {
    double j = 0.0;
    for (std::size_t u = 0; u < env.uav_count(); ++u) {
      const Eigen::Vector3d& p = (u == uav) ? position : env.uav_position()[u];
      const double dbm = (u == uav) ? power_dbm : env.uav_power_dbm()[u];
      j += uav_transmit_power_w(s.uav, dbm) * gain * expected_u2v_gain(s, (p - vessel).norm());
    }
    return j;
  };
  double strongest_eve = 0.0;
  for (std::size_t v = 0; v < r.eve_track.size(); ++v) {
    const Eigen::Vector3d e = r.eve_position(v, k);
    const double signal = eirp * s2v_power_gain(s.s2v, (sat - e).norm(), S2vDraw{});
    strongest_eve =
        std::max(strongest_eve,
                 rate_bps_hz(signal, jamming_at(e, c.uav_gain * c.eve_jamming_gain), c.noise_w));
  }
  double secrecy = 0.0;
  for (std::size_t v = 0; v < r.alice_track.size(); ++v) {
    const Eigen::Vector3d a = r.alice_position(v, k);
    const double signal = eirp * s2v_power_gain(s.s2v, (sat - a).norm(), S2vDraw{});
    const double jamming_w = jamming_in_alice_rate(c, jamming_at(a, c.uav_gain));
    secrecy += secrecy_rate_bps_hz(rate_bps_hz(signal, jamming_w, c.noise_w), strongest_eve);
  }
  return secrecy / static_cast<double>(r.alice_track.size());
}

// Probability that the realised interference exceeds I_0 when its expected-channel value lies
// `margin_db` below I_0.
double violation_probability(const U2vDeviation& dev, double margin_db) {
  if (std::isinf(margin_db)) return margin_db > 0.0 ? 0.0 : 1.0;  // no jamming at all: +inf
  if (dev.std_db <= 0.0) return margin_db - dev.mean_db < 0.0 ? 1.0 : 0.0;
  const boost::math::normal normal;
  return boost::math::cdf(boost::math::complement(normal, (margin_db - dev.mean_db) / dev.std_db));
}

// E[W_c] of Eq. 18 for UAV `uav` at `position` with `power_dbm`, the others as in `env`.
double expected_penalty_factor(const env::SsmcEnv& env, const U2vDeviation& dev, std::size_t uav,
                               const Eigen::Vector3d& position, double power_dbm) {
  const Scenario& s = env.scenario();
  const Realisation& r = env.realisation();
  const LinkConstants& c = env.link_constants();
  const std::size_t k = env.slot();
  auto jamming_dbm = [&](const Eigen::Vector3d& vessel, double gain) {
    double j = 0.0;
    for (std::size_t u = 0; u < env.uav_count(); ++u) {
      const Eigen::Vector3d& p = (u == uav) ? position : env.uav_position()[u];
      const double dbm = (u == uav) ? power_dbm : env.uav_power_dbm()[u];
      j += uav_transmit_power_w(s.uav, dbm) * gain * expected_u2v_gain(s, (p - vessel).norm());
    }
    return units::watt_to_dbm(j);
  };
  double ok6 = 1.0, ok7 = 1.0;
  for (std::size_t v = 0; v < r.alice_track.size(); ++v)
    ok6 *= 1.0 - violation_probability(dev, s.radio.interference_limit_dbm -
                                                jamming_dbm(r.alice_position(v, k), c.uav_gain));
  for (std::size_t v = 0; v < r.eve_track.size(); ++v)
    ok7 *= 1.0 - violation_probability(
                     dev, s.radio.interference_limit_dbm -
                              jamming_dbm(r.eve_position(v, k), c.uav_gain * c.eve_jamming_gain));
  return (1.0 - (1.0 - s.reward.c6_penalty) * (1.0 - ok6)) *
         (1.0 - (1.0 - s.reward.c7_penalty) * (1.0 - ok7));
}

class HoverPolicy : public Policy {
 public:
  explicit HoverPolicy(PolicyOptions o) : options_(o) {}
  std::string name() const override { return "hover"; }
  void begin_episode(const env::SsmcEnv& env, std::uint64_t) override {
    backoff_db_ = chance_backoff_db(env.scenario().u2v, options_.violation_probability);
  }
  std::vector<double> act(const env::SsmcEnv& env) override {
    std::vector<double> action;
    for (std::size_t u = 0; u < env.uav_count(); ++u) {
      env::UavCommand c;
      c.power_dbm = expected_power_bound_dbm(env, u, env.uav_position()[u], backoff_db_);
      const auto a = env.encode(c);
      action.insert(action.end(), a.begin(), a.end());
    }
    return action;
  }

 private:
  PolicyOptions options_;
  double backoff_db_ = 0.0;
};

class GreedyPolicy : public Policy {
 public:
  explicit GreedyPolicy(PolicyOptions o) : options_(o) {}
  std::string name() const override { return "greedy"; }
  void begin_episode(const env::SsmcEnv& env, std::uint64_t) override {
    const Scenario& s = env.scenario();
    cruise_mps_ = std::min(max_endurance_speed_mps(s.propulsion), s.uav.max_horizontal_speed_mps);
    deviation_ = u2v_deviation(s.u2v);
    backoff_db_ = chance_backoff_db(s.u2v, options_.violation_probability);
  }
  std::vector<double> act(const env::SsmcEnv& env) override {
    const Scenario& s = env.scenario();
    const auto& reg = s.region;
    std::vector<double> action;
    for (std::size_t u = 0; u < env.uav_count(); ++u) {
      const Eigen::Vector3d target = best_hover_point(env, u);
      const Eigen::Vector3d here = env.uav_position()[u];
      Eigen::Vector3d d = target - here;
      const double horizontal = std::hypot(d.x(), d.y());
      const double reach = cruise_mps_ * s.time.slot_s;
      if (horizontal > reach) {
        d.x() *= reach / horizontal;
        d.y() *= reach / horizontal;
      }
      d.z() = std::clamp(d.z(), -s.uav.max_vertical_speed_mps * s.time.slot_s,
                         s.uav.max_vertical_speed_mps * s.time.slot_s);
      env::UavCommand c;
      c.displacement_m = d;
      Eigen::Vector3d next = here + d;
      next.x() = std::clamp(next.x(), reg.x_min_m, reg.x_max_m);
      next.y() = std::clamp(next.y(), reg.y_min_m, reg.y_max_m);
      next.z() = std::clamp(next.z(), reg.z_min_m, reg.z_max_m);
      c.power_dbm = best_power(env, u, next).power_dbm;
      const auto a = env.encode(c);
      action.insert(action.end(), a.begin(), a.end());
    }
    return action;
  }

 private:
  struct PowerChoice {
    double power_dbm = 0.0;
    double score = 0.0;  // expected penalised secrecy rate
  };
  // The power at the chance-constrained bound, or off (P_min with power_off_at_min) where jamming
  // there hurts Alice more than Eve: the one with the higher expected penalised secrecy rate.
  PowerChoice best_power(const env::SsmcEnv& env, std::size_t u, const Eigen::Vector3d& p) const {
    const Scenario& s = env.scenario();
    auto score = [&](double power_dbm) {
      return expected_secrecy(env, u, p, power_dbm) *
             expected_penalty_factor(env, deviation_, u, p, power_dbm);
    };
    PowerChoice bound{expected_power_bound_dbm(env, u, p, backoff_db_), 0.0};
    bound.score = score(bound.power_dbm);
    if (!s.uav.power_off_at_min || bound.power_dbm <= s.uav.power_min_dbm) return bound;
    const PowerChoice off{s.uav.power_min_dbm, score(s.uav.power_min_dbm)};
    return off.score > bound.score ? off : bound;
  }

  // Grid point with the highest expected penalised secrecy rate at the chance-constrained power.
  Eigen::Vector3d best_hover_point(const env::SsmcEnv& env, std::size_t u) const {
    const Scenario& s = env.scenario();
    const auto& reg = s.region;
    const std::size_t nxy = options_.grid_points_xy;  // >= 2 (PolicyOptions::describe)
    const std::size_t nz = options_.grid_points_z;
    Eigen::Vector3d best = env.uav_position()[u];
    double best_score = -1.0;
    for (std::size_t i = 0; i < nxy; ++i)
      for (std::size_t j = 0; j < nxy; ++j)
        for (std::size_t k = 0; k < nz; ++k) {
          const Eigen::Vector3d p(
              reg.x_min_m + (reg.x_max_m - reg.x_min_m) * static_cast<double>(i) / (nxy - 1),
              reg.y_min_m + (reg.y_max_m - reg.y_min_m) * static_cast<double>(j) / (nxy - 1),
              nz == 1
                  ? reg.z_min_m
                  : reg.z_min_m + (reg.z_max_m - reg.z_min_m) * static_cast<double>(k) / (nz - 1));
          double score = best_power(env, u, p).score;
          // Among equals prefer the nearer point, so the UAV does not wander.
          score -= 1e-9 * (p - env.uav_position()[u]).norm();
          if (score > best_score) {
            best_score = score;
            best = p;
          }
        }
    return best;
  }

  PolicyOptions options_;
  double cruise_mps_ = 10.0;
  double backoff_db_ = 0.0;
  U2vDeviation deviation_;
};

class RandomPolicy : public Policy {
 public:
  std::string name() const override { return "random"; }
  void begin_episode(const env::SsmcEnv&, std::uint64_t seed) override {
    rng_ = Rng(seed, "random_policy");
  }
  std::vector<double> act(const env::SsmcEnv& env) override {
    std::vector<double> action(env.action_size());
    for (double& a : action) a = rng_.uniform(-1.0, 1.0);
    return action;
  }

 private:
  Rng rng_{0};
};

}  // namespace

U2vDeviation u2v_deviation(const U2vChannelParameters& channel) {
  Rng rng(0, "u2v_deviation");
  const int n = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const U2vDraw d = draw_u2v(rng, channel);
    const double db = units::linear_to_db(d.fading_power) + d.shadowing_db;
    sum += db;
    sum2 += db * db;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(sum2 / n - mean * mean, 0.0))};
}

double chance_backoff_db(const U2vChannelParameters& channel, double violation_probability) {
  if (!(violation_probability > 0.0 && violation_probability < 1.0))
    throw std::invalid_argument(
        fmt::format("violation_probability = {}: must lie in (0, 1)", violation_probability));
  const U2vDeviation dev = u2v_deviation(channel);
  const boost::math::normal normal;
  return dev.mean_db +
         dev.std_db * boost::math::quantile(boost::math::complement(normal, violation_probability));
}

double expected_power_bound_dbm(const env::SsmcEnv& env, std::size_t /*uav*/,
                                const Eigen::Vector3d& position, double backoff_db) {
  const Scenario& s = env.scenario();
  const Realisation& r = env.realisation();
  const std::size_t k = env.slot();
  // The expected gain is the same whichever UAV transmits.
  const double bound = interference_power_bound_dbm(
      s, r.alice_track.size(), r.eve_track.size(), backoff_db, [&](Victim victim, std::size_t v) {
        const Eigen::Vector3d vessel =
            victim == Victim::alice ? r.alice_position(v, k) : r.eve_position(v, k);
        return expected_u2v_gain(s, (position - vessel).norm());
      });
  return std::clamp(bound, s.uav.power_min_dbm, s.uav.power_max_dbm);
}

std::vector<std::string> policy_names() {
  return {"hover", "greedy", "random"};
}

void PolicyOptions::describe(FieldList& f) {
  // Above one half the chance bound would put the power above the median-interference bound.
  f.positive("violation_probability", violation_probability,
             "chance level of the C6/C7 bound per vessel and slot", 0.5);
  f.count("grid_points_xy", grid_points_xy, "greedy search grid per horizontal axis", 2, 1000);
  f.count("grid_points_z", grid_points_z, "greedy search grid in altitude (1: z_min only)", 1,
          1000);
}

std::unique_ptr<Policy> make_policy(std::string_view name, const PolicyOptions& options) {
  PolicyOptions checked = options;
  check_ranges(checked, "policy");
  if (name == "hover") return std::make_unique<HoverPolicy>(options);
  if (name == "greedy") return std::make_unique<GreedyPolicy>(options);
  if (name == "random") return std::make_unique<RandomPolicy>();
  throw std::invalid_argument(fmt::format("policy \"{}\": unknown; known policies are {}", name,
                                          fmt::join(policy_names(), ", ")));
}

}  // namespace ssmc
