#include "stages/ensemble_stage.h"

#include <cmath>
#include <map>
#include <tuple>

#include "stages/confidence_param.h"
#include "stages/group_inputs.h"
#include "stages/physics/ensemble_statistics.h"

namespace ppipe::stages {

using nlohmann::json;
using ColumnType = ColumnSpec::Type;

namespace {

// The input slots whose scalars are summarised, in table order.
const std::vector<std::string> kSources = {"packing", "lmpm", "sample"};
// Packing quantities that also become the stage's own scalars, so that the
// `results` view answers the common questions without the table.
const std::vector<std::string> kHeadlineQuantities = {"phi", "Z", "Z_nr"};

// One quantity over the replicates: a bulk scalar (component < 0) or a
// per-component scalar of one source.
struct Quantity {
  std::string source;
  int component = -1;
  std::string name;
  std::string unit;
  std::vector<double> values;
};

struct QuantityTable {
  std::vector<Quantity> quantities;  // in the order first seen
  std::map<std::tuple<std::string, int, std::string>, std::size_t> index;

  void add(const std::string& source, int component, const std::string& name,
           const std::string& unit, double value) {
    if (!std::isfinite(value)) return;
    const auto key = std::make_tuple(source, component, name);
    auto found = index.find(key);
    if (found == index.end()) {
      found = index.emplace(key, quantities.size()).first;
      quantities.push_back({source, component, name, unit, {}});
    }
    quantities[found->second].values.push_back(value);
  }
};

json nullable(bool present, double value) { return present ? json(value) : json(); }

std::string component_name(const GroupMember& member, int component) {
  const json& components =
      member.params.contains("components") ? member.params.at("components") : json::array();
  if (component >= 0 && static_cast<std::size_t>(component) < components.size() &&
      components.at(component).contains("name")) {
    return components.at(component).at("name").get<std::string>();
  }
  return std::to_string(component);
}

}  // namespace

EnsembleStage::EnsembleStage() {
  spec_.name = "ensemble";
  spec_.version = 2;  // 2: the packing's Z and Z_nr (were z, z_nr)
  spec_.section = "ensemble";
  spec_.summary = "mean, standard deviation and confidence intervals over the replicates";
  spec_.inputs = {"sample", "packing", "lmpm"};
  spec_.provides = {"ensemble"};
  spec_.group.enabled = true;
  spec_.group.across = {};
  spec_.params = {
      confidence_param("confidence level of the intervals of the mean and the standard deviation"),
  };
  spec_.tables = {
      {"ensemble_stats",
       {{"point", ColumnType::Text, "", "the sweep point's swept values, JSON"},
        {"n_particles", ColumnType::Integer, "particles", "sampling.target_n, if set"},
        {"source", ColumnType::Text, "", "the stage the quantity comes from"},
        {"quantity", ColumnType::Text, "", "the scalar's name in that stage"},
        {"component", ColumnType::Text, "", "component name; NULL for a bulk quantity"},
        {"unit", ColumnType::Text, "", "the quantity's unit"},
        {"replicates", ColumnType::Integer, "", "replicates with a value: n"},
        {"excluded", ColumnType::Integer, "", "replicates excluded (failed, invalid, no value)"},
        {"mean", ColumnType::Real, "", "mean over the replicates"},
        {"std", ColumnType::Real, "", "sample standard deviation s (n - 1); NULL for n < 2"},
        {"std_error", ColumnType::Real, "", "s / sqrt(n), standard error of the mean"},
        {"std_ci_low", ColumnType::Real, "", "lower end of the chi-square interval of sigma"},
        {"std_ci_high", ColumnType::Real, "", "upper end of the chi-square interval of sigma"},
        {"mean_ci_low", ColumnType::Real, "", "lower end of the t interval of the mean"},
        {"mean_ci_high", ColumnType::Real, "", "upper end of the t interval of the mean"},
        {"cov", ColumnType::Real, "", "coefficient of variation s / |mean|"},
        {"min", ColumnType::Real, "", "smallest value"},
        {"max", ColumnType::Real, "", "largest value"}},
       "one row per sweep point and quantity: statistics over the replicates"},
  };
}

StageResult EnsembleStage::run(const StageContext& context) const {
  const double confidence = context.params.at(spec_.section).at("confidence").get<double>();
  QuantityTable table;
  std::size_t usable = 0;
  const GroupMember* first_usable = nullptr;
  for (const GroupMember& member : context.members) {
    if (!member.ok) continue;
    ++usable;
    if (!first_usable) first_usable = &member;
    for (const std::string& source : kSources) {
      const StageResult upstream = read_stage_result(member.inputs.at(source));
      for (const Scalar& s : upstream.scalars) table.add(source, -1, s.name, s.unit, s.value);
      for (const ComponentScalar& s : upstream.component_scalars) {
        table.add(source, s.component, s.name, s.unit, s.value);
      }
    }
  }
  const std::size_t members = context.members.size();

  StageResult result;
  result.add("members", static_cast<double>(members), "replicates");
  result.add("replicates", static_cast<double>(usable), "replicates");
  result.add("excluded", static_cast<double>(members - usable), "replicates");
  if (members == 0) return result;
  const GroupMember& labelled = first_usable ? *first_usable : context.members.front();
  const std::string point = point_text(labelled);
  const auto target = target_particle_count(labelled);
  const json n_particles = target ? json(*target) : json();

  for (const Quantity& q : table.quantities) {
    const physics::SampleStatistics s = physics::sample_statistics(q.values);
    const bool spread = s.count >= 2;
    physics::Interval std_ci, mean_ci;
    if (spread) {
      std_ci = physics::standard_deviation_confidence_interval(s.standard_deviation, s.count,
                                                               confidence);
      mean_ci =
          physics::mean_confidence_interval(s.mean, s.standard_deviation, s.count, confidence);
    }
    const bool has_cov = spread && s.mean != 0.0;
    result.add_row("ensemble_stats",
                   {point, n_particles, q.source, q.name,
                    q.component < 0 ? json() : json(component_name(labelled, q.component)), q.unit,
                    s.count, members - s.count, s.mean, nullable(spread, s.standard_deviation),
                    nullable(spread, s.standard_error), nullable(spread, std_ci.low),
                    nullable(spread, std_ci.high), nullable(spread, mean_ci.low),
                    nullable(spread, mean_ci.high),
                    nullable(has_cov, s.standard_deviation / std::abs(s.mean)), s.min, s.max});
    if (q.source != "packing" || q.component >= 0) continue;
    for (const std::string& headline : kHeadlineQuantities) {
      if (q.name != headline) continue;
      result.add(q.name + "_mean", s.mean, q.unit);
      if (!spread) continue;
      result.add(q.name + "_std", s.standard_deviation, q.unit);
      result.add(q.name + "_std_ci_low", std_ci.low, q.unit);
      result.add(q.name + "_std_ci_high", std_ci.high, q.unit);
      result.add(q.name + "_mean_ci_low", mean_ci.low, q.unit);
      result.add(q.name + "_mean_ci_high", mean_ci.high, q.unit);
    }
  }
  return result;
}

}  // namespace ppipe::stages
