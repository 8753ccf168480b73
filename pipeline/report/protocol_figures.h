// The run-time-against-error figures of the protocol benchmark
// (tools/bench/protocol_bench.sh, docs/performance.md): per benchmark scene,
// the CPU seconds of compress + adhere of every protocol variant against
// the absolute error of its packing fraction and of its Z_nr (each the mean
// paired difference from the converged reference, with its 95 % interval),
// the Pareto front drawn and the thesis protocol marked. They are drawn from
// the CSV that tests/bench/protocol_table writes, by `ppipe report
// --protocols FILE`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/report/figure.h"

namespace ppipe::report {

// protocols.csv as protocol_table writes it: a header, then plain fields
// (no quotes: the scene and variant names are the script's own). Throws
// std::invalid_argument naming the file and line if a row is malformed.
Table read_protocol_table(const std::filesystem::path& csv);

// A variant is on the Pareto front when no other variant of its scene is
// at most as costly and at most as wrong, and better in one of the two.
// `cost` and `error` per variant; returns one flag per variant.
std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error);

// Two figures per scene of the table (|error in phi|, |error in Z_nr|);
// variants without both numbers (not run, or not yet compared with the
// reference) are left out, and a scene with fewer than two variants left
// gives a figure that says so.
std::vector<Figure> protocol_figures(const Table& protocols, const std::string& source_name);

}  // namespace ppipe::report
