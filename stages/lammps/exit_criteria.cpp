#include "stages/lammps/exit_criteria.h"

#include <algorithm>
#include <stdexcept>

namespace ppipe::lammps {

using nlohmann::json;

namespace {

struct CriterionInfo {
  Criterion criterion;
  const char* name;
};

constexpr CriterionInfo kCriteria[] = {
    {Criterion::Cundall, "cundall"},
    {Criterion::PressureRatio, "pressure_ratio"},
    {Criterion::ZeroContactFraction, "zero_contact_fraction"},
    {Criterion::RattlerFractionChange, "rattler_fraction_change"},
    {Criterion::CoordinationChange, "coordination_change"},
};

bool contains(const std::vector<Criterion>& list, Criterion c) {
  return std::find(list.begin(), list.end(), c) != list.end();
}

}  // namespace

std::string criterion_name(Criterion criterion) {
  for (const auto& info : kCriteria) {
    if (info.criterion == criterion) return info.name;
  }
  return "unknown";
}

Criterion criterion_from_name(const std::string& name) {
  for (const auto& info : kCriteria) {
    if (name == info.name) return info.criterion;
  }
  throw std::runtime_error("unknown exit criterion '" + name + "'");
}

int criterion_bit(Criterion criterion) { return 1 << static_cast<int>(criterion); }

json to_json(const ExitRule& rule) {
  json criteria = json::array();
  for (const auto& limit : rule.criteria) {
    criteria.push_back(
        {{"criterion", criterion_name(limit.criterion)}, {"tolerance", limit.tolerance}});
  }
  return {{"criteria", criteria}, {"combine", rule.combine == Combination::All ? "all" : "any"}};
}

ExitRule exit_rule_from_json(const json& j) {
  ExitRule rule;
  for (const auto& c : j.at("criteria")) {
    rule.criteria.push_back({criterion_from_name(c.at("criterion").get<std::string>()),
                             c.at("tolerance").get<double>()});
  }
  const std::string combine = j.at("combine").get<std::string>();
  if (combine != "all" && combine != "any") {
    throw std::runtime_error("exit.combine must be 'all' or 'any', not '" + combine + "'");
  }
  rule.combine = combine == "all" ? Combination::All : Combination::Any;
  if (rule.criteria.empty())
    throw std::runtime_error("exit.criteria is empty: the run would never end");
  return rule;
}

double value_of(const CriterionValues& v, Criterion criterion) {
  switch (criterion) {
    case Criterion::Cundall:
      return v.cundall;
    case Criterion::PressureRatio:
      return v.pressure_ratio;
    case Criterion::ZeroContactFraction:
      return v.zero_contact_fraction;
    case Criterion::RattlerFractionChange:
      return v.rattler_fraction_change;
    case Criterion::CoordinationChange:
      return v.coordination_change;
  }
  return 0.0;
}

ExitDecision evaluate_exit(const ExitRule& rule, const CriterionValues& values,
                           const std::vector<Criterion>& satisfied_before) {
  ExitDecision decision;
  for (const auto& limit : rule.criteria) {
    // "value < tolerance" is false for NaN, as it should be.
    if (value_of(values, limit.criterion) < limit.tolerance) {
      decision.satisfied.push_back(limit.criterion);
    }
  }
  if (rule.combine == Combination::All) {
    decision.exit = decision.satisfied.size() == rule.criteria.size();
    if (decision.exit) {
      for (Criterion c : decision.satisfied) {
        if (!contains(satisfied_before, c)) decision.fired.push_back(c);
      }
      // All held at the previous check too (a rule changed on resume): all fired.
      if (decision.fired.empty()) decision.fired = decision.satisfied;
    }
  } else {
    decision.exit = !decision.satisfied.empty();
    if (decision.exit) decision.fired = decision.satisfied;
  }
  return decision;
}

std::string criteria_names(const std::vector<Criterion>& criteria) {
  std::string text;
  for (Criterion c : criteria) {
    if (!text.empty()) text += '+';
    text += criterion_name(c);
  }
  return text;
}

int criteria_bits(const std::vector<Criterion>& criteria) {
  int bits = 0;
  for (Criterion c : criteria) bits |= criterion_bit(c);
  return bits;
}

}  // namespace ppipe::lammps
