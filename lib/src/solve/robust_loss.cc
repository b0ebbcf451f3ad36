#include "tirefit/solve/robust_loss.h"

#include <cmath>

#include <ceres/loss_function.h>

#include "util/enum_names.h"

namespace tirefit {
namespace {

constexpr LossKind kLossKinds[] = {LossKind::kNone, LossKind::kHuber, LossKind::kSoftL1,
                                   LossKind::kCauchy, LossKind::kArctan};

}  // namespace

const char* LossKindToString(LossKind kind) {
  switch (kind) {
    case LossKind::kNone: return "none";
    case LossKind::kHuber: return "huber";
    case LossKind::kSoftL1: return "soft-l1";
    case LossKind::kCauchy: return "cauchy";
    case LossKind::kArctan: return "arctan";
  }
  return "none";
}

bool StringToLossKind(const std::string& text, LossKind* kind) {
  return EnumFromName(text, kLossKinds, LossKindToString, kind);
}

std::string LossKindList() {
  std::string list;
  for (LossKind kind : kLossKinds) list += (list.empty() ? "" : ", ") + std::string(LossKindToString(kind));
  return list;
}

const char* RobustLayoutToString(RobustLayout layout) {
  return layout == RobustLayout::kReweighted ? "reweighted" : "per-row-loss";
}

bool StringToRobustLayout(const std::string& text, RobustLayout* layout) {
  return EnumFromName(text, {RobustLayout::kReweighted, RobustLayout::kPerRowLoss},
                      RobustLayoutToString, layout);
}

bool LossOptions::IsValid(std::string* error) const {
  if (robust() && !(scale > 0.0 && std::isfinite(scale))) {
    *error = "loss: the scale of a " + std::string(LossKindToString(kind)) +
             " loss must be finite and > 0";
    return false;
  }
  return true;
}

std::unique_ptr<ceres::LossFunction> MakeCeresLoss(const LossOptions& options) {
  switch (options.kind) {
    case LossKind::kNone: return nullptr;
    case LossKind::kHuber: return std::make_unique<ceres::HuberLoss>(options.scale);
    case LossKind::kSoftL1: return std::make_unique<ceres::SoftLOneLoss>(options.scale);
    case LossKind::kCauchy: return std::make_unique<ceres::CauchyLoss>(options.scale);
    case LossKind::kArctan: return std::make_unique<ceres::ArctanLoss>(options.scale);
  }
  return nullptr;
}

RobustLoss::RobustLoss(const LossOptions& options) : loss_(MakeCeresLoss(options)) {}

RobustLoss::~RobustLoss() = default;

LossValue RobustLoss::operator()(double s) const {
  if (loss_ == nullptr) return {s, 1.0};
  double rho[3];
  loss_->Evaluate(s, rho);
  return {rho[0], rho[1]};
}

LossSums SumLoss(const LossOptions& options, const std::vector<double>& residuals, size_t per_row) {
  const RobustLoss loss(options);
  const double threshold = options.scale * options.scale;
  LossSums sums;
  const size_t rows = per_row == 0 ? 0 : residuals.size() / per_row;
  sums.derivatives.resize(rows);
  for (size_t r = 0; r < rows; ++r) {
    double s = 0.0;
    for (size_t i = 0; i < per_row; ++i) s += residuals[r * per_row + i] * residuals[r * per_row + i];
    const LossValue value = loss(s);
    sums.cost += value.rho;
    sums.derivatives[r] = value.derivative;
    if (options.robust() && s > threshold) ++sums.downweighted;
  }
  return sums;
}

}  // namespace tirefit
