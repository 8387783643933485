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
  void finalize(bool log_axis, double max_decades) {
    if (!std::isfinite(lo)) { lo = 0; hi = 1; return; }
    if (log_axis) {
      // A log axis is labelled at decades only: one holding fewer than two is widened to whole decades so at
      // least two labelled ticks show; a wider one keeps its data's extent (a curve to 2.5 × 10⁴ on an axis to 10⁵
      // looks cut short) with a margin, so that nothing lies on the frame.
      // At most max_decades (Figure::log_decades) below the top, whatever lies lower: a survival of 10⁻²²⁴ at one
      // knot made an axis of 230 decades, its labels one black smear; the curves run off the frame's bottom instead.
      lo = std::max(lo, hi - max_decades);
      // Fewer than two whole decades inside (a span of one decade between two of them showed a single label on each
      // axis of a cut-rate-by-size figure): widened to whole decades, so that two or more are labelled.
      if (std::floor(hi) - std::ceil(lo) < 1) {
        lo = std::floor(lo + 1e-9);
        hi = std::ceil(hi - 1e-9);
        if (hi <= lo) hi = lo + 1;
      } else {
        const double d = 0.03 * (hi - lo);
        lo -= d;
        hi += d;
      }
      return;
    }
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) { const double d = std::max(std::abs(hi) * 0.05, 1e-9); lo -= d; hi += d; }
    else { const double d = 0.04 * (hi - lo); lo -= d; hi += d; }
  }
};

// Point glyphs, drawn by plstring: the plot and its legend use the same string, so the legend shows the glyph on
// the data (it showed "#(728)", an asterisk, beside filled dots). U+25CF and U+25CB are one size; Hershey's filled
// #(850) is a third of its open #(840).
constexpr const char* kFilledDot = "●";
constexpr const char* kOpenCircle = "○";
constexpr double kGlyphScale = 0.7;

// A line figure being drawn: its axis ranges in plotted units (log10 on a log axis), the page geometry recorded
// as it is drawn, and the legend's entries in PLplot's parallel arrays (bands, then series, then markers).
struct LinePlot {
  const Figure& fig;
  Range xr{}, yr{};
  FigureGeometry g{};
  LegendEntries legend{};
  double tx(double v) const { return fig.log_x ? (v > 0 ? std::log10(v) : NAN) : v; }
  double ty(double v) const { return fig.log_y ? (v > 0 ? std::log10(v) : NAN) : v; }
  // One legend entry in PLplot's parallel arrays: a line (or symbol) sample of colour `color`, its text in
  // `text_color`.
  void add_legend_entry(PLINT opt, PLINT color, PLINT text_color, PLINT style, PLFLT width, const char* text,
                        const char* glyph = kFilledDot) {
    legend.opts.push_back(opt);
    legend.colors.push_back(color);
    legend.text_colors.push_back(text_color);
    legend.styles.push_back(style);
    legend.widths.push_back(width);
    legend.symcolors.push_back(color);
    legend.symnumbers.push_back(1);
    legend.symscales.push_back(kGlyphScale);
    legend.texts.push_back(text);
    legend.symbols.push_back(glyph);
  }
  std::pair<double, double> to_page(double x, double y) const {
    return std::pair{g.plot.x0 + (x - xr.lo) / (xr.hi - xr.lo) * (g.plot.x1 - g.plot.x0),
                     g.plot.y0 + (y - yr.lo) / (yr.hi - yr.lo) * (g.plot.y1 - g.plot.y0)};
  }
};

// The axis ranges over every series, band and marker.
void find_ranges(LinePlot& p) {
  const Figure& fig = p.fig;
  auto tx = [&](double v) { return p.tx(v); };
  auto ty = [&](double v) { return p.ty(v); };
  Range& xr = p.xr;
  Range& yr = p.yr;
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
  xr.finalize(fig.log_x, fig.log_decades);
  yr.finalize(fig.log_y, fig.log_decades);
  // A marker on a range end (a decade the axis was widened to) would be drawn on the frame and hidden by it.
  for (const auto& mk : fig.markers) {
    Range& r = mk.axis == Marker::Axis::x ? xr : yr;
    const double v = mk.axis == Marker::Axis::x ? tx(mk.value) : ty(mk.value);
    const double margin = 0.03 * (r.hi - r.lo);
    if (std::isfinite(v) && v - r.lo < 0.5 * margin) r.lo = v - margin;
    if (std::isfinite(v) && r.hi - v < 0.5 * margin) r.hi = v + margin;
  }
  // A categorical y axis: the first and last categories half a row from the bottom and top edges (a success chart's
  // point on its row, not under the frame).
  if (!fig.y_names.empty() && !fig.log_y)
    for (const auto& [y, name] : fig.y_names) {
      yr.lo = std::min(yr.lo, y - 0.5);
      yr.hi = std::max(yr.hi, y + 0.5);
    }
}

