#include "tirefit/solve/objective.h"

#include <algorithm>
#include <cmath>

#include <ceres/loss_function.h>
#include <ceres/problem.h>

#include "models/fast_kernel.h"
#include "solve/compressed_block_cost.h"
#include "util/enum_names.h"
#include "util/numbers.h"
#include "util/parallel.h"

namespace tirefit {
namespace {

std::string Join(const std::vector<std::string>& items) {
  std::string list;
  for (const std::string& item : items) list += (list.empty() ? "" : ", ") + item;
  return list;
}

Status UnmeasuredChannel(const TireData& data, const VariableInfo& channel, const std::string& why) {
  return Status::InvalidInput(data.source + ": no column for channel '" + channel.name + "'" +
                              why + " (default column '" + channel.default_column +
                              "'; columns: " + Join(data.dataset_columns) +
                              "; map one with --columns=" + channel.name + ":COLUMN)");
}

// The channels the free parameters act on, in model order.
std::vector<int> ChannelsOfFreeParameters(const ModelInfo& model, const TireData& data,
                                          const std::vector<bool>& free) {
  std::vector<bool> wanted(static_cast<size_t>(model.num_channels()), false);
  bool any_free = false;
  for (int i = 0; i < model.num_parameters(); ++i) {
    if (!free[static_cast<size_t>(i)]) continue;
    any_free = true;
    const int channel = model.FindChannel(model.parameters[i].channel);
    if (channel >= 0) {
      wanted[static_cast<size_t>(channel)] = true;
      continue;
    }
    for (int c = 0; c < model.num_channels(); ++c) {  // acts on every channel
      if (data.measures(c)) wanted[static_cast<size_t>(c)] = true;
    }
  }
  std::vector<int> channels;
  for (int c = 0; c < model.num_channels(); ++c) {
    if (wanted[static_cast<size_t>(c)] || (!any_free && data.measures(c))) channels.push_back(c);
  }
  return channels;
}

Status ResolveChannels(const ModelInfo& model, const TireData& data,
                       const ObjectiveOptions& options, std::vector<int>* channels) {
  if (options.channels.empty()) {
    *channels = ChannelsOfFreeParameters(model, data, options.free);
    for (int c : *channels) {
      if (!data.measures(c)) {
        return UnmeasuredChannel(data, model.channels[static_cast<size_t>(c)],
                                 ", which the free parameters act on");
      }
    }
    if (channels->empty()) {
      return Status::InvalidInput(data.source + ": measures none of the channels of " +
                                  model.name + " (" + model.ChannelList() + ")");
    }
    return Status::Ok();
  }
  channels->clear();
  for (const std::string& name : options.channels) {
    const int c = model.FindChannel(name);
    if (c < 0) {
      return Status::InvalidInput("--channels: model " + model.name + " has no channel '" + name +
                                  "' (channels: " + model.ChannelList() + ")");
    }
    if (std::find(channels->begin(), channels->end(), c) != channels->end()) {
      return Status::InvalidInput("--channels: channel '" + name + "' given twice");
    }
    if (!data.measures(c)) return UnmeasuredChannel(data, model.channels[static_cast<size_t>(c)], "");
    channels->push_back(c);
  }
  return Status::Ok();
}

Status ResolveScales(const TireData& data, const std::vector<int>& channels,
                     const ObjectiveOptions& options, std::vector<double>* scales) {
  if (!options.channel_scales.empty()) {
    if (options.channel_scales.size() != channels.size()) {
      return Status::InvalidInput("objective: " + std::to_string(options.channel_scales.size()) +
                                  " channel scales for " + std::to_string(channels.size()) +
                                  " channels");
    }
    for (double scale : options.channel_scales) {
      if (!(scale > 0.0) || !std::isfinite(scale)) {
        return Status::InvalidInput("objective: a channel scale must be finite and > 0");
      }
    }
    *scales = options.channel_scales;
    return Status::Ok();
  }
  scales->assign(channels.size(), 1.0);
  if (channels.size() == 1) return Status::Ok();
  for (size_t i = 0; i < channels.size(); ++i) {
    double peak = 0.0;
    for (double y : data.channels[static_cast<size_t>(channels[i])]) peak = std::max(peak, std::abs(y));
    if (peak > 0.0) (*scales)[i] = 1.0 / peak;
  }
  return Status::Ok();
}

// Multiplies each fitted channel's scale by the square root of its weight.
Status ApplyChannelWeights(const ModelInfo& model, const std::vector<int>& channels,
                           const std::map<std::string, double>& weights, std::vector<double>* scales) {
  for (const auto& [name, weight] : weights) {
    const int c = model.FindChannel(name);
    const auto it = std::find(channels.begin(), channels.end(), c);
    if (c < 0 || it == channels.end()) {
      std::vector<std::string> fitted;
      for (int channel : channels) fitted.push_back(model.channels[static_cast<size_t>(channel)].name);
      return Status::InvalidInput("--channel-weights: '" + name + "' is not a fitted channel (" +
                                  Join(fitted) + ")");
    }
    if (!(weight > 0.0) || !std::isfinite(weight)) {
      return Status::InvalidInput("--channel-weights: the weight of " + name + " = " +
                                  FormatShortest(weight) + " must be finite and > 0");
    }
    (*scales)[static_cast<size_t>(it - channels.begin())] *= std::sqrt(weight);
  }
  return Status::Ok();
}

// Per bin, the largest |s_c·y| of its rows and fitted channels.
std::vector<double> BinPeaks(const TireData& data, const RowGroups& groups,
                             const std::vector<int>& channels, const std::vector<double>& scales) {
  std::vector<double> peaks(static_cast<size_t>(groups.count()), 0.0);
  for (size_t i = 0; i < channels.size(); ++i) {
    const std::vector<double>& y = data.channels[static_cast<size_t>(channels[i])];
    for (size_t r = 0; r < y.size(); ++r) {
      double& peak = peaks[static_cast<size_t>(groups.group[r])];
      peak = std::max(peak, std::abs(scales[i] * y[r]));
    }
  }
  return peaks;
}

// The rows' weights: the data's column times the bin weights, normalised to
// mean 1; empty when neither is given.
Status RowWeights(const TireData& data, const RowGroups& groups, const std::vector<int>& channels,
                  const std::vector<double>& scales, BinWeighting weighting,
                  std::vector<double>* weights) {
  Status status = BinWeights(groups, weighting, BinPeaks(data, groups, channels, scales), weights);
  if (!status.ok() || data.weights.empty()) return status;
  if (data.weights.size() != static_cast<size_t>(data.num_rows())) {
    return Status::InvalidInput(data.source + ": " + std::to_string(data.weights.size()) +
                                " weights for " + std::to_string(data.num_rows()) + " rows");
  }
  if (weights->empty()) {
    *weights = data.weights;
  } else {
    for (size_t r = 0; r < weights->size(); ++r) (*weights)[r] *= data.weights[r];
  }
  return Status::Ok();
}

Status NormaliseToMeanOne(const std::string& source, std::vector<double>* weights) {
  double sum = 0.0;
  for (double w : *weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      return Status::InvalidInput(source + ": a row weight must be finite and >= 0");
    }
    sum += w;
  }
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    return Status::InvalidInput(source + ": the row weights sum to " + FormatShortest(sum) +
                                ", not a finite number > 0");
  }
  const double mean = sum / static_cast<double>(weights->size());
  for (double& w : *weights) w /= mean;
  return Status::Ok();
}

