#include "pipeline/report/plot_style.h"

#include <fmt/format.h>

namespace ppipe::report {

namespace {

// Okabe & Ito (2008), "Color Universal Design": distinguishable with the
// common colour-vision deficiencies; in recipe order.
constexpr const char* kComponentColours[] = {"#E69F00", "#0072B2", "#009E73", "#CC79A7",
                                             "#D55E00", "#56B4E9", "#000000", "#F0E442"};
// Filled circle, square, triangle, diamond, inverted triangle, ... (gnuplot
// point types), and dash patterns, so that greyscale keeps them apart.
constexpr int kComponentPoints[] = {7, 5, 9, 13, 11, 15, 1, 2};
constexpr const char* kComponentDashes[] = {"solid", "(8,4)", "(2,3)", "(8,3,2,3)",
                                            "(12,4)", "(4,4)", "(8,3,2,3,2,3)", "(1,2)"};

}  // namespace

std::string gp_string(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'' ? std::string("''") : std::string(1, c));
  return quoted + "'";
}

std::string style_preamble(std::size_t components) {
  std::string text =
      "set encoding utf8\n"
      "set datafile separator comma\n"
      "set datafile columnheaders\n"
      "set datafile missing ''\n"
      "set border lw 1.2\n"
      "set grid lc rgb '#dddddd' lw 1\n"
      "set key noopaque box lc rgb '#bbbbbb'\n"
      "set tics out nomirror\n"
      // viridis (van der Walt and Smith 2015) at eight stops: lightness rises
      // monotonically, so the order of colours survives greyscale.
      "set palette defined (0 '#440154', 1 '#46327e', 2 '#365c8d', 3 '#277f8e', 4 '#1fa187', "
      "5 '#4ac16d', 6 '#a0da39', 7 '#fde725')\n";
  const std::size_t palette = sizeof kComponentColours / sizeof *kComponentColours;
  for (std::size_t k = 0; k < components; ++k) {
    text += fmt::format("set linetype {} lc rgb '{}' lw 2 pt {} ps 1.1 dt {}\n", k + 1,
                        kComponentColours[k % palette], kComponentPoints[k % palette],
                        kComponentDashes[k % palette]);
  }
  text +=
      "set style line 101 lc rgb '#0072B2' lw 2 dt solid pt 7 ps 0.6\n"
      "set style line 102 lc rgb '#D55E00' lw 2 dt (8,4) pt 5 ps 0.6\n"
      "set style line 103 lc rgb '#D55E00' lw 2 dt solid pt 7 ps 0.6\n"
      "set style line 104 lc rgb '#777777' lw 1.5 dt (6,4)\n"
      "set style line 105 lc rgb '#0072B2' lw 2 dt solid pt 7 ps 0.6\n"
      "set style line 106 lc rgb '#D55E00' lw 2 dt (8,4) pt 5 ps 0.6\n"
      "set style line 107 lc rgb '#000000' lw 1.5 pt 7 ps 1.0\n"
      "set style line 108 lc rgb '#0072B2' lw 2 dt solid pt 5 ps 0.9\n"
      "set style line 109 lc rgb '#56B4E9' lw 2 dt (8,4) pt 4 ps 0.9\n"
      "set style line 110 lc rgb '#009E73' lw 2 dt (2,3) pt 9 ps 0.9\n"
      "set style line 111 lc rgb '#000000' lw 1.5 dt (8,4)\n"
      "set style line 112 lc rgb '#000000' lw 2 dt solid\n"
      "set style line 113 lc rgb '#0072B2' lw 2 dt (8,4)\n"
      "set style line 114 lc rgb '#D55E00' lw 1.5 dt (6,4)\n"
      "set style line 115 lc rgb '#000000' lw 2 dt (2,3) pt 6 ps 0.9\n"
      "set style line 116 lc rgb '#D55E00' lw 2 dt (8,4) pt 5 ps 0.9\n"
      "set style line 117 lc rgb '#0072B2' lw 2 dt solid pt 7 ps 0.9\n";
  return text;
}

std::string terminal_line(bool svg, int width_px, int height_px) {
  // DejaVu Sans (fonts-dejavu-core) at 12 pt reads well at 100 % zoom.
  return svg ? fmt::format("set terminal svg size {},{} enhanced font 'DejaVu Sans,12' "
                           "linewidth 1.2 background rgb 'white'\n",
                           width_px, height_px)
             : fmt::format("set terminal pngcairo size {},{} enhanced font 'DejaVu Sans,12' "
                           "linewidth 1.2 background rgb 'white'\n",
                           width_px, height_px);
}

}  // namespace ppipe::report
