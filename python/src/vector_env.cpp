// ssmc.VectorEnv (docs/python.md): n environments of one scenario stepped together in C++ with
// the GIL released; numpy arrays of n rows in and out. Sub-environment i plays the seeds s + i,
// s + i + n, s + i + 2n, ... after reset(seed=s): an episode that ends is reset at once (its last
// observation in infos["final_observation"], as Gymnasium 0.29's vector environments do).
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <random>

#include "env.hpp"

namespace ssmc::python {
namespace {

class PyVectorEnv {
 public:
  PyVectorEnv(std::size_t n, const Scenario& scenario,
              std::optional<std::array<double, 2>> reward_weights)
      : weights_(checked_weights(reward_weights)) {
    if (n == 0) throw std::invalid_argument("VectorEnv: n = 0; at least one environment");
    envs_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) envs_.emplace_back(scenario);
    seeds_.assign(n, 0);
  }

  std::size_t size() const { return envs_.size(); }
  const env::SsmcEnv& first() const { return envs_.front(); }

  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& options) {
    if (!options.is_none() && !options.cast<py::dict>().empty())
      throw std::invalid_argument("VectorEnv.reset: the environment takes no reset options");
    if (!seed)
      seed = started_ ? seeds_.front() + envs_.size()
                      : (std::uint64_t{std::random_device{}()} << 32) ^ std::random_device{}();
    const std::size_t n = size(), o = first().observation_size();
    py::array_t<double> obs({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(o)});
    py::array_t<std::uint64_t> seeds(static_cast<py::ssize_t>(n));
    double* po = obs.mutable_data();
    {
      py::gil_scoped_release release;
      for (std::size_t i = 0; i < n; ++i) {
        seeds_[i] = *seed + i;
        const std::vector<double> first_obs = envs_[i].reset(seeds_[i]);
        std::memcpy(po + i * o, first_obs.data(), o * sizeof(double));
      }
    }
    std::memcpy(seeds.mutable_data(), seeds_.data(), n * sizeof(std::uint64_t));
    started_ = true;
    py::dict infos;
    infos["seed"] = seeds;
    return py::make_tuple(obs, infos);
  }

