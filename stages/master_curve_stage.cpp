#include "stages/master_curve_stage.h"

#include <algorithm>

#include "stages/packing_source.h"
#include "stages/particle_cell.h"
#include "stages/physics/master_curve.h"
#include "stages/voronoi_artifact.h"

namespace ppipe::stages {

using ColumnType = ColumnSpec::Type;

MasterCurveStage::MasterCurveStage() {
  spec_.name = "master_curve";
  spec_.version = 1;
  spec_.section = "master_curve";
  spec_.summary = "specific volume of Voronoi cells against normalised area and volume, by size";
  spec_.inputs = {packing_input(), "tessellate"};
  spec_.provides = {"master_curve"};
  spec_.params = {
      {.name = "bins",
       .type = ParamType::Int,
       .default_value = 200,
       .min = 1.0,
       .unit = "bins",
       .doc = "equal-count diameter bins (Sec. 4.2: 200); at most one per particle"},
  };
  spec_.tables = {
      {"master_curve_bins",
       {{"bin", ColumnType::Integer, "", "bin index, ascending diameter, from 0"},
        {"particles", ColumnType::Integer, "particles", "|B_i|"},
        {"empty_cells", ColumnType::Integer, "particles", "particles of the bin with empty cells"},
        {"min_diameter", ColumnType::Real, "d_min", "smallest diameter in the bin"},
        {"max_diameter", ColumnType::Real, "d_min", "largest diameter in the bin"},
        {"mean_diameter", ColumnType::Real, "d_min", "mean diameter of the bin"},
        {"normalised_area", ColumnType::Real, "", "A_i^(2) = mean D^2 of the bin / mean D^2"},
        {"normalised_volume", ColumnType::Real, "", "A_i^(3) = mean D^3 of the bin / mean D^3"},
        {"specific_volume", ColumnType::Real, "", "e_i, bin mean of V_cell / V_particle"},
        {"specific_volume_std", ColumnType::Real, "",
         "s_e,i, sample standard deviation of V_cell / V_particle in the bin"},
        {"volume_weighted_specific_volume", ColumnType::Real, "",
         "sum V_cell / sum V_particle over the bin"}},
       "the master curve of structural universality (Sec. 2.5.1), one row per bin"},
  };
}

StageResult MasterCurveStage::run(const StageContext& context) const {
  const auto& section = context.params.at(spec_.section);
  const TessellatedPacking packing = read_tessellated_packing(context);
  const ParticleState& state = packing.state;
  const std::vector<double>& cells = packing.cell_volumes;
  const std::size_t bins =
      std::min<std::size_t>(section.at("bins").get<std::size_t>(), state.size());
  const physics::MasterCurve curve = physics::master_curve(state.diameters, cells, bins);

  StageResult result;
  result.add("bins", static_cast<double>(bins), "bins");
  result.add("mean_area", curve.mean_area, "d_min^2");
  result.add("mean_volume", curve.mean_volume, "d_min^3");
  result.add("phi", curve.total_particle_volume / curve.total_cell_volume);
  result.add("phi_master_curve",
             physics::master_curve_packing_fraction(curve, state.diameters, false));
  result.add("phi_master_curve_volume_weighted",
             physics::master_curve_packing_fraction(curve, state.diameters, true));

  std::vector<double> columns[10];
  for (std::size_t b = 0; b < bins; ++b) {
    const physics::MasterCurveBin& bin = curve.bins[b];
    result.add_row("master_curve_bins",
                   {b, bin.particle_count, bin.empty_cells, bin.min_diameter, bin.max_diameter,
                    bin.mean_diameter, bin.normalised_area, bin.normalised_volume,
                    bin.specific_volume, bin.specific_volume_std,
                    bin.volume_weighted_specific_volume});
    const double values[10] = {static_cast<double>(bin.particle_count),
                               static_cast<double>(bin.empty_cells),
                               bin.min_diameter,
                               bin.max_diameter,
                               bin.mean_diameter,
                               bin.normalised_area,
                               bin.normalised_volume,
                               bin.specific_volume,
                               bin.specific_volume_std,
                               bin.volume_weighted_specific_volume};
    for (int c = 0; c < 10; ++c) columns[c].push_back(values[c]);
  }

  store::Hdf5Writer out(context.output_dir / "master_curve.h5", context.identity);
  const std::uint64_t k = bins;
  for (int c = 0; c < 10; ++c) {
    out.write("bins/" + spec_.tables[0].columns[c + 1].name, columns[c], {k});
  }
  std::vector<std::int32_t> bin_of(curve.bin_of_particle.begin(), curve.bin_of_particle.end());
  out.write("particles/bin", bin_of, {bin_of.size()});
  out.write_attribute("mean_area", curve.mean_area);
  out.write_attribute("mean_volume", curve.mean_volume);
  out.close();
  return result;
}

}  // namespace ppipe::stages
