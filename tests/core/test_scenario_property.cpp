// Property: every scenario the check accepts runs. Thousands of random scenarios, every numeric
// field drawn in its declared range; those validate() accepts must play one episode with every
// number of every slot finite. The ranges and the cross-field rules are those of the describe()
// functions and of validate() in lib/src/scenario.cpp.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "ssmc/episode.hpp"
#include "ssmc/random.hpp"
#include "ssmc/scenario.hpp"
#include "ssmc/uav_power.hpp"

namespace {

double log_uniform(ssmc::Rng& rng, double low, double high) {
  return std::exp(rng.uniform(std::log(low), std::log(high)));
}

// A number in [low, high] (low excluded when `open`): uniform, or log-uniform where the range
// spans more than three decades. An infinite bound is replaced by a million times the current
// value (or 1), so that unbounded fields are still drawn over twelve decades.
double draw_in(ssmc::Rng& rng, double low, double high, bool open, double current) {
  const double scale = std::max(std::abs(current), 1.0) * 1e6;
  if (!std::isfinite(high)) high = scale;
  if (!std::isfinite(low)) low = -scale;
  if (low >= 0.0) {
    if (high - low < 1e3 && (low == 0.0 || high / low < 1e3)) {
      double v = rng.uniform(low, high);
      while (open && v <= low) v = rng.uniform(low, high);
      return v;
    }
    if (low == 0.0 && !open && rng.uniform() < 0.1) return 0.0;
    return log_uniform(rng, low > 0.0 ? low : high * 1e-12, high);
  }
  if (high <= 0.0) return -draw_in(rng, -high, -low, false, -current);
  const double magnitude = std::max(-low, high);
  if (magnitude < 1e3 || rng.uniform() < 0.5) return rng.uniform(low, high);
  for (;;) {
    const double v =
        (rng.uniform() < 0.5 ? -1.0 : 1.0) * log_uniform(rng, magnitude * 1e-9, magnitude);
    if (v >= low && v <= high) return v;
  }
}

// Draws each numeric field and flag of `fields` with probability `share`.
void draw_fields(ssmc::Rng& rng, const ssmc::FieldList& fields, double share) {
  for (const ssmc::FieldSpec& f : fields.fields()) {
    if (!(rng.uniform() < share)) continue;
    if (auto* d = std::get_if<double*>(&f.target)) {
      **d = draw_in(rng, f.min, f.max, f.min_exclusive, **d);
    } else if (auto* i = std::get_if<std::int64_t*>(&f.target)) {
      const auto low = static_cast<std::int64_t>(f.min), high = static_cast<std::int64_t>(f.max);
      **i = low + static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(high - low + 1)));
    } else if (auto* b = std::get_if<bool*>(&f.target)) {
      **b = rng.uniform() < 0.5;
    } else if (auto* v = std::get_if<std::vector<double>*>(&f.target)) {
      for (double& x : **v) x = draw_in(rng, f.min, f.max, f.min_exclusive, x);
    }
  }
}

template <class T>
void draw_struct(ssmc::Rng& rng, T& parameters, double share) {
  ssmc::FieldList fields;
  parameters.describe(fields);
  draw_fields(rng, fields, share);
}

template <class T>
void draw_count(ssmc::Rng& rng, std::vector<T>& entries, double share, std::size_t most) {
  if (rng.uniform() < share) entries.resize(1 + rng.below(most));
  for (T& e : entries) draw_struct(rng, e, share);
}

template <class T>
void sort_pair(T& low, T& high) {
  if (high < low) std::swap(low, high);
}

