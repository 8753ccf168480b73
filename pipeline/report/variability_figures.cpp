// Figs. 4.13-4.15 (C.10-C.12): the spread of the packing fraction
// against N, from the simulations (with chi-square intervals), the LMPM and
// the master curve, and the fits (table variability of each blend), and
// the fits carried beyond the simulated N.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

namespace {

// Fig. 4.13: left sigma_phi against N on log-log axes, right sqrt(N) sigma_phi.
Figure sigma_against_n(ReportSource& source) {
  Figure f;
  f.name = "campaign-sigma-phi-against-n";
  f.group = "Campaign " + source.campaign();
  f.title = "Spread of the packing fraction against N";
  f.thesis_figures = "Fig. 4.13";
  f.sql = fmt::format(
      "SELECT point, dense_rank() OVER (ORDER BY point) AS blend, n_particles, replicates, "
      "excluded, phi_mean, sigma_sim, sigma_sim_ci_low, sigma_sim_ci_high, sqrt_n_sigma_sim, "
      "sigma_lmpm, sigma_lmpm_bins, sigma_mc, dn_over_sqrt_n, power_law_sigma FROM variability "
      "WHERE campaign_id = {} ORDER BY point, n_particles",
      source.campaign_id());
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) return not_computed(f.name, f.group, f.title, f.thesis_figures, "variability");
  const double blends = column_max(f.data, "blend");
  f.shows = fmt::format("{} blend(s) of campaign {}; each N over its replicates (column replicates)",
                        static_cast<int>(blends), source.campaign());
  f.description =
      "Left: the standard deviation of the packing fraction over the replicates, sigma_sim, with "
      "its 95 % chi-square interval, the LMPM's over resampled blends (component means and size "
      "bins), the master curve's, and the fits d_n/sqrt(N) and A N^b; log-log axes. Right: the "
      "same spreads times sqrt(N), flat where sigma is proportional to N^{-1/2}.";
  f.width_px = 1150;
  f.height_px = 520;
  const std::string n = col("n_particles");
  const std::string root_n = "sqrt(" + n + ")";
  std::string left, right;
  for (int b = 1; b <= static_cast<int>(blends); ++b) {
    const std::string only = fmt::format("{} == {}", col("blend"), b);
    const std::string suffix = blends > 1 ? fmt::format(" (blend {})", b) : "";
    const std::string sep = b > 1 ? ", \\\n  " : "";
    left += fmt::format(
        "{0}DATA using {1}:({2} ? {3} : NaN):({2} ? {4} : NaN):({2} ? {5} : NaN) with yerrorbars ls 107 title {6}, \\\n"
        "  DATA using {1}:({2} ? {7} : NaN) with linespoints ls 108 title {8}, \\\n"
        "  DATA using {1}:({2} ? {9} : NaN) with linespoints ls 109 title {10}, \\\n"
        "  DATA using {1}:({2} ? {11} : NaN) with linespoints ls 110 title {12}, \\\n"
        "  DATA using {1}:({2} ? {13} : NaN) with lines ls 111 title {14}, \\\n"
        "  DATA using {1}:({2} ? {15} : NaN) with lines ls 104 title {16}",
        sep, n, only, col("sigma_sim"), col("sigma_sim_ci_low"), col("sigma_sim_ci_high"),
        gp_string("simulations, 95 % interval" + suffix), col("sigma_lmpm"),
        gp_string("LMPM, component means" + suffix), col("sigma_lmpm_bins"),
        gp_string("LMPM, size bins" + suffix), col("sigma_mc"),
        gp_string("master curve" + suffix), col("dn_over_sqrt_n"),
        gp_string("fit d_n / √N" + suffix), col("power_law_sigma"),
        gp_string("fit A N^b" + suffix));
    right += fmt::format(
        "{0}DATA using {1}:({2} ? {3}*{4} : NaN):({2} ? {5}*{4} : NaN):({2} ? {6}*{4} : NaN) with yerrorbars ls 107 title {7}, \\\n"
        "  DATA using {1}:({2} ? {8}*{4} : NaN) with linespoints ls 108 title {9}, \\\n"
        "  DATA using {1}:({2} ? {10}*{4} : NaN) with linespoints ls 109 title {11}, \\\n"
        "  DATA using {1}:({2} ? {12}*{4} : NaN) with linespoints ls 110 title {13}",
        sep, n, only, col("sigma_sim"), root_n, col("sigma_sim_ci_low"), col("sigma_sim_ci_high"),
        gp_string("simulations" + suffix), col("sigma_lmpm"), gp_string("LMPM, component means" + suffix),
        col("sigma_lmpm_bins"), gp_string("LMPM, size bins" + suffix), col("sigma_mc"),
        gp_string("master curve" + suffix));
  }
  const std::string n_tics = swept_log_axis(f.data, "n_particles");
  f.plot = "set multiplot layout 1,2\nset logscale x\n" + n_tics + "set xlabel 'number of particles N'\n"
           ""
           "set logscale y\nset ylabel 'standard deviation σ_φ'\n"
           "set key top right font ',10'\nplot " + left + "\n"
           "unset logscale y\nset ylabel '√N σ_φ'\nset yrange [0:*]\n"
           "set offsets 0, 0, graph 0.35, 0\n"
           "set key top right font ',10'\nplot " + right + "\nunset multiplot\n";
  return f;
}

