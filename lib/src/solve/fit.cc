#include "tirefit/solve/fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <ceres/cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "util/enum_names.h"
#include "util/numbers.h"
#include "util/parallel.h"

namespace tirefit {
namespace {

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

ceres::LinearSolverType ToCeres(LinearSolver solver) {
  return solver == LinearSolver::kDenseQr ? ceres::DENSE_QR : ceres::DENSE_NORMAL_CHOLESKY;
}

ceres::Solver::Options SolverOptions(const FitOptions& options, int num_blocks) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ToCeres(options.linear_solver);
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  // More threads than residual blocks only cost their start-up.
  solver.num_threads = std::max(1, std::min(ResolveThreadCount(options.num_threads), num_blocks));
  // Bounds make Ceres follow each trust-region step with a projected line
  // search that evaluates the Jacobian at the trial point ("not terribly
  // effective", its source says): a second Jacobian per iteration. Without
  // it the step is projected onto the bounds as it is taken.
  solver.max_num_line_search_step_size_iterations = 0;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  return solver;
}

// JᵀJ of the problem at its current values, over the coordinates the
// solver moves (the tangent space of the one parameter block, the free
// values: the free parameters not held), summed block by block with each
// block's loss applied as Ceres applies it; false where the model is not
// finite there. A compressed block's Jacobian R has RᵀR = JᵀJ of its rows.
// Evaluated block by block rather than by Problem::Evaluate, which builds
// an evaluator and a sparse Jacobian on every call: that was a sixth of a
// 336-row fit.
bool GaussNewtonHessian(ceres::Problem* problem, double* free_values, Eigen::MatrixXd* jtj) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const int m = problem->ParameterBlockTangentSize(free_values);
  std::vector<ceres::ResidualBlockId> blocks;
  problem->GetResidualBlocks(&blocks);
  *jtj = Eigen::MatrixXd::Zero(m, m);
  std::vector<double> jacobian;
  for (const ceres::ResidualBlockId block : blocks) {
    const int rows = problem->GetCostFunctionForResidualBlock(block)->num_residuals();
    jacobian.resize(static_cast<size_t>(rows) * static_cast<size_t>(m));
    double* jacobians[] = {jacobian.data()};
    double cost = 0.0;
    if (!problem->EvaluateResidualBlock(block, true, &cost, nullptr, jacobians) ||
        !std::isfinite(cost)) {
      return false;
    }
    const Eigen::Map<const RowMajor> j(jacobian.data(), rows, m);
    jtj->noalias() += j.transpose() * j;
  }
  return jtj->allFinite();
}

// Free positions whose Jacobian column vanishes, at a point a little away
// from the start (so that a coefficient that only multiplies one that
// happens to be 0 there is not taken for one without effect), or at the
// start when the model is not finite there: what they act on does not vary
// in the data (one pressure, no camber).
std::vector<int> WithoutSensitivity(ceres::Problem* problem, std::vector<double>* free_values) {
  const std::vector<double> start = *free_values;
  for (double& value : *free_values) value += 0.05 * (std::abs(value) + 0.01);
  Eigen::MatrixXd jtj;
  bool finite = GaussNewtonHessian(problem, free_values->data(), &jtj);
  *free_values = start;
  if (!finite) finite = GaussNewtonHessian(problem, free_values->data(), &jtj);
  std::vector<int> flat;
  if (!finite) return flat;  // the solver reports the non-finite start
  const Eigen::VectorXd norms = jtj.diagonal();  // the squared norms of J's columns
  const double largest = norms.maxCoeff();
  for (int j = 0; j < norms.size(); ++j) {
    if (!(norms[j] > 1e-24 * largest)) flat.push_back(j);
  }
  return flat;
}