// Where many fields are drawn at once, the ordering rules of validate() (x_min < x_max, P_min <
// P_max, ...) would refuse nearly every draw. Sorting two independent uniform draws gives the
// uniform draw over the ordered pairs, so the draw stays uniform over the accepted set; a fixed
// UAV start is drawn inside the region it must lie in.
void draw_inside_the_simple_rules(ssmc::Rng& rng, ssmc::Scenario& s) {
  auto& r = s.region;
  sort_pair(r.x_min_m, r.x_max_m);
  sort_pair(r.y_min_m, r.y_max_m);
  sort_pair(r.z_min_m, r.z_max_m);
  r.x_max_m = std::max(r.x_max_m, r.x_min_m + 1.0);  // the region is at least 1 m wide
  r.y_max_m = std::max(r.y_max_m, r.y_min_m + 1.0);
  sort_pair(s.uav.power_min_dbm, s.uav.power_max_dbm);
  for (auto& u : s.uavs) {
    u.x_m = rng.uniform(r.x_min_m, r.x_max_m);
    u.y_m = rng.uniform(r.y_min_m, r.y_max_m);
    u.z_m = rng.uniform(r.z_min_m, r.z_max_m);
  }
  sort_pair(s.vessel_model.draft, s.vessel_model.length);
  // The hull floats at its draft: m / rho within L B T (VesselParameters::validate).
  auto& hull = s.vessel_model;
  if (!(hull.mass / hull.water_density <= hull.length * hull.beam * hull.draft))
    hull.water_density = 2.0 * hull.mass / (hull.length * hull.beam * hull.draft);
  auto& c = s.route_controller;
  if (!(c.acceptance_radius < 4.0 * c.lookahead_distance))
    c.acceptance_radius =
        log_uniform(rng, 4e-12 * c.lookahead_distance, 4.0 * c.lookahead_distance);
  sort_pair(s.sea.current_speed_min, s.sea.current_speed_max);
  sort_pair(s.sea.wave_frequency_min_factor, s.sea.wave_frequency_max_factor);
}

// A random scenario: each field drawn with probability `share` (1: all of them), the others keep
// their defaults. Episodes are kept short: T in 3..5 slots, the vessel sub-step at least slot_s /
// 1000 and the gust step at least the episode / 1e5 (validate allows up to 1e7 of each per
// episode, test_scenario.cpp checks that limit).
ssmc::Scenario random_scenario(ssmc::Rng& rng, double share) {
  ssmc::Scenario s = ssmc::default_scenario();
  draw_struct(rng, s.time, share);
  draw_struct(rng, s.region, share);
  draw_struct(rng, s.earth, share);
  draw_struct(rng, s.orbit, share);
  draw_count(rng, s.satellites, share, 2);
  draw_struct(rng, s.uav, share);
  draw_count(rng, s.uavs, share, 3);
  draw_struct(rng, s.propulsion, share);
  draw_struct(rng, s.radio, share);
  draw_struct(rng, s.s2v, share);
  draw_struct(rng, s.u2v, share);
  draw_struct(rng, s.reward, share);
  draw_struct(rng, s.state, share);
  for (auto* vessels : {&s.alices, &s.eves}) {
    if (rng.uniform() < share) vessels->resize(1 + rng.below(3), vessels->front());
    for (auto& v : *vessels) {
      if (rng.uniform() < share) {
        const std::size_t waypoints = 1 + rng.below(3);
        v.route_x_m.resize(waypoints, v.route_x_m.front());
        v.route_y_m.resize(waypoints, v.route_y_m.front());
      }
      draw_struct(rng, v, share);
    }
  }
  // The hull's 37 coefficients drawn together over their ranges nearly always make an unstable
  // hull (check_vessel_substep refuses it), so where most fields are drawn the hull keeps most of
  // its own and the draw reaches episodes that combine everything else.
  draw_struct(rng, s.vessel_model, share >= 0.5 ? 1.0 / 16.0 : share);
  draw_struct(rng, s.route_controller, share);
  draw_struct(rng, s.sea, share);

  if (share >= 0.5) draw_inside_the_simple_rules(rng, s);

  s.time.slot_count = 3 + static_cast<std::int64_t>(rng.below(3));
  if (!(s.time.vessel_substep_s >= s.time.slot_s / 1e3 &&
        s.time.vessel_substep_s <= s.time.slot_s) ||
      rng.uniform() < share)
    s.time.vessel_substep_s = log_uniform(rng, s.time.slot_s / 1e3, s.time.slot_s);
  const double episode_s = static_cast<double>(s.time.slot_count) * s.time.slot_s;
  if (s.sea.wind_gust_step_s < episode_s / 1e5)
    s.sea.wind_gust_step_s = log_uniform(rng, std::min(episode_s / 1e5, 60.0), 60.0);
  return s;
}