// Reference lines at the same value (the design point that is also a sizing answer) are one line with both names:
// two dashed lines on top of each other read as one, with one of the names lost.
std::vector<Marker> merge_coincident(const std::vector<Marker>& markers) {
  std::vector<Marker> out;
  for (const auto& mk : markers) {
    auto same = std::find_if(out.begin(), out.end(), [&](const Marker& o) {
      return o.axis == mk.axis && std::abs(o.value - mk.value) <= 1e-9 * std::max(std::abs(o.value), std::abs(mk.value));
    });
    if (same == out.end()) out.push_back(mk);
    else same->label += "; " + mk.label;
  }
  return out;
}

// Bands first, under the lines: a polygon along the low curve and back along the high one, in a light tint
// (colour 12 + k: the series colour mixed 3:1 with white), with a thick line of that tint in the legend.
void draw_bands(LinePlot& p) {
  const Figure& fig = p.fig;
  auto tx = [&](double v) { return p.tx(v); };
  auto ty = [&](double v) { return p.ty(v); };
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
    // the name in the full colour: the tint is too light
    p.add_legend_entry(PL_LEGEND_LINE, tint, 2 + static_cast<PLINT>(b.color % 8), 1, 6.0, b.name.c_str());
  }
}

void draw_series(LinePlot& p) {
  const Figure& fig = p.fig;
  FigureGeometry& g = p.g;
  auto tx = [&](double v) { return p.tx(v); };
  auto ty = [&](double v) { return p.ty(v); };
  auto to_page = [&](double x, double y) { return p.to_page(x, y); };
  std::size_t lines = 0;  // line series so far: each the next PLplot dash pattern (1 solid … 8)
  for (std::size_t k = 0; k < fig.series.size(); ++k) {
    const auto& s = fig.series[k];
    const PLINT col = s.muted ? 12 : 2 + static_cast<PLINT>((s.color >= 0 ? static_cast<std::size_t>(s.color) : k) % 8);
    // Styles as well as colours, so that coinciding curves both show and a greyscale print tells them apart; a
    // categorical chart's bars (a tornado's) each have their own row and stay solid.
    const bool solid = s.points || s.muted || !fig.y_names.empty();
    const PLINT style = solid ? 1 : 1 + static_cast<PLINT>(lines++ % 8);
    const char* glyph = s.open ? kOpenCircle : kFilledDot;
    g.series_styles.push_back(s.points ? 0 : style);
    g.series_colors.push_back(col);
    plcol0(col);
    plwidth(1.5);
    pllsty(style);
    // Split the line at non-finite points.
    std::vector<PLFLT> xs, ys;
    auto flush = [&] {
      if (xs.empty()) return;
      if (s.points || xs.size() == 1) {  // at 0.7 of the text size: dense Monte Carlo circles overlapped
        PLFLT def = 0, ht = 0;
        plgchr(&def, &ht);
        plschr(0, kGlyphScale * ht / def);
        plstring(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), glyph);
        plschr(0, ht / def);
      }
      else plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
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
    pllsty(1);
    p.add_legend_entry(s.points ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE, col, col, style, 1.5, s.name.c_str(), glyph);
  }
}

