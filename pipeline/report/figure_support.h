// Small pieces the figure families share: a table built from columns of
// numbers, a scene's section title, the gnuplot clauses that draw one
// series per component.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/report/figure.h"

namespace ppipe::report {

// A table of numeric columns of equal length.
Table numeric_table(const std::vector<std::string>& names,
                    const std::vector<std::vector<double>>& columns);

// "Scene 3: placement.phi0=0.05, rep 1".
std::string scene_group(const SceneInfo& scene);
// "scene 3 (placement.phi0=0.05, rep 1)".
std::string scene_shows(const SceneInfo& scene);

// `plot` clauses, one per component k present in the table's column
// `component_column`, drawing y against x with line type k + 1, titled with
// the component's name: "DATA using X:(column('component')==0 ? Y : NaN)
// with STYLE lt 1 title 'API', ...". `x` and `y` are gnuplot expressions.
std::string per_component_clauses(const std::vector<std::string>& components, const std::string& x,
                                  const std::string& y, const std::string& style,
                                  const std::string& component_column = "component");

// gnuplot's tics for the components: ("API" 0, "filler" 1).
std::string component_tics(const std::vector<std::string>& components);

// gnuplot `column('name')`.
std::string col(const std::string& name);

// Largest and smallest value of a numeric column (NaN if none).
double column_max(const Table& table, const std::string& column);
double column_min_positive(const Table& table, const std::string& column);

// gnuplot tics at 1, 2 and 5 times each power of ten in [low, high]: a log
// axis spanning about a decade gets labels ("(0.5, 1, 2, 5)").
std::string log_tics(double low, double high);

// For a log axis of a few swept values (N of an N-sweep): the range a
// little beyond them and a tic at each distinct value, "set xrange [..]\n
// set xtics (200, 500, 1000)\n".
std::string swept_log_axis(const Table& table, const std::string& column);

// Where a figure from a LAMMPS stage's run.h5 takes its numbers:
// "objects/ab/abcd.../run.h5 (DATASETS; the object of stage STAGE: SELECT
// key FROM scene_stages WHERE ...)".
std::string run_artifact_text(ReportSource& source, std::int64_t scene, const std::string& stage,
                              const std::string& datasets);
// Columns of run.h5's time series (timeseries/<column>) as a table.
Table run_time_series(const std::filesystem::path& run_file,
                      const std::vector<std::string>& columns);

// Numeric value of a cell (NaN for NULL or text).
double number(const pipeline::SqlValue& value);
int column_index(const Table& table, const std::string& column);

}  // namespace ppipe::report