// Every number of a slot is finite, except the interference of a vessel when every jammer is off
// (-inf dBm, and then a margin of +inf dB). Returns the first offending quantity, or "".
std::string first_non_finite(const ssmc::Scenario& s, const ssmc::env::SlotInfo& i) {
  auto finite = [](const auto& values) {
    for (const auto& v : values)
      if (!std::isfinite(v)) return false;
    return true;
  };
  auto finite_points = [](const std::vector<Eigen::Vector3d>& points) {
    for (const auto& p : points)
      if (!p.allFinite()) return false;
    return true;
  };
  bool all_off = true;
  for (double p : i.uav_power_dbm) all_off = all_off && ssmc::jammer_off(s.uav, p);
  auto interference_ok = [&](const std::vector<double>& dbm, const std::vector<double>& margin) {
    for (std::size_t v = 0; v < dbm.size(); ++v) {
      if (std::isfinite(dbm[v]) && std::isfinite(margin[v])) continue;
      if (!(all_off && dbm[v] == -HUGE_VAL && margin[v] == HUGE_VAL)) return false;
    }
    return true;
  };
  const double scalars[] = {i.time_s,   i.satellite_elevation_deg, i.secrecy_rate_bps_hz,
                            i.energy_j, i.out_of_region_severity,  i.reward[0],
                            i.reward[1]};
  if (!finite(scalars)) return "a scalar (time, elevation, secrecy rate, energy, severity, reward)";
  if (!i.satellite_position.allFinite()) return "satellite position";
  if (!finite_points(i.uav_position)) return "UAV position";
  if (!finite_points(i.alice_position) || !finite_points(i.eve_position)) return "vessel position";
  if (!finite(i.uav_power_dbm) || !finite(i.uav_energy_j)) return "UAV power or energy";
  if (!finite(i.uav_horizontal_speed_mps) || !finite(i.uav_vertical_speed_mps)) return "UAV speed";
  if (!finite(i.distance_satellite_alice_m) || !finite(i.distance_satellite_eve_m) ||
      !finite(i.distance_uav_alice_m) || !finite(i.distance_uav_eve_m))
    return "distance";
  if (!finite(i.rate_alice_bps_hz) || !finite(i.rate_eve_bps_hz)) return "rate";
  if (!interference_ok(i.interference_alice_dbm, i.c6_margin_db))
    return "interference at Alice or C6 margin";
  if (!interference_ok(i.interference_eve_dbm, i.c7_margin_db))
    return "interference at Eve or C7 margin";
  if (!finite(i.c5_margin_j)) return "C5 margin";
  return {};
}

// The lines of a scenario's TOML that differ from the default's, under their section headers: a
// failure message shows what was drawn.
std::string drawn_lines(const std::string& toml) {
  static const std::string defaults = ssmc::to_toml(ssmc::default_scenario(), false);
  std::string out, header;
  std::size_t start = 0;
  while (start < toml.size()) {
    std::size_t end = toml.find('\n', start);
    if (end == std::string::npos) end = toml.size();
    const std::string line = toml.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line[0] == '[') {
      header = line;
    } else if (!line.empty() && defaults.find(line + "\n") == std::string::npos) {
      if (!header.empty()) out += header + "\n";
      header.clear();
      out += line + "\n";
    }
  }
  return out;
}

struct Tally {
  std::size_t drawn = 0, accepted = 0, simulated = 0;
  std::array<std::size_t, 4> accepted_by_share{};  // of 1/64, 1/8, 1/2, all fields drawn
};

