#pragma once
// Presentation: the report's figures drawn as SVG by PLplot (dtes::render, linked by the CLI only; the document
// model and the text writers stay in dtes::core, free of any plotting library).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dtes/report.hpp"

namespace dtes::report {

// Where a figure's parts land on the page, in SVG user units (origin bottom left, y up): the plot frame, the legend
// box (none when the figure has no legend) and every drawn data point and marker end point, per series (consecutive
// points of one polyline form its segments). What the legend-overlap test checks.
struct Box {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
};
struct FigureGeometry {
  double page_width = 0, page_height = 0;
  Box plot;
  std::optional<Box> legend;
  std::vector<std::vector<std::pair<double, double>>> polylines;  // each drawn line or point set
  // Each series as drawn, in Figure::series order: its PLplot line style (1 solid, 2–8 dashed; 0 for points) and
  // palette colour, the same in its legend entry.
  std::vector<int> series_styles, series_colors;
  // Contour maps (Figure::contour): the colour bar with its tick labels and title, the level values (real z, the
  // colour bar's labels), every filled polygon and every contour-line label box, all in page units. The design
  // point, when drawn, is the one entry of polylines (its cross's centre), labelled beside it and named in `legend`;
  // `plot` is then 4 % wider than the grid on every side when the design lies on the grid's edge.
  std::optional<Box> colorbar;
  std::vector<double> levels;
  std::vector<std::vector<std::pair<double, double>>> fills;
  std::vector<Box> line_labels;
  std::optional<Box> design_label;  // the design point's "design" beside its cross, inside the frame
  // A date axis (Figure::x_dates): each labelled tick, at its x in data units (decimal years), as drawn.
  std::vector<std::pair<double, std::string>> x_date_ticks;
  // Interval series (Series::caps): each end's cap as drawn, its two ends in page units, in the series' order.
  std::vector<std::pair<std::pair<double, double>, std::pair<double, double>>> caps;
  // A categorical y axis (Figure::y_names): each name drawn, at its y in data units.
  std::vector<std::pair<double, std::string>> y_names;
};

// Calendar ticks for an axis from lo to hi in decimal years (Julian years from 1970, as Figure::x_dates) on a frame
// frame_width page units wide (a line figure's is 632), labels font_units high (23 on a one-legend page): under two
// years, month starts every 1, 2, 3, 6 or 12 months labelled "Mar 2027" on the first tick and on Januaries, "May"
// between; from two years, year starts every 1, 2, 5, 10, … years labelled "2027"; the smallest step whose labels
// stand apart (half an em between neighbours) and are at most 8.
struct DateTick {
  double x = 0;  // decimal year of the month's or year's first day, 00:00 UTC
  std::string label;
};
std::vector<DateTick> date_ticks(double lo, double hi, double frame_width = 632, double font_units = 23);

// "Nice" contour levels covering lo..hi (both included): linear, the 1-2-5 step giving at most 12 intervals; log
// (lo > 0), 1, 2, 5 per decade up to 4 decades, half decades (1, 3) up to 6, every decade up to 12, every k-th
// decade beyond.
std::vector<double> contour_levels(double lo, double hi, bool log_scale);

std::string figure_svg(const Figure& fig);  // SVG text drawn by PLplot's svg driver (one plot at a time)
// The figure as it is drawn: each axis (and a map's colour bar) in the unit it is shown in (report::shown_unit's
// kilometres, millimetres, years; on a line figure the prefixed unit that spares PLplot's "(x10ᵏ)"), its values,
// markers, bands and the title's words naming it converted with it; reference lines at one value merged. What
// figure_svg draws, and the title the report's text names the figure by (write_report's drawn_title).
Figure figure_as_drawn(const Figure& fig);
// The same drawing, returning its geometry as well (the svg text goes to *svg when given).
FigureGeometry figure_geometry(const Figure& fig, std::string* svg = nullptr);

// write_report(doc, dir, stem, figure_svg, figure_as_drawn(f).title): the Markdown, text, HTML, JSON and
// figures/<id>.svg files of a report, the text naming each figure by the title it is drawn with.
void write_report(const Document& doc, const std::filesystem::path& dir, const std::string& stem);

}  // namespace dtes::report
