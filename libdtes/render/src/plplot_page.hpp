#pragma once
// What the line figures (report_svg.cpp) and the contour maps (contour_svg.cpp) share: PLplot's page setup, the
// page size and the gap between the frame and whatever sits beside it (legend, colour bar).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <plplot.h>

#include "dtes/report_svg.hpp"

namespace dtes::report::detail {

constexpr double kPageHeight = 560, kPlotWidth = 800;
constexpr double kLegendGap = 0.03;  // between the frame and a legend or colour bar, in viewport widths
// The frame's bottom and top, in page heights: room below for the tick labels and the x label with its descenders
// (at 0.14 a "p" of the label was cut by the page's edge), above for the title.
constexpr double kFrameBottom = 0.16, kFrameTop = 0.88;
constexpr double kFrameLeft = 0.16 * kPlotWidth;  // page units: room for the y tick labels and the y label

// The frame's margins in page units on a page page_height high whose text is font_units high (tick_font_units):
// the fixed ones above, or more where the text needs it (PLplot's text grows with the page's width, a long legend's
// page). note: a note under the title; ticks_out: how far outward ticks reach above the frame (a contour map's).
struct FrameMargins {
  double left = 0, bottom = 0, top = 0;
};
FrameMargins frame_margins(double page_height, double font_units, bool note, double ticks_out = 0);

// PLplot's character height in page units for a font `font_units` high (tick_font_units; the size is 1.317 × the
// height, measured on PLplot 5.15's svg output).
constexpr double kSvgFontPerCharHeight = 1.317;
inline double char_height(double font_units) { return font_units / kSvgFontPerCharHeight; }

// The UTF-8 code points of a text (what the width estimates count as glyphs).
inline std::size_t code_points(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

// Starts a PLplot stream drawing to `file` with the svg driver: a page of width x height units, white background,
// colour map 0 = white, black, the eight series colours (2–9), grid grey (10), marker grey (11).
void begin_svg_page(const std::string& file, double width, double height);
// PLplot's default character height in page units on a page page_width × page_height units: 4 mm per 200 mm of the
// page's mean side (plP_subpInit), so (width + height) / 100; a long legend's wider page has larger text.
inline double default_char_height(double page_width, double page_height) { return (page_width + page_height) / 100; }
// Width in page units of a text set font_units high in DejaVu Sans (the sans-serif PLplot's svg output is shown in),
// from the font's advance widths (text_metrics.cpp): what a box around the text must hold.
double glyph_text_width(const std::string& text, double font_units);

// A legend's entries in pllegend's parallel arrays.
struct LegendEntries {
  std::vector<PLINT> opts{}, colors{}, styles{}, symcolors{}, symnumbers{}, text_colors{};
  std::vector<PLFLT> widths{}, symscales{};
  std::vector<const char*> texts{}, symbols{};
};
// A legend's look, in character heights of the page's default size: its line (or symbol) sample's width; the text
// at 0.8 of the page's size; 0.6 of a height between the box and the sample or the text, 0.8 between the two, and a
// height between the box and the page's right edge.
struct LegendStyle {
  double sample_heights = 3.0;
};
constexpr double kLegendTextScale = 0.8, kLegendPad = 0.6, kLegendTextGap = 0.8, kLegendPageMargin = 1.0;
// Page width a legend with these labels needs beside the plot (beyond kPlotWidth): the frame's gap, its box fitted
// to the longest label (fitted_legend_width) on a page whose text grows with the page, and a margin to the edge.
double legend_width(const std::vector<std::string>& labels, const LegendStyle& style = {});
// The box width of a legend of these labels on a page page_width units wide: the sample, the gap, the longest text
// and the pads on either side.
double fitted_legend_width(const std::vector<std::string>& labels, const LegendStyle& style, double page_width);
// Draws a legend beside the frame `plot` (g.plot), its box's left edge kLegendGap frame widths right of it, level
// with the frame's top (at_top) or bottom, the box fitted to its longest text (pllegend's own box is as wide as
// PLplot's Hershey measure of the text); the box drawn, in page units (legend.cpp).
Box draw_fitted_legend(const LegendEntries& e, const FigureGeometry& g, bool at_top, const LegendStyle& style = {});
// A date x axis (Figure::x_dates) over the window [lo, hi] × [ylo, yhi], on a frame frame_width page units wide,
// labels font_units high: grid, ticks, labels; what it labelled.
std::vector<std::pair<double, std::string>> draw_date_axis(double lo, double hi, double ylo, double yhi,
                                                           double frame_width, double font_units);

// The SVG font-size, in page units, of PLplot's current character height on a page page_width units wide: PLplot
// scales its default height with the page (23 units on a 1187-unit page, 28 on 1559), and the svg driver writes
// 1.317 × the height in points (measured on both). Valid while a page is being drawn.
double tick_font_units(double page_width);
// Estimated width in page units of a text font_units high: 0.65 em a glyph (DejaVu Sans's digits are 0.636, its
// letters 0.3–0.9), 0.35 for a space, full stop or comma; errs wide, so that labels judged apart are apart.
double text_width(const std::string& text, double font_units);
// The common factor PLplot writes beside a linear axis's labels ("(x10⁴)", at the y axis's top left) for labels at
// multiples of `tick` (0: PLplot's default interval): 10ᵏ, k the leading digit's place of the larger end, or 1 (none).
// PLplot 5.15's pldprec with its default 4 digits: the larger end needs more than 4 digits (a minus sign counts), or
// an end below 1 needs more than 2 decimals to resolve the tick (0.7486 … 0.7496 is written "7.486 (x10⁻¹)").
double plplot_label_scale(double lo, double hi, double tick = 0);
// The plbox option a log axis from 10^lo to 10^hi adds: "o" (labels from a label function it installs, every second
// decade) beyond 6 labelled decades, where each decade's "10ᵏ" touched the next on a small frame; else "".
std::string log_label_option(double lo, double hi);
// A tick interval for a linear axis from lo to hi on a frame frame_width page units wide, labels font_units high,
// whose labels stand apart: 0 (PLplot's own choice) when PLplot's default interval leaves half an em between its
// labels, else the smallest 1-2-5 interval above it that does (a tornado's narrow frame wrote "-1.0-0.8-0.6" as one
// string).
double linear_tick_that_fits(double lo, double hi, double frame_width, double font_units);
// The title and axis labels at pllab's places, each shrunk to fit the page if it would not; the title kept right of
// the frame's left edge when PLplot writes the y axis's "(x10ᵏ)" there (y_exponent), and a note under it at 0.8 of
// the size (the locus's "(scales not equal)") when given, clear of the frame and of ticks reaching ticks_out above it
// (frame_layout.cpp; frame_margins leaves the room).
void draw_axis_labels(const std::string& x_label, const std::string& y_label, const std::string& title,
                      const FigureGeometry& g, const std::string& note = "", bool y_exponent = false,
                      double ticks_out = 0);
// A linear length axis in metres reads in millimetres below 10 cm ("0.5" mm, not 5 × 10⁻⁴ m) and in kilometres from
// 10 km (not under PLplot's "(x10⁴)"), a linear axis in days reaching two years in years, and so does a map's colour
// bar: report::shown_unit decides, and the values and the label's unit (and the title's words naming the axis) are
// converted together (axis_units.cpp). Log axes keep their units (their ticks are decades).
void prefer_shown_units(Figure& f);
// The unit of an axis label "… [unit]" (words may follow: "z₂ − z_cm [m] (toward the Earth)"), if it has one.
std::optional<std::string> label_unit(const std::string& label);
// An axis's drawn extent, in its label's unit.
struct AxisSpan {
  double lo = 0, hi = 0;
};
// A unit to draw an axis in, and the factor its values take (the value in it is the value in the label's unit × it).
struct UnitChange {
  std::string unit;
  double factor = 1;
};
// Where PLplot would write "(x10ᵏ)" beside an axis labelled "… [unit]" over any of `spans` (one axis, or both axes
// of an equal-scales locus, which must keep one unit), the nearest unit of the same quantity (mm/s, mrad, µN, km,
// years for days) over which it writes none; nullopt when none is needed or no unit of the label's quantity helps.
std::optional<UnitChange> unit_without_exponent(const std::string& label, const std::vector<AxisSpan>& spans);
// Converts one axis (x or y) of f: its label's unit (and the same words in the title) and every value along it.
void change_axis_unit(Figure& f, bool x, const UnitChange& c);
// A Figure with `contour` set; the caller holds PLplot's lock.
FigureGeometry contour_geometry(const Figure& fig, std::string* svg_out);

}  // namespace dtes::report::detail
