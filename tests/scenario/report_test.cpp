// `ppipe report` through the real binary on the fixture campaign
// (tests/scenario/report_support.h): every figure family is drawn, at the
// size the page says, as a PNG and an SVG that parses and carries its axis
// labels and legend; the numbers beside each figure are what a direct
// query (or a direct read of the stored file) gives; missing data are
// "not computed"; and nothing in the store changes.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "store/hdf5_artifact.h"
#include "tests/scenario/report_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

// The report of the fixture campaign (written once, shared by the tests).
class ReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fixture_ = new ReportFixture(report_fixture()); }
  static void TearDownTestSuite() { delete fixture_; }
  static fs::path dir() { return fixture_->report; }
  static fs::path store() { return fixture_->store; }
  static std::string csv(const std::string& name) { return read_file_text(dir() / (name + ".csv")); }

  static ReportFixture* fixture_;
};

ReportFixture* ReportTest::fixture_ = nullptr;

// The figure families and, for each, texts its SVG must hold (axis labels,
// legend entries; enhanced text joins sub- and superscripts to the text).
const std::map<std::string, std::vector<std::string>> kFigures = {
    {"scene-1-diameter-distributions", {"diameter d", "probability density", "API", "filler"}},
    {"scene-1-compression-phi-z", {"packing fraction", "coordination number", "Z = 6 (isostatic)", "step"}},
    {"scene-1-compression-exit-criteria", {"Cundall parameter C", "pressure ratio PR", "C tolerance 0.01", "PR tolerance 0.001", "criterion value"}},
    {"scene-1-adhesion-contacts", {"mean coordination number Z", "share of non-rattlers", "from the check before", "tolerance 0.01"}},
    {"scene-1-adhesion-size-classes", {"contacts", "S-S", "S-L", "L-L", "contacts / largest during adhesion", "step + 1"}},
    {"scene-1-adhesion-contact-number-shares", {"share of particles", "z = 0", "z = 7", "z ≥ 8", "step + 1"}},
    {"scene-1-adhesion-contact-numbers-0", {"contact number z", "share of API's particles", "step 0"}},
    {"scene-1-relative-overlaps", {"relative overlap", "share of contacts", "largest:"}},
    {"scene-1-relative-overlap-radius", {"particle radius r", "largest relative overlap", "API", "filler"}},
    {"scene-1-coordination-matrix", {"particles of component i", "contacts with particles of component j", "API", "filler"}},
    {"scene-1-contact-numbers", {"contact number z", "share of the component's particles", "API", "filler"}},
    {"scene-1-content-uniformity", {"sampling radius r", "concentration / bulk", "COV", "Stange", "Hilden", "concentric shells", "concentric shells, volume fraction"}},
    {"scene-1-local-packing", {"local packing fraction", "share of particles", "all", "API", "filler"}},
    {"campaign-master-curve", {"normalised area A", "normalised volume A", "specific volume e", "target_n=30", "target_n=45"}},
    {"group-1-master-curve", {"normalised area A", "normalised volume A", "specific volume e", "rep 1 (scene 1)", "rep 3 (scene"}},
    {"group-1-content-uniformity", {"sampling radius r", "concentration / bulk", "mean over 3 replicates", "COV", "concentric shells, range over replicates", "Stange", "Hilden"}},
    {"campaign-sweep-sampling-target-n", {"sampling.target_n (particles)", "packing fraction", "coordination number Z", "LMPM, size bins"}},
    {"campaign-sigma-phi-against-n", {"number of particles N", "standard deviation", "simulations, 95 % interval", "LMPM, component means", "master curve"}},
    {"campaign-sigma-phi-extrapolation", {"number of particles N", "standard deviation", "simulations, 95 % interval (b = ", "LMPM, component means (b = ", "master curve (b = ", "95 % interval", "A N", "largest simulated N", "at N = "}},
    {"campaign-dstar-sigma", {"number of particles N", "standard deviation of", "95 % interval", "mean and std over realisations"}},
    {"campaign-dstar-distribution", {"d*", "probability density", "normal ("}},
    {"campaign-lmpm-residuals", {"simulated packing fraction", "LMPM, component means", "LMPM, size bins"}},
    {"campaign-lmpm-error-curve", {"initial porosity", "RMS, component means", "max |error|, size bins"}},
};

