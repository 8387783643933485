// The width a text takes in the figure: PLplot's svg driver writes font-family "sans-serif", which a viewer on Debian
// (and rsvg-convert) sets in DejaVu Sans, one of the widest sans-serifs; Arial or Helvetica elsewhere are narrower,
// so a box fitted to DejaVu Sans's widths holds the text in any of them. PLplot's own measure (plstrl) is its Hershey
// font's, about a third wider than DejaVu Sans for lower case: a legend box sized by it had a third of its width empty.
#include <cstdint>
#include <string>
#include <utility>

#include "plplot_page.hpp"

namespace dtes::report::detail {

namespace {

// DejaVu Sans (2.37) advance widths in 1/2048 em, U+0020 (space) to U+007E (~), read from the font's hmtx table.
constexpr std::uint16_t kAsciiAdvance[95] = {
    651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,  651,  690,   //  !"#$%&'()*+,-./
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,  1716, 1716, 1716, 1087,  // 0-9 :;<=>?
    2048, 1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604,  604,  1343, 1141, 1767, 1532, 1612,  // @A-O
    1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799,  690,  799,  1716, 1024,  // P-Z [\]^_
    1024, 1255, 1300, 1126, 1300, 1260, 721,  1300, 1298, 569,  569,  1186, 569,  1995, 1298, 1253,  // `a-o
    1300, 1300, 842,  1067, 803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716,        // p-z {|}~
};

// The figures' other glyphs (units, subscripts, exponents, relations, Greek symbols, point glyphs), same source.
constexpr std::pair<char32_t, std::uint16_t> kOtherAdvance[] = {
    {U'°', 1024},  {U'±', 1716}, {U'²', 821},  {U'³', 821},  {U'µ', 1303}, {U'·', 651},  {U'¹', 821},
    {U'×', 1716},  {U'é', 1260}, {U'Δ', 1401}, {U'Ω', 1565}, {U'α', 1350}, {U'β', 1307}, {U'γ', 1212},
    {U'δ', 1253},  {U'ε', 1107}, {U'η', 1298}, {U'θ', 1253}, {U'λ', 1212}, {U'ν', 1144}, {U'π', 1233},
    {U'ρ', 1300},  {U'σ', 1298}, {U'τ', 1233}, {U'φ', 1351}, {U'ω', 1715}, {U'–', 1024}, {U'—', 2048},
    {U'…', 2048},  {U'⁰', 821},  {U'⁴', 821},  {U'⁵', 821},  {U'⁶', 821},  {U'⁷', 821},  {U'⁸', 821},
    {U'⁹', 821},   {U'⁻', 1081}, {U'₀', 821},  {U'₁', 821},  {U'₂', 821},  {U'₃', 821},  {U'−', 1716},
    {U'√', 1305},  {U'∞', 1706}, {U'≤', 1716}, {U'≥', 1716}, {U'○', 1787}, {U'●', 1787},
};
// Anything else: as wide as the widest of the above but the dashes, so that a box errs wide.
constexpr std::uint16_t kUnlistedAdvance = 1787;

char32_t next_code_point(const std::string& s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(k < s.size() ? s[k] : 0); };
  const unsigned char c = byte(i);
  const int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
  char32_t cp = extra == 0 ? c : extra == 1 ? c & 0x1F : extra == 2 ? c & 0x0F : c & 0x07;
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(i + k) & 0x3F);
  i += 1 + extra;
  return cp;
}

}  // namespace

double glyph_text_width(const std::string& text, double font_units) {
  double units = 0;  // 1/2048 em
  for (std::size_t i = 0; i < text.size();) {
    const char32_t cp = next_code_point(text, i);
    if (cp >= 0x20 && cp <= 0x7E) {
      units += kAsciiAdvance[cp - 0x20];
      continue;
    }
    std::uint16_t w = kUnlistedAdvance;
    for (const auto& [c, advance] : kOtherAdvance)
      if (c == cp) w = advance;
    units += w;
  }
  return units / 2048.0 * font_units;
}

}  // namespace dtes::report::detail
