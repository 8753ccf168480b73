// One figure of a report: what it shows, where its numbers come from, the
// numbers themselves (written beside it as NAME.csv) and the gnuplot
// commands that draw them. A figure whose data the campaign did not compute
// carries the output to add instead of numbers.
#pragma once

#include <cstdint>
#include <string>

#include "pipeline/report/report_source.h"

namespace ppipe::report {

struct Figure {
  std::string name;            // file stem in the report folder: "scene-1-compression"
  std::string group;           // the page's section: "Scene 1 (...)" or "Campaign"
  std::string title;           // "Packing fraction and coordination during compression"
  std::string thesis_figures;  // "Fig. 4.2"
  std::string description;     // what is drawn, in a sentence or two
  std::string shows;           // the scenes and replicates drawn
  // The SELECT whose result is NAME.csv, to be run as it is with
  // `ppipe query --csv`; empty when the numbers come from an artifact.
  std::string sql;
  // For numbers read from a stored artifact: which file and datasets.
  std::string artifact_source;
  // The SELECT of reference values drawn over the data (tolerances, say).
  std::string reference_sql;
  Table data;
  // gnuplot commands; the data file is the variable DATA. They run twice,
  // for the PNG and for the SVG, each time after `reset`.
  std::string plot;
  int width_px = 900;
  int height_px = 560;
  // Not empty: the campaign did not compute the data; the page says "not
  // computed: add OUTPUT to outputs".
  std::string missing_output;
  // Not empty: why the data are missing although the output was asked for
  // (a failed stage, say); the page says "not computed: REASON" instead.
  std::string missing_reason;
  // The scene a per-scene figure shows (0: a campaign figure).
  std::int64_t scene_id = 0;

  bool computed() const { return missing_output.empty(); }
};

// A figure that could not be drawn because `output` was not computed.
inline Figure not_computed(std::string name, std::string group, std::string title,
                           std::string thesis_figures, std::string output) {
  Figure figure;
  figure.name = std::move(name);
  figure.group = std::move(group);
  figure.title = std::move(title);
  figure.thesis_figures = std::move(thesis_figures);
  figure.missing_output = std::move(output);
  return figure;
}

}  // namespace ppipe::report