// A channel's curves run over its slip input: it must take two values.
Status CheckSlipVaries(const ModelInfo& model, const TireData& data, int channel) {
  const int k = model.FindInput(model.channels[static_cast<size_t>(channel)].slip_input);
  if (k < 0) return Status::Ok();
  const std::vector<double>& slip = data.inputs[static_cast<size_t>(k)];
  if (std::any_of(slip.begin(), slip.end(), [&](double v) { return v != slip[0]; })) {
    return Status::Ok();
  }
  return Status::InvalidInput(data.source + ": every row has the same " + model.inputs[k].name +
                              " = " + FormatShortest(slip.empty() ? 0.0 : slip[0]) +
                              ": the slip dependence of " +
                              model.channels[static_cast<size_t>(channel)].name +
                              " cannot be identified");
}

}  // namespace

Status Objective::Create(const Model& model, const TireData& data, const ObjectiveOptions& options,
                         std::unique_ptr<Objective>* objective) {
  const ModelInfo& info = model.info();
  if (data.num_rows() == 0) return Status::InvalidInput(data.source + ": no data rows");
  if (data.inputs.size() != static_cast<size_t>(info.num_inputs()) ||
      data.channels.size() != static_cast<size_t>(info.num_channels())) {
    return Status::InvalidInput(data.source + ": data laid out for another model than " +
                                info.name);
  }
  if (options.residuals.rows_per_block <= 0) {
    return Status::InvalidInput("objective: rows_per_block must be > 0");
  }
  std::string loss_error;
  if (!options.loss.IsValid(&loss_error)) return Status::InvalidInput(loss_error);
  std::string error;
  if (!options.bins.IsValid(&error)) return Status::InvalidInput("objective: " + error);
  std::unique_ptr<Objective> result(new Objective());
  result->model_ = &model;
  result->data_ = &data;
  result->options_ = options;
  if (options.loss.robust() && options.loss.layout == RobustLayout::kPerRowLoss) {
    result->options_.residuals.rows_per_block = 1;  // a loss applies to a block's whole norm
    result->options_.residuals.compress_blocks = false;
  }
  std::vector<bool>& free = result->options_.free;
  if (free.empty()) free = info.UsedParameters();
  if (free.size() != static_cast<size_t>(info.num_parameters())) {
    return Status::InvalidInput("objective: free must flag all " +
                                std::to_string(info.num_parameters()) + " parameters of " +
                                info.name);
  }
  for (size_t i = 0; i < free.size(); ++i) {
    const ParameterInfo& p = info.parameters[i];
    if (free[i] && !p.used()) {
      return Status::InvalidInput("objective: " + p.name + " is not a parameter of " + info.name +
                                  " (" + p.only_in + " only) and cannot be free");
    }
  }
  for (int i = 0; i < info.num_parameters(); ++i) {
    if (free[static_cast<size_t>(i)]) result->free_.push_back(i);
  }
  Status status = ResolveChannels(info, data, result->options_, &result->channels_);
  if (status.ok()) status = ResolveScales(data, result->channels_, result->options_, &result->scales_);
  if (status.ok()) {
    status = ApplyChannelWeights(info, result->channels_, options.channel_weights, &result->scales_);
  }
  for (size_t i = 0; status.ok() && i < result->channels_.size(); ++i) {
    status = CheckSlipVaries(info, data, result->channels_[i]);
  }
  if (status.ok()) status = model.Prepare(data, &result->inputs_);
  if (!status.ok()) return status;
  for (int c : result->channels_) result->mask_ |= ChannelMask{1} << c;
  result->groups_ = GroupRows(data, info, options.bins);
  std::vector<double>& weights = result->row_weights_;
  status = RowWeights(data, result->groups_, result->channels_, result->scales_,
                      options.bin_weighting, &weights);
  if (status.ok() && !weights.empty()) status = NormaliseToMeanOne(data.source, &weights);
  if (!status.ok()) return status;
  if (!weights.empty()) {
    auto roots = std::make_shared<std::vector<double>>(weights.size());
    for (size_t r = 0; r < weights.size(); ++r) (*roots)[r] = std::sqrt(weights[r]);
    result->sqrt_weights_ = std::move(roots);
  }
  *objective = std::move(result);
  return Status::Ok();
}

