#include "pipeline/recipe_yaml.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <cstdint>
#include <map>
#include <sstream>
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

// Where the documents of a YAML stream start, without building them.
// yaml-cpp 0.7 (Debian 12) has a parser that, at a token no node can begin
// with (a ',' outside [] or {}), reports an empty document and leaves the
// token where it is, so the next call reports another at the same place:
// YAML::LoadAll then loops forever, allocating (found by the recipe
// fuzzer: tests/fuzz/regressions/stray-comma-hang.yaml; yaml-cpp fixed it
// upstream in 2024). Two documents starting at one position are that
// loop, not a second document.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Throws RecipeError at a token the parser is stuck on, or at the start of
// a second document; at most two documents are looked at.
void require_one_document(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
  }
  if (starts.marks.size() < 2) return;
  const YAML::Mark& first = starts.marks[0];
  const YAML::Mark& second = starts.marks[1];
  if (second.pos == first.pos) {
    const char at = first.pos >= 0 && static_cast<std::size_t>(first.pos) < text.size()
                        ? text[static_cast<std::size_t>(first.pos)]
                        : ' ';
    throw RecipeError({file, first.line + 1, first.column + 1},
                      fmt::format("YAML syntax error: unexpected '{}' (no value can start "
                                  "with it here)",
                                  at));
  }
  throw RecipeError(second_document(text, file),
                    "a second YAML document; a recipe is one document (remove the '---' "
                    "and what follows, or merge it into the first)");
}

}  // namespace

YAML::Node parse_recipe_yaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    require_one_document(text, file);
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw RecipeError({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  TreeCheck(file).visit(root);
  return root;
}

}  // namespace ppipe::pipeline
