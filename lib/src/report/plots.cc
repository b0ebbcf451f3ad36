#include "tirefit/report/plots.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <mutex>
#include <numeric>

#include "io/temporary_file.h"
#include "report/plplot_library.h"


namespace tirefit {
namespace {

// Colour map 0: background, ink, grid lines, other groups' rows, then one
// colour per group drawn (Tableau 10, its grey replaced by black), then the
// marks' red and orange.
constexpr int kBackground = 0;
constexpr int kInk = 1;
constexpr int kGridLines = 2;
constexpr int kOtherRows = 3;
constexpr int kFirstGroup = 4;
constexpr int kGroupColours = 10;
constexpr int kFirstMark = kFirstGroup + kGroupColours;

void SetPalette(const PlplotLibrary& pls) {
  const PLINT r[] = {255, 0, 225, 190, 31, 255, 44, 214, 148, 140, 227, 0, 188, 23, 255, 255};
  const PLINT g[] = {255, 0, 225, 190, 119, 127, 160, 39, 103, 86, 119, 0, 189, 190, 40, 165};
  const PLINT b[] = {255, 0, 225, 190, 180, 14, 44, 40, 189, 75, 194, 0, 34, 207, 40, 0};
  pls.scmap0(r, g, b, static_cast<PLINT>(sizeof(r) / sizeof(r[0])));
  // Colour map 1, of the χ² map: viridis (dark blue - green - yellow), in
  // five RGB stops.
  const PLFLT stops[] = {0.0, 0.25, 0.5, 0.75, 1.0};
  const PLFLT red[] = {0.267, 0.231, 0.129, 0.369, 0.993};
  const PLFLT green[] = {0.005, 0.322, 0.569, 0.788, 0.906};
  const PLFLT blue[] = {0.329, 0.546, 0.549, 0.384, 0.144};
  pls.scmap1l(1, 5, stops, red, green, blue, nullptr);  // no alternative hue paths
  // Plain numbers on the axes up to 6 digits, not "(x10^4)".
  pls.sxax(6, 0);
  pls.syax(6, 0);
}

// A filled circle and the marks' glyphs (Unicode; PLplot's cairo and svg
// drivers render UTF-8 text).
constexpr char kDot[] = "•";
const char* const kMarkGlyphs[] = {"✚", "■"};
constexpr int kMarkColours[] = {kFirstMark, kFirstMark + 1};

// PLplot reports recoverable errors through plabort; the last one, for the
// Status (PLplot keeps one global state, so figures are drawn one at a time).
std::string& AbortMessage() {
  static std::string message;
  return message;
}

void OnPlplotAbort(const char* message) { AbortMessage() = message; }

using Draw = std::function<void(const PlplotLibrary&)>;

// "alpha: slip angle [rad]", "fx: longitudinal force [N]"; a
// dimensionless variable's unit is shown as [-].
std::string AxisLabel(const VariableInfo& variable) {
  const std::string unit = variable.unit.empty() || variable.unit == "1" ? "-" : variable.unit;
  return variable.name + (variable.description.empty() ? "" : ": " + variable.description) +
         " [" + unit + "]";
}

// `value` to 4 significant digits, for titles.
std::string Printf4(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

// χ²'s unit: the fitted channel's unit squared when one channel is fitted
// unscaled, else dimensionless (ObjectiveOptions::channel_scales).
std::string ChiSquareUnit(const Objective& objective) {
  if (objective.channels().size() != 1 || objective.scales()[0] != 1.0) return "-";
  const std::string& unit =
      objective.info().channels[static_cast<size_t>(objective.channels()[0])].unit;
  return unit.empty() || unit == "1" ? "-" : unit + "#u2#d";
}

std::string ParameterLabel(const ParameterInfo& parameter) {
  const std::string unit = parameter.unit.empty() || parameter.unit == "1" ? "-" : parameter.unit;
  return parameter.name + " [" + unit + "]";
}

// [lo, hi] of the finite values, widened by 5 % on each side (by 1 when
// they are all equal, or [0, 1] when there are none).
std::pair<double, double> PaddedRange(const std::vector<const std::vector<double>*>& sets) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const std::vector<double>* values : sets) {
    for (double v : *values) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi) return {0.0, 1.0};
  const double pad = hi > lo ? 0.05 * (hi - lo) : 1.0;
  return {lo - pad, hi + pad};
}

// A viewport that leaves the right third of the page to the legend, the
// window, grid lines and a labelled box.
void DrawFrame(const PlplotLibrary& pls, double x_lo, double x_hi, double y_lo, double y_hi,
               const std::string& x_label, const std::string& y_label, const std::string& title,
               double right = 0.6) {
  pls.adv(0);
  pls.vpor(0.1, right, 0.1, 0.9);
  pls.wind(x_lo, x_hi, y_lo, y_hi);
  pls.col0(kGridLines);
  pls.box("g", 0.0, 0, "g", 0.0, 0);
  pls.col0(kInk);
  pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  pls.lab(x_label.c_str(), y_label.c_str(), title.c_str());
}

// One legend entry: a line and/or a glyph in a colour.
struct LegendEntry {
  std::string text;
  int colour = kInk;
  bool line = false;
  std::string glyph;
};

// The legend, by default right of the viewport, centred.
void DrawLegend(const PlplotLibrary& pls, const std::vector<LegendEntry>& entries,
                PLINT position = PL_POSITION_OUTSIDE | PL_POSITION_RIGHT) {
  const PLINT n = static_cast<PLINT>(entries.size());
  std::vector<PLINT> options, colours, text_colours, styles, symbol_numbers;
  std::vector<PLFLT> widths, scales;
  std::vector<const char*> texts, glyphs;
  for (const LegendEntry& entry : entries) {
    options.push_back((entry.line ? PL_LEGEND_LINE : 0) |
                      (entry.glyph.empty() ? 0 : PL_LEGEND_SYMBOL));
    colours.push_back(entry.colour);
    text_colours.push_back(entry.colour == kOtherRows ? kInk : entry.colour);
    styles.push_back(1);
    widths.push_back(1.5);
    scales.push_back(1.0);
    symbol_numbers.push_back(entry.line ? 2 : 1);
    texts.push_back(entry.text.c_str());
    glyphs.push_back(entry.glyph.c_str());
  }
  // Text at 0.7 of the page's character size, smaller for labels longer
  // than the 34 characters ("fz = 8000 N, gamma = 0.06 rad") that fit right
  // of the plot at that size (three keys: load, camber and pressure).
  size_t longest = 1;
  for (const LegendEntry& entry : entries) longest = std::max(longest, entry.text.size());
  const PLFLT text_scale = 0.7 * std::min(1.0, 34.0 / static_cast<double>(longest));
  PLFLT width = 0.0;
  PLFLT height = 0.0;
  pls.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             position, 0.02, 0.0, 0.06, kBackground, kInk, 1, 0, 0, n, options.data(), 1.0,
             text_scale, 2.0, 0.0, text_colours.data(),
             texts.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(),
             widths.data(), colours.data(), scales.data(), symbol_numbers.data(), glyphs.data());
}

