#include "ssmc/scenario.hpp"

#include "scenario_sections.hpp"

#include "ssmc/option_reader.hpp"

#include "ssmc/hash.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "ssmc/atomic_file.hpp"
#include "ssmc/detail/toml_fields.hpp"
#include "ssmc/orbit.hpp"
#include "ssmc/toml_limits.hpp"
#include "ssmc/vessel/scenario_checks.hpp"

namespace ssmc {

namespace {

using scenario_detail::fields_of;
using scenario_detail::section_doc;
using scenario_detail::SectionRef;
using scenario_detail::single_sections;

template <class T>
void apply_array(const toml::node& node, std::vector<T>& entries, const std::vector<T>& defaults,
                 const std::string& name, const detail::TomlDocument& doc) {
  const toml::array* array = node.as_array();
  if (array && array->empty())
    throw ScenarioError(fmt::format("{}: {} = []{}: at least one [[{}]] is required", doc.name,
                                    name, detail::toml_line_of(node), name));
  if (!array || !array->is_array_of_tables())
    throw ScenarioError(fmt::format("{}: {}{}: expected an array of tables ([[{}]])", doc.name,
                                    name, detail::toml_line_of(node), name));
  entries.clear();
  for (std::size_t k = 0; k < array->size(); ++k) {
    T entry = k < defaults.size() ? defaults[k] : T{};
    FieldList f;
    entry.describe(f);
    detail::apply_toml_fields(*array->get(k)->as_table(), f, fmt::format("{}[{}]", name, k), doc);
    entries.push_back(entry);
  }
}

// The shortest text that reads back as the same double. It is TOML integer syntax where the
// value is integral ("2"), except where a TOML integer would read back differently: -0 (the
// integer 0 is +0) and integers beyond 2^53 (refused by read_real), written as floats.
std::string format_real(double v) {
  std::string text = fmt::format("{}", v);
  const bool integer_syntax = text.find_first_not_of("-0123456789") == std::string::npos;
  const bool negative_zero = v == 0.0 && std::signbit(v);
  if (integer_syntax &&
      (negative_zero || std::abs(v) > static_cast<double>(detail::kExactIntegerLimit)))
    text += ".0";
  return text;
}

// A TOML basic string: quotes, backslashes and control characters escaped, so that any name
// reads back as written (TOML 1.0, "String").
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7F)
          out += fmt::format("\\u{:04X}", u);
        else
          out += c;
    }
  }
  return out + "\"";
}

void format_value(std::string& out, const FieldSpec& f) {
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, double>) {
          out += format_real(*target);
        } else if constexpr (std::is_same_v<T, bool>) {
          out += *target ? "true" : "false";
        } else if constexpr (std::is_integral_v<T>) {
          out += fmt::format("{}", *target);
        } else if constexpr (std::is_same_v<T, std::string>) {
          out += toml_string(*target);
        } else {
          std::vector<std::string> values;
          for (double v : *target) values.push_back(format_real(v));
          out += fmt::format("[{}]", fmt::join(values, ", "));
        }
      },
      f.target);
}

void emit_fields(std::string& out, const FieldList& fields, bool with_comments) {
  for (const auto& f : fields.fields()) {
    out += f.key + " = ";
    format_value(out, f);
    if (with_comments && !f.doc.empty()) out += "  # " + f.doc;
    out += "\n";
  }
}

void emit_section(std::string& out, const std::string& header, const std::string& name,
                  const FieldList& fields, bool with_comments) {
  out += "\n";
  if (with_comments && !section_doc(name).empty()) out += "# " + section_doc(name) + "\n";
  out += header + "\n";
  emit_fields(out, fields, with_comments);
}

template <class T>
void emit_array(std::string& out, const std::string& name, std::vector<T>& entries,
                bool with_comments) {
  bool first = true;
  for (auto& e : entries) {
    FieldList f;
    e.describe(f);
    emit_section(out, "[[" + name + "]]", first ? name : std::string{}, f, with_comments);
    first = false;
  }
}

