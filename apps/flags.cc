#include "flags.h"

// Each description holds for every command that takes the flag, unless the
// command's table in main.cc says otherwise for it.
DEFINE_string(data, "",
              "data file: a CSV with a header line, a TTC .dat run file or its MATLAB .mat form "
              "('-' for stdin, not for .mat; "
              "default: the bundled Beckman data, datasets/beckman-ferrari-fx.csv)");
DEFINE_string(data_format, "auto",
              "auto, csv, ttc or mat (auto: mat for a .mat file or one that starts 'MATLAB 5.0 "
              "MAT-file' or 'MATLAB 7.3 MAT-file', ttc for a .dat file or one whose second line "
              "names the channels ET and FZ, else csv)");
DEFINE_string(delimiter, "", ", ; or tab: the CSV delimiter (default: detected from the header)");
DEFINE_string(units, "",
              "COLUMN:UNIT,... units of data columns, e.g. SA:deg,FZ:kN,P:psi, converted to SI "
              "on load (default: SI for CSV, the units line of a TTC file, channel.units of a .mat)");
DEFINE_string(axes, "",
              "iso or sae: the sign convention of the data, turned to ISO-W on load (default: "
              "iso for CSV, sae for TTC and .mat)");
DEFINE_string(where, "",
              "COLUMN:LO..HI,... keep only the rows whose value of each COLUMN lies within "
              "LO..HI (inclusive; either bound may be left out: ET:30.. drops the first 30 s), in "
              "the file's own units and axes, before they are converted; the report counts the "
              "rows each range removed");
DEFINE_string(bin_tolerance, "",
              "fz:N,gamma:RAD,p:PA: the largest gap between sorted loads (cambers, pressures) "
              "that still joins them into one nominal level, SI units; the rows are binned by "
              "level for the per-group statistics and the error near each curve's peak (default: "
              "fz:200,gamma:0.00873,p:5000; 0 bins by exact equality)");
DEFINE_int64(points_per_bin, 0,
             "keep at most N rows of each load/camber/pressure bin, evenly spread over the "
             "slip of the first fitted channel (not over time), before fitting (0: every row)");
DEFINE_string(model, "",
              "built-in model: magic-trick, magic-trick-unscaled, pac89-fx, pac89 or pac94 "
              "(default: magic-trick)");
DEFINE_string(tir, "",
              "a Magic Formula property file (.tir): the model (MF 5.2 or 6.1, from its FITTYP or "
              "PROPERTY_FILE_FORMAT) and the values of its coefficients, instead of --model");
DEFINE_string(tir_out, "",
              "write the fitted coefficients into a copy of the --tir file (every other line "
              "kept byte for byte), only after a converged fit");
DEFINE_string(columns, "",
              "VAR:COLUMN,... which CSV column holds each model variable; a variable not named "
              "is read from its default column: its name, except x (slip_ratio) and y (fx) of "
              "magic-trick, magic-trick-unscaled and pac89-fx");
DEFINE_string(grid, "",
              "NAME=lo:hi:step,... grid axes, outermost loop first, at most 10^7 values each "
              "(default for magic-trick: Beckman's A=9.5:9.75:0.125,B=30.5:31.5:0.125,"
              "P=2.25:2.5:0.125; required for every other model)");
DEFINE_string(start, "",
              "NAME=value,... values of the parameters not searched (default: the model's start "
              "values, or the --tir file's)");
DEFINE_string(fix, "",
              "GROUP|NAME|PATTERN,... parameters the fit holds at their start values (the others "
              "are free)");
DEFINE_string(free, "",
              "GROUP|NAME|PATTERN,... the parameters the fit frees (the others are held), e.g. "
              "Fy0 or PDY*,PKY1 (default: every parameter; of a --tir file, every coefficient of "
              "its Magic Formula version)");
DEFINE_string(channels, "",
              "CHANNEL,... the channels fitted (default: those the free parameters act on, e.g. "
              "fy for Fy0)");
DEFINE_string(plan, "",
              "a staged fit: a JSON file {\"stages\": [{\"name\", \"free\", \"data\", "
              "\"channels\", \"columns\", \"seeding\"}, ...]}, each stage from the last; the "
              "stages replace --data, --free, --fix, --channels and --columns");
DEFINE_string(seeding, "default",
              "how the fit finds its start: default (candidates from the data and a coarse grid, "
              "each fitted on a subsample; the best fitted on all rows) or none (the plain local "
              "fit from --start); with --plan, for the stages that do not say");
DEFINE_string(json, "", "also write the result as JSON to this file");
DEFINE_string(residuals, "",
              "also write every data row with its fit to this CSV file: line, group, the model's "
              "inputs and, per fitted channel C, C, C_fit and C_residual = C - C_fit (SI units)");