  py::tuple step(const py::handle& actions_in) {
    if (!started_) throw std::invalid_argument("VectorEnv.step: call reset(seed) first");
    using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
    Array actions = Array::ensure(actions_in);
    const std::size_t n = size(), a = first().action_size(), o = first().observation_size();
    if (!actions || actions.ndim() != 2 || static_cast<std::size_t>(actions.shape(0)) != n ||
        static_cast<std::size_t>(actions.shape(1)) != a)
      throw std::invalid_argument("VectorEnv.step: actions must have shape (" + std::to_string(n) +
                                  ", " + std::to_string(a) + ")" + shape_text(actions));
    const double* pa = actions.data();
    for (std::size_t k = 0; k < n * a; ++k)
      if (!std::isfinite(pa[k]))
        throw std::invalid_argument("VectorEnv.step: actions[" + std::to_string(k / a) + "][" +
                                    std::to_string(k % a) +
                                    "] is not finite; actions must lie in [-1, 1]");
    const std::size_t na = first().scenario().alices.size();
    const std::size_t ne = first().scenario().eves.size();
    const std::size_t nu = first().uav_count();
    const auto N = static_cast<py::ssize_t>(n);
    py::array_t<double> obs({N, static_cast<py::ssize_t>(o)});
    py::array_t<double> final_obs({N, static_cast<py::ssize_t>(o)});
    py::array_t<double> rewards =
        weights_ ? py::array_t<double>(N) : py::array_t<double>({N, py::ssize_t{2}});
    py::array_t<bool> terminated(N), truncated(N), final_mask(N), c5(N), c6(N), c7(N), out(N);
    py::array_t<double> secrecy(N), energy(N);
    py::array_t<double> i_alice({N, static_cast<py::ssize_t>(na)});
    py::array_t<double> i_eve({N, static_cast<py::ssize_t>(ne)});
    py::array_t<double> position({N, static_cast<py::ssize_t>(nu), py::ssize_t{3}});
    py::array_t<double> power({N, static_cast<py::ssize_t>(nu)});
    py::array_t<std::uint64_t> seeds(N);
    double *po = obs.mutable_data(), *pf = final_obs.mutable_data(), *pr = rewards.mutable_data();
    bool *pt = terminated.mutable_data(), *ptr = truncated.mutable_data(),
         *pm = final_mask.mutable_data(), *p5 = c5.mutable_data(), *p6 = c6.mutable_data(),
         *p7 = c7.mutable_data(), *pout = out.mutable_data();
    double *ps = secrecy.mutable_data(), *pe = energy.mutable_data(), *pia = i_alice.mutable_data(),
           *pie = i_eve.mutable_data(), *ppos = position.mutable_data(),
           *ppow = power.mutable_data();
    std::uint64_t* pseed = seeds.mutable_data();
    {
      py::gil_scoped_release release;
      for (std::size_t i = 0; i < n; ++i) {
        env::SsmcStep s = envs_[i].step(std::span<const double>(pa + i * a, a));
        const env::SlotInfo& info = s.info;
        if (weights_) {
          pr[i] = (*weights_)[0] * s.reward[0] + (*weights_)[1] * s.reward[1];
        } else {
          pr[2 * i] = s.reward[0];
          pr[2 * i + 1] = s.reward[1];
        }
        pt[i] = s.terminated;
        ptr[i] = s.truncated;
        p5[i] = info.c5_violated;
        p6[i] = info.c6_violated;
        p7[i] = info.c7_violated;
        pout[i] = info.out_of_region;
        ps[i] = info.secrecy_rate_bps_hz;
        pe[i] = info.energy_j;
        std::memcpy(pia + i * na, info.interference_alice_dbm.data(), na * sizeof(double));
        std::memcpy(pie + i * ne, info.interference_eve_dbm.data(), ne * sizeof(double));
        for (std::size_t u = 0; u < nu; ++u) {
          for (int k = 0; k < 3; ++k) ppos[(i * nu + u) * 3 + k] = info.uav_position[u](k);
          ppow[i * nu + u] = info.uav_power_dbm[u];
        }
        pseed[i] = seeds_[i];
        pm[i] = s.done();
        if (s.done()) {
          std::memcpy(pf + i * o, s.observation.data(), o * sizeof(double));
          seeds_[i] += n;
          s.observation = envs_[i].reset(seeds_[i]);
        } else {
          std::fill(pf + i * o, pf + (i + 1) * o, std::nan(""));
        }
        std::memcpy(po + i * o, s.observation.data(), o * sizeof(double));
      }
    }
    py::dict infos;
    infos["seed"] = seeds;
    infos["secrecy_rate_bps_hz"] = secrecy;
    infos["energy_j"] = energy;
    infos["interference_alice_dbm"] = i_alice;
    infos["interference_eve_dbm"] = i_eve;
    infos["c5_violated"] = c5;
    infos["c6_violated"] = c6;
    infos["c7_violated"] = c7;
    infos["out_of_region"] = out;
    infos["uav_position"] = position;
    infos["uav_power_dbm"] = power;
    infos["final_observation"] = final_obs;
    infos["_final_observation"] = final_mask;
    return py::make_tuple(obs, rewards, terminated, truncated, infos);
  }

  const std::optional<std::array<double, 2>>& reward_weights() const { return weights_; }

 private:
  static std::string shape_text(const py::array& a) {
    if (!a) return "";
    std::string shape = "; got shape (";
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
      shape += (k ? ", " : "") + std::to_string(a.shape(k));
    return shape + (a.ndim() == 1 ? ",)" : ")");
  }

  std::vector<env::SsmcEnv> envs_;
  std::vector<std::uint64_t> seeds_;  // of the episode each environment plays
  std::optional<std::array<double, 2>> weights_;
  bool started_ = false;
};

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<PyVectorEnv>(m, "VectorEnv",
                          "n environments stepped together in C++ (docs/python.md); "
                          "python/ssmc/env.py adds the spaces.")
      .def(py::init([](std::size_t n, const py::object& scenario,
                       std::optional<std::array<double, 2>> reward_weights) {
             return PyVectorEnv(n, scenario_from(scenario), reward_weights);
           }),
           py::arg("n"), py::arg("scenario") = py::none(), py::arg("reward_weights") = py::none())
      .def("reset", &PyVectorEnv::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none())
      .def("step", &PyVectorEnv::step, py::arg("actions"))
      .def_property_readonly("num_envs", &PyVectorEnv::size)
      .def_property_readonly("observation_size",
                             [](const PyVectorEnv& e) { return e.first().observation_size(); })
      .def_property_readonly("action_size",
                             [](const PyVectorEnv& e) { return e.first().action_size(); })
      .def_property_readonly("reward_size",
                             [](const PyVectorEnv& e) { return e.first().reward_size(); })
      .def_property_readonly("max_episode_steps",
                             [](const PyVectorEnv& e) { return e.first().max_episode_steps(); })
      .def_property_readonly("reward_weights", &PyVectorEnv::reward_weights)
      .def_property_readonly("scenario", [](const PyVectorEnv& e) { return e.first().scenario(); });
}

}  // namespace ssmc::python
