#ifndef TIREFIT_APPS_FLAGS_H_
#define TIREFIT_APPS_FLAGS_H_

#include <gflags/gflags.h>

// The flags of the tirefit subcommands. Each subcommand accepts only the
// flags its help lists (see command_line.cc).
DECLARE_string(data);
DECLARE_string(model);
DECLARE_string(tir);
DECLARE_string(tir_out);
DECLARE_string(columns);
DECLARE_string(where);
DECLARE_string(bin_tolerance);
DECLARE_int64(points_per_bin);
DECLARE_string(data_format);
DECLARE_string(delimiter);
DECLARE_string(units);
DECLARE_string(axes);
DECLARE_string(grid);
DECLARE_string(start);
DECLARE_string(fix);
DECLARE_string(free);
DECLARE_string(channels);
DECLARE_string(seeding);
DECLARE_string(plan);
DECLARE_string(json);
DECLARE_string(residuals);
DECLARE_string(plot);
DECLARE_string(contour);
DECLARE_string(format);
DECLARE_string(loss);
DECLARE_double(loss_scale);
DECLARE_string(loss_layout);
DECLARE_string(weights);
DECLARE_string(bin_weights);
DECLARE_string(channel_weights);
DECLARE_bool(bounds);
DECLARE_string(linear_solver);
DECLARE_string(curvature);
DECLARE_int32(max_iterations);
DECLARE_int32(threads);
DECLARE_bool(progress);
DECLARE_string(out);
DECLARE_string(params);
DECLARE_string(ranges);
DECLARE_double(noise);
DECLARE_uint64(seed);
DECLARE_string(rig_run);
DECLARE_string(manifest);
DECLARE_string(summary);
DECLARE_bool(resume);
DECLARE_string(shard);
DECLARE_string(merge);

#endif  // TIREFIT_APPS_FLAGS_H_
