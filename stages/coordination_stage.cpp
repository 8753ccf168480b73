#include "stages/coordination_stage.h"

#include "stages/contact_artifact.h"
#include "stages/packing_source.h"
#include "stages/particle_cell.h"
#include "stages/physics/coordination.h"

namespace ppipe::stages {

using ColumnType = ColumnSpec::Type;
using nlohmann::json;

namespace {

const char* const kClassNames[2] = {"small", "large"};

StageInput contact_list_input() {
  // The contact list comes from stage `packing`; the slot has its own name
  // because "packing" is the slot of the particles (packing_input()).
  return StageInput("contacts", {"packing"}, [](const json&) { return std::string("packing"); });
}

std::vector<std::int32_t> as_int32(const std::vector<std::uint64_t>& values) {
  return std::vector<std::int32_t>(values.begin(), values.end());
}

}  // namespace

CoordinationStage::CoordinationStage() {
  spec_.name = "coordination";
  spec_.version = 1;
  spec_.section = "coordination";
  spec_.summary = "contact-number distributions, component coordination matrix, small/large split";
  spec_.inputs = {packing_input(), contact_list_input()};
  spec_.provides = {"coordination"};
  spec_.params = {
      {.name = "split_percentile",
       .type = ParamType::Float,
       .default_value = 95.0,
       .min = 0.0,
       .max = 100.0,
       .unit = "%",
       .doc = "particles above this percentile of diameter are large (Fig. 4.4: 95)"},
      {.name = "count_bonded",
       .type = ParamType::Bool,
       .default_value = false,
       .doc = "count the JKR bonded pairs of stage packing as contacts too"},
  };
  spec_.tables = {
      {"coordination_matrix",
       {{"component_i", ColumnType::Integer, "", "row component (recipe order, from 0)"},
        {"name_i", ColumnType::Text, "", "row component name"},
        {"component_j", ColumnType::Integer, "", "column component"},
        {"name_j", ColumnType::Text, "", "column component name"},
        {"particles_i", ColumnType::Integer, "particles", "N_i, particles of the row component"},
        {"contacts", ColumnType::Integer, "contacts", "M_ij, contacts between i and j particles"},
        {"coordination", ColumnType::Real, "contacts/particle",
         "Z_ij: contacts of i particles with j particles / N_i (Fig. 4.8)"}},
       "component-by-component coordination numbers; N_i Z_ij = N_j Z_ji"},
      {"contact_number_distribution",
       {{"component", ColumnType::Integer, "", "component (recipe order, from 0)"},
        {"name", ColumnType::Text, "", "component name"},
        {"contacts", ColumnType::Integer, "contacts", "contact number z"},
        {"particles", ColumnType::Integer, "particles", "particles of the component with z"},
        {"fraction", ColumnType::Real, "", "particles / particles of the component (Fig. 4.7a)"}},
       "distribution of contact numbers per component"},
      {"size_class_contacts",
       {{"class_i", ColumnType::Text, "", "small or large (split at split_percentile)"},
        {"class_j", ColumnType::Text, "", "small or large"},
        {"particles_i", ColumnType::Integer, "particles", "particles of class i"},
        {"contacts", ColumnType::Integer, "contacts", "contacts between class i and class j"},
        {"coordination", ColumnType::Real, "contacts/particle",
         "contacts of class i particles with class j particles / particles of i"}},
       "contacts between small and large particles (Fig. 4.4)"},
  };
}

StageResult CoordinationStage::run(const StageContext& context) const {
  const json& section = context.params.at(spec_.section);
  const ParticleState state = read_packing(context.input("packing"));
  const std::filesystem::path contacts_file = context.input("contacts") / kContactFileName;
  std::vector<physics::ParticlePair> pairs = read_contact_pairs(contacts_file, "contacts");
  if (section.at("count_bonded").get<bool>()) {
    const auto bonded = read_contact_pairs(contacts_file, "bonded");
    pairs.insert(pairs.end(), bonded.begin(), bonded.end());
  }
  const std::size_t n = state.size();
  if (n == 0) throw StageFailure("the packing holds no particles");
  const std::size_t k_count = state.component_names.size();
  const std::vector<int> groups(state.components.begin(), state.components.end());
  std::vector<int> counts;
  try {
    counts = physics::contacts_per_particle(pairs, n);
  } catch (const std::out_of_range& e) {
    throw StageFailure(std::string("the contact list does not belong to this packing: ") +
                       e.what());
  }
  const physics::CoordinationMatrix matrix = physics::coordination_matrix(pairs, groups, k_count);
  const auto distribution = physics::contact_number_distribution(counts, groups, k_count);
  const double split = physics::size_split_diameter(
      state.diameters, section.at("split_percentile").get<double>());
  const std::vector<int> classes = physics::size_classes(state.diameters, split);
  const physics::CoordinationMatrix by_size = physics::coordination_matrix(pairs, classes, 2);

  StageResult result;
  result.add("contacts_counted", static_cast<double>(pairs.size()), "contacts");
  result.add("split_diameter", split, "d_min");
  result.add("small_particles", static_cast<double>(by_size.particles(0)), "particles");
  result.add("large_particles", static_cast<double>(by_size.particles(1)), "particles");
  result.add("contacts_small_small", static_cast<double>(by_size.contacts(0, 0)), "contacts");
  result.add("contacts_small_large", static_cast<double>(by_size.contacts(0, 1)), "contacts");
  result.add("contacts_large_large", static_cast<double>(by_size.contacts(1, 1)), "contacts");

  std::vector<double> z(k_count * k_count);
  std::vector<std::uint64_t> m(k_count * k_count);
  for (std::size_t a = 0; a < k_count; ++a) {
    const int ca = static_cast<int>(a);
    for (std::size_t b = 0; b < k_count; ++b) {
      z[a * k_count + b] = matrix.coordination(a, b);
      m[a * k_count + b] = matrix.contacts(a, b);
      result.add_row("coordination_matrix",
                     {ca, state.component_names[a], static_cast<int>(b), state.component_names[b],
                      matrix.particles(a), matrix.contacts(a, b), matrix.coordination(a, b)});
    }
    const double particles = static_cast<double>(matrix.particles(a));
    result.add_component(ca, "mean_contacts", matrix.mean_contacts(a), "contacts/particle");
    result.add_component(ca, "zero_contact_fraction",
                         particles > 0 ? distribution[a][0] / particles : 0.0);
    for (std::size_t contacts = 0; contacts < distribution[a].size(); ++contacts) {
      result.add_row("contact_number_distribution",
                     {ca, state.component_names[a], contacts, distribution[a][contacts],
                      particles > 0 ? distribution[a][contacts] / particles : 0.0});
    }
  }
  for (std::size_t a = 0; a < 2; ++a) {
    for (std::size_t b = 0; b < 2; ++b) {
      result.add_row("size_class_contacts", {kClassNames[a], kClassNames[b], by_size.particles(a),
                                             by_size.contacts(a, b), by_size.coordination(a, b)});
    }
  }

  store::Hdf5Writer out(context.output_dir / "coordination.h5", context.identity);
  const std::uint64_t k = k_count;
  out.write("components/coordination", z, {k, k});
  out.write("components/contacts", as_int32(m), {k, k});
  const std::uint64_t width = distribution.empty() ? 0 : distribution[0].size();
  std::vector<std::uint64_t> flat;
  for (const auto& row : distribution) flat.insert(flat.end(), row.begin(), row.end());
  out.write("components/distribution", as_int32(flat), {k, width});
  out.write("size_classes/class", std::vector<std::int32_t>(classes.begin(), classes.end()),
            {classes.size()});
  const std::vector<double> by_size_z = {by_size.coordination(0, 0), by_size.coordination(0, 1),
                                         by_size.coordination(1, 0), by_size.coordination(1, 1)};
  out.write("size_classes/coordination", by_size_z, {2, 2});
  out.write_attribute("split_diameter", split);
  out.close();
  return result;
}

}  // namespace ppipe::stages