TEST_F(ReportTest, WritesEveryFigureAsPngAndSvgOfThePagesSize) {
  const std::string html = read_file_text(dir() / "index.html");
  const auto images = page_images(html);
  for (const auto& [name, texts] : kFigures) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(images.count(name)) << "not on the page";
    const auto [width, height] = images.at(name);
    EXPECT_GE(width, 300);
    EXPECT_GE(height, 300);
    const auto png = png_size(dir() / (name + ".png"));
    EXPECT_EQ(png.first, static_cast<std::uint32_t>(width));
    EXPECT_EQ(png.second, static_cast<std::uint32_t>(height));
    EXPECT_GT(fs::file_size(dir() / (name + ".png")), 5000u);  // more than an empty frame
    const SvgContent svg = read_svg(dir() / (name + ".svg"));
    ASSERT_TRUE(svg.parsed);
    EXPECT_EQ(svg.width, std::to_string(width));
    EXPECT_EQ(svg.height, std::to_string(height));
    for (const auto& text : texts) EXPECT_TRUE(svg.has_text(text)) << "no text '" << text << "'";
    EXPECT_TRUE(fs::exists(dir() / (name + ".gp")));
  }
  EXPECT_EQ(images.size(), kFigures.size()) << "a figure the test does not know";
  EXPECT_EQ(html.find("not computed"), std::string::npos);
}

