// Figs. 4.4, 4.5 and 4.7b: how the contact network grows during adhesion,
// from the per-check counts in adhere's run.h5 (stages/lammps/contact_classes.h):
// the contacts between small and large particles, every particle's contact
// number, and one component's contact-number distribution at a few checks.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"
#include "store/hdf5_artifact.h"

namespace fs = std::filesystem;

namespace ppipe::report {

namespace {

// Fig. 4.5 draws these contact numbers one by one and the rest together.
constexpr int kSeparateContactNumbers = 8;  // z = 0 .. 7, then z >= 8
// Fig. 4.7b: the distribution at this many checks, spread evenly in log step.
constexpr std::size_t kDistributionSnapshots = 7;

// timeseries/contact_numbers: (T, C, K) particles of component c with z
// contacts at check t, the last bin z >= K - 1.
struct ContactNumberSeries {
  std::vector<double> steps;
  std::size_t components = 0;
  std::size_t bins = 0;
  std::vector<std::int32_t> counts;  // row-major (t, c, z)
  double at(std::size_t t, std::size_t c, std::size_t z) const {
    return counts[(t * components + c) * bins + z];
  }
};

std::optional<ContactNumberSeries> read_contact_numbers(const fs::path& run) {
  const store::Hdf5Reader reader(run);
  if (!reader.has("timeseries/contact_numbers")) return std::nullopt;
  ContactNumberSeries s;
  s.steps = reader.read_doubles("timeseries/step");
  const auto shape = reader.shape("timeseries/contact_numbers");
  if (shape.size() != 3 || shape[0] != s.steps.size() || shape[2] < 2) return std::nullopt;
  s.components = shape[1];
  s.bins = shape[2];
  s.counts = reader.read_ints("timeseries/contact_numbers");
  return s;
}

// The figure of an adhesion run from before adhere version 6, which
// recorded no contact classes at its checks: not computed, and why.
Figure older_run(const std::string& name, const std::string& group, const std::string& title,
                 const std::string& thesis) {
  Figure f = not_computed(name, group, title, thesis, "adhere");
  f.missing_reason =
      "this adhesion run predates the per-check contact classes (adhere version 6): run it again";
  return f;
}

// Fig. 4.4: contacts small-small, small-large and large-large against step
// (left), and each over its largest value during adhesion (right).
Figure size_class_contacts(ReportSource& source, const SceneInfo& scene, const fs::path& run) {
  Figure f;
  f.name = fmt::format("scene-{}-adhesion-size-classes", scene.id);
  f.group = scene_group(scene);
  f.title = "Contacts between small and large particles during adhesion";
  f.thesis_figures = "Fig. 4.4";
  f.shows = scene_shows(scene);
  const store::Hdf5Reader reader(run);
  if (!reader.has("timeseries/contacts_small_small")) {
    return older_run(f.name, f.group, f.title, f.thesis_figures);
  }
  f.artifact_source = run_artifact_text(
      source, scene.id, "adhere",
      "timeseries/step, contacts_small_small, contacts_small_large, contacts_large_large");
  std::vector<std::string> names = {"step", "contacts_small_small", "contacts_small_large",
                                    "contacts_large_large"};
  std::vector<std::vector<double>> columns;
  for (const auto& name : names) columns.push_back(reader.read_doubles("timeseries/" + name));
  // Each count over its largest during adhesion, beside the counts, so that
  // the CSV holds what is drawn.
  for (std::size_t k = 1; k <= 3; ++k) {
    const double largest =
        columns[k].empty() ? 0.0 : *std::max_element(columns[k].begin(), columns[k].end());
    std::vector<double> scaled;
    for (double v : columns[k]) scaled.push_back(largest > 0 ? v / largest : std::nan(""));
    columns.push_back(std::move(scaled));
    names.push_back(names[k] + "_over_max");
  }
  f.data = numeric_table(names, columns);
  f.description =
      "Contacts (overlapping pairs, as in Z) between small particles (S-S), small and large "
      "(S-L) and large particles (L-L) at every check of the adhesion stage; small are the "
      "particles within the 95th percentile of diameter, large those above it (the split of "
      "table size_class_contacts). Left: the counts; right: each over its largest value during "
      "adhesion. Step + 1 on a log scale, so that step 0 (the compressed packing) is drawn.";
  f.width_px = 1100;
  f.height_px = 480;
  const std::string x = fmt::format("({} + 1)", col("step"));
  f.plot = fmt::format(
      "set multiplot layout 1,2\n"
      "set logscale x\nset autoscale xfix\nset xlabel 'step + 1 (log scale)'\nset format x '10^{{%L}}'\n"
      "set ylabel 'contacts'\nset yrange [0:*]\nset key top left\n"
      "plot DATA using {0}:{1} with linespoints ls 117 title 'S-S', \\\n"
      "  DATA using {0}:{2} with linespoints ls 116 title 'S-L', \\\n"
      "  DATA using {0}:{3} with linespoints ls 115 title 'L-L'\n"
      "set ylabel 'contacts / largest during adhesion'\nset yrange [0:1.05]\nset key bottom right\n"
      "plot DATA using {0}:{4} with linespoints ls 117 title 'S-S', \\\n"
      "  DATA using {0}:{5} with linespoints ls 116 title 'S-L', \\\n"
      "  DATA using {0}:{6} with linespoints ls 115 title 'L-L'\n"
      "unset multiplot\n",
      x, col("contacts_small_small"), col("contacts_small_large"), col("contacts_large_large"),
      col("contacts_small_small_over_max"), col("contacts_small_large_over_max"),
      col("contacts_large_large_over_max"));
  return f;
}

// Fig. 4.5: the share of all particles with z = 0, 1, ..., 7 contacts and
// with 8 or more, against step.
Figure contact_number_shares(ReportSource& source, const SceneInfo& scene,
                             const ContactNumberSeries& s) {
  Figure f;
  f.name = fmt::format("scene-{}-adhesion-contact-number-shares", scene.id);
  f.group = scene_group(scene);
  f.title = "Particles by contact number during adhesion";
  f.thesis_figures = "Fig. 4.5";
  f.shows = scene_shows(scene);
  f.artifact_source = run_artifact_text(source, scene.id, "adhere",
                                        "timeseries/step, contact_numbers summed over components");
  const int separate = std::min<int>(kSeparateContactNumbers, static_cast<int>(s.bins) - 1);
  std::vector<std::string> names = {"step"};
  for (int z = 0; z < separate; ++z) names.push_back(fmt::format("share_z{}", z));
  names.push_back(fmt::format("share_z{}_or_more", separate));
  std::vector<std::vector<double>> columns(names.size());
  columns[0] = s.steps;
  for (std::size_t t = 0; t < s.steps.size(); ++t) {
    std::vector<double> particles(separate + 1, 0.0);
    double total = 0.0;
    for (std::size_t c = 0; c < s.components; ++c) {
      for (std::size_t z = 0; z < s.bins; ++z) {
        particles[std::min<std::size_t>(z, separate)] += s.at(t, c, z);
        total += s.at(t, c, z);
      }
    }
    for (int k = 0; k <= separate; ++k) columns[k + 1].push_back(total > 0 ? particles[k] / total : 0.0);
  }
  f.data = numeric_table(names, columns);
  f.description = fmt::format(
      "Share of all particles with z contacts (overlapping pairs, as in Z) at every check of the "
      "adhesion stage, z = 0 to {0} and z >= {1} (colours from dark to light as z grows); step + 1 "
      "on a log scale, so that step 0 (the compressed packing) is drawn.",
      separate - 1, separate);
  std::string clauses;
  for (int k = 0; k <= separate; ++k) {
    const std::string title = k < separate ? fmt::format("z = {}", k) : fmt::format("z ≥ {}", k);
    clauses += fmt::format("{}DATA using ({} + 1):{} with linespoints lw 2 pt {} ps 0.7 "
                           "lc palette frac {:.3f} title {}",
                           k ? ", \\\n  " : "", col("step"), col(names[k + 1]), 4 + 2 * (k % 6),
                           separate > 0 ? 0.9 * k / separate : 0.0, gp_string(title));
  }
  f.width_px = 960;
  f.plot =
      "set logscale x\nset autoscale xfix\nset xlabel 'step + 1 (log scale)'\nset format x '10^{%L}'\n"
      "set ylabel 'share of particles'\nset yrange [0:*]\nunset colorbox\n"
      "set key outside right top\nplot " +
      clauses + "\n";
  return f;
}

// The checks Fig. 4.7b shows: all of them when there are few; otherwise
// the first (the compressed packing) and the others nearest to steps
// spread evenly in log step between the first check after it and the last.
std::vector<std::size_t> snapshot_checks(const std::vector<double>& steps) {
  std::vector<std::size_t> chosen;
  if (steps.size() <= kDistributionSnapshots) {
    for (std::size_t t = 0; t < steps.size(); ++t) chosen.push_back(t);
    return chosen;
  }
  chosen.push_back(0);
  const double lo = std::log10(steps[1] + 1), hi = std::log10(steps.back() + 1);
  for (std::size_t k = 0; k + 1 < kDistributionSnapshots; ++k) {
    const double target = lo + (hi - lo) * k / (kDistributionSnapshots - 2);
    std::size_t best = 1;
    for (std::size_t t = 2; t < steps.size(); ++t) {
      if (std::abs(std::log10(steps[t] + 1) - target) < std::abs(std::log10(steps[best] + 1) - target)) {
        best = t;
      }
    }
    if (std::find(chosen.begin(), chosen.end(), best) == chosen.end()) chosen.push_back(best);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

// Fig. 4.7b: the first component's contact-number distribution at up to
// seven checks of the adhesion stage.
Figure component_contact_numbers(ReportSource& source, const SceneInfo& scene,
                                 const ContactNumberSeries& s) {
  const auto& names = source.components();
  const std::string component = names.empty() ? "component 0" : names.front();
  Figure f;
  f.name = fmt::format("scene-{}-adhesion-contact-numbers-{}", scene.id, 0);
  f.group = scene_group(scene);
  f.title = "Contact numbers of " + component + " during adhesion";
  f.thesis_figures = "Fig. 4.7b";
  f.shows = scene_shows(scene);
  f.artifact_source = run_artifact_text(source, scene.id, "adhere",
                                        "timeseries/step, contact_numbers[:, 0, :]");
  const std::vector<std::size_t> checks = snapshot_checks(s.steps);
  // The x axis: to one past the largest z any shown check has particles at,
  // so that the last fall to zero is drawn (the open last bin is z >= K - 1).
  std::size_t z_end = 1;
  std::vector<std::vector<double>> columns;
  std::vector<double> z_values;
  for (std::size_t z = 0; z < s.bins; ++z) z_values.push_back(static_cast<double>(z));
  columns.push_back(z_values);
  std::vector<std::string> column_names = {"contacts"};
  for (std::size_t t : checks) {
    double total = 0.0;
    for (std::size_t z = 0; z < s.bins; ++z) total += s.at(t, 0, z);
    std::vector<double> share(s.bins, 0.0);
    for (std::size_t z = 0; z < s.bins; ++z) {
      share[z] = total > 0 ? s.at(t, 0, z) / total : 0.0;
      if (share[z] > 0) z_end = std::max(z_end, z);
    }
    columns.push_back(share);
    column_names.push_back(fmt::format("step_{:.0f}", s.steps[t]));
  }
  f.data = numeric_table(column_names, columns);
  f.description = fmt::format(
      "Share of {}'s particles (the recipe's first component, as component 1 of the thesis) "
      "with z contacts at {} checks of the adhesion stage (the first, and the others spread "
      "evenly in log step); colours "
      "from dark (the compressed packing) to light (the end). Contacts are overlapping pairs, "
      "as in Z; the last bin of the stored counts holds z >= {}.",
      component, checks.size(), s.bins - 1);
  std::string clauses;
  for (std::size_t k = 0; k < checks.size(); ++k) {
    clauses += fmt::format(
        "{}DATA using {}:{} with linespoints lw 2 pt 7 ps 0.8 lc palette frac {:.3f} title {}",
        k ? ", \\\n  " : "", col("contacts"), col(column_names[k + 1]),
        checks.size() > 1 ? 0.9 * k / (checks.size() - 1) : 0.0,
        gp_string(fmt::format("step {:.0f}", s.steps[checks[k]])));
  }
  f.plot = fmt::format(
               "set xlabel 'contact number z'\nset ylabel {} noenhanced\n"
               "set xrange [-0.5:{}.5]\nset xtics 1\nset yrange [0:*]\nunset colorbox\n"
               "set key top right\nplot ",
               gp_string("share of " + component + "'s particles"),
               std::min(z_end + 1, s.bins - 1)) +
           clauses + "\n";
  return f;
}

}  // namespace

std::vector<Figure> adhesion_figures(ReportSource& source, const SceneInfo& scene) {
  const std::string group = scene_group(scene);
  const std::string shares_name = fmt::format("scene-{}-adhesion-contact-number-shares", scene.id);
  const std::string component_name = fmt::format("scene-{}-adhesion-contact-numbers-0", scene.id);
  const char* shares_title = "Particles by contact number during adhesion";
  const char* component_title = "Contact numbers of the first component during adhesion";
  const auto run = source.artifact(scene.id, "adhere", "run.h5");
  if (!run) {
    return {not_computed(fmt::format("scene-{}-adhesion-size-classes", scene.id), group,
                         "Contacts between small and large particles during adhesion", "Fig. 4.4",
                         "adhere"),
            not_computed(shares_name, group, shares_title, "Fig. 4.5", "adhere"),
            not_computed(component_name, group, component_title, "Fig. 4.7b", "adhere")};
  }
  std::vector<Figure> figures = {size_class_contacts(source, scene, *run)};
  const auto series = read_contact_numbers(*run);
  if (series && series->components > 0) {
    figures.push_back(contact_number_shares(source, scene, *series));
    figures.push_back(component_contact_numbers(source, scene, *series));
  } else {
    figures.push_back(older_run(shares_name, group, shares_title, "Fig. 4.5"));
    figures.push_back(older_run(component_name, group, component_title, "Fig. 4.7b"));
  }
  return figures;
}

}  // namespace ppipe::report
