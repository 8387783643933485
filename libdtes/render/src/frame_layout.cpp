// Where the frame sits on the page and where its title, note and axis labels go. PLplot scales its character height
// with the page (a long legend widens the page: 23 units on a 1187-unit page, 30 on 1714) while the page height and
// the frame's fixed margins stay put, so on a page with a long legend the x label's descenders ran off the bottom
// (distribution_5: "accumulating-cut model" lost its "p" and "g"), the y label touched the left edge, and a note under
// the title sat on the frame (a map's outward ticks ran through "intact system: … median"). The margins are
// therefore computed from the character height, never less than the fixed ones every short-legend figure keeps.
#include <plplot.h>

#include <algorithm>

#include "plplot_page.hpp"

namespace dtes::report::detail {

namespace {
// Measured on PLplot 5.15's svg output (DejaVu Sans in the viewer), in character heights h (font size / 1.317):
// plmtex puts the text's middle `disp` heights from the edge, its baseline 0.47 h nearer the edge (top, left) or
// farther (bottom); capitals and brackets reach 1.0 h above the baseline, descenders 0.31 h below.
constexpr double kBaselineFromMiddle = 0.47, kAscent = 1.0, kDescent = 0.31;
constexpr double kPad = 4;                                        // page units between ink and the page's edge
constexpr double kTitleDisp = 2.0, kXLabelDisp = 3.2, kYLabelDisp = 5.0;  // pllab's places
constexpr double kNoteScale = 0.8;                                // a note is 0.8 of the title's size

// Baselines above the frame's top, in page units: the note's, clear of the frame and of outward ticks, and the
// title's above the note's capitals.
double note_baseline(double h, double ticks_out) { return ticks_out + 0.2 * h + kNoteScale * kDescent * h; }
double title_baseline_over_note(double h, double ticks_out) {
  return note_baseline(h, ticks_out) + kNoteScale * kAscent * h + 0.2 * h + kDescent * h;
}
}  // namespace

FrameMargins frame_margins(double page_height, double font_units, bool note, double ticks_out) {
  const double h = char_height(font_units);
  FrameMargins m;
  m.left = std::max(kFrameLeft, (kYLabelDisp - kBaselineFromMiddle + kAscent) * h + kPad);
  m.bottom = std::max(kFrameBottom * page_height, (kXLabelDisp + kBaselineFromMiddle + kDescent) * h + kPad);
  const double title_baseline =
      note ? title_baseline_over_note(h, ticks_out) : (kTitleDisp - kBaselineFromMiddle) * h;
  m.top = std::max((1 - kFrameTop) * page_height, title_baseline + kAscent * h + kPad);
  return m;
}

// Each text shrunk, down to 60 %, to fit the page: a trade study's long title or y label would otherwise run off it.
// The width estimate (text_width: 0.65 em a glyph) errs wide, so a text judged to fit does.
void draw_axis_labels(const std::string& x_label, const std::string& y_label, const std::string& title,
                      const FigureGeometry& g, const std::string& note, bool y_exponent, double ticks_out) {
  const double cx = (g.plot.x0 + g.plot.x1) / 2, cy = (g.plot.y0 + g.plot.y1) / 2;
  PLFLT default_mm = 0, height_mm = 0;  // the page's character height, to scale from and restore
  plgchr(&default_mm, &height_mm);
  const double base = default_mm > 0 ? height_mm / default_mm : 1.0;
  const double font = tick_font_units(g.page_width), h = char_height(font);
  auto width_of = [&](const std::string& text) { return text_width(text, font); };
  auto shrink = [](double need, double room) { return need > room ? std::max(0.6, room / need) : 1.0; };
  // at: where along the frame's edge (0–1) the text's point `just` (0 its start, 0.5 its middle) goes; baseline:
  // the distance from the frame in page units when given (a title over a note), else pllab's `disp`.
  auto draw = [&](const char* side, double disp, const std::string& text, double room, double at = 0.5,
                  double just = 0.5, double baseline = -1) {
    const double scale = shrink(width_of(text), room);
    plschr(0, base * scale);
    plmtex(side, baseline >= 0 ? baseline / (scale * h) + kBaselineFromMiddle : disp / scale, at, just, text.c_str());
  };
  const double title_at = note.empty() ? -1 : title_baseline_over_note(h, ticks_out);
  // PLplot writes a y axis's "(x10ᵏ)" just left of the frame's top: a centred title wider than the frame would run
  // over it, so such a title starts at the frame's left edge instead and may use the page to its right.
  if (y_exponent && cx - 0.5 * width_of(title) < g.plot.x0)
    draw("t", kTitleDisp, title, 0.98 * (g.page_width - g.plot.x0), 0.0, 0.0, title_at);
  else
    draw("t", kTitleDisp, title, 0.98 * 2 * std::min(cx, g.page_width - cx), 0.5, 0.5, title_at);
  if (!note.empty()) {  // between the title and the frame, at 0.8 of the size, shrunk (to 60 % of that) to fit
    const double room = 0.98 * 2 * std::min(cx, g.page_width - cx);
    const double scale = shrink(kNoteScale * width_of(note), room);
    plschr(0, kNoteScale * scale * base);
    plmtex("t", note_baseline(h, ticks_out) / (kNoteScale * scale * h) + kBaselineFromMiddle, 0.5, 0.5, note.c_str());
  }
  draw("b", kXLabelDisp, x_label, 0.98 * 2 * std::min(cx, g.page_width - cx));
  draw("l", kYLabelDisp, y_label, 0.98 * 2 * std::min(cy, g.page_height - cy));
  plschr(0, base);
}

}  // namespace dtes::report::detail