// Standard errors and correlations at the optimum from the Gauss-Newton
// covariance (JᵀJ)⁻¹·χ²/(n − k), J the Jacobian Ceres evaluates there, and
// the combinations of free parameters the data cannot tell apart: the
// directions in which the equilibrated JᵀJ (unit diagonal) is singular to
// within 1e-8, and the parameters whose column of J vanishes there (a term
// saturated at the result). Their parameters lose their standard errors; the
// inverse is taken over the other directions (the pseudo-inverse Ceres'
// Covariance computes with DENSE_SVD). Without any, uncertainty_note says why.
void EstimateUncertainty(const Objective& objective, ceres::Problem* problem,
                         double* free_values, double chi2, FitSummary* summary) {
  const int64_t dof = summary->num_residuals - summary->num_free_parameters;
  if (dof <= 0) {
    summary->uncertainty_note = std::to_string(summary->num_residuals) + " residuals for " +
                                std::to_string(summary->num_free_parameters) +
                                " free parameters leave no degree of freedom";
    return;
  }
  const ModelInfo& info = objective.info();
  std::vector<int> moving;  // schema indices of the solver's coordinates, in order
  for (int i : objective.free_parameters()) {
    if (summary->free[static_cast<size_t>(i)]) moving.push_back(i);
  }
  const int m = static_cast<int>(moving.size());
  Eigen::MatrixXd jtj;
  if (!GaussNewtonHessian(problem, free_values, &jtj) || jtj.rows() != m) {
    summary->uncertainty_note = "the Jacobian is not finite at the result";
    return;
  }
  Eigen::VectorXd d = jtj.diagonal().cwiseMax(0.0).cwiseSqrt();
  std::vector<bool> flat(static_cast<size_t>(m), false);  // J's column vanishes: JᵀJ's row too
  for (int j = 0; j < m; ++j) {
    flat[static_cast<size_t>(j)] = !(d[j] > 0.0);
    if (flat[static_cast<size_t>(j)]) d[j] = 1.0;
  }
  const Eigen::MatrixXd unit = d.cwiseInverse().asDiagonal() * jtj * d.cwiseInverse().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(unit);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();
  const Eigen::MatrixXd& v = eigen.eigenvectors();
  Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(m, m);
  std::vector<bool> dependent = flat;
  std::vector<std::string> partners(static_cast<size_t>(m));
  for (int e = 0; e < m; ++e) {
    if (lambda[e] > 1e-8 * lambda[m - 1]) {
      inverse += v.col(e) * v.col(e).transpose() / lambda[e];
      continue;
    }
    std::vector<int> members;
    for (int j = 0; j < m; ++j) {
      if (std::abs(v(j, e)) >= 0.01 && !flat[static_cast<size_t>(j)]) members.push_back(j);
    }
    for (int j : members) {
      dependent[static_cast<size_t>(j)] = true;
      for (int other : members) {
        const std::string& name = info.parameters[static_cast<size_t>(moving[static_cast<size_t>(other)])].name;
        if (other != j && partners[static_cast<size_t>(j)].find(name) == std::string::npos) {
          partners[static_cast<size_t>(j)] += (partners[static_cast<size_t>(j)].empty() ? "" : ", ") + name;
        }
      }
    }
  }
  const Eigen::MatrixXd covariance = d.cwiseInverse().asDiagonal() * inverse * d.cwiseInverse().asDiagonal();
  const double scale = chi2 / static_cast<double>(dof);
  summary->standard_errors.assign(summary->parameters.size(), 0.0);
  summary->correlation.assign(static_cast<size_t>(m) * static_cast<size_t>(m), 0.0);
  for (int a = 0; a < m; ++a) {
    summary->standard_errors[static_cast<size_t>(moving[static_cast<size_t>(a)])] =
        dependent[static_cast<size_t>(a)] ? std::nan("") : std::sqrt(covariance(a, a) * scale);
    for (int b = 0; b < m; ++b) {
      const double norm = std::sqrt(covariance(a, a) * covariance(b, b));
      summary->correlation[static_cast<size_t>(a * m + b)] =
          a == b ? 1.0 : (norm > 0.0 ? covariance(a, b) / norm : 0.0);
    }
  }
  for (int j = 0; j < m; ++j) {
    if (!dependent[static_cast<size_t>(j)]) continue;
    summary->unidentifiable.push_back(
        {moving[static_cast<size_t>(j)],
         flat[static_cast<size_t>(j)]
             ? std::string("no sensitivity at the fitted values (its column of J vanishes there)")
         : partners[static_cast<size_t>(j)].empty()
             ? std::string("not determined by the data (its direction of JᵀJ is singular)")
             : "only its combination with " + partners[static_cast<size_t>(j)] + " is determined"});
  }
}

