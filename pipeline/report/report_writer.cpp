#include "pipeline/report/report_writer.h"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "pipeline/report/html_page.h"
#include "pipeline/report/plot_style.h"

namespace fs = std::filesystem;

namespace ppipe::report {

namespace {

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

std::string csv_text(const Table& table) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* memory = ::open_memstream(&buffer, &size);
  if (!memory) throw std::runtime_error("out of memory");
  cli::print_table(memory, table, cli::TableFormat::Csv);
  std::fclose(memory);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

std::string figure_script(const Figure& figure, std::size_t components) {
  std::string script = fmt::format(
      "# {} ({})\n# Written by ppipe report; run `gnuplot {}.gp` in this folder to draw it "
      "again from {}.csv.\n",
      figure.title, figure.thesis_figures, figure.name, figure.name);
  for (const bool svg : {false, true}) {
    script += "reset\n" + style_preamble(components);
    script += fmt::format("DATA = {}\n", gp_string(figure.name + ".csv"));
    script += terminal_line(svg, figure.width_px, figure.height_px);
    script += fmt::format("set output {}\n", gp_string(figure.name + (svg ? ".svg" : ".png")));
    script += figure.plot;
    if (!figure.plot.empty() && figure.plot.back() != '\n') script += "\n";
    script += "unset output\n";
  }
  return script;
}

ReportSummary write_report(const std::vector<Figure>& figures, std::size_t components,
                           const std::string& heading, const std::string& campaign_summary,
                           const fs::path& folder, PlotProgram& program) {
  fs::create_directories(folder);
  ReportSummary summary;
  for (const Figure& figure : figures) {
    if (!figure.computed()) {
      summary.not_computed++;
      continue;
    }
    write_text(folder / (figure.name + ".csv"), csv_text(figure.data));
    const fs::path script = folder / (figure.name + ".gp");
    write_text(script, figure_script(figure, components));
    program.run(script, folder);
    summary.drawn++;
  }
  write_text(folder / "index.html", html_page(figures, heading, campaign_summary));
  return summary;
}

}  // namespace ppipe::report
