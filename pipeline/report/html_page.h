// index.html of a report: one self-contained page (inline style, no script,
// no font or file from elsewhere) that shows each figure's PNG with its
// caption: the thesis figure it corresponds to, the scenes it shows, the
// SQL (or the stored file) its numbers come from, and links to its SVG, CSV
// and gnuplot script. Figures not computed are listed with the output to add.
#pragma once

#include <string>
#include <vector>

#include "pipeline/report/figure.h"

namespace ppipe::report {

// `summary` is a paragraph under the heading (the campaign in a sentence).
std::string html_page(const std::vector<Figure>& figures, const std::string& heading,
                      const std::string& summary = "");

std::string html_escape(const std::string& text);

}  // namespace ppipe::report
