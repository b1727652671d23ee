#include "ssmc/solvers/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ssmc/solvers/detail/blas_threads.hpp"

namespace ssmc::solvers {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The TNLP adapter. Every callback catches what the problem throws and keeps it; from then on
// every callback fails and intermediate_callback asks Ipopt to stop, and solve_with_ipopt
// rethrows the kept exception once Ipopt has returned.
class Adapter final : public Ipopt::TNLP {
 public:
  Adapter(const ScalarisedProblem& problem, std::span<const double> x0, bool exact_hessian,
          const Multipliers* dual_start)
      : problem_(problem),
        start_(x0.begin(), x0.end()),
        best_(start_),
        exact_(exact_hessian),
        dual_start_(dual_start) {}

  std::exception_ptr error() const { return error_; }
  const std::vector<double>& final_x() const { return best_; }
  const Multipliers& final_multipliers() const { return multipliers_; }
  int iterations() const { return iterations_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(problem_.dimension());
    m = static_cast<Index>(problem_.constraint_count());
    nnz_jac_g = static_cast<Index>(problem_.constraint_jacobian_pattern().size());
    // Without an exact Hessian Ipopt runs limited-memory and never calls eval_h.
    nnz_h_lag = exact_ ? static_cast<Index>(problem_.hessian_pattern().size()) : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    const auto& bounds = problem_.bounds();
    for (Index j = 0; j < n; ++j) {
      x_l[j] = bounds.lower[static_cast<std::size_t>(j)];
      x_u[j] = bounds.upper[static_cast<std::size_t>(j)];
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = -std::numeric_limits<double>::infinity();  // below nlp_lower_bound_inf: no bound
      g_u[i] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u,
                          Index, bool init_lambda, Number* lambda) override {
    if (!init_x || ((init_z || init_lambda) && dual_start_ == nullptr)) return false;
    std::copy(start_.begin(), start_.end(), x);
    (void)n;
    if (init_z) {
      std::copy(dual_start_->lower.begin(), dual_start_->lower.end(), z_l);
      std::copy(dual_start_->upper.begin(), dual_start_->upper.end(), z_u);
    }
    if (init_lambda)
      std::copy(dual_start_->constraints.begin(), dual_start_->constraints.end(), lambda);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    return guarded([&] { obj_value = problem_.objective(view(n, x)); });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    return guarded([&] {
      problem_.objective_gradient(view(n, x), std::span<double>(grad_f, static_cast<size_t>(n)));
    });
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return guarded(
        [&] { problem_.constraints(view(n, x), std::span<double>(g, static_cast<size_t>(m))); });
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    // The problem's structural nonzeros (a dense pattern when it declares none): MUMPS factors
    // a KKT matrix with only those, 2.3 % of the dense entries for the SSMCMOP.
    const problem::JacobianPattern& pattern = problem_.constraint_jacobian_pattern();
    if (values == nullptr) return write_pattern(pattern, i_row, j_col);
    (void)m;
    return guarded([&] {
      problem_.constraint_jacobian_values(view(n, x), std::span<double>(values, pattern.size()));
    });
  }

  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda,
              bool, Index, Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) return write_pattern(problem_.hessian_pattern(), i_row, j_col);
    return guarded([&] {
      const std::vector<double> h = problem_.lagrangian_hessian(
          view(n, x), obj_factor, std::span<const double>(lambda, static_cast<std::size_t>(m)));
      std::copy(h.begin(), h.end(), values);
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = static_cast<int>(iter);
    return !error_;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (x != nullptr) best_.assign(x, x + n);
    if (z_l != nullptr && z_u != nullptr && lambda != nullptr) {
      multipliers_.lower.assign(z_l, z_l + n);
      multipliers_.upper.assign(z_u, z_u + n);
      multipliers_.constraints.assign(lambda, lambda + m);
    }
  }

 private:
  // Ipopt's first call of eval_jac_g / eval_h asks for the structure only.
  static bool write_pattern(const problem::JacobianPattern& pattern, Index* i_row, Index* j_col) {
    for (std::size_t k = 0; k < pattern.size(); ++k) {
      i_row[k] = static_cast<Index>(pattern.rows[k]);
      j_col[k] = static_cast<Index>(pattern.cols[k]);
    }
    return true;
  }

  static std::span<const double> view(Index n, const Number* x) {
    return {x, static_cast<std::size_t>(n)};
  }

  template <class F>
  bool guarded(F&& body) {
    if (error_) return false;
    try {
      body();
      return true;
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }

  const ScalarisedProblem& problem_;
  std::vector<double> start_;
  std::vector<double> best_;
  std::exception_ptr error_;
  int iterations_ = 0;
  bool exact_;
  const Multipliers* dual_start_;  // nullptr: a primal start only
  Multipliers multipliers_;
};

// Warm starts along a sweep (docs/solvers.md, "Ipopt settings"): the initial barrier parameter
// and the push off the bounds, in Ipopt's units.
constexpr double kWarmStartBarrier = 1e-4;
constexpr double kWarmStartPush = 1e-6;

SolveOutcome outcome_of(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return SolveOutcome::converged;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      return SolveOutcome::acceptable;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveOutcome::budget;
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return SolveOutcome::stalled;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed:
      return SolveOutcome::infeasible;
    default:
      return SolveOutcome::failed;
  }
}

std::string status_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "status_" + std::to_string(static_cast<int>(status));
  }
}

}  // namespace

