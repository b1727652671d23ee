// libFuzzer target: the front CSV reader (pareto/src/front.cpp, pareto/src/csv.cpp).
// Contract: parse_front_csv returns a Front or throws std::invalid_argument naming source, line
// and column; anything else is a bug. An accepted front must also be written (format_front_csv)
// and read back to the same columns and points, bit for bit (NaN as NaN).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "ssmc/pareto/front.hpp"

namespace {

bool same_number(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

bool same_point(const ssmc::pareto::FrontPoint& a, const ssmc::pareto::FrontPoint& b) {
  if (a.solver != b.solver || a.scenario != b.scenario || a.seed != b.seed ||
      !same_number(a.weight, b.weight) || a.feasible != b.feasible ||
      a.objectives.size() != b.objectives.size() || a.extras.size() != b.extras.size())
    return false;
  for (std::size_t j = 0; j < a.objectives.size(); ++j)
    if (!same_number(a.objectives[j], b.objectives[j])) return false;
  for (const auto& [key, value] : a.extras) {
    const std::string* other = b.extra(key);
    if (other == nullptr || *other != value) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ssmc::pareto::Front front;
  try {
    front = ssmc::pareto::parse_front_csv(text, "fuzz.csv");
  } catch (const std::invalid_argument&) {
    return 0;  // refused with the documented error
  }
  const std::string written = ssmc::pareto::format_front_csv(front);
  const ssmc::pareto::Front again = ssmc::pareto::parse_front_csv(written, "fuzz.csv (written)");
  bool same = again.objective_names == front.objective_names &&
              again.directions == front.directions && again.points.size() == front.points.size();
  for (std::size_t i = 0; same && i < front.points.size(); ++i)
    same = same_point(front.points[i], again.points[i]);
  if (!same) {
    std::fprintf(stderr, "front does not read back the same from:\n%s\n", written.c_str());
    std::abort();
  }
  return 0;
}
