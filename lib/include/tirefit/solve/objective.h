#ifndef TIREFIT_SOLVE_OBJECTIVE_H_
#define TIREFIT_SOLVE_OBJECTIVE_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tirefit/data/row_groups.h"
#include "tirefit/data/row_weights.h"
#include "tirefit/data/tire_data.h"
#include "tirefit/models/model.h"
#include "tirefit/solve/robust_loss.h"
#include "tirefit/status.h"

namespace ceres {
class Problem;
}  // namespace ceres

namespace tirefit {

/// How a fit differentiates the residuals.
enum class Derivatives {
  /// The model's vectorised, hand-derived kernel where it has one (the Magic
  /// Trick; the Magic Formula's Fx and Fy), else automatic. Tests hold every
  /// kernel to the formula.
  kAnalytic,
  /// ceres::Jet through the templated formula: the reference.
  kAutomatic,
};

/// What a compressed residual block (ResidualOptions::compress_blocks) gives
/// Ceres for the curvature of its rows' ½Σr².
enum class Curvature {
  /// JᵀJ: Gauss-Newton's model, which drops Σ r·∇²r. It converges linearly
  /// where the residuals at the optimum are large (a model that does not fit
  /// the data exactly, as on most rig data); the standard errors use it.
  kGaussNewton,
  /// JᵀJ + Σ r·∇²r, the full Hessian, where the model's kernel has the
  /// second derivatives (the Magic Trick's) and that Hessian lies within a
  /// factor 2 of JᵀJ (compressed_block_cost.h, CompressFullHessian):
  /// Newton's model, which converges quadratically near the optimum; JᵀJ
  /// elsewhere.
  kFull,
};

const char* CurvatureToString(Curvature curvature);
/// Accepts "full" and "gauss-newton"; false for anything else.
bool StringToCurvature(const std::string& text, Curvature* curvature);

/// What one Ceres problem's blocks carry beyond the objective's layout
/// (Objective::AddResidualBlocks).
struct BlockOptions {
  /// u_r per row, which multiplies row r's squared residuals (the robust
  /// reweighting of RobustLayout::kReweighted); empty: 1.
  std::vector<double> reweighting;
  /// What compressed blocks tell Ceres of their curvature.
  Curvature curvature = Curvature::kGaussNewton;
  /// Threads with which a kernel sums its compressed block (0: every
  /// core); the chunks' sums are added in row order whatever the count.
  int num_threads = 0;
};

/// How an objective lays its residuals out for Ceres.
struct ResidualOptions {
  /// Rows per residual block: one block per row costs an order of magnitude
  /// more time on large data. A kernel's compressed rows are one block,
  /// whose sums run in chunks of this many rows (in parallel, added in row
  /// order).
  int rows_per_block = 4096;
  Derivatives derivatives = Derivatives::kAnalytic;
  /// Replace each block's residuals by k + 1 that give the same cost,
  /// gradient and Gauss-Newton Hessian (R with RᵀR = JᵀJ: Householder QR of
  /// J for auto-diff blocks, Cholesky of the summed, equilibrated JᵀJ in the
  /// kernels; see lib/src/solve/compressed_block_cost.h), so that Ceres'
  /// linear algebra scales with the number of blocks, not rows. Off: every
  /// residual is one of Ceres'.
  bool compress_blocks = true;
};

/// What is fitted: which channels, how they are weighed against each other,
/// which parameters are free.
struct ObjectiveOptions {
  /// Channels to fit, by name. Empty: the channels the free parameters act
  /// on (ParameterInfo::channel), each of which the data must measure.
  std::vector<std::string> channels;
  /// One scale per fitted channel: residual = scale·(y − F). Empty: 1 for a
  /// single channel (χ² in the channel's unit squared), 1/max|y| per channel
  /// for several (each channel counts in proportion to its own size).
  std::vector<double> channel_scales;
  /// Per parameter (schema order): free in a fit. Empty: every parameter
  /// the model uses (ModelInfo::UsedParameters); one it does not use (a
  /// coefficient of the other Magic Formula version) cannot be free.
  std::vector<bool> free;
  /// Keep free parameters within the schema's bounds.
  bool use_bounds = true;
  /// Per fitted channel, by name: w_c, which multiplies the channel's
  /// squared residuals (its residuals by √w_c, so the effective scale
  /// scales() is √w_c·s_c). Channels not named weigh 1; a name that is not
  /// a fitted channel is refused. Finite and > 0.
  std::map<std::string, double> channel_weights;
  /// Weights of the bins of groups() against each other (row_weights.h).
  BinWeighting bin_weighting = BinWeighting::kNone;
  /// The robust loss of each row's squared residual norm, and how it is
  /// solved (robust_loss.h). A loss with RobustLayout::kPerRowLoss makes
  /// every residual block one uncompressed row.
  LossOptions loss;
  ResidualOptions residuals;
  /// How rows are binned by load, camber and pressure (groups()): the bins
  /// of the per-group statistics, the peaks and the seeding's curves.
  BinOptions bins;
};

/// The least-squares objective χ²(θ) = Σ_rows w_r·Σ_channels (s_c·(y_rc − F_c(θ, x_r)))²
/// over one model and one set of data: the channels fitted with their
/// scales, the rows with their weights, the free parameters, and the layout
/// of the residuals for Ceres. Grid searches evaluate it; fits hand it to
/// Ceres, with its robust loss (options().loss) when it has one.
///
/// The row weights w_r are the data's weight column (TireData::weights)
/// times the bin weights (options().bin_weighting), normalised to mean 1
/// over the rows, so that χ² keeps the size of an unweighted one; 1 on
/// every row when neither is set.
class Objective {
 public:
  /// Checks `options` against the model and the data and lays the data out.
  /// `model` and `data` must outlive the objective.
  static Status Create(const Model& model, const TireData& data, const ObjectiveOptions& options,
                       std::unique_ptr<Objective>* objective);