void require(bool ok, const std::string& message) {
  if (!ok) throw ScenarioError(message);
}

constexpr double kMinRegionWidth_m = 1.0;

// Each reset draws the satellite's initial argument uniformly over the intervals LeoOrbit finds
// from the elevation at the start, the middle and the end of the episode, and keeps the first of
// 64 draws that stays above the minimum elevation at 17 points of the episode (orbit.cpp). Where
// the elevation is not unimodal over an episode (a long episode, a fast-turning Earth) most of
// those intervals fail the 17-point test and a reset can fail. At least half of 128 arguments
// spread evenly over the intervals must pass it, so that 64 draws all fail with probability
// below 2^-64.
void check_pass_draw(const Scenario& s, const LeoOrbit& orbit, std::size_t k) {
  const auto& intervals = orbit.visible_intervals();
  double total = 0.0;
  for (const auto& [lo, hi] : intervals) total += hi - lo;
  if (intervals.empty() || !(total > 0.0)) return;  // no pass at all: refused below
  const double episode_s = static_cast<double>(s.time.slot_count) * s.time.slot_s;
  const double min_elevation = s.orbit.min_elevation_deg * std::numbers::pi / 180.0;
  constexpr int samples = 128, checks = 16;
  int passed = 0;
  for (int n = 0; n < samples; ++n) {
    double u = (n + 0.5) / samples * total, w0 = intervals.back().second;
    for (const auto& [lo, hi] : intervals) {
      if (u <= hi - lo) {
        w0 = lo + u;
        break;
      }
      u -= hi - lo;
    }
    bool visible = true;
    for (int c = 0; c <= checks && visible; ++c)
      visible = orbit.elevation_rad(w0, episode_s * c / checks) >= min_elevation;
    passed += visible ? 1 : 0;
  }
  require(2 * passed >= samples,
          fmt::format("satellite[{}] (altitude_m = {}): only {} of {} initial positions that see "
                      "the satellite above orbit.min_elevation_deg = {} at the start, middle and "
                      "end of the episode ({} s) keep it there throughout; at least half must, or "
                      "a reset may find no visible pass: shorten the episode (time.slot_count x "
                      "time.slot_s) or lower min_elevation_deg",
                      k, s.satellites[k].altitude_m, passed, samples, s.orbit.min_elevation_deg,
                      episode_s));
}

}  // namespace

