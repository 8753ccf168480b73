#include "stages/lammps/driver_control.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ppipe::lammps {

using nlohmann::json;

namespace {

json contact_to_json(const ContactSettings& c) {
  return {{"model", c.model == ContactModel::Hertz ? "hertz" : "jkr"},
          {"youngs_modulus", c.youngs_modulus},
          {"poisson_ratio", c.poisson_ratio},
          {"restitution", c.restitution},
          {"damping_map", c.exact_damping_map ? "tsuji/exact" : "tsuji"},
          {"surface_energy", c.surface_energy}};
}

ContactSettings contact_from_json(const json& j) {
  ContactSettings c;
  const std::string model = j.at("model").get<std::string>();
  if (model != "hertz" && model != "jkr") {
    throw std::runtime_error("contact.model must be 'hertz' or 'jkr', not '" + model + "'");
  }
  c.model = model == "hertz" ? ContactModel::Hertz : ContactModel::Jkr;
  c.youngs_modulus = j.at("youngs_modulus").get<double>();
  c.poisson_ratio = j.at("poisson_ratio").get<double>();
  c.restitution = j.at("restitution").get<double>();
  const std::string map = j.at("damping_map").get<std::string>();
  if (map != "tsuji" && map != "tsuji/exact") {
    throw std::runtime_error("contact.damping_map must be 'tsuji' or 'tsuji/exact'");
  }
  c.exact_damping_map = map == "tsuji/exact";
  c.surface_energy = j.at("surface_energy").get<double>();
  return c;
}

void require(bool condition, const std::string& what) {
  if (!condition) throw std::runtime_error("control file: " + what);
}

bool multiple_of(std::int64_t value, std::int64_t base) { return value % base == 0; }

}  // namespace

json to_json(const DriverControl& c) {
  return {{"format", kDriverControlFormat},
          {"phase", c.phase},
          {"run_identity", c.run_identity},
          {"artifact_stage", c.artifact_stage},
          {"artifact_stage_version", c.artifact_stage_version},
          {"start_data", c.start_data.string()},
          {"run_dir", c.run_dir.string()},
          {"atom_types", c.atom_types},
          {"contact", contact_to_json(c.contact)},
          {"barostat",
           {{"enabled", c.barostat.enabled},
            {"pressure", c.barostat.pressure},
            {"damping_time", c.barostat.damping_time},
            {"temperature", c.barostat.temperature},
            {"drag", c.barostat.drag},
            {"precompression_factor", c.barostat.precompression_factor}}},
          {"neighbor",
           {{"skin", c.neighbor.skin},
            {"max_skin", c.neighbor.max_skin},
            {"collection_upper_diameters", c.neighbor.collection_upper_diameters},
            {"style", c.neighbor.style == NeighborStyle::Multi ? "multi" : "bin"}}},
          {"timestep", to_json(c.timestep)},
          {"exit", to_json(c.exit)},
          {"guards",
           {{"max_relative_overlap", c.max_relative_overlap},
            {"unstable_relative_overlap", c.unstable_relative_overlap}}},
          {"check_interval", c.check_interval},
          {"change_window", c.change_window},
          {"checkpoint_interval", c.checkpoint_interval},
          {"max_steps", c.max_steps},
          {"min_contacts", c.min_contacts},
          {"watch_pid", c.watch_pid},
          {"expected_ranks", c.expected_ranks}};
}