  const Model& model() const { return *model_; }
  const ModelInfo& info() const { return model_->info(); }
  const TireData& data() const { return *data_; }
  const PreparedInputs& inputs() const { return inputs_; }
  const ObjectiveOptions& options() const { return options_; }
  const RowGroups& groups() const { return groups_; }

  /// The fitted channels (model channel indices) and their scales (with
  /// the channel weights: √w_c·s_c).
  const std::vector<int>& channels() const { return channels_; }
  const std::vector<double>& scales() const { return scales_; }
  /// The free parameters (schema indices, in the order of a free vector).
  const std::vector<int>& free_parameters() const { return free_; }
  bool is_free(int parameter) const { return options_.free[static_cast<size_t>(parameter)]; }

  /// Per row, w_r (mean 1); empty when every row weighs 1.
  const std::vector<double>& row_weights() const { return row_weights_; }
  /// Per row, √w_r; null when every row weighs 1.
  const std::vector<double>* sqrt_row_weights() const { return sqrt_weights_.get(); }

  int64_t num_rows() const { return inputs_.num_rows(); }
  int64_t num_residuals() const {
    return num_rows() * static_cast<int64_t>(channels_.size());
  }

  /// χ² at `params` (every parameter, schema order), summed row by row:
  /// bit for bit the sum of the squares of Residuals(params) in order. The
  /// least-squares χ², not the robust cost (RobustCost).
  double ChiSquare(const double* params) const;

  /// Every residual √w_r·s_c·(y_rc − F_c) at `params` (without √w_r when
  /// `weighted` is false), row-major, computed over the threads. With Derivatives::kAnalytic the model's kernel computes
  /// them where it has one for the fitted channels, as it computes the
  /// fit's, so that what is reported is what was minimised (the kernels
  /// agree with the formula to about 1e-13 of a channel's peak, so exact
  /// synthetic data give round-off, not 0); else the templated formula.
  std::vector<double> Residuals(const std::vector<double>& params, bool weighted = true) const;
  /// The residuals of rows [begin, end) only, as Residuals(params, weighted)
  /// has them, into `residuals` ((end − begin)·channels().size() doubles),
  /// computed over the threads: for callers that go through the rows a
  /// block at a time in one buffer rather than allocate all the rows'.
  void Residuals(const std::vector<double>& params, int64_t begin, int64_t end, bool weighted,
                 double* residuals) const;

  /// The robust loss over `residuals` (Residuals(params), weighted).
  LossSums RobustCost(const std::vector<double>& residuals) const;

  /// The free parameters' values out of a full parameter vector, and back.
  std::vector<double> FreeValues(const std::vector<double>& params) const;
  void SetFreeValues(const double* free_values, std::vector<double>* params) const;

  /// Adds the residual blocks to `problem` on the one parameter block
  /// `free_values` (free_parameters().size() doubles, outliving the
  /// problem); the other parameters keep their values in `params`. Adds
  /// nothing when no parameter is free. Row r's residuals carry √(w_r·u_r),
  /// u_r = options.reweighting[r]; with RobustLayout::kPerRowLoss every
  /// block (one row) carries the loss.
  void AddResidualBlocks(const std::vector<double>& params, double* free_values,
                         ceres::Problem* problem, const BlockOptions& options = BlockOptions()) const;

  /// Rows [begin, end) as a block spec, the other parameters at `params`.
  ResidualBlockSpec Block(int64_t begin, int64_t end, const std::vector<double>& params) const;

 private:
  Objective() = default;

  // Residuals of rows [begin, end) into `residuals`, on the calling thread,
  // with √w_r when `weighted`.
  void EvaluateResiduals(const double* params, int64_t begin, int64_t end, bool weighted,
                         double* residuals) const;
  void EvaluateUnweightedResiduals(const double* params, int64_t begin, int64_t end,
                                   double* residuals) const;

  const Model* model_ = nullptr;
  const TireData* data_ = nullptr;
  ObjectiveOptions options_;
  PreparedInputs inputs_;
  RowGroups groups_;
  std::vector<int> channels_;
  std::vector<double> scales_;
  std::vector<double> row_weights_;
  std::shared_ptr<const std::vector<double>> sqrt_weights_;  // null: every row 1
  std::vector<int> free_;
  ChannelMask mask_ = 0;
};

}  // namespace tirefit

#endif  // TIREFIT_SOLVE_OBJECTIVE_H_
