#include "stages/local_packing_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stages/packing_source.h"
#include "stages/particle_cell.h"
#include "stages/physics/sampling_statistics.h"
#include "stages/voronoi_artifact.h"

namespace ppipe::stages {

using ColumnType = ColumnSpec::Type;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Local packing fractions of one group of particles (a component, or all).
struct LocalPackingGroup {
  std::vector<double> phi;      // particles with a cell
  std::vector<double> weight;   // their d^3
  double particle_volume = 0.0;  // all particles of the group, empty cells included
  double cell_volume = 0.0;
  std::size_t empty_cells = 0;
};

// Counts per bin on [0, 1) plus one overflow bin for phi >= 1, and the
// d^3-weighted fractions.
struct Histogram {
  std::vector<double> particles;
  std::vector<double> volume_weighted_fraction;
};

Histogram histogram_of(const LocalPackingGroup& group, std::size_t bins) {
  Histogram h;
  h.particles = physics::equal_width_histogram(group.phi, 0.0, 1.0, bins);
  std::vector<double> weighted = physics::equal_width_histogram(group.phi, 0.0, 1.0, bins,
                                                                group.weight);
  double above = 0.0, weight_above = 0.0, weight_total = 0.0;
  for (std::size_t i = 0; i < group.phi.size(); ++i) {
    weight_total += group.weight[i];
    if (group.phi[i] >= 1.0) {
      above += 1.0;
      weight_above += group.weight[i];
    }
  }
  h.particles.push_back(above);
  weighted.push_back(weight_above);
  for (double& w : weighted) w = weight_total > 0.0 ? w / weight_total : 0.0;
  h.volume_weighted_fraction = std::move(weighted);
  return h;
}

double weighted_mean(const std::vector<double>& x, const std::vector<double>& w) {
  double sum = 0.0, weights = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sum += w[i] * x[i];
    weights += w[i];
  }
  return weights > 0.0 ? sum / weights : 0.0;
}

}  // namespace

LocalPackingStage::LocalPackingStage() {
  spec_.name = "local_packing";
  spec_.version = 1;
  spec_.section = "local_packing";
  spec_.summary = "per-particle solid volume over Voronoi cell volume, and its distribution";
  spec_.inputs = {packing_input(), "tessellate"};
  spec_.provides = {"local_packing"};
  spec_.params = {
      {.name = "histogram_bins",
       .type = ParamType::Int,
       .default_value = 50,
       .min = 1.0,
       .max = 100000.0,
       .unit = "bins",
       .doc = "equal-width bins of the local packing fraction on [0, 1), plus one for phi_i >= 1"},
  };
  spec_.tables = {
      {"local_packing_histogram",
       {{"component", ColumnType::Integer, "", "component (recipe order, from 0); -1: all"},
        {"name", ColumnType::Text, "", "component name; 'all' for all components"},
        {"bin", ColumnType::Integer, "", "bin index from 0; the last bin holds phi_i >= 1"},
        {"lower", ColumnType::Real, "", "lower edge of the bin"},
        {"upper", ColumnType::Real, "",
         "upper edge (excluded); for the last bin the largest phi_i, at least 1"},
        {"particles", ColumnType::Integer, "particles", "particles with phi_i in the bin"},
        {"fraction", ColumnType::Real, "", "particles / particles of the group with a cell"},
        {"volume_weighted_fraction", ColumnType::Real, "",
         "share of the group's particle volume (d^3) in the bin"}},
       "distribution of the local packing fraction phi_i = V_particle / V_cell"},
  };
}

