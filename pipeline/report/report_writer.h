// Writes a report folder: for every computed figure NAME.csv (its numbers),
// NAME.gp (the gnuplot script, runnable again by hand in the folder),
// NAME.png and NAME.svg; and index.html, which shows them with their
// captions and lists the figures that were not computed. Everything the
// page uses is in the folder: it opens offline.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/report/figure.h"
#include "pipeline/report/plot_program.h"

namespace ppipe::report {

struct ReportSummary {
  std::size_t drawn = 0;
  std::size_t not_computed = 0;
};

// `heading` names the campaign on the page, `campaign_summary` says what
// it is (scenes, components, swept parameters) under it.
ReportSummary write_report(const std::vector<Figure>& figures, std::size_t components,
                           const std::string& heading, const std::string& campaign_summary,
                           const std::filesystem::path& folder, PlotProgram& program);

// The gnuplot script of a figure, writing NAME.png and NAME.svg from NAME.csv.
std::string figure_script(const Figure& figure, std::size_t components);

// The CSV text of a table, exactly as `ppipe query --csv` prints it.
std::string csv_text(const Table& table);

}  // namespace ppipe::report