// Draws `count` scenarios from `seed`; returns the failures (scenario TOML and what went wrong).
std::vector<std::string> run_property(std::uint64_t seed, std::size_t count, Tally& tally) {
  ssmc::Rng rng(seed);
  std::vector<std::string> failures;
  constexpr double shares[] = {1.0 / 64.0, 1.0 / 8.0, 0.5, 1.0};
  for (std::size_t n = 0; n < count && failures.size() < 5; ++n) {
    const double share = shares[n % 4];
    const ssmc::Scenario s = random_scenario(rng, share);
    const std::uint64_t episode_seed = rng();
    ++tally.drawn;
    const std::string toml = ssmc::to_toml(s, false);
    auto fail = [&](const std::string& what) {
      // SSMC_PROPERTY_DUMP=DIR writes each failing scenario to DIR/property_N.toml.
      if (const char* dir = std::getenv("SSMC_PROPERTY_DUMP"))
        std::ofstream(fmt::format("{}/property_{}.toml", dir, n)) << toml;
      failures.push_back(fmt::format("scenario {} (seed {}, episode seed {}): {}\n{}", n, seed,
                                     episode_seed, what, drawn_lines(toml)));
    };
    try {
      ssmc::validate(s);
    } catch (const ssmc::ScenarioError&) {
      continue;
    } catch (const std::exception& e) {
      fail(fmt::format("validate threw something other than ScenarioError: {}", e.what()));
      continue;
    }
    ++tally.accepted;
    ++tally.accepted_by_share[n % 4];
    try {
      if (ssmc::scenario_hash(ssmc::parse_scenario(toml, "drawn.toml")) != ssmc::scenario_hash(s))
        fail("its TOML reads back as another scenario");
      const char* policy = tally.accepted % 8 == 0 ? "greedy" : "random";
      const ssmc::EpisodeResult e = ssmc::run_policy_episode(s, policy, episode_seed);
      if (e.slots.size() != s.slot_count()) fail("the episode is short");
      for (const auto& slot : e.slots) {
        const std::string bad = first_non_finite(s, slot);
        if (!bad.empty()) {
          fail(fmt::format("{} policy, slot {}: {} is not finite", policy, slot.slot, bad));
          break;
        }
      }
      if (!std::isfinite(e.f1_secrecy_bps_hz) || !std::isfinite(e.f2_energy_j))
        fail(
            fmt::format("{} policy: f1 = {}, f2 = {}", policy, e.f1_secrecy_bps_hz, e.f2_energy_j));
      ++tally.simulated;
    } catch (const std::exception& e) {
      fail(fmt::format("accepted but the episode failed: {}", e.what()));
    }
  }
  return failures;
}

// SSMC_PROPERTY_SEED=N and SSMC_PROPERTY_COUNT=N rerun another or a longer draw.
std::uint64_t from_environment(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  return text ? std::strtoull(text, nullptr, 10) : fallback;
}

}  // namespace

TEST_CASE("property: every scenario the check accepts plays an episode with finite numbers",
          "[scenario][property]") {
  const std::uint64_t seed = from_environment("SSMC_PROPERTY_SEED", 20240611);
  const std::uint64_t count = from_environment("SSMC_PROPERTY_COUNT", 3000);
  Tally tally;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> failures = run_property(seed, count, tally);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format(
      "scenario property: seed {} (SSMC_PROPERTY_SEED), {} drawn, {} accepted ({} with 1/64 of "
      "the fields drawn, {} with 1/8, {} with 1/2, {} with all), {} simulated, {:.1f} s\n",
      seed, tally.drawn, tally.accepted, tally.accepted_by_share[0], tally.accepted_by_share[1],
      tally.accepted_by_share[2], tally.accepted_by_share[3], tally.simulated, seconds);
  INFO("seed " << seed);
  for (const auto& f : failures) {
    UNSCOPED_INFO(f);
    std::cout << f << "\n";
  }
  CHECK(failures.empty());
  // The draw must reach the episodes: a check that refused everything would pass vacuously.
  CHECK(tally.accepted >= tally.drawn / 10);
  CHECK(tally.simulated == tally.accepted);
}
