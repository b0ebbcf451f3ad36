// plot_beckman: a Ceres fit of the Magic Trick from Beckman's values, and
// its figures (the data against the fitted curves, the residuals) as SVG
// and PNG in an existing directory.
//
//   usage: plot_beckman DATA.csv FIGURE_DIR
//
// Exit status: 0 on success, 2 on bad usage, unreadable data or a figure
// that cannot be written, 1 when the fit fails numerically.

#include <cstdio>
#include <memory>
#include <string>

#include <tirefit/report/plots.h>
#include <tirefit/tirefit.h>

namespace {

int Fail(const tirefit::Status& status) {
  std::fprintf(stderr, "plot_beckman: %s\n", status.message().c_str());
  return status.code() == tirefit::StatusCode::kNumericalFailure ? 1 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: plot_beckman DATA.csv FIGURE_DIR\n");
    return 2;
  }
  tirefit::Dataset dataset;
  tirefit::Status status = tirefit::ReadCsv(argv[1], &dataset);
  if (!status.ok()) return Fail(status);
  const tirefit::Model* model = tirefit::FindModel("magic-trick");
  if (model == nullptr) {
    std::fprintf(stderr, "plot_beckman: model magic-trick is not registered\n");
    return 1;
  }
  tirefit::TireData data;
  status = tirefit::MakeTireData(dataset, model->info(), tirefit::ColumnMap(), &data);
  std::unique_ptr<tirefit::Objective> objective;
  if (status.ok()) {
    status = tirefit::Objective::Create(*model, data, tirefit::ObjectiveOptions(), &objective);
  }
  if (!status.ok()) return Fail(status);

  // Beckman's (A, B, P) = (9.625, 31.0, 2.375) as the start.
  tirefit::FitSummary fit;
  status = tirefit::Fit(*objective, {9.625, 31.0, 2.375}, tirefit::FitOptions(), &fit);
  if (!status.ok()) return Fail(status);
  std::printf("%s\n", fit.BriefReport().c_str());

  tirefit::FigureInputs figures;
  figures.objective = objective.get();
  figures.params = fit.parameters;
  figures.fit_label = "Ceres fit";
  tirefit::StagedFigures staged;
  status = tirefit::RenderFigures(figures, tirefit::PlotOptions(), argv[2], &staged);
  if (status.ok()) status = staged.Commit();
  if (!status.ok()) return Fail(status);
  for (const std::string& path : staged.paths()) std::printf("%s\n", path.c_str());
  return 0;
}
