// Tick labels that stand apart: PLplot picks a linear axis's interval from its range alone (3 to 7.5 intervals,
// pldtik), whatever the frame's width, so on a narrow frame (a tornado beside its input names, a locus at equal
// scales) its labels ran together ("-1.0-0.8-0.6", "0 2000 4000 6000" as one string). Here the labels PLplot would
// write are estimated, and a wider interval is asked for only when they would not stand apart: every figure whose
// labels fit keeps PLplot's choice.
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include <plplot.h>

#include "plplot_page.hpp"

namespace dtes::report::detail {

namespace {

// PLplot 5.15's default interval (plbox.c, pldtik): from the range's leading digits, 2, 1, 0.5 or 0.2 × 10^⌊log r⌋.
double plplot_default_tick(double range) {
  const double np = std::floor(std::log10(range)), t1 = std::log10(range) - np;
  if (t1 > 0.7781512503) return 2.0 * std::pow(10.0, np);         // a range of 6–10 × 10^np
  if (t1 > 0.4771212549) return 1.0 * std::pow(10.0, np);         // 3–6
  return (t1 > 0.1760912591 ? 5.0 : 2.0) * std::pow(10.0, np - 1);  // 1.5–3, 1–1.5
}

// The next interval of the 1-2-5 sequence above `tick`.
double next_nice(double tick) {
  const double p = std::pow(10.0, std::floor(std::log10(tick) + 1e-9));
  const double m = tick / p;
  return (m < 1.5 ? 2.0 : m < 3.5 ? 5.0 : 10.0) * p;
}

// The labels at multiples of `tick`, written with as many decimals as it needs over PLplot's common scale, leave
// half an em between neighbours.
bool labels_stand_apart(double lo, double hi, double tick, double frame_width, double font_units) {
  const double scale = plplot_label_scale(lo, hi, tick);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(tick / scale) + 1e-9)));
  double widest = 0;
  for (double k = std::ceil(lo / tick - 1e-9); k * tick <= hi + 1e-9 * tick; k += 1)
    widest = std::max(widest, text_width(fmt::format("{:.{}f}", k * tick / scale, decimals), font_units));
  const double spacing = tick / (hi - lo) * frame_width;
  return spacing >= widest + 0.5 * font_units;
}

}  // namespace

double plplot_label_scale(double lo, double hi, double tick) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return 1.0;
  if (!(tick > 0) && hi != lo) tick = plplot_default_tick(std::abs(hi - lo));
  const bool hi_chosen = std::abs(hi) >= std::abs(lo);
  const double chosen = hi_chosen ? hi : lo, other = hi_chosen ? lo : hi;
  auto place = [](double v) { return v != 0 ? static_cast<int>(std::floor(std::log10(std::abs(v)))) : 0; };
  const int msd = place(chosen), other_msd = other != 0 ? place(other) : msd;
  // A minus sign is a digit, on the larger end or on the other when it has as many digits (−2500 … 2500 → x10³).
  const int digits = msd + 1 + (chosen < 0 || (other < 0 && other_msd == msd) ? 1 : 0);
  constexpr int kDigitsMax = 4;  // PLplot's default (plsxax / plsyax)
  bool scientific = msd >= 0 ? digits > kDigitsMax : msd <= -2;  // measured: 0.09 is "9 (x10⁻²)", −0.5 stays
  if (!scientific && std::abs(chosen) < 1 && chosen != 0 && tick > 0) {
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(tick))));
    scientific = kDigitsMax - 2 - decimals < 0;
  }
  return scientific ? std::pow(10.0, msd) : 1.0;
}

namespace {
// PLplot's own log label, "10" with the exponent raised, on the even decades only (`value` is the exponent).
void even_decades(PLINT, PLFLT value, char* label, PLINT length, PLPointer) {
  const long k = std::lround(value);
  if (k % 2 != 0) label[0] = '\0';
  else std::snprintf(label, static_cast<std::size_t>(length), "10#u%ld#d", k);
}
}  // namespace

std::string log_label_option(double lo, double hi) {
  constexpr double kEveryDecadeUpTo = 6;  // decades labelled one by one; wider, their superscripts ran together
  if (!(std::floor(hi) - std::ceil(lo) > kEveryDecadeUpTo)) return "";
  plslabelfunc(even_decades, nullptr);
  return "o";
}

double tick_font_units(double page_width) {
  PLFLT default_mm = 0, height_mm = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  plgchr(&default_mm, &height_mm);
  plgspa(&x0, &x1, &y0, &y1);
  return x1 > x0 ? kSvgFontPerCharHeight * height_mm * page_width / (x1 - x0) : 23.0;
}

double text_width(const std::string& text, double font_units) {
  double em = 0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: the code point was counted
    em += c == ' ' || c == '.' || c == ',' ? 0.35 : 0.65;
  }
  return em * font_units;
}

double linear_tick_that_fits(double lo, double hi, double frame_width, double font_units) {
  if (!(hi > lo) || !(frame_width > 0) || !std::isfinite(lo) || !std::isfinite(hi)) return 0;
  double tick = plplot_default_tick(hi - lo);
  if (labels_stand_apart(lo, hi, tick, frame_width, font_units)) return 0;
  for (int i = 0; i < 6; ++i) {  // ×10 at most two and a half times over: two labels always stand apart by then
    tick = next_nice(tick);
    if (labels_stand_apart(lo, hi, tick, frame_width, font_units)) break;
  }
  return tick;
}

}  // namespace dtes::report::detail
