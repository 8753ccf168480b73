// The look every figure shares, so that the same thing is drawn the same
// way everywhere: one colour, dash and point type per component in recipe
// order (distinct in greyscale too: the dashes and points differ, the
// Okabe-Ito colours differ in lightness), fixed styles for the quantities
// that recur (phi, Z, Z_nr, C, PR, model curves), and a colour map whose
// lightness rises monotonically (viridis), so heat maps survive greyscale
// printing.
#pragma once

#include <string>

namespace ppipe::report {

// gnuplot `set linetype` lines for K components (line types 1..K) and the
// quantity styles (line styles below), the data file format, and fonts.
std::string style_preamble(std::size_t components);

// The terminal line: pngcairo or svg, in pixels.
std::string terminal_line(bool svg, int width_px, int height_px);

// Line style numbers for recurring quantities (`ls N`).
inline constexpr int kStylePhi = 101;        // packing fraction: blue, solid
inline constexpr int kStyleZ = 102;          // Z: red, dashed (thesis Fig. 4.2)
inline constexpr int kStyleZnr = 103;        // Z_nr: red, solid
inline constexpr int kStyleReference = 104;  // a reference value (Z = 6, a tolerance): grey dashed
inline constexpr int kStyleCundall = 105;    // C: blue
inline constexpr int kStylePressureRatio = 106;  // PR: red
inline constexpr int kStyleSimulation = 107;     // simulations: black points with error bars
inline constexpr int kStyleLmpm = 108;           // LMPM (component means): blue
inline constexpr int kStyleLmpmBins = 109;       // LMPM (size bins): blue, dashed
inline constexpr int kStyleMasterCurve = 110;    // master curve: green
inline constexpr int kStyleFit = 111;            // a fitted curve: black dashed
inline constexpr int kStyleStange = 112;         // Stange: black
inline constexpr int kStyleHilden = 113;         // Hilden: blue
inline constexpr int kStyleMarker = 114;         // a marked value (maximum, minimum): vermillion dashed
inline constexpr int kStyleNoContact = 115;      // share without contact: black dotted, open circles
inline constexpr int kStyleRattlers = 116;       // share of rattlers (< 4 contacts): vermillion dashed
inline constexpr int kStyleNonRattlers = 117;    // share of non-rattlers: blue solid

// The legend of a figure with one curve per component: beside the plot,
// where it never covers a curve.
inline constexpr const char* kComponentKey = "set key outside right top\n";

// gnuplot string literal (single quotes doubled).
std::string gp_string(const std::string& text);

}  // namespace ppipe::report
