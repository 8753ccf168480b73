// Every figure of a report, in page order: for each scene asked for (by
// default the campaign's first), the figures of one packing; then the
// campaign's: master curves, sweeps, variability, the LMPM fit.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/report/figure.h"

namespace ppipe::report {

// Throws std::invalid_argument for a scene id that is not an active scene
// of the campaign.
std::vector<Figure> report_figures(ReportSource& source, const std::vector<std::int64_t>& scene_ids);

}  // namespace ppipe::report