// The groups drawn in colour: all, or at most `most` spread evenly over
// the groups sorted by their keys.
std::vector<int32_t> ShownGroups(const RowGroups& groups, int most) {
  std::vector<int32_t> sorted(static_cast<size_t>(groups.count()));
  std::iota(sorted.begin(), sorted.end(), 0);
  std::sort(sorted.begin(), sorted.end(), [&](int32_t a, int32_t b) {
    return groups.keys[static_cast<size_t>(a)] < groups.keys[static_cast<size_t>(b)];
  });
  if (groups.count() <= most) return sorted;
  std::vector<int32_t> shown;
  for (int i = 0; i < most; ++i) {
    const int64_t k = static_cast<int64_t>(i) * (groups.count() - 1) / (most - 1);
    shown.push_back(sorted[static_cast<size_t>(k)]);
  }
  return shown;
}

// Per group, its colour, or kOtherRows for a group not shown.
std::vector<int> GroupColours(const RowGroups& groups, const std::vector<int32_t>& shown) {
  std::vector<int> colours(static_cast<size_t>(groups.count()), kOtherRows);
  for (size_t i = 0; i < shown.size(); ++i) {
    colours[static_cast<size_t>(shown[i])] = kFirstGroup + static_cast<int>(i) % kGroupColours;
  }
  return colours;
}

// Every step-th row is drawn, so that a figure holds at most about
// `max_points` dots (an SVG of a million-row rig run would be 100 MB).
size_t RowStep(int64_t rows, int max_points) {
  return static_cast<size_t>(std::max<int64_t>(1, (rows + max_points - 1) / max_points));
}

