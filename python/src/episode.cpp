// Played episodes: ssmc.ScriptedPolicy (the C++ baselines hover, greedy, random acting on an
// ssmc.Env), ssmc.play_episode (one episode through the C++ episode loop, run_episode, with a
// scripted policy or a Python callable obs -> action) and ssmc.Episode, the result a front row is
// made of (ssmc/played_point.hpp).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "env.hpp"
#include "ssmc/episode.hpp"
#include "ssmc/policies.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/trajectory_io.hpp"

namespace ssmc::python {
namespace {

// A Python callable as a Policy: act() passes the observation and reads back the action.
class CallablePolicy final : public Policy {
 public:
  CallablePolicy(py::object act, std::string name, bool keep_in_region)
      : act_(std::move(act)), name_(std::move(name)), keep_in_region_(keep_in_region) {}
  std::string name() const override { return name_; }
  void begin_episode(const env::SsmcEnv&, std::uint64_t) override {}
  std::vector<double> act(const env::SsmcEnv& env) override {
    const auto a =
        as_vector(act_(to_array(env.observation())), "play_episode: the policy's action");
    const std::span<const double> action(a.data(), static_cast<std::size_t>(a.size()));
    if (keep_in_region_) return env.keep_in_region(action);
    return {action.begin(), action.end()};
  }

 private:
  py::object act_;
  std::string name_;
  bool keep_in_region_;
};

struct ScriptedPolicy {
  std::shared_ptr<Policy> policy;
};

}  // namespace

void bind_episode(py::module_& m) {
  py::class_<ScriptedPolicy>(m, "ScriptedPolicy",
                             "A scripted baseline of lib/include/ssmc/policies.hpp acting on an "
                             "ssmc.Env: begin_episode(env) after each reset, then act(env).")
      .def(py::init([](const std::string& name, double violation_probability) {
             PolicyOptions options;
             options.violation_probability = violation_probability;
             return ScriptedPolicy{std::shared_ptr<Policy>(make_policy(name, options))};
           }),
           py::arg("name"),
           py::arg("violation_probability") = PolicyOptions{}.violation_probability)
      .def_property_readonly("name", [](const ScriptedPolicy& p) { return p.policy->name(); })
      .def(
          "begin_episode",
          [](ScriptedPolicy& p, const PyEnv& env) {
            if (!env.episode_seed())
              throw std::invalid_argument("ScriptedPolicy.begin_episode: call env.reset() first");
            p.policy->begin_episode(env.env(), *env.episode_seed());
          },
          py::arg("env"))
      .def(
          "act",
          [](ScriptedPolicy& p, const PyEnv& env) { return to_array(p.policy->act(env.env())); },
          py::arg("env"));
  m.def("policy_names", &policy_names, "The scripted policies ScriptedPolicy knows");

  py::class_<EpisodeResult>(m, "Episode", "One played episode (the C++ EpisodeResult)")
      .def_readonly("policy", &EpisodeResult::policy)
      .def_readonly("seed", &EpisodeResult::seed)
      .def_readonly("f1_secrecy_bps_hz", &EpisodeResult::f1_secrecy_bps_hz,
                    "mean secrecy rate over the slots")
      .def_readonly("f2_energy_j", &EpisodeResult::f2_energy_j, "mean UAV energy per slot")
      .def_property_readonly("reward_sum",
                             [](const EpisodeResult& e) { return to_array(e.reward_sum); })
      .def_readonly("c5_violations", &EpisodeResult::c5_violations)
      .def_readonly("c6_violations", &EpisodeResult::c6_violations)
      .def_readonly("c7_violations", &EpisodeResult::c7_violations)
      .def_readonly("out_of_region_slots", &EpisodeResult::out_of_region_slots)
      .def_property_readonly("decision_vector",
                             [](const EpisodeResult& e) { return to_array(e.decision_vector); })
      .def_property_readonly("slots",
                             [](const EpisodeResult& e) {
                               py::list out;
                               for (const auto& s : e.slots) out.append(slot_info_dict(s, true));
                               return out;
                             })
      .def(
          "write",
          [](const EpisodeResult& e, const std::string& dir, const py::object& scenario) {
            const Scenario s = scenario_from(scenario);
            write_episode(dir, s, e, reference_rates(s, e.seed));
          },
          py::arg("dir"), py::arg("scenario") = py::none(),
          "DIR/trajectory.csv and DIR/summary.json, as `ssmc simulate` writes them");

  m.def(
      "play_episode",
      [](const py::object& scenario, const py::object& policy, std::uint64_t seed,
         const std::string& name, bool keep_in_region) {
        env::SsmcEnv env(scenario_from(scenario));
        if (py::isinstance<py::str>(policy)) {
          auto scripted = make_policy(policy.cast<std::string>());
          py::gil_scoped_release release;
          return run_episode(env, *scripted, seed);
        }
        if (py::isinstance<ScriptedPolicy>(policy))
          return run_episode(env, *policy.cast<ScriptedPolicy&>().policy, seed);
        if (!PyCallable_Check(policy.ptr()))
          throw std::invalid_argument(
              "play_episode: policy must be a scripted policy's name, an ssmc.ScriptedPolicy or a "
              "callable obs -> action");
        CallablePolicy callable(policy, name, keep_in_region);
        return run_episode(env, callable, seed);
      },
      py::arg("scenario"), py::arg("policy"), py::arg("seed"), py::arg("name") = "python",
      py::arg("keep_in_region") = false,
      "One episode of `seed` through the C++ episode loop. A callable's episodes are labelled "
      "`name`; with keep_in_region its actions pass through Env.keep_in_region, as the C++ "
      "agents' do by default");
}

}  // namespace ssmc::python