DEFINE_string(plot, "",
              "also draw the figures (SVG and PNG, PLplot) into this existing directory: each "
              "fitted channel's data and curves per load/camber group against slip, its residuals "
              "against slip and load, and a chi-square map (see --contour)");
DEFINE_string(contour, "",
              "X,Y or X=lo:hi:step,Y=lo:hi:step: the two parameters of the chi-square map --plot "
              "draws, the others at the fit's values (default for magic-trick: A,P over the "
              "grid's axes or +/-25 % of the optimum; no map for other models)");
DEFINE_string(loss, "none",
              "robust loss of each row's residual: none, huber, soft-l1, cauchy or arctan "
              "(Ceres' losses; needs --loss-scale)");
DEFINE_double(loss_scale, 0.0,
              "the loss's scale a: rows whose residual norm exceeds a count less than in least "
              "squares; in the residual's unit (N for one force channel, after the channel "
              "scale and the row weight; dimensionless for several channels at their default "
              "scales 1/max|y|)");
DEFINE_string(loss_layout, "reweighted",
              "how a loss is solved: reweighted (iteratively reweighted least squares on the "
              "compressed blocks, fast) or per-row-loss (one Ceres block per row with its "
              "loss function: the reference)");
DEFINE_string(weights, "",
              "COLUMN: a data column of per-row weights (finite, >= 0; each multiplies its "
              "row's squared residual; normalised to mean 1)");
DEFINE_string(bin_weights, "none",
              "none, equal (each load/camber/pressure bin the same total weight) or peak "
              "(equal, and each bin's residuals relative to its peak |y|, so high loads do not "
              "dominate)");
DEFINE_string(channel_weights, "",
              "CHANNEL:W,... multiply a fitted channel's squared residuals by W, e.g. "
              "fx:1,fy:2 (default 1)");
DEFINE_string(format, "console", "what to print on stdout: console, json or csv");
DEFINE_bool(bounds, true,
            "keep fitted parameters within the model's bounds (--nobounds or --no-bounds: "
            "unbounded)");
DEFINE_string(linear_solver, "dense-qr", "Ceres linear solver: dense-qr or dense-normal-cholesky");
DEFINE_string(curvature, "full",
              "the curvature of the solver's model: full (the Hessian, where the model's kernel has "
              "it: the Magic Trick) or gauss-newton (JᵀJ)");
DEFINE_int32(max_iterations, 500, "most Ceres iterations of the final fit (must be > 0)");
DEFINE_int32(threads, 0, "most worker threads (0: every core)");
DEFINE_bool(progress, true,
            "show grid progress on stderr when a search runs over a second (--noprogress or "
            "--no-progress: none)");
DEFINE_string(out, "", "output CSV file ('-' for stdout; required)");
DEFINE_string(params, "",
              "NAME=value,... model parameters (default: the model's start values, or the --tir "
              "file's)");
DEFINE_string(ranges, "",
              "VAR=lo:hi:step,... input grid, outermost loop first; an input not named takes "
              "the value the model states for an absent column (a Magic Formula's kappa, alpha "
              "and gamma 0, ...), else Beckman's fz=1:8000:500 or x=-0.2:0.2:0.02");
DEFINE_double(noise, 0.0,
              "standard deviation of Gaussian noise added to every channel, in its unit (finite, "
              ">= 0)");
DEFINE_uint64(seed, 1, "seed of the noise");
DEFINE_string(rig_run, "",
              "RUN.json: write a synthetic test-rig run (warm-up, then lateral and "
              "longitudinal sweeps at every load, camber and pressure, with noise, drift and "
              "outliers) as a TTC file in SAE axes instead of a grid; needs --tir "
              "(docs/data.md describes RUN.json)");
DEFINE_string(manifest, "",
              "a CSV with a header line, one fit per row: the columns id (unique; names the row "
              "in the summary), data (required) and any of fit's flags without dashes (tir, "
              "free, columns, units, json, tir-out, ...; an empty cell: the flag's default)");
DEFINE_string(summary, "",
              "also write the summary to this file: FILE.csv (id,status,exit_code,chi2,rms,"
              "iterations,seconds,message, in manifest order) or FILE.json (the same and each "
              "fit's parameters)");
DEFINE_bool(resume, false,
            "skip the rows whose json and other outputs exist (written whole, as every output "
            "is), taking their summary line from their json; rows without a json column run");
DEFINE_string(shard, "",
              "K/N: run only the manifest rows i (0-based) with i mod N = K, K = 0..N-1, for "
              "several processes or machines (GNU parallel, a Slurm array); --merge joins their "
              "summaries");
DEFINE_string(merge, "",
              "S0.csv,S1.csv,...: join the shards' summaries into the one a single process would "
              "have written (manifest order; needs --manifest and --summary), instead of fitting");