// ", every 7th row" when not every row is drawn.
std::string StepNote(size_t step) {
  if (step == 1) return "";
  const char* suffix = step % 10 == 1 && step % 100 != 11   ? "st"
                       : step % 10 == 2 && step % 100 != 12 ? "nd"
                       : step % 10 == 3 && step % 100 != 13 ? "rd"
                                                            : "th";
  return ", every " + std::to_string(step) + suffix + " row";
}

// Scatter of (x[r], y[r]) for every step-th row, coloured by group, the
// other groups' rows first so that the colours lie on top.
void DrawRows(const PlplotLibrary& pls, const RowGroups& groups, const std::vector<int>& colours,
              const std::vector<double>& x, const std::vector<double>& y, size_t step) {
  std::vector<std::vector<PLFLT>> gx(static_cast<size_t>(groups.count()));
  std::vector<std::vector<PLFLT>> gy(gx.size());
  for (size_t r = 0; r < x.size(); r += step) {
    if (!std::isfinite(y[r])) continue;
    gx[static_cast<size_t>(groups.group[r])].push_back(x[r]);
    gy[static_cast<size_t>(groups.group[r])].push_back(y[r]);
  }
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t g = 0; g < gx.size(); ++g) {
      if ((colours[g] == kOtherRows) != (pass == 0) || gx[g].empty()) continue;
      pls.col0(colours[g]);
      pls.string(static_cast<PLINT>(gx[g].size()), gx[g].data(), gy[g].data(), kDot);
    }
  }
}

// The legend of the groups shown, and of the others if any.
std::vector<LegendEntry> GroupLegend(const ModelInfo& model, const RowGroups& groups,
                                     const std::vector<int32_t>& shown,
                                     const std::vector<int>& colours, bool lines) {
  std::vector<LegendEntry> entries;
  for (int32_t g : shown) {
    entries.push_back({GroupLabel(model, groups, g), colours[static_cast<size_t>(g)], lines, kDot});
  }
  if (static_cast<int32_t>(shown.size()) < groups.count()) {
    const int32_t others = groups.count() - static_cast<int32_t>(shown.size());
    entries.push_back({std::to_string(others) + (others == 1 ? " other group" : " other groups"),
                       kOtherRows, false, kDot});
  }
  return entries;
}

// The data and fitted curves of one channel against its slip.
Draw ChannelFigure(const FigureInputs& inputs, int channel, const std::vector<FittedCurve>& curves,
                   const std::vector<int32_t>& shown, size_t step) {
  return [&inputs, channel, &curves, &shown, step](const PlplotLibrary& pls) {
    const Objective& objective = *inputs.objective;
    const ModelInfo& model = objective.info();
    const VariableInfo& info = model.channels[static_cast<size_t>(channel)];
    const int slip = model.FindInput(info.slip_input);
    const std::vector<double>& x = objective.data().inputs[static_cast<size_t>(slip)];
    const std::vector<double>& y = objective.data().channels[static_cast<size_t>(channel)];
    std::vector<const std::vector<double>*> ys = {&y};
    for (const FittedCurve& curve : curves) ys.push_back(&curve.value);
    const auto [x_lo, x_hi] = PaddedRange({&x});
    const auto [y_lo, y_hi] = PaddedRange(ys);
    const std::vector<int> colours = GroupColours(objective.groups(), shown);
    DrawFrame(pls, x_lo, x_hi, y_lo, y_hi, AxisLabel(model.inputs[static_cast<size_t>(slip)]),
              AxisLabel(info),
              info.name + ": data (dots" + StepNote(step) + ") and " + inputs.fit_label + " (lines)");
    DrawRows(pls, objective.groups(), colours, x, y, step);
    pls.width(1.5);
    for (const FittedCurve& curve : curves) {
      const int colour = colours[static_cast<size_t>(curve.group)];
      if (colour == kOtherRows) continue;
      pls.col0(colour);
      pls.line(static_cast<PLINT>(curve.slip.size()), curve.slip.data(), curve.value.data());
    }
    pls.width(1.0);
    DrawLegend(pls, GroupLegend(model, objective.groups(), shown, colours, true));
  };
}