// Fig. 4.14 left (C.10-C.12 left): sigma_sim with its interval against the
// LMPM's spread scaled by d*, mean and standard deviation over the
// realisations, and the fit d_n / sqrt(N).
Figure dstar_scaled_sigma(ReportSource& source) {
  Figure f;
  f.name = "campaign-dstar-sigma";
  f.group = "Campaign " + source.campaign();
  f.title = "Simulated spread against the LMPM's spread scaled by d*";
  f.thesis_figures = "Fig. 4.14 (left), C.10-C.12 (left)";
  f.sql = fmt::format(
      "SELECT point, dense_rank() OVER (ORDER BY point) AS blend, n_particles, replicates, sigma_sim, "
      "sigma_sim_ci_low, sigma_sim_ci_high, dstar_sigma_lmpm, dstar_sigma_lmpm_mean, "
      "dstar_sigma_lmpm_std, dn_over_sqrt_n FROM variability WHERE campaign_id = {} "
      "ORDER BY point, n_particles",
      source.campaign_id());
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) return not_computed(f.name, f.group, f.title, f.thesis_figures, "variability");
  const double blends = column_max(f.data, "blend");
  f.shows = fmt::format("{} blend(s) of campaign {}; each N over its replicates (column replicates)",
                        static_cast<int>(blends), source.campaign());
  f.description =
      "sigma_sim with its 95 % chi-square interval (black), d* sigma_LMPM as the mean and standard "
      "deviation over the realisations of sigma_LMPM (blue; d* fitted to each), and d_n / sqrt(N) "
      "(dashed), against N on log-log axes.";
  std::string plot;
  for (int b = 1; b <= static_cast<int>(blends); ++b) {
    const std::string only = fmt::format("{} == {}", col("blend"), b);
    const std::string suffix = blends > 1 ? fmt::format(" (blend {})", b) : "";
    const std::string lower = fmt::format("({} - {})", col("dstar_sigma_lmpm_mean"), col("dstar_sigma_lmpm_std"));
    const std::string upper = fmt::format("({} + {})", col("dstar_sigma_lmpm_mean"), col("dstar_sigma_lmpm_std"));
    plot += fmt::format(
        "{0}DATA using {1}:({2} ? {3} : NaN):({2} ? {4} : NaN):({2} ? {5} : NaN) with yerrorbars ls 107 title {6}, \\\n"
        "  DATA using ({1}*1.03):({2} ? {7} : NaN):({2} ? {8} : NaN):({2} ? {9} : NaN) with yerrorlines ls 108 title {10}, \\\n"
        "  DATA using {1}:({2} ? {11} : NaN) with lines ls 111 title {12}",
        b > 1 ? ", \\\n  " : "", col("n_particles"), only, col("sigma_sim"), col("sigma_sim_ci_low"),
        col("sigma_sim_ci_high"), gp_string("σ_{sim}, 95 % interval" + suffix),
        col("dstar_sigma_lmpm_mean"), lower, upper,
        gp_string("d* σ_{LMPM}, mean and std over realisations" + suffix),
        col("dn_over_sqrt_n"), gp_string("d_n / √N" + suffix));
  }
  f.plot = "set logscale xy\n" +
           swept_log_axis(f.data, "n_particles") +
           "set xlabel 'number of particles N'\n"
           "set ylabel 'standard deviation of φ'\nset format y '10^{%L}'\n"
           "set key bottom left font ',10'\nplot " +
           plot + "\n";
  return f;
}

