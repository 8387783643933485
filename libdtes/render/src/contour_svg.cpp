// Filled contour maps of one result over two swept fields (issue #15): PLplot's plshades fills the levels on the
// rectilinear grid, plcont draws the level lines over them (labelled here, in the real values, where there is room),
// plcolorbar draws the colour bar beside the frame, and the design point is a black cross named in a legend.
#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dtes/io.hpp"
#include "plplot_page.hpp"

namespace dtes::report {

std::vector<double> contour_levels(double lo, double hi, bool log_scale) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  std::vector<double> out;
  if (log_scale) {
    if (lo <= 0) throw std::invalid_argument("contour_levels: log levels need lo > 0");
    const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    if (d1 <= d0) d1 = d0 + 1;
    const int decades = d1 - d0;
    // 1-2-5 in each decade while that stays near a dozen levels, then half decades (1, 3), then decades (every k-th).
    const std::vector<double> mantissas = decades <= 4   ? std::vector<double>{1, 2, 5}
                                          : decades <= 6 ? std::vector<double>{1, 3}
                                                         : std::vector<double>{1};
    const int every = decades <= 12 ? 1 : (decades + 11) / 12;
    std::vector<double> all;
    for (int d = d0; d <= d1; d += every)
      for (double m : mantissas)  // m / 10⁵ rather than m × 10⁻⁵: the double nearest 3 × 10⁻⁵, not one ulp off
        all.push_back(d < 0 ? m / std::pow(10.0, -d) : m * std::pow(10.0, d));
    // Keep the levels that bracket the data: the last at or below lo to the first at or above hi.
    std::size_t first = 0, last = all.size() - 1;
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all[k] <= lo * (1 + 1e-9)) first = k;
    for (std::size_t k = all.size(); k-- > 0;)
      if (all[k] >= hi * (1 - 1e-9)) last = k;
    out.assign(all.begin() + static_cast<long>(first), all.begin() + static_cast<long>(last) + 1);
    return out;
  }
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {  // a constant field: one band around it
    const double d = std::max(std::abs(hi) * 0.05, 1e-9);
    lo -= d;
    hi += d;
  }
  const double magnitude = std::pow(10.0, std::floor(std::log10((hi - lo) / 12)));
  for (double m : {1.0, 2.0, 5.0, 10.0, 20.0}) {
    const double step = m * magnitude;
    const double k0 = std::floor(lo / step + 1e-9), k1 = std::ceil(hi / step - 1e-9);
    if (k1 - k0 > 12) continue;
    for (double k = k0; k <= k1; ++k) out.push_back(k * step == 0 ? 0.0 : k * step);  // no "−0"
    break;
  }
  return out;
}

