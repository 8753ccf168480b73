#include "stages/packing_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

#include "stages/adhere_stage.h"
#include "stages/contact_artifact.h"
#include "stages/geometry/contact_finder.h"
#include "stages/geometry/contact_statistics.h"
#include "stages/packing_source.h"
#include "stages/particle_cell.h"
#include "stages/physics/contact_mechanics.h"

namespace ppipe::stages {

using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The JKR tear-off distance of each pair: a bonded pair separates once its
// surface gap exceeds delta_c = a0^2 / (2 6^(1/3) R*) (thesis Sec. 2.2.1.2,
// physics::jkr_critical_overlap, the rule of the ppipe/jkr pair style),
// which grows as R*^(1/3).
struct BondedPairRule {
  double surface_energy = 0.0;
  double effective_modulus = 0.0;
  double tear_off_gap(double radius_i, double radius_j) const {
    physics::JkrContact contact;
    contact.surface_energy = surface_energy;
    contact.effective_radius = physics::effective_radius(radius_i, radius_j);
    contact.effective_modulus = effective_modulus;
    return physics::jkr_critical_overlap(contact);
  }
};

// The rule for bonded pairs the section asks for, if any (docs/analysis.md).
std::optional<BondedPairRule> bonded_pair_rule(const json& contacts, const json& adhesion) {
  const std::string mode = contacts.at("bonded_pairs").get<std::string>();
  BondedPairRule rule;
  if (mode == "none") return std::nullopt;
  if (mode == "auto") {
    // The adhered packing is the one analysed exactly when adhesion is on.
    if (!adhesion.value("enabled", false)) return std::nullopt;
    rule.surface_energy = adhesion_surface_energy(adhesion);
    rule.effective_modulus = physics::effective_modulus_of_like_pair(
        adhesion.at("youngs_modulus").get<double>(), adhesion.at("poisson_ratio").get<double>());
    return rule;
  }
  if (contacts.at("bonded_surface_energy").is_null()) {
    throw StageFailure(
        "contacts.bonded_pairs is 'given' but contacts.bonded_surface_energy is not set");
  }
  rule.surface_energy = contacts.at("bonded_surface_energy").get<double>();
  rule.effective_modulus = physics::effective_modulus_of_like_pair(
      contacts.at("bonded_youngs_modulus").get<double>(),
      contacts.at("bonded_poisson_ratio").get<double>());
  return rule;
}

}  // namespace

PackingStage::PackingStage() {
  spec_.name = "packing";
  // 2: pruned_contacts and isostatic_excess; 3: Z, Z_nr, Z_nr_pruned,
  // Z_with_bonded and relative_overlap_p99, the LAMMPS stages' spellings
  // (were z, z_nr, z_nr_pruned, z_with_bonded, p99_relative_overlap).
  spec_.version = 3;
  spec_.section = "contacts";
  spec_.summary = "packing fraction, contacts, Z, Z_nr, rattlers and overlaps from positions";
  spec_.inputs = {packing_input()};
  spec_.extra_reads = {"adhesion"};  // the JKR parameters of bonded pairs
  spec_.provides = {"packing"};
  spec_.params = {
      {.name = "rattler_contacts",
       .type = ParamType::Int,
       .default_value = 4,
       .min = 1.0,
       .unit = "contacts",
       .doc = "particles with fewer contacts are rattlers (Sec. 2.1.2: 4 for frictionless "
              "spheres)"},
      {.name = "bonded_pairs",
       .type = ParamType::String,
       .default_value = "auto",
       .choices = {"auto", "none", "given"},
       .doc = "non-overlapping pairs within the JKR tear-off gap: 'auto' with the adhesion "
              "section's parameters when adhesion is on, 'given' with the bonded_* parameters "
              "below, 'none'"},
      {.name = "bonded_surface_energy",
       .type = ParamType::Float,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "lj",
       .doc = "JKR surface energy gamma for bonded_pairs: given"},
      {.name = "bonded_youngs_modulus",
       .type = ParamType::Float,
       .default_value = 5.0,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "lj",
       .doc = "Young's modulus E for bonded_pairs: given"},
      {.name = "bonded_poisson_ratio",
       .type = ParamType::Float,
       .default_value = 0.0,
       .min = 0.0,
       .max = 0.5,
       .max_inclusive = false,
       .doc = "Poisson ratio nu for bonded_pairs: given; E* = E / (2 (1 - nu^2))"},
  };
}