// Fig. 4.14 right (C.10-C.12): the distribution of d* over the realisations.
Figure dstar_distribution(ReportSource& source) {
  Figure f;
  f.name = "campaign-dstar-distribution";
  f.group = "Campaign " + source.campaign();
  f.title = "Distribution of d*";
  f.thesis_figures = "Fig. 4.14 (right), C.10-C.12";
  f.sql = fmt::format(
      "SELECT point, classes, realisation, d_star FROM variability_dstar WHERE campaign_id = {} "
      "ORDER BY point, classes, realisation",
      source.campaign_id());
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) return not_computed(f.name, f.group, f.title, f.thesis_figures, "variability");
  f.shows = fmt::format("every realisation of campaign {}'s variability study", source.campaign());
  f.description =
      "Density histogram of d* (sigma_sim ~ d* sigma_LMPM) over the realisations of sigma_LMPM, "
      "classes the component means, with the normal density of the same mean and standard "
      "deviation (the size-bin d* are in the CSV).";
  f.plot = fmt::format(
      "set xlabel 'd*'\nset ylabel 'probability density'\nset yrange [0:*]\nset key top right\n"
      "set style fill transparent solid 0.35 border\n"
      "stats DATA using ((strcol('classes') eq 'components') ? {0} : NaN) name 'C' nooutput\n"
      "width_c = (C_max - C_min) / 20.0 + 1e-12\n"
      "bin_c(x) = width_c * (floor((x - C_min) / width_c) + 0.5) + C_min\n"
      "set boxwidth width_c absolute\nset xrange [C_min - width_c:C_max + width_c]\nset samples 400\n"
      "normal(x, m, s) = exp(-0.5 * ((x - m) / s)**2) / (s * sqrt(2 * pi))\n"
      "plot DATA using (strcol('classes') eq 'components' ? bin_c({0}) : NaN):(1.0 / (C_records * width_c)) "
      "smooth frequency with boxes lc rgb '#0072B2' title 'd*, component means', \\\n"
      "  normal(x, C_mean, C_stddev) with lines ls 111 title sprintf('normal (%.3g, %.3g)', C_mean, C_stddev)\n",
      col("d_star"));
  return f;
}

// The fitted scalars of each blend's variability study (table results),
// by blend (the rank of its point, as in the figures' dense_rank).
std::map<int, std::map<std::string, double>> fit_scalars(ReportSource& source, const std::string& sql) {
  std::map<int, std::map<std::string, double>> scalars;
  const Table table = source.query(sql);
  for (const auto& row : table.rows) {
    scalars[static_cast<int>(number(row[1]))][cli::value_text(row[2])] = number(row[3]);
  }
  return scalars;
}

double scalar(const std::map<std::string, double>& values, const std::string& name) {
  const auto it = values.find(name);
  return it == values.end() ? NAN : it->second;
}

