#pragma once
// Self-describing parameter structs. Every struct of model parameters exposes
//     void describe(ssmc::FieldList& fields);
// listing each field once: its key (units in the name where not SI, e.g. power_dbm), a one-line
// doc, and the range rule it must obey. The scenario reader, the default-file writer and the
// validator all work from these lists, so a new parameter is added in exactly one place.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace ssmc {

// Bad input: the message names the key, the value and the rule.
class ScenarioError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// One field. Every number a field holds is finite and exact in its type: the scenario reader
// (scenario.cpp) refuses inf and nan, integers beyond 2^53 on real fields (they have no exact
// double) and, on integer fields, floats that are not whole or lie outside [min, max] or the 64-bit
// integers, quoting the value as written. [min, max] is the accepted range; a doc states the
// physical (or numerical) reason for a bound.
struct FieldSpec {
  // Integers of three widths: the scenario's 64-bit ones, counts (std::size_t, never negative) and
  // the int of a library's parameter (NLopt's maxeval, Ipopt's max_iter).
  using Target = std::variant<double*, std::int64_t*, std::size_t*, int*, bool*, std::string*,
                              std::vector<double>*>;
  std::string key;
  std::string doc;
  Target target;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  // for text fields; empty means any text
};

class FieldList;

// A named table of fields inside another (an algorithm's own parameters: [solver.options.nsga2]).
struct FieldSection {
  std::string key;
  std::string doc;
  std::shared_ptr<FieldList> fields;
};

class FieldList {
 public:
  static constexpr double inf = std::numeric_limits<double>::infinity();

  FieldList& real(std::string key, double& value, std::string doc, double min = -inf,
                  double max = inf) {
    fields_.push_back({std::move(key), std::move(doc), &value, min, max, false, {}});
    return *this;
  }
  // Strictly positive real.
  FieldList& positive(std::string key, double& value, std::string doc, double max = inf) {
    fields_.push_back({std::move(key), std::move(doc), &value, 0.0, max, true, {}});
    return *this;
  }
  FieldList& integer(std::string key, std::int64_t& value, std::string doc, double min = -inf,
                     double max = inf) {
    fields_.push_back({std::move(key), std::move(doc), &value, min, max, false, {}});
    return *this;
  }
  // A count: a whole number >= min (0 unless told).
  FieldList& count(std::string key, std::size_t& value, std::string doc, double min = 0.0,
                   double max = inf) {
    fields_.push_back({std::move(key), std::move(doc), &value, min, max, false, {}});
    return *this;
  }
  FieldList& integer(std::string key, int& value, std::string doc,
                     double min = std::numeric_limits<int>::min(),
                     double max = std::numeric_limits<int>::max()) {
    fields_.push_back({std::move(key), std::move(doc), &value, min, max, false, {}});
    return *this;
  }
  FieldList& flag(std::string key, bool& value, std::string doc) {
    fields_.push_back({std::move(key), std::move(doc), &value, -inf, inf, false, {}});
    return *this;
  }
  FieldList& text(std::string key, std::string& value, std::string doc,
                  std::vector<std::string> choices = {}) {
    fields_.push_back(
        {std::move(key), std::move(doc), &value, -inf, inf, false, std::move(choices)});
    return *this;
  }
  FieldList& reals(std::string key, std::vector<double>& value, std::string doc, double min = -inf,
                   double max = inf) {
    fields_.push_back({std::move(key), std::move(doc), &value, min, max, false, {}});
    return *this;
  }

  // The fields of `parameters` (its describe()) as the table `key`.
  template <class T>
  FieldList& section(std::string key, T& parameters, std::string doc) {
    auto fields = std::make_shared<FieldList>();
    parameters.describe(*fields);
    sections_.push_back({std::move(key), std::move(doc), std::move(fields)});
    return *this;
  }

  const std::vector<FieldSpec>& fields() const { return fields_; }
  const std::vector<FieldSection>& sections() const { return sections_; }
  const FieldSpec* field(const std::string& key) const {
    for (const auto& f : fields_)
      if (f.key == key) return &f;
    return nullptr;
  }
  const FieldSection* section(const std::string& key) const {
    for (const auto& s : sections_)
      if (s.key == key) return &s;
    return nullptr;
  }
  // Field keys, then section keys, in declaration order.
  std::vector<std::string> keys() const;

 private:
  std::vector<FieldSpec> fields_;
  std::vector<FieldSection> sections_;
};

// The rule of a field's range, as messages state it: "must lie in [0, 1]", "must be > 0".
std::string range_rule(const FieldSpec& field);
// Whether `value` obeys the field's range (finite, inside [min, max]).
bool in_field_range(const FieldSpec& field, double value);

// Throws ScenarioError when a field's current value breaks its range or choice rule (sections
// included). `prefix` is the dotted section path used in the message (e.g. "uav.propulsion").
void check_field_ranges(const FieldList& fields, const std::string& prefix);

// Describe-able struct: check every field of one struct.
template <class T>
void check_ranges(T& parameters, const std::string& prefix) {
  FieldList fields;
  parameters.describe(fields);
  check_field_ranges(fields, prefix);
}

}  // namespace ssmc