// Holds the coordinates `flat` of `free_values` and keeps the others inside
// their bounds when the objective has them.
void Constrain(const Objective& objective, const std::vector<int>& flat, double* free_values,
               ceres::Problem* problem) {
  const ModelInfo& info = objective.info();
  const std::vector<int>& free = objective.free_parameters();
  const int k = static_cast<int>(free.size());
  if (!flat.empty()) problem->SetManifold(free_values, new ceres::SubsetManifold(k, flat));
  for (int j = 0; objective.options().use_bounds && j < k; ++j) {
    if (std::find(flat.begin(), flat.end(), j) != flat.end()) continue;
    const ParameterInfo& p = info.parameters[static_cast<size_t>(free[static_cast<size_t>(j)])];
    if (std::isfinite(p.lower)) problem->SetParameterLowerBound(free_values, j, p.lower);
    if (std::isfinite(p.upper)) problem->SetParameterUpperBound(free_values, j, p.upper);
  }
}

double MaxChange(const std::vector<double>& before, const std::vector<double>& after) {
  double change = 0.0;
  for (size_t r = 0; r < after.size(); ++r) {
    change = std::max(change, std::abs(after[r] - (before.empty() ? 1.0 : before[r])));
  }
  return change;
}

}  // namespace

Status CheckFitStart(const Objective& objective, const std::vector<double>& start) {
  const ModelInfo& info = objective.info();
  if (static_cast<int>(start.size()) != info.num_parameters()) {
    return Status::InvalidInput("fit: start must hold all " + std::to_string(info.num_parameters()) +
                                " parameters of " + info.name);
  }
  if (!AllFinite(start)) return Status::InvalidInput("fit: a start value is not finite");
  if (!objective.options().use_bounds) return Status::Ok();
  for (int i : objective.free_parameters()) {
    const ParameterInfo& p = info.parameters[static_cast<size_t>(i)];
    if (start[static_cast<size_t>(i)] < p.lower || start[static_cast<size_t>(i)] > p.upper) {
      return Status::InvalidInput("fit: start " + p.name + " = " +
                                  FormatShortest(start[static_cast<size_t>(i)]) +
                                  " is outside its bounds " + FormatShortest(p.lower) + ".." +
                                  FormatShortest(p.upper) + " (fit without bounds to allow it)");
    }
  }
  return Status::Ok();
}

const char* LinearSolverToString(LinearSolver solver) {
  return solver == LinearSolver::kDenseQr ? "dense-qr" : "dense-normal-cholesky";
}

bool StringToLinearSolver(const std::string& text, LinearSolver* solver) {
  return EnumFromName(text, {LinearSolver::kDenseQr, LinearSolver::kDenseNormalCholesky},
                      LinearSolverToString, solver);
}

bool FitOptions::IsValid(std::string* error) const {
  if (max_iterations <= 0 || num_threads < 0) {
    *error = "fit: max_iterations must be > 0, num_threads >= 0";
    return false;
  }
  if (!(function_tolerance >= 0.0) || !(gradient_tolerance >= 0.0) ||
      !(parameter_tolerance >= 0.0)) {
    *error = "fit: tolerances must be >= 0";
    return false;
  }
  return true;
}

std::vector<int> FitSummary::FreeIndices() const {
  std::vector<int> indices;
  for (size_t i = 0; i < free.size(); ++i) {
    if (free[i]) indices.push_back(static_cast<int>(i));
  }
  return indices;
}

