#include "pipeline/cli/subcommand_lookup.h"

#include <cstdio>

#include "pipeline/cli/closest_name.h"
#include "pipeline/cli/commands.h"

namespace ppipe::cli {

namespace {

// The subcommands --help lists (the internal `worker` is in no group).
std::vector<std::string> visible_subcommands(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (!sub->get_group().empty()) names.push_back(sub->get_name());
  }
  return names;
}

bool is_subcommand(const CLI::App& app, const std::string& word) {
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == word) return true;
  }
  return false;
}

int unknown_subcommand(const CLI::App& app, const std::string& word) {
  const auto names = visible_subcommands(app);
  std::string line = "ppipe: unknown subcommand '" + word + "'";
  if (const auto near = closest_name(word, names)) {
    line += "; did you mean '" + *near + "'?";
  } else {
    std::string listed;
    for (const auto& name : names) listed += (listed.empty() ? "" : ", ") + name;
    line += " (subcommands: " + listed + ")";
  }
  std::fprintf(stderr, "%s\n", line.c_str());
  return kExitBadInput;
}

}  // namespace

FirstWord read_first_word(const CLI::App& app, std::vector<std::string> args) {
  FirstWord result;
  if (args.size() < 2 || args[1].empty() || args[1][0] == '-') {
    result.args = std::move(args);
    return result;
  }
  const std::string word = args[1];
  if (word == "help") {
    if (args.size() == 2) {
      result.args = {args[0], "--help"};
      return result;
    }
    if (!is_subcommand(app, args[2])) {
      result.exit_code = unknown_subcommand(app, args[2]);
      return result;
    }
    result.args = {args[0], args[2], "--help"};
    return result;
  }
  if (!is_subcommand(app, word)) {
    result.exit_code = unknown_subcommand(app, word);
    return result;
  }
  result.args = std::move(args);
  return result;
}

}  // namespace ppipe::cli
