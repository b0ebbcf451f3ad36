#include "weighting.h"

#include <cmath>

#include "flags.h"

namespace tirefit::cli {

Status MakeWeightingOptions(const Run& run, ObjectiveOptions* options) {
  LossOptions& loss = options->loss;
  if (!StringToLossKind(run.flags.loss, &loss.kind)) {
    return Status::InvalidInput("--loss: '" + run.flags.loss + "' is not " + LossKindList());
  }
  if (!StringToRobustLayout(run.flags.loss_layout, &loss.layout)) {
    return Status::InvalidInput("--loss-layout: '" + run.flags.loss_layout +
                                "' is not reweighted or per-row-loss");
  }
  loss.scale = run.flags.loss_scale;
  if (loss.robust() && !(loss.scale > 0.0 && std::isfinite(loss.scale))) {
    return Status::InvalidInput("--loss-scale: required with --loss=" + run.flags.loss +
                                ", finite and > 0 (the residual beyond which a row counts "
                                "less, in the residual's unit: N for one force channel)");
  }
  if (!StringToBinWeighting(run.flags.bin_weights, &options->bin_weighting)) {
    return Status::InvalidInput("--bin-weights: '" + run.flags.bin_weights +
                                "' is not none, equal or peak");
  }
  return ParseChannelWeights(run.flags.channel_weights, &options->channel_weights);
}

}  // namespace tirefit::cli