void validate(const Scenario& scenario_in) {
  Scenario s = scenario_in;  // describe() needs mutable access
  for (auto& section : single_sections(s)) check_field_ranges(section.fields, section.name);
  auto check_all = [](auto& list, const char* name) {
    for (std::size_t k = 0; k < list.size(); ++k)
      check_ranges(list[k], fmt::format("{}[{}]", name, k));
  };
  check_all(s.satellites, "satellite");
  check_all(s.uavs, "uav");
  check_all(s.alices, "alice");
  check_all(s.eves, "eve");

  const auto& r = s.region;
  require(r.x_max_m - r.x_min_m >= kMinRegionWidth_m,
          fmt::format("region.x_min_m = {} and region.x_max_m = {}: x_max_m must exceed x_min_m "
                      "by at least 1 m (the observation scales positions by the half width)",
                      r.x_min_m, r.x_max_m));
  require(r.y_max_m - r.y_min_m >= kMinRegionWidth_m,
          fmt::format("region.y_min_m = {} and region.y_max_m = {}: y_max_m must exceed y_min_m "
                      "by at least 1 m (the observation scales positions by the half width)",
                      r.y_min_m, r.y_max_m));
  require(r.z_min_m <= r.z_max_m,
          fmt::format("region.z_min_m = {} > region.z_max_m = {}: z_min_m must be <= z_max_m",
                      r.z_min_m, r.z_max_m));
  const double breakup_radps =
      std::sqrt(s.earth.gravitational_parameter_m3ps2 / std::pow(s.earth.radius_m, 3));
  require(s.earth.rotation_rate_radps <= breakup_radps,
          fmt::format("earth.rotation_rate_radps = {}: must be <= sqrt(gravitational_parameter / "
                      "radius^3) = {:.4g}, the rate at which the equator would be in orbit (the "
                      "Earth's is 7.29e-5, 6 % of its limit)",
                      s.earth.rotation_rate_radps, breakup_radps));
  require(s.uav.power_min_dbm <= s.uav.power_max_dbm,
          fmt::format("uav_model.power_min_dbm = {} > uav_model.power_max_dbm = {}: P_min must be "
                      "<= P_max",
                      s.uav.power_min_dbm, s.uav.power_max_dbm));
  require(!s.uav.power_off_at_min || s.uav.power_min_dbm < s.uav.power_max_dbm,
          fmt::format("uav_model.power_min_dbm = {} = uav_model.power_max_dbm: with "
                      "power_off_at_min the floor P_min means off, so P_min must be < P_max",
                      s.uav.power_min_dbm));
  require(s.time.vessel_substep_s <= s.time.slot_s,
          fmt::format("time.vessel_substep_s = {}: must be <= time.slot_s = {}",
                      s.time.vessel_substep_s, s.time.slot_s));
  require(!s.satellites.empty(), "satellite: at least one [[satellite]] is required");
  require(!s.uavs.empty(), "uav: at least one [[uav]] is required");
  require(!s.alices.empty(), "alice: at least one [[alice]] is required");
  require(!s.eves.empty(), "eve: at least one [[eve]] is required");
  for (std::size_t k = 0; k < s.uavs.size(); ++k) {
    const auto& u = s.uavs[k];
    if (u.random_start) continue;
    const bool inside = u.x_m >= r.x_min_m && u.x_m <= r.x_max_m && u.y_m >= r.y_min_m &&
                        u.y_m <= r.y_max_m && u.z_m >= r.z_min_m && u.z_m <= r.z_max_m;
    require(inside, fmt::format("uav[{}] start ({}, {}, {}) m: must lie inside the region "
                                "[{}, {}] x [{}, {}] x [{}, {}]",
                                k, u.x_m, u.y_m, u.z_m, r.x_min_m, r.x_max_m, r.y_min_m, r.y_max_m,
                                r.z_min_m, r.z_max_m));
  }
  auto check_routes = [&](const std::vector<VesselSpec>& list, const char* name) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto& v = list[k];
      require(v.route_x_m.size() == v.route_y_m.size(),
              fmt::format("{}[{}].route_x_m has {} waypoints, route_y_m has {}: the lengths must "
                          "match",
                          name, k, v.route_x_m.size(), v.route_y_m.size()));
      require(
          !v.route_x_m.empty(),
          fmt::format("{}[{}].route_x_m is empty: a route needs at least one waypoint", name, k));
    }
  };
  check_routes(s.alices, "alice");
  check_routes(s.eves, "eve");
  s.vessel_model.validate();
  s.route_controller.validate();
  s.sea.validate();
  vessel::check_vessel_simulation(s);
  for (std::size_t k = 0; k < s.satellites.size(); ++k) {
    const LeoOrbit orbit(s, k);
    check_pass_draw(s, orbit, k);
    if (!orbit.has_visible_pass()) {
      throw ScenarioError(fmt::format(
          "satellite[{}] (altitude_m = {}, inclination_deg = {}, raan_deg = {}): never above "
          "orbit.min_elevation_deg = {} from the service area (highest elevation {:.2f} deg over "
          "the episode); the satellite must be visible for the whole episode",
          k, s.satellites[k].altitude_m, s.satellites[k].inclination_deg, s.satellites[k].raan_deg,
          s.orbit.min_elevation_deg, orbit.best_elevation_deg()));
    }
  }
}