// The residuals of one channel against an input, with the zero line.
Draw ResidualFigure(const FigureInputs& inputs, int channel, int input,
                    const std::vector<double>& residuals, const std::vector<int32_t>& shown,
                    size_t step) {
  return [&inputs, channel, input, &residuals, &shown, step](const PlplotLibrary& pls) {
    const Objective& objective = *inputs.objective;
    const ModelInfo& model = objective.info();
    const VariableInfo& info = model.channels[static_cast<size_t>(channel)];
    const std::vector<double>& x = objective.data().inputs[static_cast<size_t>(input)];
    const auto [x_lo, x_hi] = PaddedRange({&x});
    const auto [y_lo, y_hi] = PaddedRange({&residuals});
    const std::vector<int> colours = GroupColours(objective.groups(), shown);
    const std::string unit = info.unit.empty() || info.unit == "1" ? "-" : info.unit;
    DrawFrame(pls, x_lo, x_hi, y_lo, y_hi, AxisLabel(model.inputs[static_cast<size_t>(input)]),
              "residual " + info.name + " - fit [" + unit + "]",
              info.name + ": residuals of the " + inputs.fit_label + StepNote(step));
    pls.col0(kInk);
    pls.join(x_lo, 0.0, x_hi, 0.0);
    DrawRows(pls, objective.groups(), colours, x, residuals, step);
    DrawLegend(pls, GroupLegend(model, objective.groups(), shown, colours, false));
  };
}

// The χ² map: log10 χ² as filled contours with a colour bar, the marks on
// top. Cells where χ² is not finite are drawn in the top shade.
Draw ContourFigure(const FigureInputs& inputs) {
  return [&inputs](const PlplotLibrary& pls) {
    const ChiSquareLandscape& map = *inputs.landscape;
    const ModelInfo& model = inputs.objective->info();
    const size_t nx = static_cast<size_t>(map.x.range.size());
    const size_t ny = static_cast<size_t>(map.y.range.size());
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    std::vector<double> z(map.chi2.size());
    for (size_t c = 0; c < z.size(); ++c) {
      z[c] = map.chi2[c] > 0.0 ? std::log10(map.chi2[c]) : std::nan("");
      if (!std::isfinite(z[c])) continue;
      lo = std::min(lo, z[c]);
      hi = std::max(hi, z[c]);
    }
    if (lo > hi) lo = hi = 0.0;
    if (hi == lo) hi = lo + 1.0;
    for (double& value : z) value = std::isfinite(value) ? value : hi;
    std::vector<const PLFLT*> rows(nx);
    for (size_t i = 0; i < nx; ++i) rows[i] = z.data() + i * ny;
    constexpr int kLevels = 21;
    std::vector<PLFLT> levels(kLevels);
    for (int k = 0; k < kLevels; ++k) levels[static_cast<size_t>(k)] = lo + (hi - lo) * k / (kLevels - 1);

    const ParameterInfo& px = model.parameters[static_cast<size_t>(map.x.parameter)];
    const ParameterInfo& py = model.parameters[static_cast<size_t>(map.y.parameter)];
    const double x_lo = map.x.range.lo, x_hi = map.x.range.value(map.x.range.size() - 1);
    const double y_lo = map.y.range.lo, y_hi = map.y.range.value(map.y.range.size() - 1);
    std::string held;
    for (int p : inputs.objective->free_parameters()) {
      if (p == map.x.parameter || p == map.y.parameter) continue;
      held += (held.empty() ? "" : ", ") + model.parameters[static_cast<size_t>(p)].name + " = " +
              Printf4(inputs.params[static_cast<size_t>(p)]);
    }
    pls.adv(0);
    pls.vpor(0.1, 0.8, 0.1, 0.9);
    pls.wind(x_lo, x_hi, y_lo, y_hi);
    pls.shades(rows.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny), nullptr, x_lo, x_hi,
               y_lo, y_hi, levels.data(), kLevels, 1.0, 0, 0.0, pls.fill, true, nullptr,
               nullptr);
    pls.col0(kInk);
    pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pls.lab(ParameterLabel(px).c_str(), ParameterLabel(py).c_str(),
            ("chi-square over " + px.name + " and " + py.name +
             (held.empty() ? "" : ", " + held + " (" + inputs.fit_label + ")"))
                .c_str());
    std::vector<LegendEntry> entries;
    for (size_t m = 0; m < inputs.marks.size() && m < 2; ++m) {
      const MarkedPoint& mark = inputs.marks[m];
      PLFLT x = mark.params[static_cast<size_t>(map.x.parameter)];
      PLFLT y = mark.params[static_cast<size_t>(map.y.parameter)];
      pls.col0(kMarkColours[m]);
      pls.schr(0.0, 1.6);
      pls.string(1, &x, &y, kMarkGlyphs[m]);
      pls.schr(0.0, 1.0);
      entries.push_back({mark.label, kMarkColours[m], false, kMarkGlyphs[m]});
    }
    if (!entries.empty()) {
      DrawLegend(pls, entries, PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT);
    }
    pls.col0(kInk);
    const std::string unit = "log#d10#u chi-square [" + ChiSquareUnit(*inputs.objective) + "]";
    const char* axis_options[] = {"bcvtm"};
    const char* labels[] = {unit.c_str()};
    PLINT label_options[] = {PL_COLORBAR_LABEL_RIGHT};
    PLFLT ticks[] = {0.0};
    PLINT sub_ticks[] = {0};
    PLINT counts[] = {kLevels};
    const PLFLT* values[] = {levels.data()};
    PLFLT width = 0.0;
    PLFLT height = 0.0;
    pls.colorbar(&width, &height, PL_COLORBAR_SHADE, PL_POSITION_OUTSIDE | PL_POSITION_RIGHT,
                 0.04, 0.0, 0.03, 0.8, kBackground, kInk, 1, 0.0, 0.0, 0, 0.0, 1, label_options, labels, 1,
                 axis_options, ticks, sub_ticks, counts, values);
  };
}

