// Figs. 4.13 and 4.14 (C.10-C.12): the spread of the packing fraction
// against N, from the simulations (with chi-square intervals), the LMPM and
// the master curve, and the fits (table variability of each blend).
#include <fmt/format.h>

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
  f.thesis_figures = "Figs. 4.13 and 4.15";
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
           "set key bottom left font ',10'\nplot " + left + "\n"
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

}  // namespace

std::vector<Figure> variability_figures(ReportSource& source) {
  return {sigma_against_n(source), dstar_scaled_sigma(source), dstar_distribution(source)};
}

}  // namespace ppipe::report
