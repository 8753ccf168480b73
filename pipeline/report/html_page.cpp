#include "pipeline/report/html_page.h"

#include <fmt/format.h>

#include <algorithm>

namespace ppipe::report {

std::string html_escape(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

namespace {

constexpr const char* kStyle = R"CSS(
body { font-family: "DejaVu Sans", sans-serif; max-width: 1000px; margin: 2em auto; padding: 0 1em; color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; } h2 { font-size: 1.3em; border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
figure { margin: 1.5em 0 2.5em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: .95em; }
figcaption .title { font-weight: bold; }
pre { background: #f5f5f5; padding: .6em; overflow-x: auto; font-size: .85em; white-space: pre-wrap; }
ul.missing li { margin: .2em 0; }
.files a { margin-right: 1em; }
nav ul { columns: 2; }
)CSS";

std::string figure_html(const Figure& figure) {
  std::string source;
  if (!figure.sql.empty()) {
    source = fmt::format(
        "<details><summary>SQL of these numbers (<code>ppipe query --csv</code> prints "
        "{}.csv)</summary><pre>{}</pre></details>",
        html_escape(figure.name), html_escape(figure.sql));
  }
  if (!figure.reference_sql.empty()) {
    source += fmt::format("<details><summary>SQL of the reference lines</summary><pre>{}</pre></details>",
                          html_escape(figure.reference_sql));
  }
  if (!figure.artifact_source.empty()) {
    source += fmt::format("<p>Numbers from the stored file: <code>{}</code></p>",
                          html_escape(figure.artifact_source));
  }
  return fmt::format(
      "<figure id=\"{0}\">\n<img src=\"{0}.png\" width=\"{1}\" height=\"{2}\" alt=\"{3}\">\n"
      "<figcaption><span class=\"title\">{3}</span> (corresponds to thesis {4}). {5}<br>\n"
      "Shows: {6}.<br>\n<span class=\"files\"><a href=\"{0}.svg\">SVG</a><a href=\"{0}.csv\">"
      "data (CSV)</a><a href=\"{0}.gp\">gnuplot script</a></span>\n{7}</figcaption>\n</figure>\n",
      html_escape(figure.name), figure.width_px, figure.height_px, html_escape(figure.title),
      html_escape(figure.thesis_figures), html_escape(figure.description),
      html_escape(figure.shows), source);
}

}  // namespace

std::string html_page(const std::vector<Figure>& figures, const std::string& heading,
                      const std::string& summary) {
  std::string page = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>{0}</title>\n<style>{1}</style>\n</head>\n<body>\n<h1>{0}</h1>\n",
      html_escape(heading), kStyle);
  if (!summary.empty()) page += "<p>" + html_escape(summary) + "</p>\n";
  // Groups in the order their first figure comes.
  std::vector<std::string> groups;
  for (const auto& figure : figures) {
    if (std::find(groups.begin(), groups.end(), figure.group) == groups.end()) {
      groups.push_back(figure.group);
    }
  }
  page += "<nav><ul>\n";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    page += fmt::format("<li><a href=\"#group-{}\">{}</a></li>\n", g, html_escape(groups[g]));
  }
  page += "</ul></nav>\n";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    page += fmt::format("<h2 id=\"group-{}\">{}</h2>\n", g, html_escape(groups[g]));
    std::string missing;
    for (const auto& figure : figures) {
      if (figure.group != groups[g]) continue;
      if (figure.computed()) {
        page += figure_html(figure);
      } else {
        const std::string why = figure.missing_reason.empty()
                                    ? "add " + figure.missing_output + " to outputs"
                                    : figure.missing_reason;
        missing += fmt::format("<li class=\"not-computed\">{} (thesis {}): not computed: {}</li>\n",
                               html_escape(figure.title), html_escape(figure.thesis_figures),
                               html_escape(why));
      }
    }
    if (!missing.empty()) page += "<ul class=\"missing\">\n" + missing + "</ul>\n";
  }
  page += "</body>\n</html>\n";
  return page;
}

}  // namespace ppipe::report
