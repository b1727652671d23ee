#include "ssmc/trajectory_io.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "ssmc/atomic_file.hpp"

namespace ssmc {

std::string trajectory_csv(const EpisodeResult& e, const ReferenceRates& ref) {
  if (e.slots.empty()) return "";
  const env::SlotInfo& first = e.slots.front();
  const std::size_t nu = first.uav_position.size(), na = first.alice_position.size(),
                    ne = first.eve_position.size();
  std::vector<std::string> cols{"slot", "time_s"};
  for (std::size_t u = 0; u < nu; ++u)
    for (const char* c : {"x_m", "y_m", "z_m", "power_dbm", "horizontal_speed_mps",
                          "vertical_speed_mps", "energy_j", "c5_margin_j", "out_of_region"})
      cols.push_back(fmt::format("uav{}_{}", u, c));
  for (std::size_t v = 0; v < na; ++v)
    for (const char* c : {"x_m", "y_m", "z_m"}) cols.push_back(fmt::format("alice{}_{}", v, c));
  for (std::size_t v = 0; v < ne; ++v)
    for (const char* c : {"x_m", "y_m", "z_m"}) cols.push_back(fmt::format("eve{}_{}", v, c));
  for (const char* c : {"satellite_index", "satellite_x_m", "satellite_y_m", "satellite_z_m",
                        "satellite_elevation_deg"})
    cols.push_back(c);
  for (std::size_t v = 0; v < na; ++v)
    cols.push_back(fmt::format("distance_satellite_alice{}_m", v));
  for (std::size_t v = 0; v < ne; ++v) cols.push_back(fmt::format("distance_satellite_eve{}_m", v));
  for (std::size_t u = 0; u < nu; ++u) {
    for (std::size_t v = 0; v < na; ++v)
      cols.push_back(fmt::format("distance_uav{}_alice{}_m", u, v));
    for (std::size_t v = 0; v < ne; ++v)
      cols.push_back(fmt::format("distance_uav{}_eve{}_m", u, v));
  }
  for (std::size_t v = 0; v < na; ++v) cols.push_back(fmt::format("rate_alice{}_bps_hz", v));
  for (std::size_t v = 0; v < ne; ++v) cols.push_back(fmt::format("rate_eve{}_bps_hz", v));
  for (const char* c : {"secrecy_rate_bps_hz", "optimal_secrecy_rate_bps_hz",
                        "non_uav_secrecy_rate_bps_hz", "energy_j"})
    cols.push_back(c);
  for (std::size_t v = 0; v < na; ++v) cols.push_back(fmt::format("interference_alice{}_dbm", v));
  for (std::size_t v = 0; v < ne; ++v) cols.push_back(fmt::format("interference_eve{}_dbm", v));
  for (std::size_t v = 0; v < na; ++v) cols.push_back(fmt::format("c6_margin_alice{}_db", v));
  for (std::size_t v = 0; v < ne; ++v) cols.push_back(fmt::format("c7_margin_eve{}_db", v));
  for (const char* c :
       {"c6_violated", "c7_violated", "out_of_region", "reward_secrecy", "reward_energy"})
    cols.push_back(c);

  std::string out = fmt::format("{}\n", fmt::join(cols, ","));
  for (const env::SlotInfo& s : e.slots) {
    std::vector<std::string> row{fmt::format("{}", s.slot), fmt::format("{}", s.time_s)};
    auto num = [&](double v) { row.push_back(fmt::format("{:.10g}", v)); };
    for (std::size_t u = 0; u < nu; ++u) {
      num(s.uav_position[u].x());
      num(s.uav_position[u].y());
      num(s.uav_position[u].z());
      num(s.uav_power_dbm[u]);
      num(s.uav_horizontal_speed_mps[u]);
      num(s.uav_vertical_speed_mps[u]);
      num(s.uav_energy_j[u]);
      num(s.c5_margin_j[u]);
      row.push_back(s.uav_out_of_region[u] ? "1" : "0");
    }
    for (const auto& p : s.alice_position)
      for (int k = 0; k < 3; ++k) num(p(k));
    for (const auto& p : s.eve_position)
      for (int k = 0; k < 3; ++k) num(p(k));
    row.push_back(fmt::format("{}", s.serving_satellite));
    for (int k = 0; k < 3; ++k) num(s.satellite_position(k));
    num(s.satellite_elevation_deg);
    for (double d : s.distance_satellite_alice_m) num(d);
    for (double d : s.distance_satellite_eve_m) num(d);
    for (std::size_t u = 0; u < nu; ++u) {
      for (std::size_t v = 0; v < na; ++v) num(s.distance_uav_alice_m[u * na + v]);
      for (std::size_t v = 0; v < ne; ++v) num(s.distance_uav_eve_m[u * ne + v]);
    }
    for (double r : s.rate_alice_bps_hz) num(r);
    for (double r : s.rate_eve_bps_hz) num(r);
    num(s.secrecy_rate_bps_hz);
    num(ref.optimal_bps_hz.at(s.slot - 1));
    num(ref.non_uav_bps_hz.at(s.slot - 1));
    num(s.energy_j);
    for (double d : s.interference_alice_dbm) num(d);
    for (double d : s.interference_eve_dbm) num(d);
    for (double d : s.c6_margin_db) num(d);
    for (double d : s.c7_margin_db) num(d);
    row.push_back(s.c6_violated ? "1" : "0");
    row.push_back(s.c7_violated ? "1" : "0");
    row.push_back(s.out_of_region ? "1" : "0");
    num(s.reward[0]);
    num(s.reward[1]);
    out += fmt::format("{}\n", fmt::join(row, ","));
  }
  return out;
}

std::string summary_json(const Scenario& scenario, const EpisodeResult& e,
                         const ReferenceRates& ref) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["scenario_hash"] = scenario_hash(scenario);
  j["policy"] = e.policy;
  j["seed"] = e.seed;
  j["slots"] = e.slots.size();
  j["f1_secrecy_bps_hz"] = e.f1_secrecy_bps_hz;
  j["f2_energy_j"] = e.f2_energy_j;
  j["reward_sum"] = e.reward_sum;
  j["constraint_violations"] = {{"c5_slots", e.c5_violations},
                                {"c6_slots", e.c6_violations},
                                {"c7_slots", e.c7_violations},
                                {"out_of_region_slots", e.out_of_region_slots}};
  j["reference"] = {{"optimal_secrecy_bps_hz", ref.optimal_mean_bps_hz},
                    {"non_uav_secrecy_bps_hz", ref.non_uav_mean_bps_hz}};
  return j.dump(2) + "\n";
}

void write_episode(const std::filesystem::path& dir, const Scenario& scenario,
                   const EpisodeResult& episode, const ReferenceRates& reference) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "trajectory.csv", trajectory_csv(episode, reference));
  write_file_atomically(dir / "summary.json", summary_json(scenario, episode, reference));
}

}  // namespace ssmc