// The caps of interval series (Series::caps), after every series so that they lie over the points' glyphs: across
// each interval's two ends, 0.75 of a character height either side (a point's glyph reaches 0.37 of one), in the
// series' colour.
void draw_interval_caps(LinePlot& p) {
  const double half = 0.75 * char_height(tick_font_units(p.g.page_width));
  const double per_x = (p.xr.hi - p.xr.lo) / (p.g.plot.x1 - p.g.plot.x0), per_y = (p.yr.hi - p.yr.lo) / (p.g.plot.y1 - p.g.plot.y0);
  for (std::size_t k = 0; k < p.fig.series.size(); ++k) {
    const auto& s = p.fig.series[k];
    if (!s.caps) continue;
    plcol0(p.g.series_colors[k]);
    plwidth(1.5);
    pllsty(1);
    auto cap = [&](double x, double y, double dx, double dy) {  // (dx, dy): the interval's direction, page units
      const double n = std::hypot(dx, dy);
      const double ux = n > 0 ? -dy / n : 0, uy = n > 0 ? dx / n : 1;  // across it
      PLFLT xs[] = {x - half * ux * per_x, x + half * ux * per_x}, ys[] = {y - half * uy * per_y, y + half * uy * per_y};
      plline(2, xs, ys);
      p.g.caps.emplace_back(p.to_page(xs[0], ys[0]), p.to_page(xs[1], ys[1]));
    };
    std::vector<std::pair<double, double>> run;
    auto flush = [&] {
      if (run.size() >= 2) {
        const auto a = p.to_page(run.front().first, run.front().second), b = p.to_page(run.back().first, run.back().second);
        cap(run.front().first, run.front().second, b.first - a.first, b.second - a.second);
        cap(run.back().first, run.back().second, b.first - a.first, b.second - a.second);
      }
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double x = p.tx(s.x[i]), y = p.ty(s.y[i]);
      if (std::isfinite(x) && std::isfinite(y)) run.emplace_back(x, y);
      else flush();
    }
    flush();
  }
}

// Markers: dashed reference lines across the whole frame.
void draw_markers(LinePlot& p) {
  const Figure& fig = p.fig;
  FigureGeometry& g = p.g;
  const Range& xr = p.xr;
  const Range& yr = p.yr;
  auto tx = [&](double v) { return p.tx(v); };
  auto ty = [&](double v) { return p.ty(v); };
  auto to_page = [&](double x, double y) { return p.to_page(x, y); };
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
    p.add_legend_entry(PL_LEGEND_LINE, 11, 11, dash, 1.0, mk.label.c_str());
  }
}

void draw_legend(LinePlot& p) {
  plcol0(1);
  plwidth(1.0);
  p.g.legend = draw_fitted_legend(p.legend, p.g, true);
}

// An axis PLplot would label under "(x10ᵏ)" over its drawn range is drawn in the unit that spares it
// (unit_without_exponent): "60 mm/s", not "6 (x10⁻²) m/s". An equal-scales locus keeps one unit on both axes;
// log, date and categorical axes keep theirs.
void prefer_units_without_exponent(Figure& fig) {
  LinePlot probe{fig};
  find_ranges(probe);
  const AxisSpan x{probe.xr.lo, probe.xr.hi}, y{probe.yr.lo, probe.yr.hi};
  const bool x_linear = !fig.log_x && !fig.x_dates, y_linear = !fig.log_y && fig.y_names.empty();
  // Both axes in one unit, the words after it aside (a locus's y is "z₂ − z_cm [m] (toward the Earth)": compared
  // whole, TiPS's 2.8 km locus kept metres with "(x10³)" under x only).
  const auto x_unit = label_unit(fig.x_label);
  if (fig.equal_axes && x_linear && y_linear && x_unit && x_unit == label_unit(fig.y_label)) {
    if (const auto c = unit_without_exponent(fig.x_label, {x, y})) {
      change_axis_unit(fig, true, *c);
      change_axis_unit(fig, false, *c);
    }
    return;
  }
  const auto cx = x_linear && !fig.equal_axes ? unit_without_exponent(fig.x_label, {x}) : std::nullopt;
  const auto cy = y_linear && !fig.equal_axes ? unit_without_exponent(fig.y_label, {y}) : std::nullopt;
  if (cx) change_axis_unit(fig, true, *cx);
  if (cy) change_axis_unit(fig, false, *cy);
}

}  // namespace

Figure figure_as_drawn(const Figure& given) {
  Figure fig = given;
  prefer_shown_units(fig);
  if (fig.contour) return fig;
  fig.markers = merge_coincident(fig.markers);
  prefer_units_without_exponent(fig);
  return fig;
}