TEST_F(ReportTest, CaptionsNameTheThesisFigureTheScenesAndTheSql) {
  const std::string html = read_file_text(dir() / "index.html");
  for (const char* text : {"corresponds to thesis Fig. 4.2)", "corresponds to thesis Fig. 4.8)",
                           "corresponds to thesis Fig. 4.13)", "corresponds to thesis Fig. 4.15)", "Shows: scene 1 (",
                           "SELECT component_i, name_i, component_j"}) {
    EXPECT_NE(html.find(text), std::string::npos) << text;
  }
  // Offline: nothing from elsewhere.
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

// One test per figure family: the CSV beside the figure is what a direct
// query of the same data gives.
TEST_F(ReportTest, CoordinationMatrixCsvIsTheTable) {
  EXPECT_EQ(csv("scene-1-coordination-matrix"),
            query_csv(store(), "SELECT component_i, name_i, component_j, name_j, particles_i, contacts, "
                               "coordination FROM coordination_matrix WHERE scene_id = 1 "
                               "ORDER BY component_i, component_j"));
}

TEST_F(ReportTest, ContactNumberCsvIsTheTable) {
  EXPECT_EQ(csv("scene-1-contact-numbers"),
            query_csv(store(), "SELECT component, name, contacts, particles, fraction FROM "
                               "contact_number_distribution WHERE scene_id = 1 ORDER BY component, contacts"));
}

TEST_F(ReportTest, UniformityCsvIsTheTable) {
  EXPECT_EQ(csv("scene-1-content-uniformity"),
            query_csv(store(), "SELECT component, name, shell, radius, bulk_concentration, "
                               "mean_concentration, p10_concentration, p90_concentration, cov, "
                               "fraction_cov, stange_cov, hilden_cov FROM uniformity_curve "
                               "WHERE scene_id = 1 "
                               "ORDER BY component, shell"));
}

TEST_F(ReportTest, LocalPackingCsvIsTheTable) {
  EXPECT_EQ(csv("scene-1-local-packing"),
            query_csv(store(), "SELECT component, name, bin, lower, upper, particles, fraction FROM "
                               "local_packing_histogram WHERE scene_id = 1 ORDER BY component, bin"));
}

TEST_F(ReportTest, MasterCurveCsvIsTheTableOfEveryScene) {
  EXPECT_EQ(csv("campaign-master-curve"),
            query_csv(store(), "SELECT scene_id, bin, particles, mean_diameter, normalised_area, "
                               "normalised_volume, specific_volume, specific_volume_std FROM "
                               "master_curve_bins WHERE scene_id IN (1, 2, 3, 4, 5, 6) ORDER BY scene_id, bin"));
}

TEST_F(ReportTest, SweepCsvIsTheEnsembleMeans) {
  // Only the columns a reader checks by hand: value, quantity, mean, interval.
  const std::string direct = query_csv(
      store(), "SELECT json_extract(point, '$.\"sampling.target_n\"') AS swept_value, "
               "CASE json_extract(point, '$.\"sampling.target_n\"') WHEN 30 THEN 1 ELSE 2 END AS value_index, "
               "1 AS series, "
               "'{}' AS other_swept, source, quantity, replicates, excluded, mean, mean_ci_low, "
               "mean_ci_high, std FROM ensemble_stats WHERE component IS NULL AND "
               "(source, quantity) IN (VALUES ('packing', 'phi'), ('packing', 'Z'), ('packing', 'Z_nr'), "
               "('packing', 'rattler_fraction'), ('lmpm', 'phi_lmpm_components'), "
               "('lmpm', 'phi_lmpm_bins')) ORDER BY source, quantity, swept_value");
  EXPECT_EQ(csv("campaign-sweep-sampling-target-n"), direct);
}

TEST_F(ReportTest, VariabilityCsvIsTheTable) {
  EXPECT_EQ(csv("campaign-sigma-phi-against-n"),
            query_csv(store(), "SELECT point, 1 AS blend, n_particles, replicates, excluded, phi_mean, "
                               "sigma_sim, sigma_sim_ci_low, sigma_sim_ci_high, sqrt_n_sigma_sim, "
                               "sigma_lmpm, sigma_lmpm_bins, sigma_mc, dn_over_sqrt_n, power_law_sigma "
                               "FROM variability ORDER BY n_particles"));
  EXPECT_EQ(csv("campaign-dstar-sigma"),
            query_csv(store(), "SELECT point, 1 AS blend, n_particles, replicates, sigma_sim, "
                               "sigma_sim_ci_low, sigma_sim_ci_high, dstar_sigma_lmpm, "
                               "dstar_sigma_lmpm_mean, dstar_sigma_lmpm_std, dn_over_sqrt_n "
                               "FROM variability ORDER BY n_particles"));
  EXPECT_EQ(csv("campaign-dstar-distribution"),
            query_csv(store(), "SELECT point, classes, realisation, d_star FROM variability_dstar "
                               "ORDER BY point, classes, realisation"));
}

// The columns of a CSV the report wrote (numbers only, header skipped).
std::vector<std::vector<double>> csv_numbers(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    // A text field (a component's name) reads as NaN, as an empty one.
    while (std::getline(fields, field, ',')) {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      row.push_back(field.empty() || *end != '\0' ? NAN : value);
    }
    rows.push_back(row);
  }
  return rows;
}

// The replicates of scene 1's sweep point, found from the scenes table.
const char* kGroupOfScene1 =
    "(SELECT scene_id FROM scenes WHERE active = 1 AND point_json = "
    "(SELECT point_json FROM scenes WHERE scene_id = 1))";

TEST_F(ReportTest, GroupMasterCurveCsvIsTheTableOfTheReplicates) {
  EXPECT_EQ(query_csv(store(), std::string("SELECT COUNT(*) AS n FROM scenes WHERE scene_id IN ") + kGroupOfScene1),
            "n\n3\n");
  EXPECT_EQ(csv("group-1-master-curve"),
            query_csv(store(), std::string("SELECT scene_id, bin, particles, mean_diameter, normalised_area, "
                                           "normalised_volume, specific_volume, specific_volume_std FROM "
                                           "master_curve_bins WHERE scene_id IN ") +
                                   kGroupOfScene1 + " ORDER BY scene_id, bin"));
}

