#include "pipeline/recipe_values.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppipe::pipeline {

using nlohmann::json;
using stages::ParamSpec;
using stages::ParamType;

SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

namespace {

const char* type_name(ParamType type) {
  switch (type) {
    case ParamType::Float: return "a number";
    case ParamType::Int: return "a whole number";
    case ParamType::String: return "a string";
    case ParamType::Bool: return "true or false";
  }
  return "a value";
}

// "a whole number", or "a whole number or 'auto'" for a spec with words.
std::string expected(const ParamSpec& spec) {
  std::string text = type_name(spec.type);
  for (const auto& word : spec.words) text += " or '" + word + "'";
  return text;
}

bool is_word(const ParamSpec& spec, const std::string& text) {
  return spec.type != ParamType::String &&
         std::find(spec.words.begin(), spec.words.end(), text) != spec.words.end();
}

bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

std::string show(double v) { return fmt::format("{}", v); }

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

void check_range(const json& value, const ParamSpec& spec, const std::string& path,
                 const SourceLocation& where) {
  if (spec.type == ParamType::String) {
    if (!spec.choices.empty() &&
        std::find(spec.choices.begin(), spec.choices.end(), value.get<std::string>()) ==
            spec.choices.end()) {
      std::string list;
      for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
      throw RecipeError(where, fmt::format("{} must be one of {} (got '{}')", path, list,
                                           value.get<std::string>()));
    }
    return;
  }
  if (spec.type == ParamType::Bool || value.is_null()) return;
  if (value.is_string()) {
    // A swept or preset word in place of a number.
    if (is_word(spec, value.get<std::string>())) return;
    throw RecipeError(where, fmt::format("{} must be {} (got '{}')", path, expected(spec),
                                         value.get<std::string>()));
  }
  const double v = value.get<double>();
  const bool below = spec.min && (spec.min_inclusive ? v < *spec.min : v <= *spec.min);
  const bool above = spec.max && (spec.max_inclusive ? v > *spec.max : v >= *spec.max);
  if (!below && !above) return;
  std::string range;
  if (spec.min) range += fmt::format("{} {}", spec.min_inclusive ? ">=" : ">", show(*spec.min));
  if (spec.max) {
    range += fmt::format("{}{} {}", range.empty() ? "" : " and ", spec.max_inclusive ? "<=" : "<",
                         show(*spec.max));
  }
  throw RecipeError(where, fmt::format("{} must be {} (got {})", path, range, show(v)));
}

json convert_value(const YAML::Node& node, const ParamSpec& spec, const std::string& path,
                   const std::string& file) {
  const SourceLocation where = location_of(node, file);
  if (node.IsNull() && spec.default_value.is_null()) return nullptr;
  if (!node.IsScalar()) {
    throw RecipeError(where, fmt::format("{} must be {}", path, expected(spec)));
  }
  const std::string text = node.Scalar();
  if (is_word(spec, text)) return text;  // a number parameter's word ("auto")
  json value;
  switch (spec.type) {
    case ParamType::Float: {
      double v = 0;
      if (!parse_double(text, v)) {
        throw RecipeError(where, fmt::format("{} must be {} (got '{}')", path, expected(spec), text));
      }
      value = v;  // stored as a double even when written "1": one canonical form
      break;
    }
    case ParamType::Int: {
      double v = 0;
      if (!parse_double(text, v) || v != std::floor(v) || std::abs(v) > 9.0e15) {
        throw RecipeError(where, fmt::format("{} must be {} (got '{}')", path, expected(spec), text));
      }
      value = static_cast<std::int64_t>(v);
      break;
    }
    case ParamType::Bool: {
      if (text == "true" || text == "false") {
        value = text == "true";
      } else {
        throw RecipeError(where, fmt::format("{} must be true or false (got '{}')", path, text));
      }
      break;
    }
    case ParamType::String:
      value = text;
      break;
  }
  check_range(value, spec, path, where);
  return value;
}

std::string nearest_key_hint(const std::string& unknown, const std::vector<std::string>& known) {
  std::string best;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const auto& k : known) {
    const size_t d = edit_distance(unknown, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  const size_t allowed = std::max<size_t>(2, unknown.size() / 3);
  // A known key that starts with the unknown one ("mean" for "mean_um")
  // is as good a guess as a near spelling.
  if (best_distance > allowed) {
    for (const auto& k : known) {
      if (unknown.size() >= 3 && k.rfind(unknown, 0) == 0) return fmt::format(" (did you mean '{}'?)", k);
    }
  }
  if (best.empty() || best_distance > allowed) return "";
  return fmt::format(" (did you mean '{}'?)", best);
}

}  // namespace ppipe::pipeline