void Objective::EvaluateResiduals(const double* params, int64_t begin, int64_t end,
                                  bool weighted, double* residuals) const {
  EvaluateUnweightedResiduals(params, begin, end, residuals);
  if (!weighted || sqrt_weights_ == nullptr) return;
  const size_t k = channels_.size();
  for (int64_t r = begin; r < end; ++r) {
    const double weight = (*sqrt_weights_)[static_cast<size_t>(r)];
    for (size_t i = 0; i < k; ++i) residuals[static_cast<size_t>(r - begin) * k + i] *= weight;
  }
}

void Objective::EvaluateUnweightedResiduals(const double* params, int64_t begin, int64_t end,
                                            double* residuals) const {
  const FastKernel* kernel = model_->fast_kernel();
  if (options_.residuals.derivatives == Derivatives::kAnalytic && kernel != nullptr &&
      kernel->Residuals(*this, params, begin, end, residuals)) {
    return;
  }
  std::vector<double> outputs(static_cast<size_t>(info().num_channels()));
  const size_t k = channels_.size();
  for (int64_t r = begin; r < end; ++r) {
    model_->Evaluate(params, inputs_.row(r), mask_, outputs.data());
    for (size_t i = 0; i < k; ++i) {
      const int c = channels_[i];
      residuals[static_cast<size_t>(r - begin) * k + i] =
          scales_[i] * (data_->channels[static_cast<size_t>(c)][static_cast<size_t>(r)] -
                        outputs[static_cast<size_t>(c)]);
    }
  }
}

namespace {

// Rows per call of EvaluateResiduals: a kernel's copies of the chunk's
// columns stay in cache and reuse one allocation, instead of touching fresh
// pages for every row (which costs more than the arithmetic on some VMs).
constexpr int64_t kResidualChunk = 4096;

}  // namespace