StageResult LocalPackingStage::run(const StageContext& context) const {
  const auto& section = context.params.at(spec_.section);
  const std::size_t bins = section.at("histogram_bins").get<std::size_t>();
  const TessellatedPacking packing = read_tessellated_packing(context);
  const ParticleState& state = packing.state;
  const std::vector<double>& cells = packing.cell_volumes;
  const std::size_t k_count = state.component_names.size();

  // groups[k] per component, groups[K] for all particles.
  std::vector<LocalPackingGroup> groups(k_count + 1);
  std::vector<double> local(state.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < state.size(); ++i) {
    const double d3 = state.diameters[i] * state.diameters[i] * state.diameters[i];
    const double v = kPi / 6.0 * d3;
    for (LocalPackingGroup* g : {&groups[state.components[i]], &groups[k_count]}) {
      g->particle_volume += v;
      g->cell_volume += cells[i];
      if (cells[i] > 0.0) {
        g->phi.push_back(v / cells[i]);
        g->weight.push_back(d3);
      } else {
        ++g->empty_cells;
      }
    }
    if (cells[i] > 0.0) local[i] = v / cells[i];
  }

  StageResult result;
  std::vector<double> lower(bins + 1), upper(bins + 1), counts_flat, weighted_flat;
  double largest = 1.0;
  for (double phi : groups[k_count].phi) largest = std::max(largest, phi);
  for (std::size_t b = 0; b <= bins; ++b) {
    lower[b] = b < bins ? static_cast<double>(b) / bins : 1.0;
    upper[b] = b < bins ? static_cast<double>(b + 1) / bins : largest;
  }
  for (std::size_t g = 0; g <= k_count; ++g) {
    const LocalPackingGroup& group = groups[g];
    const bool all = g == k_count;
    const int component = all ? -1 : static_cast<int>(g);
    const std::string name = all ? "all" : state.component_names[g];
    const double with_cell = static_cast<double>(group.phi.size());
    const Histogram h = histogram_of(group, bins);
    for (std::size_t b = 0; b <= bins; ++b) {
      result.add_row("local_packing_histogram",
                     {component, name, b, lower[b], upper[b],
                      static_cast<std::uint64_t>(h.particles[b]),
                      with_cell > 0 ? h.particles[b] / with_cell : 0.0,
                      h.volume_weighted_fraction[b]});
    }
    counts_flat.insert(counts_flat.end(), h.particles.begin(), h.particles.end());
    weighted_flat.insert(weighted_flat.end(), h.volume_weighted_fraction.begin(),
                         h.volume_weighted_fraction.end());

    const double mean = physics::sample_mean(group.phi);
    const double std_dev = physics::sample_standard_deviation(group.phi);
    const double volume_weighted = weighted_mean(group.phi, group.weight);
    const double cell_phi = group.cell_volume > 0 ? group.particle_volume / group.cell_volume : 0.0;
    if (all) {
      result.add("local_phi_mean", mean);
      result.add("local_phi_std", std_dev);
      result.add("local_phi_volume_weighted_mean", volume_weighted);
      result.add("local_phi_min",
                 group.phi.empty() ? 0.0 : *std::min_element(group.phi.begin(), group.phi.end()));
      result.add("local_phi_max",
                 group.phi.empty() ? 0.0 : *std::max_element(group.phi.begin(), group.phi.end()));
      result.add("phi_from_cells", cell_phi);
      result.add("local_phi_above_one_fraction",
                 with_cell > 0 ? h.particles[bins] / with_cell : 0.0);
      result.add("empty_cells", static_cast<double>(group.empty_cells), "particles");
    } else {
      result.add_component(component, "local_phi_mean", mean);
      result.add_component(component, "local_phi_std", std_dev);
      result.add_component(component, "local_phi_volume_weighted_mean", volume_weighted);
      result.add_component(component, "phi_of_cells", cell_phi);
      result.add_component(component, "empty_cells", static_cast<double>(group.empty_cells),
                           "particles");
    }
  }

  store::Hdf5Writer out(context.output_dir / "local_packing.h5", context.identity);
  const std::uint64_t width = bins + 1, rows = k_count + 1;
  out.write("particles/local_packing_fraction", local, {local.size()});
  out.write("histogram/lower", lower, {width});
  out.write("histogram/upper", upper, {width});
  out.write("histogram/particles", counts_flat, {rows, width});
  out.write("histogram/volume_weighted_fraction", weighted_flat, {rows, width});
  out.close();
  return result;
}

}  // namespace ppipe::stages
