#include "tests/support/fake_stages.h"

#include <fstream>

#include "stages/stage.h"

namespace ppipe::testing {

namespace {

using stages::ParamSpec;
using stages::ParamType;

class FakeStage final : public stages::Stage {
 public:
  FakeStage(stages::StageSpec spec, std::shared_ptr<FakeStageLog> log)
      : spec_(std::move(spec)), log_(std::move(log)) {}
  const stages::StageSpec& spec() const override { return spec_; }

  stages::StageResult run(const stages::StageContext& context) const override {
    log_->runs.push_back(spec_.name + ":" + std::to_string(context.seed));
    const auto& section = context.params.at(spec_.section);
    if (section.value("fail", false)) throw stages::StageFailure("told to fail");
    if (section.value("invalid", false)) {
      throw stages::StageFailure("told to be invalid", /*physically_invalid=*/true);
    }
    // The result: the sum of this stage's numeric parameters plus the
    // inputs' values, so a test can see that data flowed along the graph.
    double value = 0;
    for (const auto& [name, v] : section.items()) {
      if (v.is_number()) value += v.get<double>();
    }
    for (const auto& [slot, folder] : context.inputs) {
      std::ifstream in(folder / "value.txt");
      double upstream = 0;
      in >> upstream;
      value += upstream;
    }
    std::ofstream(context.output_dir / "value.txt") << value;
    stages::StageResult result;
    result.add("value", value, "");
    result.add_component(0, "component_value", value * 2, "");
    return result;
  }

 private:
  stages::StageSpec spec_;
  std::shared_ptr<FakeStageLog> log_;
};

// A group stage: the sum of its members' `first` values, and how many
// members it had to leave out.
class TallyStage final : public stages::Stage {
 public:
  explicit TallyStage(std::shared_ptr<FakeStageLog> log) : log_(std::move(log)) {
    spec_.name = "tally";
    spec_.section = "epsilon";
    spec_.params = {{.name = "scale", .type = ParamType::Float, .default_value = 1.0}};
    spec_.inputs = {"first"};
    spec_.provides = {"tally"};
    spec_.group.enabled = true;
    spec_.group.across = {"alpha.fail", "alpha.a"};
  }
  const stages::StageSpec& spec() const override { return spec_; }
  stages::StageResult run(const stages::StageContext& context) const override {
    log_->runs.push_back("tally:" + std::to_string(context.members.size()));
    double sum = 0;
    int excluded = 0;
    for (const auto& member : context.members) {
      if (!member.ok) {
        ++excluded;
        continue;
      }
      std::ifstream in(member.inputs.at("first") / "value.txt");
      double v = 0;
      in >> v;
      sum += v;
    }
    stages::StageResult result;
    result.add("sum", sum * context.params.at("epsilon").at("scale").get<double>());
    result.add("members", static_cast<double>(context.members.size()));
    result.add("excluded", excluded);
    return result;
  }

 private:
  stages::StageSpec spec_;
  std::shared_ptr<FakeStageLog> log_;
};

stages::StageSpec spec(const std::string& name, int version, const std::string& section,
                       std::vector<std::string> params, std::vector<std::string> inputs,
                       bool seeded) {
  stages::StageSpec s;
  s.name = name;
  s.version = version;
  s.section = section;
  for (const auto& p : params) {
    s.params.push_back(
        {.name = p, .type = ParamType::Float, .default_value = 1.0, .doc = "a fake parameter"});
  }
  s.params.push_back({.name = "fail", .type = ParamType::Bool, .default_value = false});
  s.params.push_back({.name = "invalid", .type = ParamType::Bool, .default_value = false});
  s.params.push_back({.name = "verbosity",
                      .type = ParamType::Int,
                      .default_value = 0,
                      .affects_result = false});
  for (const auto& i : inputs) s.inputs.emplace_back(i);
  s.provides = {name};
  s.uses_seed = seeded;
  return s;
}

}  // namespace

std::unique_ptr<stages::StageRegistry> make_fake_registry(std::shared_ptr<FakeStageLog> log,
                                                          int version_of_second) {
  auto registry = std::make_unique<stages::StageRegistry>();
  registry->add(std::make_unique<FakeStage>(spec("first", 1, "alpha", {"a", "b"}, {}, true), log));
  registry->add(std::make_unique<FakeStage>(
      spec("second", version_of_second, "beta", {"c"}, {"first"}, false), log));
  registry->add(std::make_unique<FakeStage>(spec("third", 1, "gamma", {"d"}, {"second"}, false), log));
  registry->add(std::make_unique<FakeStage>(spec("side", 1, "delta", {"e"}, {"first"}, false), log));
  registry->add(std::make_unique<TallyStage>(log));
  return registry;
}

std::string fake_recipe(const std::string& extra) {
  return "campaign: fake\n"
         "seed: 7\n"
         "components:\n"
         "  - {name: A, density_kg_m3: 1000, mass_fraction: 0.5, mean_um: 10, std_um: 1}\n"
         "  - {name: B, density_kg_m3: 1000, mass_fraction: 0.5, mean_um: 20, std_um: 2}\n" +
         extra;
}

}  // namespace ppipe::testing
