#pragma once
// The scenario's sections and their field tables (the describe() of each), shared by the reader
// and writer (scenario.cpp) and by set_scenario_field (scenario_fields.cpp).
#include <string>
#include <vector>

#include "ssmc/parameter_table.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc::scenario_detail {

template <class T>
FieldList fields_of(T& t) {
  FieldList f;
  t.describe(f);
  return f;
}

struct SectionRef {
  std::string name;
  FieldList fields;
};

// The sections of one table each, [time] to [sea], in file order; the arrays of tables
// ([[satellite]], [[uav]], [[alice]], [[eve]]) are not among them.
std::vector<SectionRef> single_sections(Scenario& s);
// One line about a section (single or array), for the generated docs.
std::string section_doc(const std::string& name);

}  // namespace ssmc::scenario_detail