namespace detail {

namespace {

// Every polygon plshades fills, in world coordinates (PLplot's fill callback has no user data; one plot at a time
// under PLplot's lock, so one static is enough).
std::vector<std::vector<std::pair<double, double>>>* recorded_fills = nullptr;

void fill_and_record(PLINT n, PLFLT_VECTOR x, PLFLT_VECTOR y) {
  plfill(n, x, y);
  std::vector<std::pair<double, double>> poly;
  for (PLINT i = 0; i < n; ++i) poly.emplace_back(x[i], y[i]);
  recorded_fills->push_back(std::move(poly));
}

// Where the level v crosses the grid's cell edges, linearly interpolated as plcont draws it: the candidate places
// for that line's label.
std::vector<std::pair<double, double>> level_crossings(const std::vector<PLFLT>& xs, const std::vector<PLFLT>& ys,
                                                       const std::vector<std::vector<PLFLT>>& z, double v) {
  std::vector<std::pair<double, double>> out;
  auto edge = [&](double x0, double y0, double z0, double x1, double y1, double z1) {
    if (!std::isfinite(z0) || !std::isfinite(z1) || z0 == z1 || (v - z0) * (v - z1) > 0) return;
    const double f = (v - z0) / (z1 - z0);
    out.emplace_back(x0 + f * (x1 - x0), y0 + f * (y1 - y0));
  };
  for (std::size_t i = 0; i < xs.size(); ++i)
    for (std::size_t j = 0; j < ys.size(); ++j) {
      if (i + 1 < xs.size()) edge(xs[i], ys[j], z[i][j], xs[i + 1], ys[j], z[i + 1][j]);
      if (j + 1 < ys.size()) edge(xs[i], ys[j], z[i][j], xs[i], ys[j + 1], z[i][j + 1]);
    }
  return out;
}

// Colour-bar labels in the real values: the bar is drawn in log10 z for log levels.
void real_value_label(PLINT, PLFLT value, char* label, PLINT length, PLPointer log_z) {
  const double v = *static_cast<const bool*>(log_z) ? std::pow(10.0, value) : value;
  const std::string text = num(v, 3);
  std::snprintf(label, static_cast<std::size_t>(length), "%s", text.c_str());
}

// Viridis (van der Walt & Smith, matplotlib's default since 2.0) at nine stops, linear in RGB between them: sequential,
// perceptually uniform, readable in greyscale and by the colour-blind.
void viridis_colour_map() {
  const PLFLT pos[] = {0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1};
  const PLFLT r[] = {0.267, 0.283, 0.229, 0.164, 0.128, 0.135, 0.369, 0.667, 0.993};
  const PLFLT g[] = {0.005, 0.141, 0.322, 0.471, 0.567, 0.659, 0.789, 0.862, 0.906};
  const PLFLT b[] = {0.329, 0.458, 0.546, 0.558, 0.551, 0.518, 0.383, 0.196, 0.144};
  plscmap1n(256);
  plscmap1l(1, 9, pos, r, g, b, nullptr);
}

// One contour figure being drawn: the grid in plotted units (log10 where the axis is logarithmic), the levels, and
// the mapping between plotted units and page units once the frame is placed.
struct ContourPlot {
  const Figure& fig;
  const ContourField& c;
  std::size_t nx = 0, ny = 0;
  std::vector<PLFLT> xs{}, ys{}, lv{};
  std::vector<std::vector<PLFLT>> zt{};
  bool complete = true;
  FigureGeometry g{};
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, w = 0, h = 0;
  double tx(double v) const { return fig.log_x ? (v > 0 ? std::log10(v) : NAN) : v; }
  double ty(double v) const { return fig.log_y ? (v > 0 ? std::log10(v) : NAN) : v; }
  double tz(double v) const { return !std::isfinite(v) ? NAN : c.log_z ? (v > 0 ? std::log10(v) : NAN) : v; }
  std::pair<double, double> to_page(double x, double y) const {
    return std::pair{g.plot.x0 + (x - xlo) / (xhi - xlo) * w, g.plot.y0 + (y - ylo) / (yhi - ylo) * h};
  }
  std::pair<double, double> to_world(double px, double py) const {
    return std::pair{xlo + (px - g.plot.x0) / w * (xhi - xlo), ylo + (py - g.plot.y0) / h * (yhi - ylo)};
  }
};

// The grid checked and in plotted units; a cell with a corner without a value is left unfilled.
ContourPlot prepare_contour(const Figure& fig) {
  ContourPlot p{fig, *fig.contour};
  const ContourField& c = p.c;
  const std::size_t nx = c.x.size(), ny = c.y.size();
  p.nx = nx, p.ny = ny;
  if (nx < 2 || ny < 2 || c.z.size() != nx)
    throw std::invalid_argument("contour figure " + fig.id + ": needs a grid of at least 2 x 2 with z[x][y]");
  for (const auto& col : c.z)
    if (col.size() != ny) throw std::invalid_argument("contour figure " + fig.id + ": z[i] must have one value per y");
  auto& xs = p.xs;
  auto& ys = p.ys;
  xs.resize(nx), ys.resize(ny);
  for (std::size_t i = 0; i < nx; ++i) xs[i] = p.tx(c.x[i]);
  for (std::size_t j = 0; j < ny; ++j) ys[j] = p.ty(c.y[j]);
  for (double v : xs) if (!std::isfinite(v)) throw std::invalid_argument("contour figure " + fig.id + ": bad x");
  for (double v : ys) if (!std::isfinite(v)) throw std::invalid_argument("contour figure " + fig.id + ": bad y");

  // The field in plotted units (log10 z for log levels); a cell with a corner without a value is left unfilled.
  p.zt.assign(nx, std::vector<PLFLT>(ny));
  double zlo = INFINITY, zhi = -INFINITY;
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j) {
      p.zt[i][j] = p.tz(c.z[i][j]);
      if (std::isfinite(p.zt[i][j])) { zlo = std::min(zlo, c.z[i][j]); zhi = std::max(zhi, c.z[i][j]); }
      else p.complete = false;
    }
  p.g.levels = contour_levels(zlo, zhi, c.log_z);
  for (double v : p.g.levels) p.lv.push_back(c.log_z ? std::log10(v) : v);
  return p;
}

// The level fills (grey under them where a cell has no value) and the level lines, recorded for the geometry.
void draw_fills(ContourPlot& p) {
  FigureGeometry& g = p.g;
  const auto& xs = p.xs;
  const auto& ys = p.ys;
  const auto& zt = p.zt;
  const auto& lv = p.lv;
  const std::size_t nx = p.nx, ny = p.ny;
  // The grid's extent (the window is wider when a margin keeps the design point off the frame).
  const double xlo = xs.front(), xhi = xs.back(), ylo = ys.front(), yhi = ys.back();
  auto to_page = [&](double x, double y) { return p.to_page(x, y); };
  const bool complete = p.complete;
  // Grey under everything: what no level fills (cells with a missing corner) shows as "no value".
  if (!complete) {
    PLFLT bx[] = {xlo, xhi, xhi, xlo}, by[] = {ylo, ylo, yhi, yhi};
    plcol0(12);
    plfill(4, bx, by);
  }
  std::vector<std::vector<std::pair<double, double>>> fills;
  recorded_fills = &fills;
  // Sub-grids PLplot draws on: the whole grid when every value is there, else each cell whose four corners are.
  struct Block { std::size_t i0, j0, ni, nj; };
  std::vector<Block> blocks;
  if (complete) blocks.push_back({0, 0, nx, ny});
  else
    for (std::size_t i = 0; i + 1 < nx; ++i)
      for (std::size_t j = 0; j + 1 < ny; ++j)
        if (std::isfinite(zt[i][j]) && std::isfinite(zt[i + 1][j]) && std::isfinite(zt[i][j + 1]) &&
            std::isfinite(zt[i + 1][j + 1]))
          blocks.push_back({i, j, 2, 2});
  for (const auto& b : blocks) {
    std::vector<PLFLT> bx(xs.begin() + static_cast<long>(b.i0), xs.begin() + static_cast<long>(b.i0 + b.ni));
    std::vector<PLFLT> by(ys.begin() + static_cast<long>(b.j0), ys.begin() + static_cast<long>(b.j0 + b.nj));
    std::vector<const PLFLT*> rows;
    for (std::size_t i = 0; i < b.ni; ++i) rows.push_back(zt[b.i0 + i].data() + b.j0);
    PLcGrid grid{bx.data(), by.data(), nullptr, static_cast<PLINT>(b.ni), static_cast<PLINT>(b.nj), 0};
    const auto ni = static_cast<PLINT>(b.ni), nj = static_cast<PLINT>(b.nj);
    if (lv.size() >= 2)
      plshades(rows.data(), ni, nj, nullptr, 0, static_cast<PLFLT>(ni - 1), 0, static_cast<PLFLT>(nj - 1), lv.data(),
               static_cast<PLINT>(lv.size()), 1, 0, 0, fill_and_record, 1, pltr1, &grid);
    // The level lines over the fills.
    plcol0(1);
    plwidth(0.6);
    plcont(rows.data(), ni, nj, 1, ni, 1, nj, lv.data(), static_cast<PLINT>(lv.size()), pltr1, &grid);
  }
  if (p.xlo < xlo || p.ylo < ylo) {  // the swept range's edge, where the fills end, outlined
    PLFLT ox[] = {xlo, xhi, xhi, xlo, xlo}, oy[] = {ylo, ylo, yhi, yhi, ylo};
    plcol0(1);
    plwidth(0.6);
    plline(5, ox, oy);
  }
  for (const auto& poly : fills) {
    std::vector<std::pair<double, double>> page;
    for (const auto& [x, y] : poly) page.push_back(to_page(x, y));
    g.fills.push_back(std::move(page));
  }
  recorded_fills = nullptr;
}

bool overlap(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

// The design point's own label ("design") beside its cross, inside the frame: up and right of it where there is
// room, else on the other side; the line labels keep off it.
constexpr double kDesignLabelScale = 0.62;
Box design_label_box(const FigureGeometry& g, std::pair<double, double> at, double char_h, double cross_half) {
  const double half_w = 0.5 * (0.68 * char_h * 6 + 6), half_h = 0.6 * char_h;  // "design": 6 glyphs
  const double gap = cross_half + 3;
  double cx = at.first + gap + half_w, cy = at.second + gap + half_h;
  if (cx + half_w > g.plot.x1 - 2) cx = at.first - gap - half_w;
  if (cy + half_h > g.plot.y1 - 2) cy = at.second - gap - half_h;
  cx = std::clamp(cx, g.plot.x0 + half_w + 2, g.plot.x1 - half_w - 2);
  cy = std::clamp(cy, g.plot.y0 + half_h + 2, g.plot.y1 - half_h - 2);
  return Box{cx - half_w, cx + half_w, cy - half_h, cy + half_h};
}

// The design point, last, on a page-sized viewport: a black cross of lines on a wider white one, so that it reads on
// every level's colour (a glyph took no halo: its stroke width is ignored), and its label on a white patch.
void draw_design_point(ContourPlot& p, std::pair<double, double> at, double cross_half) {
  FigureGeometry& g = p.g;
  plvpor(0, 1, 0, 1);
  plwind(0, g.page_width, 0, g.page_height);
  for (const auto& [colour, width] : {std::pair{0, 5.0}, std::pair{1, 2.0}}) {
    plcol0(colour);
    plwidth(width);
    PLFLT ax[] = {at.first - cross_half, at.first + cross_half}, ay[] = {at.second - cross_half, at.second + cross_half};
    PLFLT bx[] = {at.first - cross_half, at.first + cross_half}, by[] = {at.second + cross_half, at.second - cross_half};
    plline(2, ax, ay);
    plline(2, bx, by);
  }
  g.polylines.push_back({at});
  if (!g.design_label) return;
  const Box& b = *g.design_label;
  PLFLT lx[] = {b.x0, b.x1, b.x1, b.x0}, ly[] = {b.y0, b.y0, b.y1, b.y1};
  plcol0(0);
  plfill(4, lx, ly);
  plcol0(1);
  plschr(0, kDesignLabelScale);
  plptex((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, 1, 0, 0.5, "design");
  plschr(0, 1.0);
}

// Line labels in the real values, on a white patch, each at the crossing farthest from the labels placed so far
// and the design point (and clear of the frame); a level with no spot clear of them (a short line in a crowded
// corner) goes unlabelled: the colour bar names it.
void draw_line_labels(ContourPlot& p) {
  const ContourField& c = p.c;
  FigureGeometry& g = p.g;
  const auto& xs = p.xs;
  const auto& ys = p.ys;
  const auto& zt = p.zt;
  const auto& lv = p.lv;
  auto to_page = [&](double x, double y) { return p.to_page(x, y); };
  auto to_world = [&](double px, double py) { return p.to_world(px, py); };
  auto tx = [&](double v) { return p.tx(v); };
  auto ty = [&](double v) { return p.ty(v); };
  PLFLT def_mm, char_mm;
  plschr(0, 0.62);
  plgchr(&def_mm, &char_mm);
  PLFLT sx0, sx1, sy0, sy1;
  plgspa(&sx0, &sx1, &sy0, &sy1);
  const double units_per_mm = g.page_width / (sx1 - sx0);
  const double char_h = char_mm * units_per_mm;
  // Clear of the grid's edge (the frame's, or the outlined grid's inside a design point's margin).
  const auto grid_lo = to_page(xs.front(), ys.front()), grid_hi = to_page(xs.back(), ys.back());
  std::vector<std::pair<double, double>> taken;
  if (c.design) taken.push_back(to_page(tx(c.design->first), ty(c.design->second)));
  if (g.design_label) taken.emplace_back((g.design_label->x0 + g.design_label->x1) / 2,
                                         (g.design_label->y0 + g.design_label->y1) / 2);
  for (std::size_t k = 0; k < lv.size(); ++k) {
    const std::string text = num(g.levels[k], 3);
    const double half_w = 0.5 * (0.68 * char_h * static_cast<double>(code_points(text)) + 6), half_h = 0.6 * char_h;
    double best = -1;
    std::pair<double, double> at;
    for (const auto& [x, y] : level_crossings(xs, ys, zt, lv[k])) {
      const auto pt = to_page(x, y);
      const double edge = std::min({pt.first - grid_lo.first - half_w, grid_hi.first - pt.first - half_w,
                                    pt.second - grid_lo.second - half_h, grid_hi.second - pt.second - half_h});
      if (edge < 2) continue;
      if (g.design_label && overlap(*g.design_label, Box{pt.first - half_w, pt.first + half_w, pt.second - half_h,
                                                          pt.second + half_h}))
        continue;
      double clear = edge + 1e6;
      for (const auto& q : taken) clear = std::min(clear, std::hypot(pt.first - q.first, pt.second - q.second));
      if (clear > best) { best = clear; at = pt; }
    }
    if (best < 2.5 * half_w + 10) continue;
    taken.push_back(at);
    const Box box{at.first - half_w, at.first + half_w, at.second - half_h, at.second + half_h};
    g.line_labels.push_back(box);
    const auto lo = to_world(box.x0, box.y0), hi = to_world(box.x1, box.y1);
    PLFLT bx[] = {lo.first, hi.first, hi.first, lo.first}, by[] = {lo.second, lo.second, hi.second, hi.second};
    plcol0(0);
    plfill(4, bx, by);
    plcol0(1);
    const auto base = to_world(at.first, at.second);  // plptex centres the text on its reference point
    plptex(base.first, base.second, 1, 0, 0.5, text.c_str());
  }
  plschr(0, 1.0);
}

// The design point's legend: its cross (1.4 times the text's size, pllegend centres it a quarter of its character
// width into the sample) in a sample 1.3 heights wide.
constexpr LegendStyle kDesignLegend{1.3};

// Beside the frame: the colour bar, level with its top, and the design point's legend entry below it.
void draw_colour_bar_and_legend(ContourPlot& p, const std::string& legend_entry, const char* cross) {
  const ContourField& c = p.c;
  FigureGeometry& g = p.g;
  const auto& lv = p.lv;
  const double w = p.w, h = p.h;
  // The colour bar beside the frame, level with its top; "inside, top left" with an x offset of 1 + gap puts its top
  // left corner at (1 + gap, 1) of the viewport, as the line figures' legends.
  if (lv.size() >= 2) {
    PLFLT cbw = 0, cbh = 0;
    bool log_flag = c.log_z;
    plslabelfunc(real_value_label, &log_flag);
    const PLINT label_opts[] = {PL_COLORBAR_LABEL_TOP};  // a long name fits across, not along
    const char* labels[] = {c.z_label.c_str()};
    const char* axis_opts[] = {"bcvtmo"};
    const PLFLT ticks[] = {0};
    const PLINT sub_ticks[] = {0};
    const PLINT n_values[] = {static_cast<PLINT>(lv.size())};
    const PLFLT* values[] = {lv.data()};
    plschr(0, 0.75);
    plcolorbar(&cbw, &cbh, PL_COLORBAR_SHADE | PL_COLORBAR_SHADE_LABEL,
               PL_POSITION_LEFT | PL_POSITION_TOP | PL_POSITION_INSIDE, 1 + kLegendGap, 0.0, 0.035, 0.72, 0, 1, 1,
               0, 0, 0, 0, 1, label_opts, labels, 1, axis_opts, ticks, sub_ticks, n_values, values);
    plschr(0, 1.0);
    plslabelfunc(nullptr, nullptr);
    g.colorbar = Box{g.plot.x1 + kLegendGap * w, g.plot.x1 + (kLegendGap + cbw) * w, g.plot.y1 - cbh * h, g.plot.y1};
  }
  // The design point's legend entry below the colour bar, level with the frame's bottom.
  if (c.design) {
    LegendEntries e;
    e.opts = {PL_LEGEND_SYMBOL};
    e.colors = e.symcolors = e.text_colors = {1};
    e.styles = e.symnumbers = {1};
    e.widths = {1};
    e.symscales = {1.4};
    e.texts = {legend_entry.c_str()};
    e.symbols = {cross};
    plcol0(1);
    g.legend = draw_fitted_legend(e, g, false, kDesignLegend);
  }
}

}  // namespace

FigureGeometry contour_geometry(const Figure& fig, std::string* svg_out) {
  ContourPlot p = prepare_contour(fig);
  const ContourField& c = p.c;
  FigureGeometry& g = p.g;
  const std::string design_text = c.design_label.empty() ? "design" : c.design_label;
  // Beside the frame: the colour bar (bar, tick labels, its title above) and below it the design point's legend.
  const bool design_inside = c.design && c.design->first >= c.x.front() && c.design->first <= c.x.back() &&
                             c.design->second >= c.y.front() && c.design->second <= c.y.back();
  const std::string legend_entry = design_inside ? design_text : design_text + " (outside the map)";
  // The colour bar's title runs across above it (about 10 units per character at its text scale).
  g.page_width = kPlotWidth + std::max({190.0, c.design ? legend_width({legend_entry}, kDesignLegend) : 0.0,
                                        90.0 + 10.0 * static_cast<double>(code_points(c.z_label))});
  g.page_height = kPageHeight;
  const io::TemporaryFile scratch("dtes-fig");
  const std::string file = scratch.path().string();
  begin_svg_page(file, g.page_width, g.page_height);
  plscol0(12, 190, 190, 190);  // cells without a value
  viridis_colour_map();
  // The text grows with the page's width, the margins with it; outward ticks reach 0.8 character heights up.
  const double font = tick_font_units(g.page_width), char_h = char_height(font), ticks_out = 0.8 * char_h;
  const FrameMargins margins = frame_margins(g.page_height, font, !fig.subtitle.empty(), ticks_out);
  plvpor(margins.left / g.page_width, 0.95 * kPlotWidth / g.page_width, margins.bottom / g.page_height,
         1 - margins.top / g.page_height);
  // A design point on the grid's edge (a swept range starting at the design) sat on the frame, half hidden by it
  // and its ticks: the window then reaches 4 % past the grid on every side, the fills stopping at the outlined grid.
  const double cross_half = 0.6 * char_h;
  auto on_edge = [](double v, double lo, double hi) { return std::abs(v - lo) <= 0.02 * (hi - lo) ||
                                                             std::abs(hi - v) <= 0.02 * (hi - lo); };
  const bool design_on_edge =
      design_inside && (on_edge(p.tx(c.design->first), p.xs.front(), p.xs.back()) ||
                        on_edge(p.ty(c.design->second), p.ys.front(), p.ys.back()));
  const double mx = design_on_edge ? 0.04 * (p.xs.back() - p.xs.front()) : 0,
               my = design_on_edge ? 0.04 * (p.ys.back() - p.ys.front()) : 0;
  p.xlo = p.xs.front() - mx, p.xhi = p.xs.back() + mx, p.ylo = p.ys.front() - my, p.yhi = p.ys.back() + my;
  plwind(p.xlo, p.xhi, p.ylo, p.yhi);
  PLFLT px0, px1, py0, py1;
  plgvpd(&px0, &px1, &py0, &py1);
  g.plot = {px0 * g.page_width, px1 * g.page_width, py0 * g.page_height, py1 * g.page_height};
  p.w = g.plot.x1 - g.plot.x0, p.h = g.plot.y1 - g.plot.y0;
  std::pair<double, double> design_at{NAN, NAN};
  if (design_inside) design_at = p.to_page(p.tx(c.design->first), p.ty(c.design->second));
  const bool design_drawn = std::isfinite(design_at.first) && std::isfinite(design_at.second);
  if (design_drawn) g.design_label = design_label_box(g, design_at, kDesignLabelScale * char_h, cross_half);
  draw_fills(p);
  draw_line_labels(p);

  // The frame over the fills, ticks outward so they are visible on any colour.
  const std::string xopt = fig.log_x ? "l" : "", yopt = fig.log_y ? "l" : "";
  plcol0(1);
  plwidth(1.0);
  plbox(("bcnsti" + xopt).c_str(), 0, 0, ("bcnstvi" + yopt).c_str(), 0, 0);
  draw_axis_labels(fig.x_label, fig.y_label, fig.title, g, fig.subtitle, false, ticks_out);

  const char* cross = "×";
  draw_colour_bar_and_legend(p, legend_entry, cross);
  if (design_drawn) draw_design_point(p, design_at, cross_half);
  plend1();
  if (svg_out) *svg_out = io::read_scratch_file(file);
  return g;
}

}  // namespace detail
}  // namespace dtes::report