// Renders `draw` with `device` into `path` (which exists: mkstemp made it).
Status RenderFile(const char* device, const std::string& path, const PlotOptions& options,
                  const Draw& draw) {
  std::string error;
  const PlplotLibrary* library = LoadPlplot(&error);
  if (library == nullptr) {
    return Status::IoError(path + ": drawing figures needs PLplot (Debian: libplplot17 and "
                           "plplot-driver-cairo): " + error);
  }
  const PlplotLibrary& pls = *library;
  // PLplot's stream table and abort handler are the process's: one figure
  // at a time (a batch renders its rows' figures from several threads).
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  AbortMessage().clear();
  pls.sabort(OnPlplotAbort);
  PLINT stream = 0;
  pls.mkstrm(&stream);  // a new stream, made the current one
  pls.sdev(device);
  pls.sfnam(path.c_str());
  pls.spage(0.0, 0.0, options.width, options.height, 0, 0);
  SetPalette(pls);
  pls.init();
  draw(pls);
  pls.end1();  // ends the page, closes the file and frees the stream
  pls.sabort(nullptr);
  struct stat info;
  if (!AbortMessage().empty()) return Status::IoError(path + ": PLplot: " + AbortMessage());
  if (stat(path.c_str(), &info) != 0 || info.st_size == 0) {
    return Status::IoError(path + ": PLplot's " + device + " driver wrote nothing");
  }
  return Status::Ok();
}

// A new empty temporary file (CreateTemporary) in `dir`, staged to become
// dir/name.
Status StageFile(const std::string& dir, const std::string& name, StagedFigures* staged,
                 std::string* temporary) {
  const std::string path = dir + "/" + name;
  const int fd = CreateTemporary(path, temporary);
  if (fd < 0) return Status::IoError(path + ": cannot create: " + std::strerror(errno));
  close(fd);
  staged->Add(*temporary, path);
  return Status::Ok();
}

// NAME.svg and NAME.png of one figure.
Status RenderFigure(const std::string& dir, const std::string& name, const PlotOptions& options,
                    const Draw& draw, StagedFigures* staged) {
  const struct {
    const char* extension;
    const char* device;
  } formats[] = {{".svg", "svg"}, {".png", "pngcairo"}};
  for (const auto& format : formats) {
    std::string temporary;
    Status status = StageFile(dir, name + format.extension, staged, &temporary);
    if (status.ok()) status = RenderFile(format.device, temporary, options, draw);
    if (!status.ok()) return status;
  }
  return Status::Ok();
}

// y − F of `channel` on every row, F the model at `params`.
Status ChannelResiduals(const Objective& objective, const std::vector<double>& params, int channel,
                        std::vector<double>* residuals) {
  std::vector<std::vector<double>> fitted;
  Status status = objective.model().EvaluateRows(params, objective.data(), &fitted);
  if (!status.ok()) return status;
  const std::vector<double>& measured = objective.data().channels[static_cast<size_t>(channel)];
  *residuals = std::move(fitted[static_cast<size_t>(channel)]);
  for (size_t r = 0; r < residuals->size(); ++r) (*residuals)[r] = measured[r] - (*residuals)[r];
  return Status::Ok();
}