double Objective::ChiSquare(const double* params) const {
  std::vector<double> residuals(static_cast<size_t>(std::min(kResidualChunk, num_rows())) * channels_.size());
  double sum = 0.0;
  for (int64_t begin = 0; begin < num_rows(); begin += kResidualChunk) {
    const int64_t end = std::min(begin + kResidualChunk, num_rows());
    EvaluateResiduals(params, begin, end, true, residuals.data());
    const size_t n = static_cast<size_t>(end - begin) * channels_.size();
    for (size_t i = 0; i < n; ++i) sum += residuals[i] * residuals[i];
  }
  return sum;
}

std::vector<double> Objective::Residuals(const std::vector<double>& params, bool weighted) const {
  std::vector<double> residuals(static_cast<size_t>(num_residuals()));
  Residuals(params, 0, num_rows(), weighted, residuals.data());
  return residuals;
}

void Objective::Residuals(const std::vector<double>& params, int64_t begin, int64_t end,
                          bool weighted, double* residuals) const {
  const size_t k = channels_.size();
  ParallelFor(ThreadsFor(0, end - begin, 8192), end - begin, [&](int, int64_t from, int64_t to) {
    for (int64_t first = begin + from; first < begin + to; first += kResidualChunk) {
      EvaluateResiduals(params.data(), first, std::min(first + kResidualChunk, begin + to),
                        weighted, residuals + static_cast<size_t>(first - begin) * k);
    }
  });
}

LossSums Objective::RobustCost(const std::vector<double>& residuals) const {
  return SumLoss(options_.loss, residuals, channels_.size());
}

std::vector<double> Objective::FreeValues(const std::vector<double>& params) const {
  std::vector<double> values;
  for (int i : free_) values.push_back(params[static_cast<size_t>(i)]);
  return values;
}

void Objective::SetFreeValues(const double* free_values, std::vector<double>* params) const {
  for (size_t j = 0; j < free_.size(); ++j) (*params)[static_cast<size_t>(free_[j])] = free_values[j];
}

ResidualBlockSpec Objective::Block(int64_t begin, int64_t end,
                                   const std::vector<double>& params) const {
  ResidualBlockSpec block;
  block.inputs = &inputs_;
  block.begin = begin;
  block.end = end;
  block.channels = channels_;
  for (int c : channels_) block.measured.push_back(data_->channels[static_cast<size_t>(c)].data());
  block.scales = scales_;
  block.free = free_;
  block.values = params;
  block.sqrt_weights = sqrt_weights_;
  return block;
}

const char* CurvatureToString(Curvature curvature) {
  return curvature == Curvature::kFull ? "full" : "gauss-newton";
}

bool StringToCurvature(const std::string& text, Curvature* curvature) {
  return EnumFromName(text, {Curvature::kFull, Curvature::kGaussNewton},
                      CurvatureToString, curvature);
}

void Objective::AddResidualBlocks(const std::vector<double>& params, double* free_values,
                                  ceres::Problem* problem, const BlockOptions& options) const {
  const std::vector<double>& reweighting = options.reweighting;
  if (free_.empty()) return;  // Ceres takes no parameter block of size 0
  BlockWeights weights;
  weights.sqrt_weights = sqrt_weights_;
  if (!reweighting.empty()) {
    auto roots = std::make_shared<std::vector<double>>(reweighting.size());
    for (size_t r = 0; r < roots->size(); ++r) {
      (*roots)[r] = std::sqrt(reweighting[r] * (row_weights_.empty() ? 1.0 : row_weights_[r]));
    }
    weights.sqrt_weights = std::move(roots);
  }
  // Every block shares the one loss, which the problem owns (rows exist).
  if (options_.loss.layout == RobustLayout::kPerRowLoss) weights.loss = MakeCeresLoss(options_.loss).release();
  const FastKernel* kernel = model_->fast_kernel();
  if (options_.residuals.derivatives == Derivatives::kAnalytic && kernel != nullptr &&
      kernel->AddResidualBlocks(*this, params, weights, options, free_values, problem)) {
    return;
  }
  const int64_t step = options_.residuals.rows_per_block;
  for (int64_t begin = 0; begin < num_rows(); begin += step) {
    const int64_t end = std::min(begin + step, num_rows());
    ResidualBlockSpec block = Block(begin, end, params);
    block.sqrt_weights = weights.sqrt_weights;
    AddBlock(model_->MakeAutoDiffBlock(block).release(), options_.residuals.compress_blocks,
             free_values, problem, weights.loss);
  }
}

}  // namespace tirefit
