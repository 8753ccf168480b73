#include "stages/uniformity_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stages/geometry/concentric_shells.h"
#include "stages/packing_source.h"
#include "stages/particle_cell.h"
#include "stages/physics/content_uniformity.h"
#include "stages/physics/random_stream.h"
#include "stages/physics/sampling_statistics.h"
#include "stages/physics/sphere_intersection.h"

namespace ppipe::stages {

using ColumnType = ColumnSpec::Type;
using nlohmann::json;

namespace {

// Thesis Sec. 4.3: shells a tenth of the smallest particle diameter thick.
constexpr double kDefaultThicknessPerSmallestDiameter = 0.1;

// Per-radius statistics in the order of the HDF5 curve/ datasets.
const char* const kCurveColumns[] = {"mean_concentration", "p10_concentration",
                                     "p90_concentration",  "std_concentration",
                                     "cov",                "stange_cov",
                                     "hilden_cov",         "mean_fraction",
                                     "std_fraction",       "fraction_cov"};
constexpr int kCurveColumnCount = 10;
enum CurveColumn { kCov = 4, kStange = 5, kHilden = 6, kFractionCov = 9 };

// The solid volume of all components in each point's sphere of radius R_j,
// [j * points + m].
std::vector<double> solid_in_spheres(const geometry::ShellSamples& samples, std::size_t points,
                                     std::size_t shells, std::size_t component_count) {
  std::vector<double> solid(shells * points, 0.0);
  for (std::size_t j = 0; j < shells; ++j) {
    for (std::size_t m = 0; m < points; ++m) {
      for (std::size_t c = 0; c < component_count; ++c) solid[j * points + m] += samples.at(m, j, c);
    }
  }
  return solid;
}

// The volume fraction of component k in each point's sphere of radius R_j:
// V_k / (sum over components of V in that sphere), the quantity Stange's
// Eq. 2.25 describes (at fixed phi). A point whose sphere holds no solid has
// no fraction and is left out.
std::vector<double> sphere_fractions(const geometry::ShellSamples& samples,
                                     const std::vector<double>& solid, std::size_t points,
                                     std::size_t shell, std::size_t component) {
  std::vector<double> fractions;
  fractions.reserve(points);
  for (std::size_t m = 0; m < points; ++m) {
    const double total = solid[shell * points + m];
    if (total > 0.0) fractions.push_back(samples.at(m, shell, component) / total);
  }
  return fractions;
}

struct ShellPlan {
  double thickness = 0.0;
  std::size_t count = 0;
  double bound = 0.0;  // half the smallest perpendicular width
};

// The radii R_j = j dL from the section (docs/analysis.md, "uniformity").
ShellPlan plan_shells(const json& section, const geometry::PeriodicCell& cell,
                      double smallest_diameter) {
  ShellPlan plan;
  plan.bound = cell.max_sampling_radius();
  const double largest =
      section.at("max_radius").is_null() ? plan.bound : section.at("max_radius").get<double>();
  if (largest > plan.bound * (1.0 + 1e-12)) {
    throw StageFailure(fmt::format(
        "uniformity.max_radius = {} exceeds half the smallest cell width, {:.6g} (Eq. 3.5, "
        "corrected)", largest, plan.bound));
  }
  const bool count_given = !section.at("shell_count").is_null();
  if (!section.at("shell_thickness").is_null()) {
    plan.thickness = section.at("shell_thickness").get<double>();
  } else if (count_given) {
    plan.thickness = largest / section.at("shell_count").get<double>();
  } else {
    plan.thickness = kDefaultThicknessPerSmallestDiameter * smallest_diameter;
  }
  plan.count = count_given ? section.at("shell_count").get<std::size_t>()
                           : static_cast<std::size_t>(std::floor(largest / plan.thickness *
                                                                 (1.0 + 1e-12)));
  if (plan.count == 0) {
    throw StageFailure(fmt::format("uniformity: shell thickness {} is larger than the largest "
                                   "radius {}", plan.thickness, largest));
  }
  if (static_cast<double>(plan.count) * plan.thickness > plan.bound * (1.0 + 1e-12)) {
    throw StageFailure(fmt::format(
        "uniformity: {} shells of thickness {} reach beyond half the smallest cell width, "
        "{:.6g}", plan.count, plan.thickness, plan.bound));
  }
  return plan;
}

}  // namespace

UniformityStage::UniformityStage() {
  spec_.name = "uniformity";
  spec_.version = 2;  // 2: the volume fraction's COV beside the concentration's
  spec_.section = "uniformity";
  spec_.summary = "content uniformity by concentric shells, with Stange and Hilden estimates";
  spec_.inputs = {packing_input()};
  spec_.provides = {"uniformity"};
  spec_.uses_seed = true;
  spec_.params = {
      {.name = "points",
       .type = ParamType::Int,
       .default_value = 1000,
       .min = 2.0,
       .unit = "points",
       .doc = "random sampling points M (Sec. 4.3: 1000)"},
      {.name = "shell_thickness",
       .type = ParamType::Float,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "d_min",
       .doc = "dL; default a tenth of the smallest diameter (Sec. 4.3), or max_radius / "
              "shell_count when shell_count is given"},
      {.name = "shell_count",
       .type = ParamType::Int,
       .min = 1.0,
       .unit = "shells",
       .doc = "J; default as many shells of thickness dL as fit within max_radius"},
      {.name = "max_radius",
       .type = ParamType::Float,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "d_min",
       .doc = "largest sampling radius L; default and upper bound half the smallest "
              "perpendicular cell width (Eq. 3.5, corrected)"},
      {.name = "record_samples",
       .type = ParamType::Bool,
       .default_value = true,
       .doc = "store every point's solid volumes (M x J x K) in uniformity.h5"},
  };
  spec_.tables = {
      {"uniformity_curve",
       {{"component", ColumnType::Integer, "", "component (recipe order, from 0)"},
        {"name", ColumnType::Text, "", "component name"},
        {"shell", ColumnType::Integer, "", "j, from 1"},
        {"radius", ColumnType::Real, "d_min", "R_j = j dL"},
        {"sample_volume", ColumnType::Real, "d_min^3", "V_s = (4/3) pi R_j^3"},
        {"bulk_concentration", ColumnType::Real, "", "solid volume of k / cell volume"},
        {"mean_concentration", ColumnType::Real, "", "Eq. 3.7, mean over points of V_k / V_s"},
        {"p10_concentration", ColumnType::Real, "", "10th percentile over points"},
        {"p90_concentration", ColumnType::Real, "", "90th percentile over points"},
        {"std_concentration", ColumnType::Real, "", "Eq. 3.8 (divisor M - 1)"},
        {"cov", ColumnType::Real, "", "Eq. 3.9, std / mean (0 if the mean is 0)"},
        {"stange_cov", ColumnType::Real, "",
         "Eqs. 2.25-2.27 (corrected) for V_s: the COV of the volume fraction at fixed phi; "
         "compare with fraction_cov"},
        {"hilden_cov", ColumnType::Real, "",
         "Eqs. 2.29-2.30 for V_s: the COV of the concentration; compare with cov"},
        {"mean_fraction", ColumnType::Real, "",
         "mean over points of V_k / (solid volume of all components in the same sphere)"},
        {"std_fraction", ColumnType::Real, "", "its standard deviation (divisor M - 1)"},
        {"fraction_cov", ColumnType::Real, "",
         "std / mean of the volume fraction (0 if the mean is 0)"}},
       "concentric-shell content uniformity per component and radius"},
  };
}

StageResult UniformityStage::run(const StageContext& context) const {
  const json& section = context.params.at(spec_.section);
  const ParticleState state = read_packing(context.input("packing"));
  if (state.size() == 0) throw StageFailure("the packing holds no particles");
  const geometry::PeriodicCell cell = periodic_cell_of(state);
  const std::size_t k_count = state.component_names.size();
  const double smallest = *std::min_element(state.diameters.begin(), state.diameters.end());
  const ShellPlan shells = plan_shells(section, cell, smallest);

  geometry::ShellSamplingRequest request;
  request.shell_thickness = shells.thickness;
  request.shell_count = shells.count;
  physics::RandomStream stream(context.seed);
  const std::size_t point_count = section.at("points").get<std::size_t>();
  request.points.reserve(point_count);
  for (std::size_t m = 0; m < point_count; ++m) {
    const double s0 = stream.uniform01(), s1 = stream.uniform01(), s2 = stream.uniform01();
    request.points.push_back(cell.to_cartesian({s0, s1, s2}));
  }
  context.report_progress(fmt::format("sampling {} points x {} shells", point_count, shells.count));
  const std::vector<int> components(state.components.begin(), state.components.end());
  geometry::ShellSamples samples;
  try {
    samples = geometry::sample_concentric_shells(cell, state.positions, state.diameters,
                                                 components, k_count, request);
  } catch (const std::invalid_argument& e) {
    throw StageFailure(e.what());
  }

  // The analytic estimates describe the scene's own blend: unit density
  // (volume forms only), phi of the cell.
  physics::ParticleBlend blend{state.diameters, components, std::vector<double>(k_count, 1.0)};
  const physics::BlendMoments moments = physics::blend_moments(blend);
  const double phi = moments.solid_volume / cell.volume();
  const bool estimates = phi > 0.0 && phi <= 1.0;

  StageResult result;
  result.add("points", static_cast<double>(point_count), "points");
  result.add("shells", static_cast<double>(shells.count), "shells");
  result.add("shell_thickness", shells.thickness, "d_min");
  result.add("max_radius", shells.thickness * static_cast<double>(shells.count), "d_min");
  result.add("max_sampling_radius", shells.bound, "d_min");
  result.add("phi", phi);

  std::vector<double> radii(shells.count);
  std::vector<double> curve[kCurveColumnCount];
  std::vector<double> bulk(k_count, 0.0);
  std::vector<double> concentration(point_count);
  const std::vector<double> solid = solid_in_spheres(samples, point_count, shells.count, k_count);
  for (std::size_t k = 0; k < k_count; ++k) {
    const int component = static_cast<int>(k);
    const bool present = moments.components[k].particle_count > 0;
    bulk[k] = moments.components[k].solid_volume / cell.volume();
    double last[kCurveColumnCount] = {};
    for (std::size_t j = 0; j < shells.count; ++j) {
      const double radius = samples.radius(j);
      const double sample_volume = physics::sphere_volume(radius);
      radii[j] = radius;
      for (std::size_t m = 0; m < point_count; ++m) {
        concentration[m] = samples.at(m, j, k) / sample_volume;
      }
      const double mean = physics::sample_mean(concentration);
      const double std_dev = physics::sample_standard_deviation(concentration);
      std::sort(concentration.begin(), concentration.end());
      const double stange = present && estimates ? physics::stange_concentration_cov(
                                                       moments, component, sample_volume, phi)
                                                 : 0.0;
      const double hilden = present && estimates ? physics::hilden_concentration_cov(
                                                       moments, component, sample_volume, phi)
                                                 : 0.0;
      const std::vector<double> fractions =
          sphere_fractions(samples, solid, point_count, j, k);
      const double mean_fraction = fractions.empty() ? 0.0 : physics::sample_mean(fractions);
      const double std_fraction =
          fractions.size() < 2 ? 0.0 : physics::sample_standard_deviation(fractions);
      const double values[kCurveColumnCount] = {
          mean,
          physics::percentile_of_sorted(concentration, 10.0),
          physics::percentile_of_sorted(concentration, 90.0),
          std_dev,
          mean > 0.0 ? std_dev / mean : 0.0,
          stange,
          hilden,
          mean_fraction,
          std_fraction,
          mean_fraction > 0.0 ? std_fraction / mean_fraction : 0.0};
      for (int c = 0; c < kCurveColumnCount; ++c) {
        curve[c].push_back(values[c]);
        last[c] = values[c];
      }
      if (!present) continue;  // no rows for a component without particles
      result.add_row("uniformity_curve",
                     {component, state.component_names[k], j + 1, radius, sample_volume, bulk[k],
                      values[0], values[1], values[2], values[3], values[4], values[5],
                      values[6], values[7], values[8], values[9]});
    }
    if (!present) continue;
    result.add_component(component, "bulk_concentration", bulk[k]);
    result.add_component(component, "cov_at_max_radius", last[kCov]);
    result.add_component(component, "fraction_cov_at_max_radius", last[kFractionCov]);
    result.add_component(component, "stange_cov_at_max_radius", last[kStange]);
    result.add_component(component, "hilden_cov_at_max_radius", last[kHilden]);
    // The thesis's ratio (Fig. 4.17): Stange over the concentration's COV.
    result.add_component(component, "stange_to_measured_cov_at_max_radius",
                         last[kCov] > 0.0 ? last[kStange] / last[kCov] : 0.0);
    // Stange over the quantity it describes, the volume fraction's COV.
    result.add_component(component, "stange_to_fraction_cov_at_max_radius",
                         last[kFractionCov] > 0.0 ? last[kStange] / last[kFractionCov] : 0.0);
  }

  store::Hdf5Writer out(context.output_dir / "uniformity.h5", context.identity);
  const std::uint64_t m_count = point_count, j_count = shells.count, k = k_count;
  out.write("radii", radii, {j_count});
  std::vector<double> flat_points;
  for (const auto& p : request.points) flat_points.insert(flat_points.end(), p.begin(), p.end());
  out.write("points", flat_points, {m_count, 3});
  for (int c = 0; c < kCurveColumnCount; ++c) {
    out.write(std::string("curve/") + kCurveColumns[c], curve[c], {k, j_count});
  }
  out.write("curve/bulk_concentration", bulk, {k});
  if (section.at("record_samples").get<bool>()) {
    out.write("samples/solid_volume", samples.solid_volume, {m_count, j_count, k});
  }
  out.write_attribute("shell_thickness", shells.thickness);
  out.write_attribute("phi", phi);
  out.close();
  return result;
}

}  // namespace ppipe::stages
