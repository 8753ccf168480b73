#include "pipeline/recipe_yaml.h"

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <vector>

#include "pipeline/recipe.h"
#include "pipeline/recipe_values.h"
#include "pipeline/utf8.h"

namespace ppipe::pipeline {

namespace {

// Aliases let a short file name one node many times; the walk visits each
// use, so it is bounded rather than exponential in the number of aliases.
constexpr std::uint64_t kMaxNodesVisited = 10'000'000;

std::string show_location(const SourceLocation& where) {
  return fmt::format("{}:{}:{}", where.file, where.line, where.column);
}

class TreeCheck {
 public:
  explicit TreeCheck(const std::string& file) : file_(file) {}

  void visit(const YAML::Node& node) {
    if (++visited_ > kMaxNodesVisited) {
      throw RecipeError(location_of(node, file_),
                        fmt::format("the recipe expands to more than {} values (through YAML "
                                    "aliases?)", kMaxNodesVisited));
    }
    if (node.IsScalar()) {
      check_utf8(node);
    } else if (node.IsSequence()) {
      for (const YAML::Node& item : node) visit(item);
    } else if (node.IsMap()) {
      std::map<std::string, SourceLocation> seen;
      for (auto it = node.begin(); it != node.end(); ++it) {
        visit(it->first);
        if (it->first.IsScalar()) {
          const SourceLocation here = location_of(it->first, file_);
          const auto [first, inserted] = seen.emplace(it->first.Scalar(), here);
          if (!inserted) {
            throw RecipeError(here, fmt::format("duplicate key '{}' (first at {})",
                                                it->first.Scalar(), show_location(first->second)));
          }
        }
        visit(it->second);
      }
    }
  }

 private:
  void check_utf8(const YAML::Node& node) const {
    const std::string& text = node.Scalar();
    if (const auto bad = first_invalid_utf8(text)) {
      throw RecipeError(location_of(node, file_),
                        fmt::format("the text is not valid UTF-8 (byte 0x{:02x} at offset {})",
                                    static_cast<unsigned char>(text[*bad]), *bad));
    }
  }

  std::string file_;
  std::uint64_t visited_ = 0;
};

// The line of the "---" that starts the second document: the node's own
// position is its first value, or the end of the file when it is empty.
SourceLocation second_document(const std::string& text, const std::string& file) {
  int line = 1, markers = 0;
  bool content_before = false;  // a first document without its own "---"
  for (std::size_t start = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string row = text.substr(start, end - start);
    if (row.rfind("---", 0) == 0) {
      if (++markers == (content_before ? 1 : 2)) return {file, line, 1};
    } else if (!row.empty() && row[0] != '#' && row.find_first_not_of(" \t\r") != std::string::npos) {
      content_before = content_before || markers == 0;
    }
    start = end + 1;
  }
  return {file, line, 1};
}

}  // namespace

YAML::Node parse_recipe_yaml(const std::string& text, const std::string& file) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw RecipeError({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    throw RecipeError(second_document(text, file),
                      "a second YAML document; a recipe is one document (remove the '---' "
                      "and what follows, or merge it into the first)");
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
  TreeCheck(file).visit(root);
  return root;
}

}  // namespace ppipe::pipeline