TEST_F(ReportTest, GroupUniformityCsvIsTheReplicatesMean) {
  // Each replicate's ratio to its bulk concentration, then the mean over
  // the shells all three replicates have.
  EXPECT_EQ(csv("group-1-content-uniformity"),
            query_csv(store(), std::string("SELECT component, name, shell, AVG(radius) AS radius, "
                                           "COUNT(*) AS replicates, "
                                           "AVG(mean_concentration / bulk_concentration) AS mean_over_bulk, "
                                           "AVG(p10_concentration / bulk_concentration) AS p10_over_bulk, "
                                           "AVG(p90_concentration / bulk_concentration) AS p90_over_bulk, "
                                           "AVG(cov) AS cov, MIN(cov) AS cov_min, MAX(cov) AS cov_max, "
                                           "AVG(fraction_cov) AS fraction_cov, AVG(stange_cov) AS stange_cov, "
                                           "AVG(hilden_cov) AS hilden_cov FROM uniformity_curve WHERE scene_id IN ") +
                                   kGroupOfScene1 + " GROUP BY component, name, shell HAVING COUNT(*) = 3 "
                                   "ORDER BY component, shell"));
  // Every shell every replicate has is there (none dropped, none of fewer).
  const auto rows = csv_numbers(csv("group-1-content-uniformity"));
  const std::string shells = query_csv(
      store(), std::string("SELECT COUNT(*) AS n FROM (SELECT component, shell FROM uniformity_curve WHERE "
                           "scene_id IN ") + kGroupOfScene1 + " GROUP BY component, shell HAVING COUNT(*) = 3)");
  EXPECT_EQ(shells, "n\n" + std::to_string(rows.size()) + "\n");
  for (const auto& row : rows) {
    EXPECT_EQ(row[4], 3.0);
    EXPECT_LE(row[9], row[8]);  // smallest replicate's COV <= mean <= largest
    EXPECT_LE(row[8], row[10]);
  }
}

// Fig. 4.15: the spreads at the simulated N are the table's; the lines
// beyond them are the stored fits, d_n / sqrt(N) and A N^b, and the marked
// N of the target spread is (d_n / target)^2.
TEST_F(ReportTest, ExtrapolationDrawsTheStoredFits) {
  // The simulated N, then the N the models were resampled at beyond them
  // (default: 3 points up to 10 times the largest, N = 45: 97, 209, 450).
  EXPECT_EQ(csv("campaign-sigma-phi-extrapolation"),
            query_csv(store(), "SELECT point, 1 AS blend, n_particles, 1 AS simulated, replicates, "
                               "sigma_sim, sigma_sim_ci_low, sigma_sim_ci_high, sigma_lmpm, "
                               "sigma_lmpm_bins, sigma_mc, dstar_sigma_lmpm FROM variability "
                               "UNION ALL SELECT point, 1, n_particles, 0, NULL, NULL, NULL, NULL, "
                               "sigma_lmpm, sigma_lmpm_bins, sigma_mc, dstar_sigma_lmpm "
                               "FROM variability_extrapolation ORDER BY n_particles"));
  const auto resampled = csv_numbers(query_csv(
      store(), "SELECT n_particles, sigma_lmpm FROM variability_extrapolation ORDER BY n_particles"));
  ASSERT_EQ(resampled.size(), 3u);
  EXPECT_EQ(resampled[0][0], 97);
  EXPECT_EQ(resampled[2][0], 450);
  const auto fits = csv_numbers(query_csv(
      store(), "SELECT MAX(CASE name WHEN 'd_n' THEN value END), MAX(CASE name WHEN 'prefactor' THEN value END), "
               "MAX(CASE name WHEN 'exponent' THEN value END), MAX(CASE name WHEN 'target_sigma_phi' THEN value END), "
               "MAX(CASE name WHEN 'n_for_target_sigma' THEN value END) FROM results WHERE stage = 'variability'"));
  ASSERT_EQ(fits.size(), 1u);
  const double d_n = fits[0][0], prefactor = fits[0][1], exponent = fits[0][2], target = fits[0][3];
  ASSERT_GT(d_n, 0);
  const double n_target = (d_n / target) * (d_n / target);
  EXPECT_NEAR(fits[0][4], n_target, 1e-9 * n_target);
  const std::string script = read_file_text(dir() / "campaign-sigma-phi-extrapolation.gp");
  char expected[128];
  std::snprintf(expected, sizeof expected, "(%.10g/sqrt($1))", d_n);
  EXPECT_NE(script.find(expected), std::string::npos) << expected;
  std::snprintf(expected, sizeof expected, "(%.10g*$1**(%.10g))", prefactor, exponent);
  EXPECT_NE(script.find(expected), std::string::npos) << expected;
  const SvgContent svg = read_svg(dir() / "campaign-sigma-phi-extrapolation.svg");
  std::snprintf(expected, sizeof expected, "at N = %.0f", n_target);
  EXPECT_TRUE(svg.has_text(expected)) << expected;
}

