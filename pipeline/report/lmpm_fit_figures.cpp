// Fig. 4.12: the packing fraction of the simulations against the LMPM at
// the fitted initial porosity (top), and the error against the porosity
// with its minimum marked (bottom) (stage lmpm_fit's tables).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

namespace {

Figure residuals(ReportSource& source) {
  Figure f;
  f.name = "campaign-lmpm-residuals";
  f.group = "Campaign " + source.campaign();
  f.title = "Simulations against the LMPM at the fitted porosity";
  f.thesis_figures = "Fig. 4.12 (top)";
  f.sql = fmt::format(
      "SELECT classes, point, replicate, n_particles, phi, phi_lmpm, residual FROM "
      "lmpm_fit_residuals WHERE campaign_id = {} ORDER BY classes, phi_lmpm",
      source.campaign_id());
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) return not_computed(f.name, f.group, f.title, f.thesis_figures, "lmpm_fit");
  f.shows = fmt::format("every scene of campaign {} that has a packing fraction ({} rows per class choice)",
                        source.campaign(), f.data.rows.size() / 2);
  f.description =
      "The simulated packing fraction phi of each scene against the LMPM's phi_LMPM at the "
      "error-minimising initial porosity, classes the component means (blue) or size bins "
      "(light blue); the line is phi = phi_LMPM.";
  f.width_px = 800;
  f.height_px = 680;
  // The same range on both axes, so that the diagonal is at 45 degrees.
  const double lo = std::min(column_min_positive(f.data, "phi"), column_min_positive(f.data, "phi_lmpm"));
  const double hi = std::max(column_max(f.data, "phi"), column_max(f.data, "phi_lmpm"));
  const double pad = 0.08 * (hi - lo) + 1e-4;
  f.plot = fmt::format(
      "set size square\nset xrange [{2}:{3}]\nset yrange [{2}:{3}]\nset format x '%.3f'\n"
      "set format y '%.3f'\n"
      "set xlabel 'φ_{{LMPM}} at the fitted porosity'\n"
      "set ylabel 'simulated packing fraction φ'\nset key top left\n"
      "plot DATA using {0}:(strcol('classes') eq 'components' ? {1} : NaN) with points ls 108 "
      "title 'LMPM, component means', \\\n"
      "  DATA using {0}:(strcol('classes') eq 'bins' ? {1} : NaN) with points ls 109 title 'LMPM, size bins', \\\n"
      "  x with lines ls 104 title 'φ = φ_{{LMPM}}'\n",
      col("phi_lmpm"), col("phi"), lo - pad, hi + pad);
  return f;
}

Figure error_curve(ReportSource& source) {
  Figure f;
  f.name = "campaign-lmpm-error-curve";
  f.group = "Campaign " + source.campaign();
  f.title = "LMPM error against the initial porosity";
  f.thesis_figures = "Fig. 4.12 (bottom)";
  f.sql = fmt::format(
      "SELECT classes, n0, mean_residual, rms_residual, max_abs_residual FROM lmpm_fit_curve "
      "WHERE campaign_id = {} ORDER BY classes, n0",
      source.campaign_id());
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) return not_computed(f.name, f.group, f.title, f.thesis_figures, "lmpm_fit");
  f.reference_sql = fmt::format(
      "SELECT name, value FROM results WHERE campaign_id = {} AND stage = 'lmpm_fit' AND name IN "
      "('n0_components', 'n0_bins') ORDER BY name",
      source.campaign_id());
  const Table fitted = source.query(f.reference_sql);
  std::string marks;
  int arrow = 1;
  for (const auto& row : fitted.rows) {
    const double n0 = number(row[1]);
    if (!std::isfinite(n0)) continue;
    const bool bins = cli::value_text(row[0]) == "n0_bins";
    marks += fmt::format("set arrow {} from {},graph 0 to {},graph 1 nohead ls {}\n", arrow++, n0,
                         n0, bins ? kStyleLmpmBins : kStyleMarker);
    // Below the curves' minimum, left of the line for the component means
    // and right of it for the bins, so that two close minima stay legible.
    marks += fmt::format("set label {} sprintf('{} = %.3f', {}) at {},graph {} {} offset {},0 font ',10'\n",
                         arrow, bins ? "η_{0,min}, size bins" : "η_{0,min}, component means",
                         n0, n0, bins ? 0.06 : 0.12, bins ? "right" : "left", bins ? -0.6 : 0.6);
  }
  f.shows = fmt::format("every scene of campaign {} with a packing fraction", source.campaign());
  f.description =
      "Root mean square and largest absolute difference phi - phi_LMPM over the scenes, against "
      "the initial porosity n0 of the LMPM, classes the component means or size bins; the dashed "
      "lines mark the error-minimising porosity found by the fit.";
  f.plot = fmt::format(
      "set xlabel 'initial porosity η_0'\nset ylabel '|φ - φ_{{LMPM}}| over the scenes'\n"
      "set logscale y\nset format y '10^{{%L}}'\nset key top center font ',10'\n{0}"
      "plot DATA using {1}:(strcol('classes') eq 'components' ? {2} : NaN) with lines ls 108 title 'RMS, component means', \\\n"
      "  DATA using {1}:(strcol('classes') eq 'components' ? {3} : NaN) with lines ls 108 dt (2,3) title 'max |error|, component means', \\\n"
      "  DATA using {1}:(strcol('classes') eq 'bins' ? {2} : NaN) with lines ls 109 title 'RMS, size bins', \\\n"
      "  DATA using {1}:(strcol('classes') eq 'bins' ? {3} : NaN) with lines ls 109 dt (2,3) title 'max |error|, size bins'\n",
      marks, col("n0"), col("rms_residual"), col("max_abs_residual"));
  return f;
}

}  // namespace

std::vector<Figure> lmpm_fit_figures(ReportSource& source) {
  return {residuals(source), error_curve(source)};
}

}  // namespace ppipe::report