Status Fit(const Objective& objective, const std::vector<double>& start_values,
           const FitOptions& options, FitSummary* summary) {
  const ModelInfo& info = objective.info();
  std::string error;
  if (!options.IsValid(&error)) return Status::InvalidInput(error);
  const std::vector<double> start = start_values.empty() ? info.DefaultValues() : start_values;
  Status status = CheckFitStart(objective, start);
  if (!status.ok()) return status;
  const std::vector<int>& free = objective.free_parameters();
  const int k = static_cast<int>(free.size());
  if (k == 0) return Status::InvalidInput("fit: every parameter is fixed, nothing to fit");
  *summary = FitSummary();
  summary->num_rows = objective.num_rows();
  summary->num_residuals = objective.num_residuals();
  if (summary->num_residuals < k) {
    return Status::InvalidInput(objective.data().source + ": " +
                                std::to_string(summary->num_rows) + " rows cannot determine " +
                                std::to_string(k) + " free parameters");
  }
  const auto clock_start = std::chrono::steady_clock::now();
  std::vector<double> free_values = objective.FreeValues(start);

  // The sensitivities and the standard errors are those of JᵀJ; the solver
  // may use the full Hessian (FitOptions::curvature).
  BlockOptions blocks;
  blocks.num_threads = options.num_threads;
  auto gauss_newton = std::make_unique<ceres::Problem>();
  objective.AddResidualBlocks(start, free_values.data(), gauss_newton.get(), blocks);
  const std::vector<int> flat = WithoutSensitivity(gauss_newton.get(), &free_values);
  if (static_cast<int>(flat.size()) == k) {
    return Status::InvalidInput(objective.data().source +
                                ": the data determine none of the free parameters");
  }
  summary->free.assign(static_cast<size_t>(info.num_parameters()), false);
  for (int i : free) summary->free[static_cast<size_t>(i)] = true;
  for (int j : flat) {
    summary->free[static_cast<size_t>(free[static_cast<size_t>(j)])] = false;
    summary->unidentifiable.push_back(
        {free[static_cast<size_t>(j)],
         "no sensitivity: the data do not vary what it acts on; held at its start"});
  }
  summary->num_free_parameters = k - static_cast<int>(flat.size());
  Constrain(objective, flat, free_values.data(), gauss_newton.get());
  // A problem on `free_values`, held and bounded as the solver needs.
  const auto constrained_problem = [&](const BlockOptions& with) {
    auto problem = std::make_unique<ceres::Problem>();
    objective.AddResidualBlocks(start, free_values.data(), problem.get(), with);
    Constrain(objective, flat, free_values.data(), problem.get());
    return problem;
  };
  BlockOptions solver_blocks = blocks;
  solver_blocks.curvature = options.curvature;

  ceres::Solver::Summary ceres_summary;
  auto problem = constrained_problem(solver_blocks);
  ceres::Solve(SolverOptions(options, problem->NumResidualBlocks()), problem.get(), &ceres_summary);
  // Ceres' cost is ½χ² (½ Σ ρ with a per-row loss).
  summary->initial_chi2 = 2.0 * ceres_summary.initial_cost;
  if (!std::isfinite(summary->initial_chi2) || ceres_summary.iterations.empty()) {
    return Status::NumericalFailure("fit: the model is not finite at the start values (" +
                                    ceres_summary.message + ")");
  }
  const LossOptions& loss = objective.options().loss;
  if (loss.robust()) summary->initial_chi2 = objective.ChiSquare(start.data());
  summary->parameters = start;
  objective.SetFreeValues(free_values.data(), &summary->parameters);
  summary->iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
  // Reweighted robust loss: solve again with each row weighted by ρ'(s_r)
  // of the last result until those weights settle.
  const bool reweighted = loss.robust() && loss.layout == RobustLayout::kReweighted;
  std::vector<double> reweighting;  // u_r of the last solve; empty: 1
  // Without a robust loss the cost is χ², which the statistics below give.
  LossSums loss_sums;
  if (loss.robust()) loss_sums = objective.RobustCost(objective.Residuals(summary->parameters));
  bool settled = !reweighted;
  while (reweighted) {
    settled = MaxChange(reweighting, loss_sums.derivatives) <= options.reweighting_tolerance;
    if (settled || !AllFinite(summary->parameters) ||
        ceres_summary.termination_type != ceres::CONVERGENCE ||
        summary->weighting.solves >= options.max_reweightings) {
      break;
    }
    reweighting = std::move(loss_sums.derivatives);
    solver_blocks.reweighting = reweighting;
    problem = constrained_problem(solver_blocks);
    ceres::Solve(SolverOptions(options, problem->NumResidualBlocks()), problem.get(), &ceres_summary);
    ++summary->weighting.solves;
    summary->iterations += static_cast<int>(ceres_summary.iterations.size()) - 1;
    objective.SetFreeValues(free_values.data(), &summary->parameters);
    loss_sums = objective.RobustCost(objective.Residuals(summary->parameters));
  }
  summary->termination = ceres::TerminationTypeToString(ceres_summary.termination_type);
  summary->message = ceres_summary.message;
  summary->stats = ComputeResidualStats(objective, summary->parameters, &summary->channels);
  summary->chi2 = summary->stats.chi2;
  summary->weighting.loss = loss;
  summary->weighting.robust_cost = loss.robust() ? loss_sums.cost : summary->chi2;
  summary->weighting.downweighted = loss_sums.downweighted;
  summary->weighting.weight_column = objective.data().weight_column;
  summary->weighting.bin_weighting = objective.options().bin_weighting;
  summary->weighting.channel_weights = objective.options().channel_weights;
  if (!AllFinite(summary->parameters) || !std::isfinite(summary->chi2) ||
      !std::isfinite(loss_sums.cost)) {
    return Status::NumericalFailure("fit: the result is not finite (" + summary->message + ")");
  }
  summary->converged = ceres_summary.termination_type == ceres::CONVERGENCE;
  if (summary->converged && !settled) {
    summary->converged = false;
    summary->termination = "NO_CONVERGENCE";
    summary->message = "the robust reweighting did not settle in " +
                       std::to_string(summary->weighting.solves) + " solves (" +
                       summary->message + ")";
  }
  if (options.compute_standard_errors) {
    // The last solve's own χ²: Σ u_r·s_r reweighted, Σ ρ with a per-row
    // loss, else χ².
    double chi2 = loss.robust() && !reweighted ? loss_sums.cost : summary->chi2;
    if (!reweighting.empty()) {
      chi2 = 0.0;
      const std::vector<double> residuals = objective.Residuals(summary->parameters);
      const size_t per_row = objective.channels().size();
      for (size_t i = 0; i < residuals.size(); ++i) {
        chi2 += reweighting[i / per_row] * residuals[i] * residuals[i];
      }
    }
    if (!reweighting.empty()) {
      blocks.reweighting = reweighting;
      gauss_newton = constrained_problem(blocks);
    }
    EstimateUncertainty(objective, gauss_newton.get(), free_values.data(), chi2, summary);
    for (const Unidentifiable& flat_parameter : summary->unidentifiable) {
      if (!summary->standard_errors.empty()) {
        summary->standard_errors[static_cast<size_t>(flat_parameter.parameter)] = std::nan("");
      }
    }
  }
  summary->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return Status::Ok();
}