FigureGeometry figure_geometry(const Figure& given, std::string* svg_out) {
  std::lock_guard lock(plplot_mutex);
  const Figure fig = figure_as_drawn(given);
  if (fig.contour) return contour_geometry(fig, svg_out);
  LinePlot p{fig};
  find_ranges(p);
  const Range& xr = p.xr;
  const Range& yr = p.yr;
  std::vector<const Series*> named;
  for (const auto& s : fig.series) if (!s.name.empty()) named.push_back(&s);
  const bool has_legend = fig.series.size() > 1 || !named.empty() || !fig.markers.empty() || !fig.bands.empty();
  FigureGeometry& g = p.g;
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
  for (const auto& [y, name] : fig.y_names) name_chars = std::max(name_chars, code_points(name));
  const double left =
      fig.y_names.empty() ? 0.16 : std::min(0.55, 0.05 + 10.5 * static_cast<double>(name_chars) / kPlotWidth);
  // Equal scales only where they leave a readable plot (a 14 km x 1 km locus would be a sliver); otherwise the
  // title says the scales differ.
  const double aspect = (yr.hi - yr.lo) / (xr.hi - xr.lo);
  const bool equal_scales = fig.equal_axes && aspect > 0.25 && aspect < 4;
  const std::string scales_note = !fig.equal_axes ? "" : equal_scales ? "(equal scales)" : "(scales not equal)";
  const std::string note = fig.subtitle.empty() || scales_note.empty() ? fig.subtitle + scales_note
                                                                       : fig.subtitle + " " + scales_note;
  // The text's size grows with the page's width: the margins with it (frame_margins).
  const FrameMargins margins = frame_margins(g.page_height, tick_font_units(g.page_width), !note.empty());
  const double vx0 = (fig.y_names.empty() ? margins.left : left * kPlotWidth) / g.page_width,
               vx1 = 0.95 * kPlotWidth / g.page_width;
  const double vy0 = margins.bottom / g.page_height, vy1 = 1 - margins.top / g.page_height;
  if (equal_scales) plvpas(vx0, vx1, vy0, vy1, aspect);
  else plvpor(vx0, vx1, vy0, vy1);
  plwind(xr.lo, xr.hi, yr.lo, yr.hi);
  PLFLT px0, px1, py0, py1;  // the viewport actually used (plvpas may shrink it), normalized page units
  plgvpd(&px0, &px1, &py0, &py1);
  g.plot = {px0 * g.page_width, px1 * g.page_width, py0 * g.page_height, py1 * g.page_height};
  // Light grid first, then the black frame with ticks and labels ("l": log-labelled axis).
  // A date axis draws its own grid, ticks and labels on month or year starts (date_axis.cpp).
  // (appended, not "l" + string: GCC 12's -Wrestrict misreads that inlined insert)
  const std::string xopt = fig.log_x ? std::string("l").append(log_label_option(xr.lo, xr.hi)) : "",
                    yopt = fig.log_y ? std::string("l").append(log_label_option(yr.lo, yr.hi)) : "";
  const bool dates = fig.x_dates && !fig.log_x;
  plcol0(10);
  plwidth(0.5);
  const double frame_width = g.plot.x1 - g.plot.x0;
  const double font = tick_font_units(g.page_width);
  const double xtick = fig.log_x || dates ? 0 : linear_tick_that_fits(xr.lo, xr.hi, frame_width, font);
  plbox(dates ? "" : ("g" + xopt).c_str(), xtick, 0, ("g" + yopt).c_str(), 0, 0);
  plcol0(1);
  plwidth(1.0);
  plbox(dates ? "bc" : ("bcnst" + xopt).c_str(), xtick, 0, fig.y_names.empty() ? ("bcnstv" + yopt).c_str() : "bc", 0,
        0);
  if (dates) g.x_date_ticks = draw_date_axis(xr.lo, xr.hi, yr.lo, yr.hi, frame_width, font);
  for (const auto& [y, name] : fig.y_names) {  // right-aligned just left of the frame, level with its category
    const double at = (p.ty(y) - yr.lo) / (yr.hi - yr.lo);
    if (at < 0 || at > 1) continue;
    plschr(0, 0.8);
    plmtex("lv", 0.8, at, 1.0, name.c_str());
    plschr(0, 1.0);
    g.y_names.emplace_back(y, name);
  }
  const bool y_exponent = !fig.log_y && fig.y_names.empty() && plplot_label_scale(yr.lo, yr.hi) != 1.0;
  draw_axis_labels(fig.x_label, fig.y_label, fig.title, g, note, y_exponent);

  draw_bands(p);
  draw_series(p);
  draw_interval_caps(p);
  draw_markers(p);
  if (has_legend) draw_legend(p);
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
  write_report(doc, dir, stem, figure_svg, [](const Figure& f) { return figure_as_drawn(f).title; });
}

}  // namespace dtes::report
