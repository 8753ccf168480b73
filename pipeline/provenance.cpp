#include "pipeline/provenance.h"

#include <fstream>
#include <iterator>

#include "pipeline/build_info.h"
#include "pipeline/results_database.h"

namespace ppipe::pipeline {

namespace {

std::vector<std::string> own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all(std::istreambuf_iterator<char>(in), {});
  std::vector<std::string> words;
  std::string word;
  for (const char c : all) {
    if (c == '\0') {
      words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

bool plain_word(const std::string& word) {
  if (word.empty()) return false;
  for (const char c : word) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       std::string("-_./=:,+@%").find(c) != std::string::npos;
    if (!plain) return false;
  }
  return true;
}

}  // namespace

std::string shell_command_line(const std::vector<std::string>& words) {
  std::string line;
  for (const auto& word : words) {
    if (!line.empty()) line += ' ';
    if (plain_word(word)) {
      line += word;
      continue;
    }
    // Single quotes keep everything but a single quote, written '\''.
    line += '\'';
    for (const char c : word) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

Provenance provenance_of_this_run(const Recipe& recipe) {
  const BuildInfo& build = build_info();
  Provenance p;
  p.ppipe_version = build.version;
  p.git_commit = build.git_commit;
  p.build_type = build.build_type;
  p.lammps_version = build.lammps;
  p.voro_version = build.voro;
  p.hdf5_version = build.hdf5;
  p.host = host_name();
  p.command_line = shell_command_line(own_command_line());
  p.recipe_text = recipe.text;
  p.effective_recipe = recipe.effective_text;
  p.recipe_overrides = recipe.overrides;
  p.recorded_at = utc_now_iso8601();
  return p;
}

nlohmann::json provenance_json(const Provenance& p) {
  return {{"ppipe_version", p.ppipe_version},   {"git_commit", p.git_commit},
          {"build_type", p.build_type},         {"lammps_version", p.lammps_version},
          {"voro_version", p.voro_version},     {"hdf5_version", p.hdf5_version},
          {"host", p.host},                     {"command_line", p.command_line},
          {"recipe_text", p.recipe_text},       {"effective_recipe", p.effective_recipe},
          {"recipe_overrides", p.recipe_overrides}, {"recorded_at", p.recorded_at}};
}

Provenance provenance_from_json(const nlohmann::json& j) {
  Provenance p;
  if (!j.is_object()) return p;
  const auto text = [&](const char* name) { return j.value(name, std::string()); };
  p.ppipe_version = text("ppipe_version");
  p.git_commit = text("git_commit");
  p.build_type = text("build_type");
  p.lammps_version = text("lammps_version");
  p.voro_version = text("voro_version");
  p.hdf5_version = text("hdf5_version");
  p.host = text("host");
  p.command_line = text("command_line");
  p.recipe_text = text("recipe_text");
  p.effective_recipe = text("effective_recipe");
  if (j.contains("recipe_overrides") && j["recipe_overrides"].is_array()) {
    p.recipe_overrides = j["recipe_overrides"].get<std::vector<std::string>>();
  }
  p.recorded_at = text("recorded_at");
  return p;
}

}  // namespace ppipe::pipeline
