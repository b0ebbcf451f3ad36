#include "settings.h"

#include "flags.h"

namespace tirefit::cli {

Settings Settings::FromFlags() {
  Settings s;
  s.data = FLAGS_data;
  s.model = FLAGS_model;
  s.tir = FLAGS_tir;
  s.tir_out = FLAGS_tir_out;
  s.columns = FLAGS_columns;
  s.where = FLAGS_where;
  s.bin_tolerance = FLAGS_bin_tolerance;
  s.points_per_bin = FLAGS_points_per_bin;
  s.data_format = FLAGS_data_format;
  s.delimiter = FLAGS_delimiter;
  s.units = FLAGS_units;
  s.axes = FLAGS_axes;
  s.grid = FLAGS_grid;
  s.start = FLAGS_start;
  s.fix = FLAGS_fix;
  s.free = FLAGS_free;
  s.channels = FLAGS_channels;
  s.seeding = FLAGS_seeding;
  s.plan = FLAGS_plan;
  s.json = FLAGS_json;
  s.residuals = FLAGS_residuals;
  s.plot = FLAGS_plot;
  s.contour = FLAGS_contour;
  s.format = FLAGS_format;
  s.loss = FLAGS_loss;
  s.loss_scale = FLAGS_loss_scale;
  s.loss_layout = FLAGS_loss_layout;
  s.weights = FLAGS_weights;
  s.bin_weights = FLAGS_bin_weights;
  s.channel_weights = FLAGS_channel_weights;
  s.bounds = FLAGS_bounds;
  s.linear_solver = FLAGS_linear_solver;
  s.curvature = FLAGS_curvature;
  s.max_iterations = FLAGS_max_iterations;
  s.threads = FLAGS_threads;
  s.progress = FLAGS_progress;
  s.out = FLAGS_out;
  s.params = FLAGS_params;
  s.ranges = FLAGS_ranges;
  s.noise = FLAGS_noise;
  s.seed = FLAGS_seed;
  s.rig_run = FLAGS_rig_run;
  s.manifest = FLAGS_manifest;
  s.summary = FLAGS_summary;
  s.resume = FLAGS_resume;
  s.shard = FLAGS_shard;
  s.merge = FLAGS_merge;
  return s;
}

}  // namespace tirefit::cli
