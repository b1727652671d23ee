// ssmc.Env (docs/python.md): reset(seed=None, options=None) -> (obs, info) and
// step(action) -> (obs, reward, terminated, truncated, info), reward the 2-vector of
// MO-Gymnasium (or its weighted sum when the Env has reward weights). The numbers are those of the
// C++ environment, bit for bit: each call is one call of SsmcEnv.
#include "env.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace ssmc::python {

std::optional<std::array<double, 2>> checked_weights(
    const std::optional<std::array<double, 2>>& weights) {
  if (weights)
    for (double w : *weights)
      if (!std::isfinite(w))
        throw std::invalid_argument("reward_weights: " + std::to_string(w) +
                                    " is not finite; two finite weights (w1, w2) are required");
  return weights;
}

PyEnv::PyEnv(Scenario scenario, std::optional<std::array<double, 2>> reward_weights, bool full_info)
    : env_(std::move(scenario)), weights_(checked_weights(reward_weights)), full_info_(full_info) {}

py::tuple PyEnv::reset(std::optional<std::uint64_t> seed, const py::object& options) {
  if (!options.is_none()) {
    const py::dict given = options.cast<py::dict>();
    if (!given.empty())
      throw std::invalid_argument("Env.reset: unknown option '" +
                                  py::str(given.begin()->first).cast<std::string>() +
                                  "'; the environment takes no reset options");
  }
  if (!seed)
    seed =
        seed_ ? *seed_ + 1 : (std::uint64_t{std::random_device{}()} << 32) ^ std::random_device{}();
  std::vector<double> obs = env_.reset(*seed);
  seed_ = seed;
  py::dict info;
  info["seed"] = *seed;
  info["slot"] = 0;
  return py::make_tuple(to_array(obs), info);
}

py::tuple PyEnv::step(const py::handle& action) {
  const auto a = as_vector(action, "Env.step: action");
  env::SsmcStep out = env_.step(std::span<const double>(a.data(), a.size()));
  py::object reward;
  if (weights_) {
    reward = py::float_((*weights_)[0] * out.reward[0] + (*weights_)[1] * out.reward[1]);
  } else {
    reward = to_array(out.reward);
  }
  return py::make_tuple(to_array(out.observation), reward, out.terminated, out.truncated,
                        slot_info_dict(out.info, full_info_));
}

namespace {

// The info dict's keys, interned once per name and kept for the life of the process, so that a
// step makes no key strings.
template <std::size_t N>
struct KeyName {
  char text[N];
  constexpr KeyName(const char (&name)[N]) { std::copy_n(name, N, text); }  // NOLINT: implicit
};

template <KeyName name>
PyObject* key() {
  static PyObject* const interned = PyUnicode_InternFromString(name.text);
  return interned;
}

void put(py::dict& d, PyObject* key, const py::object& value) {
  if (PyDict_SetItem(d.ptr(), key, value.ptr()) != 0) throw py::error_already_set();
}

}  // namespace