DriverControl driver_control_from_json(const json& j) {
  try {
    require(j.at("format").get<int>() == kDriverControlFormat,
            "format " + j.at("format").dump() + " is not " + std::to_string(kDriverControlFormat));
    DriverControl c;
    c.phase = j.at("phase").get<std::string>();
    c.run_identity = j.at("run_identity").get<std::string>();
    c.artifact_stage = j.at("artifact_stage").get<std::string>();
    c.artifact_stage_version = j.at("artifact_stage_version").get<int>();
    c.start_data = j.at("start_data").get<std::string>();
    c.run_dir = j.at("run_dir").get<std::string>();
    c.atom_types = j.at("atom_types").get<int>();
    c.contact = contact_from_json(j.at("contact"));
    const json& b = j.at("barostat");
    c.barostat.enabled = b.at("enabled").get<bool>();
    c.barostat.pressure = b.at("pressure").get<double>();
    c.barostat.damping_time = b.at("damping_time").get<double>();
    c.barostat.temperature = b.at("temperature").get<double>();
    c.barostat.drag = b.at("drag").get<double>();
    c.barostat.precompression_factor = b.at("precompression_factor").get<double>();
    const json& n = j.at("neighbor");
    c.neighbor.skin = n.at("skin").get<double>();
    c.neighbor.max_skin = n.value("max_skin", 0.0);
    c.neighbor.collection_upper_diameters =
        n.at("collection_upper_diameters").get<std::vector<double>>();
    const std::string style = n.at("style").get<std::string>();
    require(style == "multi" || style == "bin", "neighbor.style must be 'multi' or 'bin'");
    c.neighbor.style = style == "multi" ? NeighborStyle::Multi : NeighborStyle::Bin;
    c.timestep = timestep_schedule_from_json(j.at("timestep"));
    c.exit = exit_rule_from_json(j.at("exit"));
    c.max_relative_overlap = j.at("guards").at("max_relative_overlap").get<double>();
    c.unstable_relative_overlap = j.at("guards").at("unstable_relative_overlap").get<double>();
    c.check_interval = j.at("check_interval").get<std::int64_t>();
    c.change_window = j.at("change_window").get<std::int64_t>();
    c.checkpoint_interval = j.at("checkpoint_interval").get<std::int64_t>();
    c.max_steps = j.at("max_steps").get<std::int64_t>();
    c.min_contacts = j.at("min_contacts").get<int>();
    c.watch_pid = j.at("watch_pid").get<int>();
    c.expected_ranks = j.value("expected_ranks", 0);

    require(c.atom_types >= 1, "atom_types must be >= 1");
    require(c.neighbor.skin > 0.0, "neighbor.skin must be > 0");
    require(!c.neighbor.collection_upper_diameters.empty(),
            "neighbor.collection_upper_diameters is empty");
    require(c.check_interval >= 1 && c.check_interval <= 2147483647,
            "check_interval must be in 1 .. 2^31 - 1 (LAMMPS's run takes an int)");
    require(c.max_steps >= 1, "max_steps must be >= 1");
    // Timestep changes and restart files happen at analyses only, where the
    // driver has the gathered state in hand.
    require(multiple_of(c.timestep.initial_steps, c.check_interval),
            "timestep.initial_steps must be a multiple of check_interval");
    require(c.timestep.update_interval <= 0 ||
                multiple_of(c.timestep.update_interval, c.check_interval),
            "timestep.update_interval must be a multiple of check_interval");
    require(c.checkpoint_interval <= 0 || multiple_of(c.checkpoint_interval, c.check_interval),
            "checkpoint_interval must be a multiple of check_interval");
    require(c.change_window >= 0 && multiple_of(c.change_window, c.check_interval),
            "change_window must be 0 or a multiple of check_interval");
    require(c.timestep.fraction > 0.0 && c.timestep.initial_fraction > 0.0,
            "timestep fractions must be > 0");
    require(c.timestep.max_growth_per_update >= 1.0,
            "timestep.max_growth_per_update must be >= 1");
    require(c.timestep.unsettled_growth_per_update == 0.0 ||
                c.timestep.unsettled_growth_per_update >= 1.0,
            "timestep.unsettled_growth_per_update must be 0 (off) or >= 1");
    require(c.timestep.settled_volume_change >= 0.0,
            "timestep.settled_volume_change must be >= 0");
    require(c.timestep.min_resolved_relative_overlap >= 0.0,
            "timestep.min_resolved_relative_overlap must be >= 0");
    return c;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("control file: ") + e.what());
  }
}

void write_driver_control(const std::filesystem::path& file, const DriverControl& control) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << to_json(control).dump(1) << "\n";
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, file);
}

DriverControl read_driver_control(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the control file " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  return driver_control_from_json(j);
}

}  // namespace ppipe::lammps