void apply_toml(Scenario& s, const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(checked_toml(text, source), source);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(fmt::format("{}: line {}: not valid TOML: {}", source,
                                    e.source().begin.line, e.description()));
  }
  const detail::TomlDocument doc{source, text};
  const Scenario before = s;
  auto sections = single_sections(s);
  for (auto&& [key_view, node] : root) {
    const std::string key(key_view.str());
    if (key == "name") {
      if (!node.is_string())
        throw ScenarioError(
            fmt::format("{}: name{}: expected a string", source, detail::toml_line_of(node)));
      s.name = *node.value<std::string>();
      continue;
    }
    if (key == "satellite") {
      apply_array(node, s.satellites, before.satellites, key, doc);
      continue;
    }
    if (key == "uav") {
      apply_array(node, s.uavs, before.uavs, key, doc);
      continue;
    }
    if (key == "alice") {
      apply_array(node, s.alices, before.alices, key, doc);
      continue;
    }
    if (key == "eve") {
      apply_array(node, s.eves, before.eves, key, doc);
      continue;
    }
    auto it = std::find_if(sections.begin(), sections.end(),
                           [&](const SectionRef& r) { return r.name == key; });
    if (it == sections.end()) {
      std::vector<std::string> known{"name", "satellite", "uav", "alice", "eve"};
      for (const auto& sec : sections) known.push_back(sec.name);
      throw ScenarioError(fmt::format("{}: {}{}: unknown section; known sections are {}", source,
                                      shown_in_message(key), detail::toml_line_of(node),
                                      fmt::join(known, ", ")));
    }
    if (!node.is_table())
      throw ScenarioError(fmt::format("{}: {}{}: expected a table ([{}])", source, key,
                                      detail::toml_line_of(node), key));
    detail::apply_toml_fields(*node.as_table(), it->fields, key, doc);
  }
  try {
    validate(s);
  } catch (const ScenarioError& e) {
    throw ScenarioError(fmt::format("{}: {}", source, e.what()));
  }
}

Scenario parse_scenario(const std::string& toml_text, const std::string& source_name) {
  Scenario s = default_scenario();
  apply_toml(s, toml_text, source_name);
  return s;
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file(path, scenario_file_max_bytes);
  } catch (const FileReadError& e) {
    throw ScenarioError(fmt::format("{}: cannot {} the scenario file: {}", path.string(),
                                    e.opened() ? "read" : "open", e.reason()));
  }
  return parse_scenario(text, path.string());
}

Scenario load_scenario_or_default(const std::filesystem::path& path) {
  return path.empty() ? default_scenario() : load_scenario(path);
}

std::string to_toml(const Scenario& scenario, bool with_comments) {
  Scenario s = scenario;
  std::string out;
  if (with_comments)
    out +=
        "# ssmc scenario. Units are SI unless the key names them (dBm, dBi, dB, deg).\n"
        "# Every key is optional: a missing key keeps the default shown here.\n";
  out += fmt::format("name = {}\n", toml_string(s.name));
  for (auto& section : single_sections(s))
    emit_section(out, "[" + section.name + "]", section.name, section.fields, with_comments);
  emit_array(out, "satellite", s.satellites, with_comments);
  emit_array(out, "uav", s.uavs, with_comments);
  emit_array(out, "alice", s.alices, with_comments);
  emit_array(out, "eve", s.eves, with_comments);
  return out;
}

std::string scenario_options_markdown(const Scenario& scenario) {
  Scenario s = scenario;
  std::string out;
  for (auto& section : single_sections(s))
    out += fmt::format("### `[{}]`\n\n{}.\n\n{}\n", section.name, section_doc(section.name),
                       fields_markdown(section.fields, section.name));
  const auto array = [&](const std::string& name, auto& entries) {
    if (entries.empty()) return;
    FieldList fields = fields_of(entries.front());
    out += fmt::format("### `[[{}]]`\n\n{}; the defaults of the first entry.\n\n{}\n", name,
                       section_doc(name), fields_markdown(fields, name));
  };
  array("satellite", s.satellites);
  array("uav", s.uavs);
  array("alice", s.alices);
  array("eve", s.eves);
  return out;
}

std::string scenario_hash(const Scenario& scenario) {
  return fnv1a64_hex(to_toml(scenario, false));
}

}  // namespace ssmc