TEST_F(ReportTest, LmpmFitCsvIsTheTables) {
  EXPECT_EQ(csv("campaign-lmpm-residuals"),
            query_csv(store(), "SELECT classes, point, replicate, n_particles, phi, phi_lmpm, residual "
                               "FROM lmpm_fit_residuals ORDER BY classes, phi_lmpm"));
  EXPECT_EQ(csv("campaign-lmpm-error-curve"),
            query_csv(store(), "SELECT classes, n0, mean_residual, rms_residual, max_abs_residual "
                               "FROM lmpm_fit_curve ORDER BY classes, n0"));
}

fs::path object_file(const fs::path& store, int scene, const std::string& stage, const std::string& file) {
  std::string key = query_csv(store, "SELECT key FROM scene_stages WHERE scene_id = " +
                                         std::to_string(scene) + " AND stage = '" + stage + "'");
  key = key.substr(key.find('\n') + 1, 32);
  return store / "objects" / key.substr(0, 2) / key / file;
}

TEST_F(ReportTest, TimeSeriesCsvIsTheStoredRun) {
  const store::Hdf5Reader run(object_file(store(), 1, "compress", "run.h5"));
  const auto rows = csv_numbers(csv("scene-1-compression-phi-z"));
  const auto step = run.read_doubles("timeseries/step");
  const auto phi = run.read_doubles("timeseries/packing_fraction");
  const auto z_nr = run.read_doubles("timeseries/nonrattler_coordination");
  ASSERT_EQ(rows.size(), step.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], step[i]);
    EXPECT_EQ(rows[i][1], phi[i]);
    EXPECT_EQ(rows[i][3], z_nr[i]);
  }
  const auto criteria = csv_numbers(csv("scene-1-compression-exit-criteria"));
  const auto cundall = run.read_doubles("timeseries/cundall");
  ASSERT_EQ(criteria.size(), cundall.size());
  // A value that is not finite (C is infinite before the first contact) is
  // an empty field, as SQL's NULL.
  for (std::size_t i = 0; i < criteria.size(); ++i) {
    if (std::isfinite(cundall[i])) EXPECT_EQ(criteria[i][1], cundall[i]);
    else EXPECT_TRUE(std::isnan(criteria[i][1]));
  }
}

TEST_F(ReportTest, DiameterHistogramCountsEveryParticleOfItsComponent) {
  const auto rows = csv_numbers(csv("scene-1-diameter-distributions"));
  std::map<int, double> counted, density_integral;
  for (const auto& row : rows) {
    counted[static_cast<int>(row[0])] += row[3];
    density_integral[static_cast<int>(row[0])] += row[4] * (row[2] - row[1]);
  }
  const std::string n = query_csv(store(), "SELECT component, value FROM component_results WHERE "
                                           "scene_id = 1 AND stage = 'sample' AND name = 'n' ORDER BY component");
  EXPECT_EQ(n, "component,value\n0," + std::to_string(static_cast<int>(counted[0])) + "\n1," +
                   std::to_string(static_cast<int>(counted[1])) + "\n");
  for (const auto& [component, integral] : density_integral) EXPECT_NEAR(integral, 1.0, 1e-9);
}

