// Legends beside the frame, their boxes fitted to their text. pllegend sizes its box by plstrl, PLplot's Hershey
// measure of the text (about a third wider than the DejaVu Sans it is shown in), puts 0.4 "character widths" of
// border on each side and text_offset of them between sample and text, where its character width is the character
// height in subpage units of y taken along x: on a page 2.5 times as wide as high, 2.5 heights. A trade study's
// legend box took half the page with its labels in a third of it. Here pllegend draws the samples and texts only,
// placed so that the sample starts half a height inside the box and the text 0.8 of a height after the sample, and
// the box is drawn around them to the text's DejaVu Sans width (glyph_text_width).
#include <plplot.h>

#include <algorithm>
#include <cmath>

#include "plplot_page.hpp"

namespace dtes::report::detail {

namespace {
// The legend box's left edge on the page, at the widest frame (the frame's right edge is at 0.95 kPlotWidth on every
// page; a wider y margin or a categorical axis makes the frame narrower, the gap smaller and the box nearer).
constexpr double kWidestLegendLeft = 0.95 * kPlotWidth + kLegendGap * (0.95 * kPlotWidth - kFrameLeft);
constexpr double kMaxLegendWidth = 1200;  // beyond kPlotWidth: a page of at most 2000 units

double longest_text_em(const std::vector<std::string>& labels) {
  double em = 0;
  for (const auto& l : labels) em = std::max(em, glyph_text_width(l, 1.0));
  return em;
}
// The box width in character heights (all but the text) and in ems of the text's size (the text).
double box_heights(const LegendStyle& style) { return 2 * kLegendPad + style.sample_heights + kLegendTextGap; }
}  // namespace

double fitted_legend_width(const std::vector<std::string>& labels, const LegendStyle& style, double page_width) {
  const double h = default_char_height(page_width, kPageHeight);
  return box_heights(style) * h + longest_text_em(labels) * kLegendTextScale * kSvgFontPerCharHeight * h;
}

// The page is W = left + box(h) + margin·h with h = (W + H) / 100 and the box linear in h: W = (left + c·H) / (1 − c),
// c = (box per height + margin) / 100.
double legend_width(const std::vector<std::string>& labels, const LegendStyle& style) {
  const double per_height =
      box_heights(style) + longest_text_em(labels) * kLegendTextScale * kSvgFontPerCharHeight + kLegendPageMargin;
  const double c = per_height / 100;
  if (c >= 1) return kMaxLegendWidth;
  // In whole units: PLplot's page is (plspage), and the geometry's page units are then the svg's.
  const double page = std::ceil((kWidestLegendLeft + c * kPageHeight) / (1 - c));
  return std::min(kMaxLegendWidth, std::max(0.0, page - kPlotWidth));
}

Box draw_fitted_legend(const LegendEntries& e, const FigureGeometry& g, bool at_top, const LegendStyle& style) {
  PLFLT default_mm = 0, height_mm = 0, sx0 = 0, sx1 = 1, sy0 = 0, sy1 = 1;
  plgchr(&default_mm, &height_mm);
  plgspa(&sx0, &sx1, &sy0, &sy1);
  const double h = height_mm * g.page_width / (sx1 - sx0);          // the character height, page units
  const double plplot_char_width = height_mm / (sy1 - sy0) * g.page_width;  // pllegend's, page units along x
  const double w = g.plot.x1 - g.plot.x0, vh = g.plot.y1 - g.plot.y0;
  const double sample = style.sample_heights * h, pad = kLegendPad * h, gap = kLegendTextGap * h;
  const double left = g.plot.x1 + kLegendGap * w;
  // pllegend's sample starts 0.4 of its character width right of the position asked for.
  const double x = (left + pad - 0.4 * plplot_char_width - g.plot.x0) / w;
  PLFLT lw = 0, lh = 0;
  const int position = PL_POSITION_LEFT | PL_POSITION_INSIDE | (at_top ? PL_POSITION_TOP : PL_POSITION_BOTTOM);
  pllegend(&lw, &lh, 0, position, x, 0.0, sample / w, 0, 1, 1, 0, 0, static_cast<PLINT>(e.opts.size()), e.opts.data(),
           gap / plplot_char_width, kLegendTextScale, 2.0, 0.0, e.text_colors.data(), e.texts.data(), nullptr, nullptr,
           nullptr, nullptr, e.colors.data(), e.styles.data(), e.widths.data(), e.symcolors.data(), e.symscales.data(),
           e.symnumbers.data(), e.symbols.data());
  double text = 0;
  const double font = kLegendTextScale * tick_font_units(g.page_width);
  for (const char* t : e.texts) text = std::max(text, glyph_text_width(t, font));
  const double y0 = at_top ? g.plot.y1 - lh * vh : g.plot.y0, y1 = at_top ? g.plot.y1 : g.plot.y0 + lh * vh;
  const Box box{left, left + pad + sample + gap + text + pad, y0, y1};
  // The box in page units, on a page-sized viewport; the frame's viewport and window restored after.
  PLFLT vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1;
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  plgvpw(&wx0, &wx1, &wy0, &wy1);
  plvpor(0, 1, 0, 1);
  plwind(0, g.page_width, 0, g.page_height);
  PLFLT bx[] = {box.x0, box.x0, box.x1, box.x1, box.x0}, by[] = {box.y1, box.y0, box.y0, box.y1, box.y1};
  plcol0(1);
  plwidth(1.0);
  pllsty(1);
  plline(5, bx, by);
  plvpor(vx0, vx1, vy0, vy1);
  plwind(wx0, wx1, wy0, wy1);
  return box;
}

}  // namespace dtes::report::detail