LocalSolution solve_with_ipopt(const ScalarisedProblem& problem, std::span<const double> x0,
                               const LocalSolverSettings& settings) {
  if (x0.size() != problem.dimension())
    throw std::invalid_argument("ipopt: start point has " + std::to_string(x0.size()) +
                                " entries, problem dimension is " +
                                std::to_string(problem.dimension()));
  if (!problem.has_gradient())
    throw std::invalid_argument("ipopt: problem '" + problem.problem().name() +
                                "' has no gradient; use nlopt-cobyla or a swarm solver");

  const detail::SingleThreadedBlas single_threaded;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto options = app->Options();
  options->SetIntegerValue("print_level", 0);
  options->SetStringValue("sb", "yes");  // no banner
  const bool exact_hessian = settings.hessian == HessianChoice::exact && problem.has_hessian();
  options->SetStringValue("hessian_approximation", exact_hessian ? "exact" : "limited-memory");
  // The barrier update stays Ipopt's monotone default: the adaptive one (Nocedal, Wächter, Waltz
  // 2009) saved iterations on seed 6 but failed on one point of seed 1 and four of seed 4
  // (docs/solvers.md).
  const Multipliers& duals = settings.dual_start;
  const bool warm = !duals.empty() && duals.lower.size() == problem.dimension() &&
                    duals.upper.size() == problem.dimension() &&
                    duals.constraints.size() == problem.constraint_count();
  if (warm) {
    // A neighbour's primal-dual point is close to this solve's: start the barrier parameter
    // small and keep the start near its bounds instead of pushing it 1 % into the interior.
    options->SetStringValue("warm_start_init_point", "yes");
    options->SetNumericValue("mu_init", kWarmStartBarrier);
    options->SetNumericValue("warm_start_bound_push", kWarmStartPush);
    options->SetNumericValue("warm_start_bound_frac", kWarmStartPush);
    options->SetNumericValue("warm_start_slack_bound_push", kWarmStartPush);
    options->SetNumericValue("warm_start_slack_bound_frac", kWarmStartPush);
    options->SetNumericValue("warm_start_mult_bound_push", kWarmStartPush);
  }
  options->SetStringValue("linear_solver", "mumps");
  options->SetIntegerValue("max_iter", settings.max_evaluations);
  options->SetNumericValue("tol", settings.relative_tolerance);
  options->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("ipopt: IpoptApplication::Initialize failed");

  Ipopt::SmartPtr<Adapter> adapter =
      new Adapter(problem, x0, exact_hessian, warm ? &duals : nullptr);
  const long evaluations_before = problem.evaluations();
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status =
      app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(adapter)));
  if (adapter->error()) std::rethrow_exception(adapter->error());

  LocalSolution solution;
  solution.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  solution.x = adapter->final_x();
  solution.status = status_name(status);
  solution.outcome = outcome_of(status);
  solution.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  solution.iterations = adapter->iterations();
  solution.evaluations = problem.evaluations() - evaluations_before;
  solution.objective = problem.objective(solution.x);
  solution.multipliers = adapter->final_multipliers();
  return solution;
}

}  // namespace ssmc::solvers
