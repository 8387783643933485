#include "dtes/report_svg.hpp"

#include <plplot.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "dtes/io.hpp"
#include "plplot_page.hpp"

namespace dtes::report {

namespace detail {
namespace {
const int kPalette[][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                           {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
}  // namespace

// Page width the legend needs beside the plot: its line sample and the longest label (up to about 15 units per character
// at the legend's text scale; the legend test checks the box stays on the page).
double legend_width(const std::vector<std::string>& labels) {
  std::size_t chars = 0;
  for (const auto& l : labels) {
    std::size_t n = 0;
    for (unsigned char c : l) n += (c & 0xC0) != 0x80;  // UTF-8 code points
    chars = std::max(chars, n);
  }
  return std::min(1200.0, 170.0 + 15.5 * static_cast<double>(chars));
}

void begin_svg_page(const std::string& file, double width, double height) {
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev("svg");
  plsfnam(file.c_str());
  plspage(0, 0, static_cast<PLINT>(width), static_cast<PLINT>(height), 0, 0);
  plscolbg(255, 255, 255);
  plscmap0n(16);
  plscol0(0, 255, 255, 255);
  plscol0(1, 0, 0, 0);
  for (int k = 0; k < 8; ++k) plscol0(2 + k, kPalette[k][0], kPalette[k][1], kPalette[k][2]);
  plscol0(10, 215, 215, 215);  // grid
  plscol0(11, 60, 60, 60);     // markers
  plscol0(12, 175, 175, 175);  // muted series
  plinit();
  plfontld(1);
  plcol0(1);
  pladv(0);
}
}  // namespace detail

// ---------- SVG via PLplot ----------

using namespace detail;

namespace {
std::mutex plplot_mutex;  // PLplot keeps global state: one plot at a time

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); } }
  void finalize(bool log_axis) {
    if (!std::isfinite(lo)) { lo = 0; hi = 1; return; }
    if (log_axis) {
      // A log axis is labelled at decades only: widen it to whole decades so at least two labelled ticks show.
      lo = std::floor(lo + 1e-9);
      hi = std::ceil(hi - 1e-9);
      if (hi <= lo) hi = lo + 1;
      return;
    }
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) { const double d = std::max(std::abs(hi) * 0.05, 1e-9); lo -= d; hi += d; }
    else { const double d = 0.04 * (hi - lo); lo -= d; hi += d; }
  }
};

}  // namespace