StageResult PackingStage::run(const StageContext& context) const {
  const json& section = context.params.at(spec_.section);
  const int min_contacts = section.at("rattler_contacts").get<int>();
  const ParticleState state = read_packing(context.input("packing"));
  const geometry::PeriodicCell cell = periodic_cell_of(state);
  const std::size_t n = state.size();
  if (n == 0) throw StageFailure("the packing holds no particles");

  geometry::ContactSearchOptions options;
  std::optional<BondedPairRule> bonded;
  try {
    bonded = bonded_pair_rule(section, context.params.at("adhesion"));
  } catch (const json::exception& e) {
    throw StageFailure(std::string("the adhesion section lacks a JKR parameter: ") + e.what());
  }
  if (bonded) {
    const BondedPairRule& rule = *bonded;
    const double r_max = 0.5 * *std::max_element(state.diameters.begin(), state.diameters.end());
    // delta_c grows with R*, largest for the two largest spheres; the
    // margin keeps each pair's limit below the search bound under round-off.
    options.gap_limit = rule.tear_off_gap(r_max, r_max) * (1.0 + 1e-9);
    options.pair_gap_limit = [&rule, &state](std::size_t i, std::size_t j) {
      return rule.tear_off_gap(0.5 * state.diameters[i], 0.5 * state.diameters[j]);
    };
  }
  context.report_progress(fmt::format("finding contacts among {} particles", n));
  geometry::ContactLists lists;
  try {
    lists = geometry::find_contacts(cell, state.positions, state.diameters, options);
  } catch (const std::invalid_argument& e) {
    throw StageFailure(e.what());
  }
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw StageFailure("too many particles for the 32-bit indices of contacts.h5");
  }
  write_contact_lists(context.output_dir / kContactFileName, context.identity, lists, n);

  const std::vector<int> counts = geometry::contact_counts(lists.contacts, n);
  std::vector<geometry::Contact> all_pairs = lists.contacts;
  all_pairs.insert(all_pairs.end(), lists.near_pairs.begin(), lists.near_pairs.end());
  const std::vector<int> counts_with_bonded = geometry::contact_counts(all_pairs, n);
  const geometry::PrunedNetwork pruned =
      geometry::rattler_pruned_network(lists.contacts, n, min_contacts);
  const auto overlaps = geometry::summarize_relative_overlaps(lists.contacts, state.diameters);

  StageResult result;
  const double solid = solid_volume_of(state);
  result.add("n_total", static_cast<double>(n), "particles");
  result.add("cell_volume", cell.volume(), "d_min^3");
  result.add("solid_volume", solid, "d_min^3");
  result.add("phi", solid / cell.volume());
  result.add("contacts", static_cast<double>(lists.contacts.size()), "contacts");
  result.add("Z", geometry::mean_coordination_number(counts), "contacts/particle");
  result.add("Z_nr", geometry::nonrattler_coordination_number(counts, min_contacts),
             "contacts/particle");
  result.add("Z_nr_pruned", pruned.mean_coordination, "contacts/particle");
  result.add("nonrattler_fraction_pruned", static_cast<double>(pruned.spheres) / n);
  result.add("pruned_contacts", static_cast<double>(pruned.contacts), "contacts");
  result.add("isostatic_excess", static_cast<double>(pruned.isostatic_excess), "contacts");
  result.add("rattler_fraction", geometry::rattler_fraction(counts, min_contacts));
  result.add("zero_contact_fraction", geometry::zero_contact_fraction(counts));
  result.add("max_relative_overlap", overlaps.max);
  result.add("relative_overlap_p99", overlaps.percentile_99);
  result.add("bonded_pairs", static_cast<double>(lists.near_pairs.size()), "pairs");
  result.add("bonded_surface_energy", bonded ? bonded->surface_energy : 0.0, "lj");
  result.add("Z_with_bonded", geometry::mean_coordination_number(counts_with_bonded),
             "contacts/particle");
  result.add("rattler_fraction_with_bonded",
             geometry::rattler_fraction(counts_with_bonded, min_contacts));
  result.add("zero_contact_fraction_with_bonded",
             geometry::zero_contact_fraction(counts_with_bonded));

  std::vector<double> solid_by_component(state.component_names.size(), 0.0);
  std::vector<double> count_by_component(state.component_names.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = state.diameters[i];
    solid_by_component[state.components[i]] += d * d * d;
    count_by_component[state.components[i]] += 1.0;
  }
  for (std::size_t k = 0; k < solid_by_component.size(); ++k) {
    const int c = static_cast<int>(k);
    const double solid_k = kPi / 6.0 * solid_by_component[k];
    result.add_component(c, "n", count_by_component[k], "particles");
    result.add_component(c, "phi", solid_k / cell.volume());
    result.add_component(c, "volume_fraction", solid_k / solid);
  }
  return result;
}

}  // namespace ppipe::stages