// Figs. 4.4, 4.5, 4.7b: the CSVs are the per-check counts of adhere's
// run.h5, and the last check agrees with what stage coordination counts of
// the final packing on its own (size_class_contacts, contact_number_distribution).
TEST_F(ReportTest, AdhesionContactClassesAreTheRunsCountsAndEndAtTheCoordinationTables) {
  const store::Hdf5Reader run(object_file(store(), 1, "adhere", "run.h5"));
  const auto steps = run.read_doubles("timeseries/step");
  const auto small_large = run.read_doubles("timeseries/contacts_small_large");
  const auto classes = csv_numbers(csv("scene-1-adhesion-size-classes"));
  ASSERT_EQ(classes.size(), steps.size());
  double largest = 0;
  for (double v : small_large) largest = std::max(largest, v);
  for (std::size_t t = 0; t < steps.size(); ++t) {
    EXPECT_EQ(classes[t][0], steps[t]);
    EXPECT_EQ(classes[t][2], small_large[t]);
    EXPECT_NEAR(classes[t][5], small_large[t] / largest, 1e-12);
  }
  // Fig. 4.6: the non-rattler share and its change from the check before.
  const auto rattlers = run.read_doubles("timeseries/rattler_fraction");
  const auto development = csv_numbers(csv("scene-1-adhesion-contacts"));
  ASSERT_EQ(development.size(), steps.size());
  for (std::size_t t = 0; t < steps.size(); ++t) {
    EXPECT_NEAR(development[t][2], 1.0 - rattlers[t], 1e-15);
    if (t > 0) {
      EXPECT_NEAR(development[t][3], std::abs(rattlers[t] - rattlers[t - 1]), 1e-15);
    }
  }
  // The final state, counted by stage coordination from particles.h5 and
  // stage packing's contact list (split at its default 95th percentile).
  const auto final_classes = csv_numbers(query_csv(
      store(), "SELECT contacts FROM size_class_contacts WHERE scene_id = 1 AND class_i <= class_j "
               "ORDER BY class_i = 'large', class_j = 'large'"));
  ASSERT_EQ(final_classes.size(), 3u);  // small-small, small-large, large-large
  for (int k = 0; k < 3; ++k) EXPECT_EQ(classes.back()[1 + k], final_classes[k][0]) << k;

  // Fig. 4.5: shares of all particles; every row sums to 1, and the last
  // row's z = 0 share is the coordination stage's zero-contact count over N.
  const auto shares = csv_numbers(csv("scene-1-adhesion-contact-number-shares"));
  ASSERT_EQ(shares.size(), steps.size());
  for (const auto& row : shares) {
    double sum = 0;
    for (std::size_t k = 1; k < row.size(); ++k) sum += row[k];
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  const auto zero = csv_numbers(query_csv(
      store(), "SELECT SUM(CASE WHEN contacts = 0 THEN particles ELSE 0 END) * 1.0 / SUM(particles) "
               "FROM contact_number_distribution WHERE scene_id = 1"));
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_NEAR(shares.back()[1], zero[0][0], 1e-12);

  // Fig. 4.7b: the first component's distribution; the last check drawn is
  // the end of the run, and equals the coordination stage's fractions.
  const auto distribution = csv_numbers(csv("scene-1-adhesion-contact-numbers-0"));
  const auto final_fractions = csv_numbers(query_csv(
      store(), "SELECT contacts, fraction FROM contact_number_distribution WHERE scene_id = 1 AND "
               "component = 0 ORDER BY contacts"));
  ASSERT_FALSE(final_fractions.empty());
  EXPECT_NE(read_file_text(dir() / "scene-1-adhesion-contact-numbers-0.csv")
                .find(fmt::format("step_{:.0f}", steps.back())),
            std::string::npos);
  for (const auto& row : final_fractions) {
    const auto z = static_cast<std::size_t>(row[0]);
    ASSERT_LT(z, distribution.size());
    EXPECT_NEAR(distribution[z].back(), row[1], 1e-12) << "z = " << z;
  }
}

TEST_F(ReportTest, OverlapHistogramCountsTheStoredContacts) {
  const store::Hdf5Reader run(object_file(store(), 1, "adhere", "run.h5"));
  const auto overlap = run.read_doubles("contacts/overlap");
  double counted = 0;
  for (const auto& row : csv_numbers(csv("scene-1-relative-overlaps"))) counted += row[2];
  EXPECT_EQ(counted, static_cast<double>(overlap.size()));
}

TEST_F(ReportTest, WritesNothingIntoTheStore) {
  // On a copy, so that no other test's run on the fixture store can change it meanwhile.
  TempDir copy;
  fs::copy(store(), copy / "store", fs::copy_options::recursive);
  const auto snapshot = [&] {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(copy / "store")) {
      files[entry.path().string()] = entry.is_regular_file() ? read_file_text(entry.path()) : "(folder)";
    }
    return files;
  };
  const auto before = snapshot();
  const auto result = ppipe({"report", (copy / "store").string(), "-o", (copy / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(snapshot() == before) << "the store changed";
  EXPECT_TRUE(fs::exists(copy / "out" / "index.html"));
}

TEST(Report, MissingDataAreNotComputedNeverAnError) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));  // sample and place only
  ASSERT_EQ(ppipe({"run", recipe.string(), "-q"}).exit_code, 0);
  const auto result = ppipe({"report", recipe.string(), "-o", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("not computed"), std::string::npos) << result.out;
  const std::string html = read_file_text(dir / "out" / "index.html");
  for (const char* output : {"compress", "adhere", "coordination", "uniformity", "local_packing",
                             "master_curve", "ensemble", "variability", "lmpm_fit"}) {
    EXPECT_NE(html.find(std::string("not computed: add ") + output + " to outputs"), std::string::npos)
        << output;
  }
  EXPECT_EQ(png_size(dir / "out" / "scene-1-diameter-distributions.png").first, 900u);
  EXPECT_FALSE(fs::exists(dir / "out" / "scene-1-coordination-matrix.png"));
}

TEST(Report, GroupFiguresWithoutTheirDataAreNotComputed) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(2, 100));  // sample and place only, 2 replicates
  ASSERT_EQ(ppipe({"run", recipe.string(), "-q"}).exit_code, 0);
  const auto result = ppipe({"report", recipe.string(), "-o", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string html = read_file_text(dir / "out" / "index.html");
  EXPECT_NE(html.find("Packing group of scene 1"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out" / "group-1-master-curve.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / "group-1-content-uniformity.png"));
  // One replicate: no group beside the scene.
  TempDir single;
  const auto one = write_recipe(single, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", one.string(), "-q"}).exit_code, 0);
  ASSERT_EQ(ppipe({"report", one.string(), "-o", (single / "out").string()}).exit_code, 0);
  EXPECT_EQ(read_file_text(single / "out" / "index.html").find("Packing group"), std::string::npos);
}

TEST(Report, BadArgumentsExitTwoWithOneLine) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string(), "-q"}).exit_code, 0);
  const auto store = dir / ".ppipe";
  auto result = ppipe({"report", store.string(), "--campaign", "nope", "-o", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("no campaign 'nope' in the store (it holds: scenario)"), std::string::npos) << result.err;
  result = ppipe({"report", recipe.string(), "--scene", "99", "-o", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("scene 99 is not an active scene of campaign scenario"), std::string::npos) << result.err;
  result = ppipe({"report", recipe.string(), "-o", (store / "figures").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("is inside the store"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(store / "figures"));
  result = ppipe({"report", (dir / "missing").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 2);
}

}  // namespace
}  // namespace ppipe::testing
