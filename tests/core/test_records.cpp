// Bit-for-bit records of the model: the scripted policies' episodes, a stepped environment, the
// SSMCMOP's values and gradient at a played decision, and the reference rates, every number
// printed with 17 significant digits. The record files in tests/data/records were written by the
// code before a change that must not alter any number (a refactor, a new option that is off by
// default); this test compares the code of today with them line by line: bit for bit on the
// machine that wrote them, to 1e-12 relative elsewhere (same_numbers).
// SSMC_WRITE_RECORDS=1 rewrites the files instead (only when a change is meant to alter numbers,
// and said so in its commit).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "ssmc/atomic_file.hpp"
#include "ssmc/env/ssmc_env.hpp"
#include "ssmc/episode.hpp"
#include "ssmc/problem/problem.hpp"
#include "ssmc/problem/ssmcmop.hpp"
#include "ssmc/reference_rates.hpp"
#include "ssmc/scenario.hpp"

namespace {

class Record {
 public:
  Record() { out_ << std::setprecision(17); }
  void put(const std::string& key, double value) { out_ << key << ' ' << value << '\n'; }
  void put(const std::string& key, const std::vector<double>& values) {
    out_ << key;
    for (double v : values) out_ << ' ' << v;
    out_ << '\n';
  }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

void record_episode(Record& r, const std::string& prefix, const ssmc::EpisodeResult& e) {
  r.put(prefix + ".f1", e.f1_secrecy_bps_hz);
  r.put(prefix + ".f2", e.f2_energy_j);
  r.put(prefix + ".reward_sum", e.reward_sum);
  r.put(prefix + ".decision", e.decision_vector);
  for (const auto& s : e.slots) {
    const std::string p = prefix + ".slot" + std::to_string(s.slot);
    r.put(p + ".uav", {s.uav_position[0].x(), s.uav_position[0].y(), s.uav_position[0].z(),
                       s.uav_power_dbm[0], s.uav_energy_j[0]});
    r.put(p + ".rates", {s.rate_alice_bps_hz[0], s.rate_eve_bps_hz[0], s.secrecy_rate_bps_hz});
    r.put(p + ".interference_dbm", {s.interference_alice_dbm[0], s.interference_eve_dbm[0]});
    r.put(p + ".reward", {s.reward[0], s.reward[1], s.out_of_region_severity});
    r.put(p + ".flags", {double(s.c5_violated), double(s.c6_violated), double(s.c7_violated),
                         double(s.out_of_region)});
  }
}

std::string model_record() {
  const ssmc::Scenario s = ssmc::default_scenario();
  Record r;
  for (std::uint64_t seed : {1u, 4u})
    for (const char* policy : {"greedy", "hover", "random"})
      record_episode(r, std::string(policy) + ".seed" + std::to_string(seed),
                     ssmc::run_policy_episode(s, policy, seed));

  // The environment stepped by a fixed action sequence (covers clipped moves and every power).
  ssmc::env::SsmcEnv env(s);
  r.put("env.seed5.reset", env.reset(5));
  for (std::size_t k = 0; k < s.slot_count(); ++k) {
    std::vector<double> action(env.action_size());
    for (std::size_t i = 0; i < action.size(); ++i)
      action[i] = std::sin(1.3 * static_cast<double>(k) + static_cast<double>(i));
    const ssmc::env::SsmcStep step = env.step(action);
    r.put("env.seed5.step" + std::to_string(k + 1), step.observation);
    r.put("env.seed5.reward" + std::to_string(k + 1), step.reward);
  }

  // The SSMCMOP at greedy's played decision: values and every structural Jacobian entry.
  const ssmc::problem::Problem p(ssmc::problem::Ssmcmop(s, 2));
  const std::vector<double> x = ssmc::run_policy_episode(s, "greedy", 2).decision_vector;
  const ssmc::problem::EvaluationWithGradient g = p.evaluate_with_gradient(x);
  r.put("ssmcmop.seed2.objectives", g.value.objectives);
  r.put("ssmcmop.seed2.inequalities", g.value.inequalities);
  for (Eigen::Index i = 0; i < g.objective_jacobian.rows(); ++i) {
    std::vector<double> row(g.objective_jacobian.cols());
    for (Eigen::Index j = 0; j < g.objective_jacobian.cols(); ++j)
      row[j] = g.objective_jacobian(i, j);
    r.put("ssmcmop.seed2.objective_gradient" + std::to_string(i), row);
  }
  const ssmc::problem::JacobianPattern& pattern = p.inequality_jacobian_pattern();
  std::vector<double> entries;
  for (std::size_t k = 0; k < pattern.rows.size(); ++k)
    entries.push_back(g.inequality_jacobian(static_cast<Eigen::Index>(pattern.rows[k]),
                                            static_cast<Eigen::Index>(pattern.cols[k])));
  r.put("ssmcmop.seed2.inequality_jacobian", entries);

  const ssmc::ReferenceRates ref = ssmc::reference_rates(s, 3);
  r.put("reference.seed3.optimal", ref.optimal_bps_hz);
  r.put("reference.seed3.non_uav", ref.non_uav_bps_hz);
  return r.text();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Two record lines agree when their keys are equal and every number is equal or within 1e-12
// relative: exact on the machine that wrote the record; another CPU's libm may round a
// transcendental function differently in the last bit (glibc picks its variants by CPU).
bool same_numbers(const std::string& want, const std::string& got) {
  std::istringstream a(want), b(got);
  std::string ka, kb;
  a >> ka;
  b >> kb;
  if (ka != kb) return false;
  for (;;) {
    std::string ta, tb;
    const bool more_a = static_cast<bool>(a >> ta), more_b = static_cast<bool>(b >> tb);
    if (more_a != more_b) return false;
    if (!more_a) return true;
    const double x = std::stod(ta), y = std::stod(tb);
    if (x == y || (std::isnan(x) && std::isnan(y))) continue;
    if (!(std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y)))) return false;
  }
}

}  // namespace

TEST_CASE("The model's numbers equal the records written before the last refactor, bit for bit",
          "[records]") {
  const std::string path = std::string(SSMC_TEST_DATA_DIR) + "/records/model.txt";
  const std::string now = model_record();
  if (const char* write = std::getenv("SSMC_WRITE_RECORDS"); write && std::string(write) == "1") {
    ssmc::write_file_atomically(path, now);
    WARN("wrote " << path);
    return;
  }
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream recorded;
  recorded << in.rdbuf();
  const std::vector<std::string> want = lines_of(recorded.str()), got = lines_of(now);
  REQUIRE(want.size() > 1000);
  CHECK(got.size() == want.size());
  std::size_t differing = 0, inexact = 0;
  for (std::size_t i = 0; i < std::min(want.size(), got.size()); ++i) {
    if (want[i] == got[i]) continue;
    if (same_numbers(want[i], got[i])) {
      ++inexact;
      continue;
    }
    if (++differing <= 3) {
      INFO("line " << i + 1 << "\nrecorded: " << want[i].substr(0, 300)
                   << "\nnow:      " << got[i].substr(0, 300));
      CHECK(got[i] == want[i]);
    }
  }
  if (inexact > 0)
    WARN(inexact << " record lines agree to 1e-12 but not bit for bit (another CPU?)");
  CHECK(differing == 0);
}
