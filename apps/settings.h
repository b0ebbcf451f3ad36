#ifndef TIREFIT_APPS_SETTINGS_H_
#define TIREFIT_APPS_SETTINGS_H_

#include <cstdint>
#include <string>

namespace tirefit::cli {

/// The value of every tirefit flag (flags.cc describes each), read once
/// after the command line is parsed. Commands read these, never the gflags
/// globals, so that one process can run several fits at once, each with its
/// own values: the rows of `tirefit batch`.
struct Settings {
  std::string data;
  std::string model;
  std::string tir;
  std::string tir_out;
  std::string columns;
  std::string where;
  std::string bin_tolerance;
  int64_t points_per_bin;
  std::string data_format;
  std::string delimiter;
  std::string units;
  std::string axes;
  std::string grid;
  std::string start;
  std::string fix;
  std::string free;
  std::string channels;
  std::string seeding;
  std::string plan;
  std::string json;
  std::string residuals;
  std::string plot;
  std::string contour;
  std::string format;
  std::string loss;
  double loss_scale;
  std::string loss_layout;
  std::string weights;
  std::string bin_weights;
  std::string channel_weights;
  bool bounds;
  std::string linear_solver;
  std::string curvature;
  int32_t max_iterations;
  int32_t threads;
  bool progress;
  std::string out;
  std::string params;
  std::string ranges;
  double noise;
  uint64_t seed;
  std::string rig_run;
  std::string manifest;
  std::string summary;
  bool resume;
  std::string shard;
  std::string merge;

  /// The flags' current values.
  static Settings FromFlags();
};

/// A flag that names a file, and the member of Settings that holds it.
struct FileSetting {
  const char* flag;  ///< underscores: "tir_out"
  std::string Settings::*value;
};

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_SETTINGS_H_
