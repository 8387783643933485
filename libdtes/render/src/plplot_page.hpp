#pragma once
// What the line figures (report_svg.cpp) and the contour maps (contour_svg.cpp) share: PLplot's page setup, the
// page size and the gap between the frame and whatever sits beside it (legend, colour bar).
#include <string>
#include <utility>
#include <vector>

#include "dtes/report_svg.hpp"

namespace dtes::report::detail {

constexpr double kPageHeight = 560, kPlotWidth = 800;
constexpr double kLegendGap = 0.03;  // between the frame and a legend or colour bar, in viewport widths
// The frame's bottom and top, in page heights: room below for the tick labels and the x label with its descenders
// (at 0.14 a "p" of the label was cut by the page's edge), above for the title.
constexpr double kFrameBottom = 0.16, kFrameTop = 0.88;

// Starts a PLplot stream drawing to `file` with the svg driver: a page of width x height units, white background,
// colour map 0 = white, black, the eight series colours (2–9), grid grey (10), marker grey (11).
void begin_svg_page(const std::string& file, double width, double height);
// Page width a legend with these labels needs beside the plot.
double legend_width(const std::vector<std::string>& labels);
// A date x axis (Figure::x_dates) over the window [lo, hi] × [ylo, yhi]: grid, ticks, labels; what it labelled.
std::vector<std::pair<double, std::string>> draw_date_axis(double lo, double hi, double ylo, double yhi);
// The title and axis labels at pllab's places, each shrunk to fit the page if it would not.
void draw_axis_labels(const std::string& x_label, const std::string& y_label, const std::string& title,
                      const FigureGeometry& g);
// A Figure with `contour` set; the caller holds PLplot's lock.
FigureGeometry contour_geometry(const Figure& fig, std::string* svg_out);

}  // namespace dtes::report::detail