// The figures of one fitted channel.
Status RenderChannel(const FigureInputs& inputs, const PlotOptions& options, int channel,
                     const std::string& dir, StagedFigures* staged) {
  const Objective& objective = *inputs.objective;
  const ModelInfo& model = objective.info();
  const VariableInfo& info = model.channels[static_cast<size_t>(channel)];
  std::vector<FittedCurve> curves;
  Status status = SampleFittedCurves(objective, inputs.params, channel, options.curve_points, &curves);
  std::vector<double> residuals;
  if (status.ok()) status = ChannelResiduals(objective, inputs.params, channel, &residuals);
  if (!status.ok()) return status;
  const std::vector<int32_t> shown = ShownGroups(objective.groups(), options.max_curves);
  const size_t step = RowStep(objective.num_rows(), options.max_points);
  const int slip = model.FindInput(info.slip_input);
  status = RenderFigure(dir, info.name + "-vs-" + info.slip_input, options,
                        ChannelFigure(inputs, channel, curves, shown, step), staged);
  if (status.ok()) {
    status = RenderFigure(dir, info.name + "-residuals-vs-" + info.slip_input, options,
                          ResidualFigure(inputs, channel, slip, residuals, shown, step), staged);
  }
  const int load = model.FindInput("fz");
  if (status.ok() && load >= 0) {
    status = RenderFigure(dir, info.name + "-residuals-vs-fz", options,
                          ResidualFigure(inputs, channel, load, residuals, shown, step), staged);
  }
  return status;
}

}  // namespace

bool PlotOptions::IsValid(std::string* error) const {
  if (curve_points < 2) {
    *error = "PlotOptions: curve_points must be >= 2";
  } else if (max_curves < 2) {
    *error = "PlotOptions: max_curves must be >= 2";
  } else if (max_points < 1) {
    *error = "PlotOptions: max_points must be >= 1";
  } else if (width < 100 || height < 100 || width > 10000 || height > 10000) {
    *error = "PlotOptions: width and height must be 100..10000 pixels";
  } else {
    return true;
  }
  return false;
}

StagedFigures::~StagedFigures() {
  for (size_t i = committed_; i < files_.size(); ++i) std::remove(files_[i].first.c_str());
}

std::vector<std::string> StagedFigures::paths() const {
  std::vector<std::string> paths;
  for (const auto& file : files_) paths.push_back(file.second);
  return paths;
}

void StagedFigures::Add(std::string temporary, std::string path) {
  files_.emplace_back(std::move(temporary), std::move(path));
}

Status StagedFigures::Commit() {
  for (; committed_ < files_.size(); ++committed_) {
    const auto& file = files_[committed_];
    if (std::rename(file.first.c_str(), file.second.c_str()) != 0) {
      return Status::IoError(file.second + ": cannot write: " + std::strerror(errno));
    }
  }
  return Status::Ok();
}

Status RenderFigures(const FigureInputs& inputs, const PlotOptions& options,
                     const std::string& dir, StagedFigures* staged) {
  std::string error;
  if (!options.IsValid(&error)) return Status::InvalidInput(error);
  if (inputs.objective == nullptr) return Status::InvalidInput("figures: no objective");
  struct stat info;
  if (stat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    return Status::InvalidInput(dir + ": not a directory");
  }
  const Objective& objective = *inputs.objective;
  if (static_cast<int>(inputs.params.size()) != objective.info().num_parameters()) {
    return Status::InvalidInput("figures: " + std::to_string(inputs.params.size()) +
                                " parameter values for the " +
                                std::to_string(objective.info().num_parameters()) + " of " +
                                objective.info().name);
  }
  for (int channel : objective.channels()) {
    Status status = RenderChannel(inputs, options, channel, dir, staged);
    if (!status.ok()) return status;
  }
  if (inputs.landscape == nullptr) return Status::Ok();
  const ModelInfo& model = objective.info();
  const std::string name =
      "chi2-" + model.parameters[static_cast<size_t>(inputs.landscape->x.parameter)].name + "-" +
      model.parameters[static_cast<size_t>(inputs.landscape->y.parameter)].name;
  return RenderFigure(dir, name, options, ContourFigure(inputs), staged);
}

}  // namespace tirefit