py::dict slot_info_dict(const env::SlotInfo& s, bool full) {
  const std::size_t uavs = s.uav_position.size();
  auto per_uav = [uavs](const std::vector<double>& d) {  // [uav * vessels + vessel] as (U, V)
    const std::size_t vessels = uavs ? d.size() / uavs : 0;
    py::array_t<double> a({static_cast<py::ssize_t>(uavs), static_cast<py::ssize_t>(vessels)});
    if (!d.empty()) std::memcpy(a.mutable_data(), d.data(), d.size() * sizeof(double));
    return a;
  };
  auto copy_of = [](const double* v, std::size_t n) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    std::memcpy(a.mutable_data(), v, n * sizeof(double));
    return a;
  };
  py::dict d;
  put(d, key<"slot">(), py::int_(s.slot));
  put(d, key<"time_s">(), py::float_(s.time_s));
  put(d, key<"secrecy_rate_bps_hz">(), py::float_(s.secrecy_rate_bps_hz));
  put(d, key<"energy_j">(), py::float_(s.energy_j));
  put(d, key<"reward">(), copy_of(s.reward.data(), 2));
  put(d, key<"interference_alice_dbm">(), to_array(s.interference_alice_dbm));
  put(d, key<"interference_eve_dbm">(), to_array(s.interference_eve_dbm));
  put(d, key<"c5_violated">(), py::bool_(s.c5_violated));
  put(d, key<"c6_violated">(), py::bool_(s.c6_violated));
  put(d, key<"c7_violated">(), py::bool_(s.c7_violated));
  put(d, key<"out_of_region">(), py::bool_(s.out_of_region));
  put(d, key<"any_violation">(), py::bool_(s.any_violation()));
  put(d, key<"uav_position">(), to_array(s.uav_position));
  put(d, key<"uav_power_dbm">(), to_array(s.uav_power_dbm));
  put(d, key<"alice_position">(), to_array(s.alice_position));
  put(d, key<"eve_position">(), to_array(s.eve_position));
  if (!full) return d;
  put(d, key<"rate_alice_bps_hz">(), to_array(s.rate_alice_bps_hz));
  put(d, key<"rate_eve_bps_hz">(), to_array(s.rate_eve_bps_hz));
  put(d, key<"c5_margin_j">(), to_array(s.c5_margin_j));
  put(d, key<"c6_margin_db">(), to_array(s.c6_margin_db));
  put(d, key<"c7_margin_db">(), to_array(s.c7_margin_db));
  put(d, key<"out_of_region_severity">(), py::float_(s.out_of_region_severity));
  put(d, key<"uav_energy_j">(), to_array(s.uav_energy_j));
  put(d, key<"uav_horizontal_speed_mps">(), to_array(s.uav_horizontal_speed_mps));
  put(d, key<"uav_vertical_speed_mps">(), to_array(s.uav_vertical_speed_mps));
  put(d, key<"uav_out_of_region">(), to_array(s.uav_out_of_region));
  put(d, key<"serving_satellite">(), py::int_(s.serving_satellite));
  put(d, key<"satellite_position">(), copy_of(s.satellite_position.data(), 3));
  put(d, key<"satellite_elevation_deg">(), py::float_(s.satellite_elevation_deg));
  put(d, key<"distance_satellite_alice_m">(), to_array(s.distance_satellite_alice_m));
  put(d, key<"distance_satellite_eve_m">(), to_array(s.distance_satellite_eve_m));
  put(d, key<"distance_uav_alice_m">(), per_uav(s.distance_uav_alice_m));
  put(d, key<"distance_uav_eve_m">(), per_uav(s.distance_uav_eve_m));
  return d;
}

void bind_env(py::module_& m) {
  py::class_<PyEnv>(m, "Env",
                    "The SSMC environment (docs/environment.md) with Gymnasium's reset/step; "
                    "python/ssmc/env.py adds the spaces.")
      .def(py::init([](const py::object& scenario,
                       std::optional<std::array<double, 2>> reward_weights, bool full_info) {
             return PyEnv(scenario_from(scenario), reward_weights, full_info);
           }),
           py::arg("scenario") = py::none(), py::arg("reward_weights") = py::none(),
           py::arg("full_info") = false)
      .def("reset", &PyEnv::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none())
      .def("step", &PyEnv::step, py::arg("action"))
      .def(
          "keep_in_region",
          [](const PyEnv& e, const py::handle& action) {
            const auto a = as_vector(action, "Env.keep_in_region: action");
            return to_array(e.env().keep_in_region(std::span<const double>(a.data(), a.size())));
          },
          py::arg("action"),
          "The action with every move that would leave the region shortened to end inside it")
      .def("observation", [](const PyEnv& e) { return to_array(e.env().observation()); })
      .def_property_readonly("observation_size",
                             [](const PyEnv& e) { return e.env().observation_size(); })
      .def_property_readonly("action_size", [](const PyEnv& e) { return e.env().action_size(); })
      .def_property_readonly("reward_size", [](const PyEnv& e) { return e.env().reward_size(); })
      .def_property_readonly("max_episode_steps",
                             [](const PyEnv& e) { return e.env().max_episode_steps(); })
      .def_property_readonly("uav_count", [](const PyEnv& e) { return e.env().uav_count(); })
      .def_property_readonly(
          "slot", [](const PyEnv& e) { return e.env().slot(); }, "slots played in this episode")
      .def_property_readonly("episode_seed", &PyEnv::episode_seed)
      .def_property_readonly("reward_weights", &PyEnv::reward_weights)
      .def_property_readonly("full_info", &PyEnv::full_info)
      .def_property_readonly("scenario", [](const PyEnv& e) { return e.env().scenario(); });
}

}  // namespace ssmc::python