// Fig. 4.15: the spreads beyond the simulated N. The model spreads
// (sigma_lmpm, sigma_mc) continue past the simulated N where the stage
// resampled them (table variability_extrapolation, since variability
// version 4), with d* sigma_lmpm, the simulations' spread they predict;
// the fits the stage stored are carried beyond too: d_n / sqrt(N) with the
// interval of d_n, and A N^b. The fitted exponents of the model spreads
// say how close to N^{-1/2} they fall. Where d_n / sqrt(N) reaches the
// target spread, n_for_target_sigma, is marked.
Figure sigma_extrapolation(ReportSource& source) {
  Figure f;
  f.name = "campaign-sigma-phi-extrapolation";
  f.group = "Campaign " + source.campaign();
  f.title = "Spread of the packing fraction beyond the simulated N";
  f.thesis_figures = "Fig. 4.15";
  // The simulated N (simulated = 1) and those the models were resampled at
  // beyond them (simulated = 0, no simulated spread).
  f.sql = fmt::format(
      "SELECT point, dense_rank() OVER (ORDER BY point) AS blend, n_particles, simulated, "
      "replicates, sigma_sim, sigma_sim_ci_low, sigma_sim_ci_high, sigma_lmpm, sigma_lmpm_bins, "
      "sigma_mc, dstar_sigma_lmpm FROM ("
      "SELECT point, n_particles, 1 AS simulated, replicates, sigma_sim, sigma_sim_ci_low, "
      "sigma_sim_ci_high, sigma_lmpm, sigma_lmpm_bins, sigma_mc, dstar_sigma_lmpm FROM variability "
      "WHERE campaign_id = {0} UNION ALL "
      "SELECT point, n_particles, 0, NULL, NULL, NULL, NULL, sigma_lmpm, sigma_lmpm_bins, sigma_mc, "
      "dstar_sigma_lmpm FROM variability_extrapolation WHERE campaign_id = {0}) "
      "ORDER BY point, n_particles",
      source.campaign_id());
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) return not_computed(f.name, f.group, f.title, f.thesis_figures, "variability");
  // The largest simulated N, and the largest the models were resampled at.
  double n_max = 0.0, n_resampled = 0.0;
  {
    const int n_column = column_index(f.data, "n_particles");
    const int simulated_column = column_index(f.data, "simulated");
    for (const auto& row : f.data.rows) {
      double& largest = number(row[simulated_column]) > 0 ? n_max : n_resampled;
      largest = std::max(largest, number(row[n_column]));
    }
  }
  f.reference_sql = fmt::format(
      "SELECT v.point, dense_rank() OVER (ORDER BY v.point) AS blend, r.name, r.value FROM results r "
      "JOIN (SELECT DISTINCT scene_id, point FROM variability WHERE campaign_id = {}) v USING (scene_id) "
      "WHERE r.stage = 'variability' AND r.name IN ('d_n', 'd_n_ci_low', 'd_n_ci_high', 'prefactor', "
      "'exponent', 'exponent_lmpm', 'exponent_lmpm_bins', 'exponent_mc', 'target_sigma_phi', "
      "'n_for_target_sigma', 'n_for_target_sigma_ci_low', 'n_for_target_sigma_ci_high') "
      "ORDER BY v.point, r.name",
      source.campaign_id());
  const auto fits = fit_scalars(source, f.reference_sql);
  const double blends = column_max(f.data, "blend");
  const double n_min = column_min_positive(f.data, "n_particles");
  // Far enough to show the trend over two decades, every resampled N, and
  // the target spread's N, but not so far that the simulated points shrink
  // to a corner.
  double n_far = std::max(100 * n_max, 1.5 * n_resampled);
  for (const auto& [blend, values] : fits) {
    const double target_n = scalar(values, "n_for_target_sigma");
    if (std::isfinite(target_n) && target_n * 2 > n_far) n_far = std::min(target_n * 2, 1e4 * n_max);
  }
  f.shows = fmt::format("{} blend(s) of campaign {}; each simulated N over its replicates (column "
                        "replicates); the fits' scalars from results (the reference SQL)",
                        static_cast<int>(blends), source.campaign());
  f.description = fmt::format(
      "Points: the spreads at the simulated N (sigma_sim with its 95 % chi-square interval), and the "
      "LMPM's and the master curve's over resampled blends at the simulated N and beyond them, to "
      "N = {:.0f} (a resampling needs no simulation; the legend gives the exponent b of a power law "
      "fitted to each at the simulated N, -1/2 for sigma ~ N^{{-1/2}}); crosses: d* sigma_LMPM, the "
      "simulations' spread the LMPM predicts. Lines, carried to N = {:.0f}: the fits of sigma_sim, "
      "d_n / sqrt(N) with the band of d_n's 95 % interval, and A N^b; the dotted lines mark the "
      "target spread and the N at which d_n / sqrt(N) reaches it (n_for_target_sigma).",
      std::max(n_max, n_resampled), n_far);
  f.width_px = 1000;
  f.height_px = 620;
  const auto exponent = [](const std::map<std::string, double>& values, const std::string& name) {
    const double b = scalar(values, name);
    return std::isfinite(b) ? fmt::format(" (b = {:.2f})", b) : std::string();
  };
  std::string plot, marks;
  int arrow = 1;
  for (int b = 1; b <= static_cast<int>(blends); ++b) {
    const auto found = fits.find(b);
    const std::map<std::string, double> values = found == fits.end() ? std::map<std::string, double>{} : found->second;
    const std::string only = fmt::format("{} == {}", col("blend"), b);
    const std::string suffix = blends > 1 ? fmt::format(" (blend {})", b) : "";
    const std::string sep = b > 1 ? ", \\\n  " : "";
    plot += fmt::format(
        "{0}DATA using {1}:({2} ? {3} : NaN):({2} ? {4} : NaN):({2} ? {5} : NaN) with yerrorbars ls 107 title {6}, \\\n"
        "  DATA using {1}:({2} ? {7} : NaN) with points ls 108 title {8}, \\\n"
        "  DATA using {1}:({2} ? {9} : NaN) with points ls 109 title {10}, \\\n"
        "  DATA using {1}:({2} ? {11} : NaN) with points ls 110 title {12}, \\\n"
        "  DATA using {1}:({2} ? {13} : NaN) with points lc rgb '#000000' pt 2 ps 1.0 title {14}",
        sep, col("n_particles"), only, col("sigma_sim"), col("sigma_sim_ci_low"),
        col("sigma_sim_ci_high"), gp_string("simulations, 95 % interval" + exponent(values, "exponent") + suffix),
        col("sigma_lmpm"), gp_string("LMPM, component means" + exponent(values, "exponent_lmpm") + suffix),
        col("sigma_lmpm_bins"), gp_string("LMPM, size bins" + exponent(values, "exponent_lmpm_bins") + suffix),
        col("sigma_mc"), gp_string("master curve" + exponent(values, "exponent_mc") + suffix),
        col("dstar_sigma_lmpm"), gp_string("d* σ_{LMPM}" + suffix));
    const double d_n = scalar(values, "d_n");
    const double d_low = scalar(values, "d_n_ci_low");
    const double d_high = scalar(values, "d_n_ci_high");
    const double prefactor = scalar(values, "prefactor");
    const double b_sim = scalar(values, "exponent");
    if (std::isfinite(d_low) && std::isfinite(d_high) && d_low > 0) {
      plot += fmt::format(
          ", \\\n  '+' using 1:({0:.10g}/sqrt($1)):({1:.10g}/sqrt($1)) with filledcurves "
          "fs transparent solid 0.18 noborder lc rgb '#000000' title {2}",
          d_low, d_high, gp_string("d_n 95 % interval" + suffix));
    }
    if (std::isfinite(d_n)) {
      plot += fmt::format(", \\\n  '+' using 1:({:.10g}/sqrt($1)) with lines ls 111 title {}", d_n,
                          gp_string(fmt::format("d_n / √N, d_n = {:.3g}", d_n) + suffix));
    }
    if (std::isfinite(prefactor) && std::isfinite(b_sim)) {
      plot += fmt::format(
          ", \\\n  '+' using 1:({:.10g}*$1**({:.10g})) with lines lc rgb '#777777' lw 1.5 dt (2,3) title {}",
          prefactor, b_sim, gp_string(fmt::format("A N^b, b = {:.2f}", b_sim) + suffix));
    }
    const double target = scalar(values, "target_sigma_phi");
    const double target_n = scalar(values, "n_for_target_sigma");
    if (std::isfinite(target) && target > 0 && b == 1) {
      marks += fmt::format("set arrow {0} from graph 0,first {1} to graph 1,first {1} nohead ls 114\n",
                           arrow++, target);
    }
    if (std::isfinite(target) && std::isfinite(target_n) && target_n > 0 && target_n <= n_far) {
      marks += fmt::format("set arrow {} from {},graph 0 to {},first {} nohead ls 114\n", arrow++,
                           target_n, target_n, target);
      const double low = scalar(values, "n_for_target_sigma_ci_low");
      const double high = scalar(values, "n_for_target_sigma_ci_high");
      const std::string interval =
          std::isfinite(low) && std::isfinite(high) ? fmt::format(" (95 %: {:.0f} to {:.0f})", low, high) : "";
      plot += fmt::format(", \\\n  NaN with lines ls 114 title {}",
                          gp_string(fmt::format("σ_φ = {:g} at N = {:.0f}{}", target, target_n, interval) + suffix));
    }
  }
  marks += fmt::format(
      "set arrow {} from {},graph 0 to {},graph 1 nohead lc rgb '#bbbbbb' lw 1.5 dt (2,3)\n"
      "set label 1 'largest simulated N' at {},graph 0.97 right rotate by 90 offset -0.6,0 "
      "textcolor rgb '#777777' font ',10'\n",
      arrow++, n_max, n_max, n_max);
  f.plot = fmt::format(
               "set logscale xy\nset xrange [{:g}:{:g}]\nset samples 200\nset format x '10^{{%L}}'\n"
               "set format y '10^{{%L}}'\nset xlabel 'number of particles N'\n"
               "set ylabel 'standard deviation σ_φ'\nset key bottom left font ',10'\n",
               n_min / 1.5, n_far) +
           marks + "plot " + plot + "\n";
  return f;
}

}  // namespace

std::vector<Figure> variability_figures(ReportSource& source) {
  return {sigma_against_n(source), sigma_extrapolation(source), dstar_scaled_sigma(source),
          dstar_distribution(source)};
}

}  // namespace ppipe::report
