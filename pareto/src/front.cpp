#include "ssmc/pareto/front.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "ssmc/atomic_file.hpp"
#include "ssmc/pareto/detail/csv.hpp"

namespace ssmc::pareto {

namespace {

constexpr std::string_view fixed_leading[] = {"solver", "scenario", "seed", "weight"};
constexpr std::string_view feasible_column = "feasible";
constexpr std::string_view directions_key = "directions:";

bool is_fixed_column(std::string_view name) {
  return name == feasible_column || std::find(std::begin(fixed_leading), std::end(fixed_leading),
                                              name) != std::end(fixed_leading);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string> extra_columns(const Front& front) {
  std::vector<std::string> keys;
  std::unordered_set<std::string> seen;
  for (const auto& point : front.points) {
    for (const auto& [key, value] : point.extras) {
      if (seen.insert(key).second) keys.push_back(key);
    }
  }
  return keys;
}

class Located {
 public:
  Located(std::string_view source, std::size_t line) : source_(source), line_(line) {}
  [[noreturn]] void fail(std::size_t column, std::string_view column_name,
                         const std::string& what) const {
    throw std::invalid_argument(std::string(source_) + ":" + std::to_string(line_) + ": column " +
                                std::to_string(column) + " (" + std::string(column_name) +
                                "): " + what);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(std::string(source_) + ":" + std::to_string(line_) + ": " + what);
  }

 private:
  std::string_view source_;
  std::size_t line_;
};

}  // namespace

std::string_view to_string(Direction direction) noexcept {
  return direction == Direction::minimise ? "min" : "max";
}

Direction parse_direction(std::string_view text) {
  const std::string_view t = trim(text);
  if (t == "min" || t == "minimise" || t == "minimize") return Direction::minimise;
  if (t == "max" || t == "maximise" || t == "maximize") return Direction::maximise;
  throw std::invalid_argument("direction '" + std::string(t) + "' is neither 'min' nor 'max'");
}

const std::string* FrontPoint::extra(std::string_view key) const noexcept {
  for (const auto& [k, v] : extras) {
    if (k == key) return &v;
  }
  return nullptr;
}

void Front::validate() const {
  if (objective_names.size() != directions.size()) {
    throw std::invalid_argument("Front has " + std::to_string(objective_names.size()) +
                                " objective names but " + std::to_string(directions.size()) +
                                " directions; they must match");
  }
  std::unordered_set<std::string> names;
  for (const auto& name : objective_names) {
    if (name.empty()) throw std::invalid_argument("Front objective name is empty");
    if (is_fixed_column(name)) {
      throw std::invalid_argument("Front objective name '" + name +
                                  "' clashes with a fixed column");
    }
    if (!names.insert(name).second) {
      throw std::invalid_argument("Front objective name '" + name + "' appears twice");
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& point = points[i];
    if (point.objectives.size() != objective_names.size()) {
      throw std::invalid_argument(
          "Front point " + std::to_string(i) + " has " + std::to_string(point.objectives.size()) +
          " objectives; the front has " + std::to_string(objective_names.size()));
    }
    std::unordered_set<std::string_view> keys;
    for (const auto& [key, value] : point.extras) {
      if (key.empty() || is_fixed_column(key) || names.count(key) != 0) {
        throw std::invalid_argument("Front point " + std::to_string(i) + " extra column '" + key +
                                    "' is empty or clashes with a fixed or objective column");
      }
      if (!keys.insert(key).second) {
        throw std::invalid_argument("Front point " + std::to_string(i) + " has extra column '" +
                                    key + "' twice");
      }
    }
  }
}

Front make_ssmc_front() {
  Front front;
  front.objective_names = {"f1_secrecy_bps_hz", "f2_energy_j"};
  front.directions = {Direction::maximise, Direction::minimise};
  return front;
}

namespace {

void append_header(std::string& out, const Front& front, const std::vector<std::string>& extras) {
  using detail::csv_field;
  out += "# directions: ";
  for (std::size_t j = 0; j < front.directions.size(); ++j) {
    if (j != 0) out += ',';
    out += to_string(front.directions[j]);
  }
  out += '\n';
  for (std::string_view column : fixed_leading) {
    out += column;
    out += ',';
  }
  for (const auto& name : front.objective_names) out += csv_field(name) + ',';
  out += feasible_column;
  for (const auto& key : extras) out += ',' + csv_field(key);
  out += '\n';
}

void append_row(std::string& out, const FrontPoint& point, const std::vector<std::string>& extras) {
  using detail::csv_field;
  out += csv_field(point.solver) + ',' + csv_field(point.scenario) + ',' +
         std::to_string(point.seed) + ',';
  if (!std::isnan(point.weight)) out += detail::format_double(point.weight);
  out += ',';
  for (double value : point.objectives) out += detail::format_double(value) + ',';
  out += point.feasible ? "true" : "false";
  for (const auto& key : extras) {
    out += ',';
    if (const std::string* value = point.extra(key)) out += csv_field(*value);
  }
  out += '\n';
}

}  // namespace

std::string format_front_csv(const Front& front) {
  front.validate();
  const std::vector<std::string> extras = extra_columns(front);
  std::string out;
  append_header(out, front, extras);
  for (const auto& point : front.points) append_row(out, point, extras);
  return out;
}

std::string format_front_csv(const Front& columns, const std::function<bool(FrontPoint&)>& next) {
  Front names_only;
  names_only.objective_names = columns.objective_names;
  names_only.directions = columns.directions;
  names_only.validate();
  const std::vector<std::string> no_extras;
  std::string out;
  append_header(out, names_only, no_extras);
  FrontPoint point;
  for (std::size_t i = 0; next(point); ++i) {
    if (point.objectives.size() != names_only.objective_count() || !point.extras.empty()) {
      throw std::invalid_argument("Front point " + std::to_string(i) + " has " +
                                  std::to_string(point.objectives.size()) + " objectives and " +
                                  std::to_string(point.extras.size()) +
                                  " extra columns; the front has " +
                                  std::to_string(names_only.objective_count()) + " and none");
    }
    append_row(out, point, no_extras);
  }
  return out;
}

namespace {

// The front format read record by record (docs/front_format.md): the '# directions:' comment,
// the header, then the rows. The columns are handed over once the header is read; each row is
// handed over in one FrontPoint reused from row to row, so its strings keep their capacity.
class FrontCsvReader {
 public:
  FrontCsvReader(std::string_view source, const std::function<void(const Front&)>& on_columns,
                 const std::function<void(const FrontPoint&)>& on_point)
      : source_(source), on_columns_(on_columns), on_point_(on_point) {}

  void read(const detail::CsvRecord& record) {
    if (have_header_)
      read_row(record);
    else if (record.comment)
      read_directions(record);
    else
      read_header(record);
  }

  void finish() const {
    if (!have_header_)
      throw std::invalid_argument(std::string(source_) + ": no header line (solver,scenario,...)");
  }

 private:
  void read_directions(const detail::CsvRecord& record) {
    const std::string_view comment = trim(record.fields[0]);
    if (comment.substr(0, directions_key.size()) != directions_key) return;
    const Located at(source_, record.line);
    if (have_directions_) at.fail("a second '# directions:' line");
    std::string_view list = comment.substr(directions_key.size());
    while (true) {
      const std::size_t comma = list.find(',');
      try {
        front_.directions.push_back(parse_direction(list.substr(0, comma)));
      } catch (const std::invalid_argument& e) {
        at.fail(e.what());
      }
      if (comma == std::string_view::npos) break;
      list.remove_prefix(comma + 1);
    }
    have_directions_ = true;
  }

  void read_header(const detail::CsvRecord& header) {
    const Located header_at(source_, header.line);
    if (!have_directions_) {
      header_at.fail("no '# directions: ...' line before the header; the front format needs it");
    }
    const std::vector<std::string>& columns = header.fields;
    for (std::size_t c = 0; c < std::size(fixed_leading); ++c) {
      if (c >= columns.size() || columns[c] != fixed_leading[c]) {
        header_at.fail(c + 1, c < columns.size() ? columns[c] : "missing",
                       "expected '" + std::string(fixed_leading[c]) + "'");
      }
    }
    const auto feasible_it = std::find(columns.begin() + 4, columns.end(), feasible_column);
    if (feasible_it == columns.end()) header_at.fail("no 'feasible' column");
    feasible_index_ = static_cast<std::size_t>(feasible_it - columns.begin());
    column_count_ = columns.size();
    front_.objective_names.assign(columns.begin() + 4, feasible_it);
    if (front_.objective_names.size() != front_.directions.size()) {
      header_at.fail("the header names " + std::to_string(front_.objective_names.size()) +
                     " objective columns but '# directions:' lists " +
                     std::to_string(front_.directions.size()));
    }
    extra_names_.assign(feasible_it + 1, columns.end());
    try {
      Front names_only = front_;
      FrontPoint probe;
      probe.objectives.assign(front_.objective_names.size(), 0.0);
      for (const auto& key : extra_names_) probe.extras.emplace_back(key, "");
      names_only.points.push_back(std::move(probe));
      names_only.validate();
    } catch (const std::invalid_argument& e) {
      header_at.fail(e.what());
    }
    have_header_ = true;
    on_columns_(front_);
  }

  void read_row(const detail::CsvRecord& record) {
    const Located at(source_, record.line);
    if (record.comment) at.fail("comment lines are allowed only before the header");
    if (record.fields.size() != column_count_) {
      at.fail("has " + std::to_string(record.fields.size()) + " fields; the header has " +
              std::to_string(column_count_));
    }
    const auto& f = record.fields;
    point_.solver = f[0];
    point_.scenario = f[1];
    {
      const std::string_view s = trim(f[2]);
      const auto result = std::from_chars(s.data(), s.data() + s.size(), point_.seed);
      if (s.empty() || result.ec != std::errc() || result.ptr != s.data() + s.size()) {
        at.fail(3, "seed", "'" + f[2] + "' is not an unsigned 64-bit integer");
      }
    }
    point_.weight = std::numeric_limits<double>::quiet_NaN();
    if (!trim(f[3]).empty() && !detail::parse_double(f[3], point_.weight)) {
      at.fail(4, "weight", "'" + f[3] + "' is not a number (leave it empty when not applicable)");
    }
    point_.objectives.resize(front_.objective_names.size());
    for (std::size_t j = 0; j < point_.objectives.size(); ++j) {
      if (!detail::parse_double(f[4 + j], point_.objectives[j])) {
        at.fail(5 + j, front_.objective_names[j], "'" + f[4 + j] + "' is not a number");
      }
    }
    const std::string_view feasible = trim(f[feasible_index_]);
    if (feasible == "true" || feasible == "1") {
      point_.feasible = true;
    } else if (feasible == "false" || feasible == "0") {
      point_.feasible = false;
    } else {
      at.fail(feasible_index_ + 1, "feasible",
              "'" + f[feasible_index_] + "' is not true/false/1/0");
    }
    point_.extras.clear();
    for (std::size_t k = 0; k < extra_names_.size(); ++k) {
      const std::string& value = f[feasible_index_ + 1 + k];
      if (!value.empty()) point_.extras.emplace_back(extra_names_[k], value);
    }
    on_point_(point_);
  }

  std::string_view source_;
  const std::function<void(const Front&)>& on_columns_;
  const std::function<void(const FrontPoint&)>& on_point_;
  Front front_;  // the columns; never holds points
  bool have_directions_ = false;
  bool have_header_ = false;
  std::size_t column_count_ = 0;
  std::size_t feasible_index_ = 0;
  std::vector<std::string> extra_names_;
  FrontPoint point_;
};

}  // namespace

void visit_front_csv(std::string_view text, std::string_view source,
                     const std::function<void(const Front&)>& on_columns,
                     const std::function<void(const FrontPoint&)>& on_point) {
  FrontCsvReader reader(source, on_columns, on_point);
  detail::for_each_csv_record(text, source,
                              [&](const detail::CsvRecord& record) { reader.read(record); });
  reader.finish();
}

Front parse_front_csv(std::string_view text, std::string_view source) {
  Front front;
  visit_front_csv(
      text, source, [&](const Front& columns) { front = columns; },
      [&](const FrontPoint& point) { front.points.push_back(point); });
  return front;
}

void write_front_csv(const std::filesystem::path& path, const Front& front) {
  write_file_atomically(path, format_front_csv(front));
}

Front read_front_csv(const std::filesystem::path& path) {
  return parse_front_csv(read_file(path), path.string());
}

}  // namespace ssmc::pareto