std::string FitSummary::BriefReport() const {
  std::ostringstream out;
  out << "Ceres fit: " << termination << " after " << iterations << " iterations, chi2 "
      << FormatShortest(initial_chi2) << " -> " << FormatShortest(chi2) << ", " << seconds << " s";
  return out.str();
}

std::string FitSummary::FullReport(const ModelInfo& model) const {
  std::ostringstream out;
  out << BriefReport() << "\n";
  out << "Rows: " << num_rows << ", free parameters: " << num_free_parameters
      << ", converged: " << (converged ? "yes" : "no") << "\n";
  out << "Ceres: " << message << "\n";
  for (int i : FreeIndices()) {
    out << "  " << model.parameters[static_cast<size_t>(i)].name << " = "
        << FormatShortest(parameters[static_cast<size_t>(i)]);
    if (!standard_errors.empty()) out << " +/- " << standard_errors[static_cast<size_t>(i)];
    out << "\n";
  }
  for (const Unidentifiable& u : unidentifiable) {
    out << "  " << model.parameters[static_cast<size_t>(u.parameter)].name
        << ": not identifiable: " << u.reason << "\n";
  }
  out << "RMS error " << stats.rms << ", max |error| " << stats.max_abs_error << "\n";
  return out.str();
}

}  // namespace tirefit