FigureGeometry figure_geometry(const Figure& fig, std::string* svg_out) {
  std::lock_guard lock(plplot_mutex);
  if (fig.contour) return contour_geometry(fig, svg_out);
  // Transform data for log axes (PLplot plots log10 values with log-labelled axes).
  auto tx = [&](double v) { return fig.log_x ? (v > 0 ? std::log10(v) : NAN) : v; };
  auto ty = [&](double v) { return fig.log_y ? (v > 0 ? std::log10(v) : NAN) : v; };
  Range xr, yr;
  for (const auto& s : fig.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double x = tx(s.x[i]), y = ty(s.y[i]);
      if (std::isfinite(x) && std::isfinite(y)) { xr.add(x); yr.add(y); }
    }
  for (const auto& b : fig.bands)
    for (std::size_t i = 0; i < b.x.size() && i < b.low.size() && i < b.high.size(); ++i)
      for (double y : {b.low[i], b.high[i]}) {
        const double x = tx(b.x[i]), yy = ty(y);
        if (std::isfinite(x) && std::isfinite(yy)) { xr.add(x); yr.add(yy); }
      }
  // A marker the caption promises must be on the plot even when it lies beyond the data.
  for (const auto& mk : fig.markers) (mk.axis == Marker::Axis::x ? xr.add(tx(mk.value)) : yr.add(ty(mk.value)));
  xr.finalize(fig.log_x);
  yr.finalize(fig.log_y);

  std::vector<const Series*> named;
  for (const auto& s : fig.series) if (!s.name.empty()) named.push_back(&s);
  const bool has_legend = fig.series.size() > 1 || !named.empty() || !fig.markers.empty() || !fig.bands.empty();
  FigureGeometry g;
  std::vector<std::string> labels;
  for (const auto& se : fig.series) labels.push_back(se.name);
  for (const auto& mk : fig.markers) labels.push_back(mk.label);
  for (const auto& b : fig.bands) labels.push_back(b.name);
  g.page_width = kPlotWidth + (has_legend ? legend_width(labels) : 0);
  g.page_height = kPageHeight;

  // PLplot's SVG driver writes only to a named file: a scratch file in $TMPDIR, removed however this ends
  // (io::TemporaryFile: destructor, SIGINT/SIGTERM), not a fixed /tmp name left behind on an interrupt.
  const io::TemporaryFile scratch("dtes-fig");
  const std::string file = scratch.path().string();

  begin_svg_page(file, g.page_width, g.page_height);
  // Margins in page units, whatever the legend adds on the right: room for the y label and a "(x10⁻²)" exponent on
  // the left, the x label below.
  // Names on a categorical y axis, at 0.8 of PLplot's default size (about 10.5 page units a character, measured on
  // the rendered tornado), take the room the numbers and the y label would, up to 0.55 of the plot's width.
  std::size_t name_chars = 0;
  for (const auto& [y, name] : fig.y_names) {
    std::size_t n = 0;
    for (unsigned char c : name) n += (c & 0xC0) != 0x80;
    name_chars = std::max(name_chars, n);
  }
  const double left = fig.y_names.empty() ? 0.16 : std::min(0.55, 0.05 + 10.5 * static_cast<double>(name_chars) / kPlotWidth);
  const double vx0 = left * kPlotWidth / g.page_width, vx1 = 0.95 * kPlotWidth / g.page_width;
  const double vy0 = 0.14, vy1 = 0.88;
  // Equal scales only where they leave a readable plot (a 14 km x 1 km locus would be a sliver); otherwise the
  // title says the scales differ.
  const double aspect = (yr.hi - yr.lo) / (xr.hi - xr.lo);
  std::string title = fig.title;
  if (fig.equal_axes && aspect > 0.25 && aspect < 4) {
    plvpas(vx0, vx1, vy0, vy1, aspect);
    title += " (equal scales)";
  } else {
    plvpor(vx0, vx1, vy0, vy1);
    if (fig.equal_axes) title += " (scales not equal)";
  }
  plwind(xr.lo, xr.hi, yr.lo, yr.hi);
  PLFLT px0, px1, py0, py1;  // the viewport actually used (plvpas may shrink it), normalized page units
  plgvpd(&px0, &px1, &py0, &py1);
  g.plot = {px0 * g.page_width, px1 * g.page_width, py0 * g.page_height, py1 * g.page_height};
  auto to_page = [&](double x, double y) {
    return std::pair{g.plot.x0 + (x - xr.lo) / (xr.hi - xr.lo) * (g.plot.x1 - g.plot.x0),
                     g.plot.y0 + (y - yr.lo) / (yr.hi - yr.lo) * (g.plot.y1 - g.plot.y0)};
  };
  // Light grid first, then the black frame with ticks and labels ("l": log-labelled axis).
  // A date axis draws its own grid, ticks and labels on month or year starts (date_axis.cpp).
  const std::string xopt = fig.log_x ? "l" : "", yopt = fig.log_y ? "l" : "";
  const bool dates = fig.x_dates && !fig.log_x;
  plcol0(10);
  plwidth(0.5);
  plbox(dates ? "" : ("g" + xopt).c_str(), 0, 0, ("g" + yopt).c_str(), 0, 0);
  plcol0(1);
  plwidth(1.0);
  plbox(dates ? "bc" : ("bcnst" + xopt).c_str(), 0, 0, fig.y_names.empty() ? ("bcnstv" + yopt).c_str() : "bc", 0, 0);
  if (dates) g.x_date_ticks = draw_date_axis(xr.lo, xr.hi, yr.lo, yr.hi);
  for (const auto& [y, name] : fig.y_names) {  // right-aligned just left of the frame, level with its category
    const double at = (ty(y) - yr.lo) / (yr.hi - yr.lo);
    if (at < 0 || at > 1) continue;
    plschr(0, 0.8);
    plmtex("lv", 0.8, at, 1.0, name.c_str());
    plschr(0, 1.0);
    g.y_names.emplace_back(y, name);
  }
  pllab(fig.x_label.c_str(), fig.y_label.c_str(), title.c_str());

  std::vector<PLINT> opts, colors, styles, symcolors, symnumbers, text_colors;
  std::vector<PLFLT> widths, symscales;
  std::vector<const char*> texts, symbols;
  // Bands first, under the lines: a polygon along the low curve and back along the high one, in a light tint
  // (colour 12 + k: the series colour mixed 3:1 with white), with a thick line of that tint in the legend.
  for (std::size_t k = 0; k < fig.bands.size() && k < 4; ++k) {
    const auto& b = fig.bands[k];
    PLINT r, gr, bl;
    plgcol0(2 + static_cast<PLINT>(b.color % 8), &r, &gr, &bl);
    const PLINT tint = 12 + static_cast<PLINT>(k);
    plscol0(tint, (r + 3 * 255) / 4, (gr + 3 * 255) / 4, (bl + 3 * 255) / 4);
    std::vector<PLFLT> xs, ys;
    const std::size_t n = std::min({b.x.size(), b.low.size(), b.high.size()});
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(tx(b.x[i])) && std::isfinite(ty(b.low[i]))) { xs.push_back(tx(b.x[i])); ys.push_back(ty(b.low[i])); }
    for (std::size_t i = n; i-- > 0;)
      if (std::isfinite(tx(b.x[i])) && std::isfinite(ty(b.high[i]))) { xs.push_back(tx(b.x[i])); ys.push_back(ty(b.high[i])); }
    if (xs.size() < 3) continue;
    plcol0(tint);
    plfill(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    opts.push_back(PL_LEGEND_LINE);
    colors.push_back(tint);
    text_colors.push_back(2 + static_cast<PLINT>(b.color % 8));  // the name in the full colour: the tint is too light
    styles.push_back(1);
    widths.push_back(6.0);
    symcolors.push_back(tint);
    symnumbers.push_back(1);
    symscales.push_back(1.0);
    texts.push_back(b.name.c_str());
    symbols.push_back("#(728)");
  }
  for (std::size_t k = 0; k < fig.series.size(); ++k) {
    const auto& s = fig.series[k];
    const PLINT col = s.muted ? 12 : 2 + static_cast<PLINT>(k % 8);
    plcol0(col);
    plwidth(1.5);
    // Split the line at non-finite points.
    std::vector<PLFLT> xs, ys;
    auto flush = [&] {
      if (xs.empty()) return;
      if (s.points) plpoin(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), 17);
      else if (xs.size() > 1) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      else plpoin(1, xs.data(), ys.data(), 17);
      // Markers alone have no segments between them: one "polyline" per point.
      if (s.points || xs.size() == 1)
        for (std::size_t i = 0; i < xs.size(); ++i) g.polylines.push_back({to_page(xs[i], ys[i])});
      else {
        std::vector<std::pair<double, double>> line;
        for (std::size_t i = 0; i < xs.size(); ++i) line.push_back(to_page(xs[i], ys[i]));
        g.polylines.push_back(std::move(line));
      }
      xs.clear();
      ys.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double x = tx(s.x[i]), y = ty(s.y[i]);
      if (std::isfinite(x) && std::isfinite(y)) { xs.push_back(x); ys.push_back(y); }
      else flush();
    }
    flush();
    opts.push_back(s.points ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
    colors.push_back(col);
    text_colors.push_back(col);
    styles.push_back(1);
    widths.push_back(1.5);
    symcolors.push_back(col);
    symnumbers.push_back(1);
    symscales.push_back(1.0);
    texts.push_back(s.name.c_str());
    symbols.push_back("#(728)");
  }
  // Markers: dashed reference lines across the whole frame.
  for (std::size_t k = 0; k < fig.markers.size(); ++k) {
    const auto& mk = fig.markers[k];
    const PLINT dash = 2 + static_cast<PLINT>(k % 7);  // PLplot's dash patterns 2–8: each marker its own
    const bool vertical = mk.axis == Marker::Axis::x;
    const double v = vertical ? tx(mk.value) : ty(mk.value);
    if (!std::isfinite(v)) continue;
    PLFLT xs[2], ys[2];
    if (vertical) { xs[0] = xs[1] = v; ys[0] = yr.lo; ys[1] = yr.hi; }
    else { xs[0] = xr.lo; xs[1] = xr.hi; ys[0] = ys[1] = v; }
    plcol0(11);
    plwidth(1.0);
    pllsty(dash);
    plline(2, xs, ys);
    pllsty(1);
    g.polylines.push_back({to_page(xs[0], ys[0]), to_page(xs[1], ys[1])});
    opts.push_back(PL_LEGEND_LINE);
    colors.push_back(11);
    text_colors.push_back(11);
    styles.push_back(dash);
    widths.push_back(1.0);
    symcolors.push_back(11);
    symnumbers.push_back(1);
    symscales.push_back(1.0);
    texts.push_back(mk.label.c_str());
    symbols.push_back("#(728)");
  }
  if (has_legend) {
    PLFLT lw = 0, lh = 0;
    plcol0(1);
    plwidth(1.0);
    const PLFLT text_scale = 0.8;
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_LEFT | PL_POSITION_TOP | PL_POSITION_INSIDE,
             1 + kLegendGap, 0.0, 0.1, 0, 1, 1, 0, 0, static_cast<PLINT>(opts.size()), opts.data(), 1.0, text_scale, 2.0,
             0.0, text_colors.data(), texts.data(), nullptr, nullptr, nullptr, nullptr, colors.data(), styles.data(),
             widths.data(), symcolors.data(), symscales.data(), symnumbers.data(), symbols.data());
    // pllegend reports its size in normalized viewport units; "inside, top left" with an x offset of 1 + gap puts
    // its top left corner at (1 + gap, 1) of the viewport: beside the frame, level with its top.
    const double w = g.plot.x1 - g.plot.x0, h = g.plot.y1 - g.plot.y0;
    g.legend = Box{g.plot.x1 + kLegendGap * w, g.plot.x1 + (kLegendGap + lw) * w, g.plot.y1 - lh * h, g.plot.y1};
  }
  plend1();
  if (svg_out) *svg_out = io::read_scratch_file(file);
  return g;
}

std::string figure_svg(const Figure& fig) {
  std::string svg;
  figure_geometry(fig, &svg);
  return svg;
}

void write_report(const Document& doc, const std::filesystem::path& dir, const std::string& stem) {
  write_report(doc, dir, stem, figure_svg);
}

}  // namespace dtes::report
