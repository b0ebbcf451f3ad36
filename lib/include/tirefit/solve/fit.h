#ifndef TIREFIT_SOLVE_FIT_H_
#define TIREFIT_SOLVE_FIT_H_

#include <map>
#include <string>
#include <vector>

#include "tirefit/report/residual_stats.h"
#include "tirefit/solve/objective.h"
#include "tirefit/solve/robust_loss.h"
#include "tirefit/status.h"

namespace tirefit {

/// The dense linear solver for the Gauss-Newton / Levenberg-Marquardt steps.
/// Tire models have few parameters and many rows: QR is the most robust,
/// normal-equation Cholesky is faster on tall problems.
enum class LinearSolver { kDenseQr, kDenseNormalCholesky };

const char* LinearSolverToString(LinearSolver solver);
/// Accepts "dense-qr" and "dense-normal-cholesky"; false for anything else.
bool StringToLinearSolver(const std::string& text, LinearSolver* solver);

/// How Ceres solves an objective: the solver's options only. What is fitted
/// (channels, free parameters, bounds, residual layout) is the Objective's.
struct FitOptions {
  LinearSolver linear_solver = LinearSolver::kDenseQr;
  /// The curvature the solver's model uses (objective.h): the full Hessian
  /// where the model's kernel has it (the Magic Trick: a fit to Beckman's
  /// data takes 4 iterations instead of 11 to 12), else JᵀJ. The standard
  /// errors and the sensitivity check always use JᵀJ.
  Curvature curvature = Curvature::kFull;
  int max_iterations = 500;
  /// Ceres' tolerances. Its defaults (function 1e-6, gradient 1e-10,
  /// parameter 1e-8) stop several significant digits short of the optimum
  /// on tire data; these converge to the optimum within round-off.
  double function_tolerance = 1e-15;
  double gradient_tolerance = 1e-15;
  double parameter_tolerance = 1e-14;
  /// Threads for residual and Jacobian evaluation; 0 uses every core.
  int num_threads = 0;
  /// Estimate the free parameters' standard errors and correlations at the
  /// optimum (see FitSummary::standard_errors).
  bool compute_standard_errors = true;
  /// A robust fit in RobustLayout::kReweighted stops reweighting when no
  /// row's weight ρ'(s_r) changes by more than `reweighting_tolerance`
  /// between two solves, and reports no convergence after
  /// `max_reweightings` solves.
  double reweighting_tolerance = 1e-10;
  int max_reweightings = 200;

  bool IsValid(std::string* error) const;
};

/// A free parameter the data cannot determine, and why.
struct Unidentifiable {
  int parameter = 0;   ///< Schema index.
  std::string reason;  ///< e.g. "no sensitivity: the data do not vary what it multiplies".
};

/// The loss and the weights a fit used, and what the loss did.
struct FitWeighting {
  LossOptions loss;
  /// Σ_r ρ(s_r) at the result: what a robust fit minimises (= chi2 without
  /// a loss).
  double robust_cost = 0.0;
  /// Rows beyond the loss's scale at the result (LossSums::downweighted).
  int64_t downweighted = 0;
  /// Ceres solves (1 but for a reweighted robust fit).
  int solves = 1;
  std::string weight_column;  ///< The data's weight column; "" for none.
  BinWeighting bin_weighting = BinWeighting::kNone;
  std::map<std::string, double> channel_weights;
};

struct FitSummary {
  std::vector<double> parameters;  ///< Final values, all parameters, schema order.
  std::vector<bool> free;          ///< Per parameter: fitted (else held at its start).
  /// χ² = Σ w_r·Σ_c (s_c·(y − F))² at the start and the result: the
  /// (weighted) least-squares sum, also with a robust loss, whose own cost
  /// is weighting.robust_cost.
  double initial_chi2 = 0.0;
  double chi2 = 0.0;
  FitWeighting weighting;
  /// Of the objective (scaled residuals of every fitted channel together).
  ResidualStats stats;
  /// Per fitted channel, unscaled, with per-group statistics.
  std::vector<ChannelStats> channels;
  /// Standard errors, σ_i = sqrt([(JᵀJ)⁻¹]_ii · χ²/(n − k)) at the optimum,
  /// n residuals and k free parameters, J the Jacobian Ceres evaluates there
  /// (the usual linearised estimate, which ignores bounds; the inverse is
  /// the pseudo-inverse over the directions the data determine): per
  /// parameter, 0 for the fixed ones, NaN for the unidentifiable ones. Empty
  /// when not asked for, when n = k, or when the model is not finite there.
  /// With row weights J is the weighted Jacobian (rows √w_r·s_c·∂F) and χ²
  /// the weighted one; with a reweighted robust loss J and χ² are those of
  /// the last solve (rows also × √ρ'(s_r): the usual IRLS estimate, in
  /// which a down-weighted outlier counts as little as in the fit); with
  /// RobustLayout::kPerRowLoss J is Ceres' loss-corrected Jacobian and χ²
  /// the robust cost.
  std::vector<double> standard_errors;
  /// Why standard_errors is empty although they were asked for (n = k, a
  /// Jacobian that is not finite at the result); "" otherwise.
  std::string uncertainty_note;
  /// Correlations of the free parameters (FreeIndices() order), row-major;
  /// empty with standard_errors.
  std::vector<double> correlation;
  /// Free parameters the data cannot determine. Those without any
  /// sensitivity are held at their start (and so not counted as free);
  /// those in a combination the data cannot tell apart (a direction in
  /// which the equilibrated JᵀJ is singular to within 1e-8) are fitted but
  /// flagged, with the parameters of the combination; so are those whose
  /// column of the Jacobian vanishes at the result (a saturated term), which
  /// have no standard error either.
  std::vector<Unidentifiable> unidentifiable;
  int iterations = 0;
  std::string termination;  ///< Ceres' termination type, e.g. "CONVERGENCE".
  std::string message;      ///< Ceres' message.
  bool converged = false;   ///< Ceres reported CONVERGENCE and the result is finite.
  double seconds = 0.0;
  int64_t num_rows = 0;
  int64_t num_residuals = 0;
  int num_free_parameters = 0;

  /// Schema indices of the free parameters, in order.
  std::vector<int> FreeIndices() const;
  std::string BriefReport() const;
  std::string FullReport(const ModelInfo& model) const;
};

/// Checks a start for `objective`: every parameter, finite, the free ones
/// inside their bounds when the objective keeps bounds.
Status CheckFitStart(const Objective& objective, const std::vector<double>& start);

/// Fits the objective's free parameters from `start` (every parameter,
/// schema order; empty: the model's default values), with the objective's
/// weights and robust loss: in RobustLayout::kReweighted a weighted
/// least-squares solve, then solves reweighted by ρ'(s_r) of the previous
/// result until the weights settle (FitOptions::reweighting_tolerance). Returns kInvalidInput
/// for invalid options, a start outside the bounds, no free parameter or
/// fewer residuals than free parameters; kNumericalFailure when the start
/// or the result is not finite. A fit that ran but did not converge returns
/// Ok with summary->converged == false. Ceres logs non-finite evaluations
/// (rejected trial steps) through glog; set FLAGS_minloglevel to silence
/// them.
Status Fit(const Objective& objective, const std::vector<double>& start,
           const FitOptions& options, FitSummary* summary);

}  // namespace tirefit

#endif  // TIREFIT_SOLVE_FIT_H_
