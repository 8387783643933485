#include "dtes/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"

namespace dtes::report {

Section& Section::paragraph(std::string text) { blocks.emplace_back(Paragraph{std::move(text)}); return *this; }
Section& Section::note(std::string text) { blocks.emplace_back(Note{std::move(text)}); return *this; }
Section& Section::table(Table t) { blocks.emplace_back(std::move(t)); return *this; }
Section& Section::figure(Figure f) { blocks.emplace_back(std::move(f)); return *this; }
Section& Document::add_section(std::string t) {
  sections.push_back(Section{std::move(t), {}});
  return sections.back();
}

std::vector<std::size_t> thin_indices(std::size_t size, std::size_t n, const std::vector<ThinKey>& keys) {
  std::vector<std::size_t> idx;
  if (size <= std::max<std::size_t>(n, 1) || keys.empty()) {
    for (std::size_t i = 0; i < size; ++i) idx.push_back(i);
    return idx;
  }
  // Each bucket keeps two samples per key, so buckets of 2·keys·size/n samples give about n in all.
  const std::size_t bucket = std::max<std::size_t>(1, 2 * keys.size() * size / std::max<std::size_t>(n, 1));
  idx.push_back(0);
  for (std::size_t b0 = 0; b0 < size; b0 += bucket) {
    const std::size_t b1 = std::min(size, b0 + bucket);
    std::vector<std::size_t> kept;
    for (const auto& key : keys) {
      std::size_t lo = size, hi = size;
      double lo_v = 0, hi_v = 0;
      for (std::size_t i = b0; i < b1; ++i) {
        const double v = key(i);
        if (!std::isfinite(v)) continue;
        if (lo == size || v < lo_v) lo = i, lo_v = v;
        if (hi == size || v > hi_v) hi = i, hi_v = v;
      }
      if (lo != size) kept.insert(kept.end(), {lo, hi});
    }
    // A bucket with no finite value keeps one sample, so the figure still breaks its line there.
    if (kept.empty()) kept.push_back(b0);
    std::sort(kept.begin(), kept.end());
    for (std::size_t i : kept)
      if (i != idx.back()) idx.push_back(i);
  }
  if (idx.back() != size - 1) idx.push_back(size - 1);
  return idx;
}

LengthUnit length_axis_unit(const std::string& label, bool log_axis, const std::vector<double>& values) {
  const std::string unit = " [m]";
  if (log_axis || label.size() < unit.size() || label.compare(label.size() - unit.size(), unit.size(), unit) != 0)
    return LengthUnit::m;
  double most = -1;
  for (double v : values)
    if (std::isfinite(v)) most = std::max(most, std::abs(v));
  return most < 0 ? LengthUnit::m : most < 0.1 ? LengthUnit::mm : most >= 1e4 ? LengthUnit::km : LengthUnit::m;
}
double per_metre(LengthUnit u) { return u == LengthUnit::mm ? 1e3 : u == LengthUnit::km ? 1e-3 : 1.0; }
const char* unit_name(LengthUnit u) { return u == LengthUnit::mm ? "mm" : u == LengthUnit::km ? "km" : "m"; }

std::optional<ShownUnit> shown_unit(const std::string& label, bool log_axis, const std::vector<double>& values) {
  if (const LengthUnit u = length_axis_unit(label, log_axis, values); u != LengthUnit::m)
    return ShownUnit{unit_name(u), per_metre(u)};
  constexpr double kDaysPerYear = 365.25, kYearsFrom = 2;
  const std::string days = " [days]";
  if (label.size() < days.size() || label.compare(label.size() - days.size(), days.size(), days) != 0)
    return std::nullopt;
  double most = -1;
  for (double v : values)
    if (std::isfinite(v)) most = std::max(most, std::abs(v));
  if (most < kYearsFrom * kDaysPerYear) return std::nullopt;
  return ShownUnit{"years", 1 / kDaysPerYear};
}

std::string label_in_unit(const std::string& label, const std::string& unit) {
  const auto open = label.rfind('[');
  const auto close = open == std::string::npos ? std::string::npos : label.find(']', open);
  if (close == std::string::npos) return label;
  return label.substr(0, open + 1) + unit + label.substr(close);
}

namespace {
// "−7" as superscripts: "⁻⁷".
std::string superscript(int e) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = e < 0 ? "⁻" : "";
  for (char c : std::to_string(e < 0 ? -e : e)) out += digits[c - '0'];
  return out;
}
// Trailing zeros of a fixed-point mantissa carry no information.
std::string trim_zeros(std::string s) {
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s;
}
}  // namespace

std::string num(double v, int sig) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  if (v == 0) return "0";
  const std::string sign = v < 0 ? "−" : "";
  const double a = std::abs(v);
  sig = std::max(sig, 1);
  const int digits_before = static_cast<int>(std::floor(std::log10(a))) + 1;
  // Fixed below 10⁶, and up to 10⁹ when the digits asked for show the whole integer part (R = 7078140 m).
  if (a >= 1e-3 && (a < 1e6 || (a < 1e9 && sig >= digits_before))) {
    const int decimals = std::max(0, sig - digits_before);
    std::string s = trim_zeros(fmt::format("{:.{}f}", a, decimals));
    // Rounding may carry up to 10⁶ (999999.7 → "1000000"): fine in fixed notation.
    return s == "0" ? "0" : sign + s;
  }
  // Scientific: the mantissa from fmt's own rounding (9.9996e-05 → "1.000e-04"), written m × 10ⁿ.
  const std::string e = fmt::format("{:.{}e}", a, sig - 1);
  const auto at = e.find('e');
  const std::string mantissa = trim_zeros(e.substr(0, at));
  const int exponent = std::stoi(e.substr(at + 1));
  return sign + (mantissa == "1" ? "" : mantissa + " × ") + "10" + superscript(exponent);
}

std::string probability(double p, int sig) {
  if (p > 0 && p < 1e-12) return "< 10" + superscript(-12);
  return num(p, sig);
}

std::string count_of(long long n, const std::string& singular, const std::string& plural) {
  return fmt::format("{} {}", n, n == 1 ? singular : plural.empty() ? singular + "s" : plural);
}

// ---------- Markdown ----------

static std::string md_escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

// Display width of UTF-8 text: code points, not bytes (ω, ², · are one column each).
static std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

static std::vector<std::size_t> column_widths(const Table& t, bool md) {
  std::vector<std::size_t> w(t.header.size(), 3);
  auto fit = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size() && i < w.size(); ++i)
      w[i] = std::max(w[i], display_width(md ? md_escape_cell(row[i]) : row[i]));
  };
  fit(t.header);
  for (const auto& r : t.rows) fit(r);
  return w;
}

static std::string pad(const std::string& s, std::size_t w) {
  const std::size_t d = display_width(s);
  return d >= w ? s : s + std::string(w - d, ' ');
}

static void md_table(std::ostringstream& o, const Table& t) {
  if (!t.caption.empty()) o << "*" << t.caption << "*\n\n";
  auto w = column_widths(t, true);
  auto row = [&](const std::vector<std::string>& r) {
    o << "|";
    for (std::size_t i = 0; i < w.size(); ++i) o << " " << pad(md_escape_cell(i < r.size() ? r[i] : ""), w[i]) << " |";
    o << "\n";
  };
  row(t.header);
  o << "|";
  for (auto wi : w) o << std::string(wi + 2, '-') << "|";
  o << "\n";
  for (const auto& r : t.rows) row(r);
  o << "\n";
}

std::string to_markdown(const Document& doc, const std::string& figure_dir, const FigureTitle& drawn_title) {
  std::ostringstream o;
  o << "# " << doc.title << "\n\n";
  for (const auto& p : doc.preamble) o << p << "\n\n";
  if (!doc.warnings.empty()) {
    o << "## Warnings\n\n";
    for (const auto& w : doc.warnings) o << "- **" << w.code << "** (`" << w.path << "`): " << w.message << "\n";
    o << "\n";
  }
  for (const auto& s : doc.sections) {
    o << "## " << s.title << "\n\n";
    for (const auto& b : s.blocks) {
      if (auto* p = std::get_if<Paragraph>(&b)) o << p->text << "\n\n";
      else if (auto* n = std::get_if<Note>(&b)) o << "> **Assumption.** " << n->text << "\n\n";
      else if (auto* t = std::get_if<Table>(&b)) md_table(o, *t);
      else if (auto* f = std::get_if<Figure>(&b)) {
        o << "![" << (drawn_title ? drawn_title(*f) : f->title) << "](" << figure_dir << "/" << f->id << ".svg)\n\n";
        if (!f->caption.empty()) o << "*" << f->caption << "*\n\n";
      }
    }
  }
  return o.str();
}

// ---------- plain text ----------

static std::string wrap(const std::string& text, std::size_t width, const std::string& indent = "") {
  std::istringstream in(text);
  std::string word, line, out;
  while (in >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) { out += indent + line + "\n"; line.clear(); }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

// A paragraph as plain text: blank lines separate paragraphs, a line starting "- " starts a bullet (wrapped with a
// hanging indent), other lines continue the paragraph or bullet above; Markdown's ** emphasis is dropped (issue #25
// item 9: the Assumptions list ran into one paragraph).
static std::string wrap_paragraph(const std::string& text, std::size_t width) {
  std::string out, item;
  bool bullet = false, blank = false;
  auto flush = [&] {
    if (item.empty()) return;
    out += bullet ? "- " + wrap(item, width - 2, "  ").substr(2) : wrap(item, width);
    item.clear();
  };
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    for (auto p = line.find("**"); p != std::string::npos; p = line.find("**", p)) line.erase(p, 2);
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos) { flush(); blank = true; continue; }
    const bool starts_bullet = line.compare(first, 2, "- ") == 0;
    if (starts_bullet || item.empty()) {
      flush();
      // One blank line between paragraphs, and between a paragraph and the list after it; none inside a list.
      if (!out.empty() && (blank || starts_bullet != bullet)) out += "\n";
      bullet = starts_bullet;
      blank = false;
      item = line.substr(first + (starts_bullet ? 2 : 0));
    } else {
      item += ' ';
      item.append(line, first);
    }
  }
  flush();
  return out;
}

static void text_table(std::ostringstream& o, const Table& t) {
  if (!t.caption.empty()) o << t.caption << "\n";
  auto w = column_widths(t, false);
  auto row = [&](const std::vector<std::string>& r) {
    std::string line;
    for (std::size_t i = 0; i < w.size(); ++i) line += (i ? "  " : "  ") + pad(i < r.size() ? r[i] : "", w[i]);
    line.erase(line.find_last_not_of(' ') + 1);
    o << line << "\n";
  };
  row(t.header);
  std::string rule;
  for (std::size_t i = 0; i < w.size(); ++i) rule += "  " + std::string(w[i], '-');
  o << rule << "\n";
  for (const auto& r : t.rows) row(r);
  o << "\n";
}

std::string to_text(const Document& doc, bool figure_files, const FigureTitle& drawn_title) {
  std::ostringstream o;
  o << doc.title << "\n" << std::string(doc.title.size(), '=') << "\n\n";
  for (const auto& p : doc.preamble) o << wrap(p, 100) << "\n";
  if (!doc.warnings.empty()) {
    o << "WARNINGS\n--------\n\n";
    for (const auto& w : doc.warnings) o << wrap("! " + w.code + " (" + w.path + "): " + w.message, 100, "  ") << "\n";
  }
  int k = 0;
  for (const auto& s : doc.sections) {
    std::string h = fmt::format("{}. {}", ++k, s.title);
    o << h << "\n" << std::string(h.size(), '-') << "\n\n";
    for (const auto& b : s.blocks) {
      if (auto* p = std::get_if<Paragraph>(&b)) o << wrap_paragraph(p->text, 100) << "\n";
      else if (auto* n = std::get_if<Note>(&b)) o << wrap("Assumption: " + n->text, 100, "  ") << "\n";
      else if (auto* t = std::get_if<Table>(&b)) text_table(o, *t);
      else if (auto* f = std::get_if<Figure>(&b)) {
        o << "  [Figure " << f->id << ": " << (drawn_title ? drawn_title(*f) : f->title)
          << (figure_files ? " -> figures/" + f->id + ".svg]\n" : " (drawn by dtes report)]\n");
        if (!f->caption.empty()) o << wrap(f->caption, 100, "  ");
        o << "\n";
      }
    }
  }
  return o.str();
}

// ---------- JSON ----------

nlohmann::json figures_json(const Document& doc) {
  nlohmann::json figs = nlohmann::json::array();
  for (const auto& s : doc.sections)
    for (const auto& b : s.blocks)
      if (auto* f = std::get_if<Figure>(&b)) {
        nlohmann::json series = nlohmann::json::array();
        for (const auto& se : f->series)
          series.push_back({{"name", se.name}, {"x", finite_or_null(se.x)}, {"y", finite_or_null(se.y)}});
        figs.push_back({{"id", f->id}, {"section", s.title}, {"title", f->title}, {"x_label", f->x_label},
                        {"y_label", f->y_label}, {"log_x", f->log_x}, {"log_y", f->log_y},
                        {"caption", f->caption}, {"series", series}, {"equal_axes", f->equal_axes}});
        auto& markers = figs.back()["markers"] = nlohmann::json::array();
        for (const auto& mk : f->markers)
          markers.push_back({{"axis", mk.axis == Marker::Axis::x ? "x" : "y"}, {"value", finite_or_null(mk.value)},
                             {"label", mk.label}});
        for (std::size_t k = 0; k < f->series.size(); ++k) figs.back()["series"][k]["points"] = f->series[k].points;
        if (f->x_dates) figs.back()["x_axis"] = "decimal_year_dates";
        if (!f->subtitle.empty()) figs.back()["subtitle"] = f->subtitle;
        if (!f->y_names.empty()) {
          nlohmann::json names = nlohmann::json::array();
          for (const auto& [y, name] : f->y_names) names.push_back({{"y", y}, {"name", name}});
          figs.back()["y_names"] = names;
        }
        if (!f->bands.empty()) {
          auto& bands = figs.back()["bands"] = nlohmann::json::array();
          for (const auto& b : f->bands)
            bands.push_back({{"name", b.name}, {"x", finite_or_null(b.x)}, {"low", finite_or_null(b.low)},
                             {"high", finite_or_null(b.high)}});
        }
        if (const auto& c = f->contour) {  // a contour map's grid (null where a point has no value)
          nlohmann::json z = nlohmann::json::array();
          for (const auto& col : c->z) z.push_back(finite_or_null(col));
          auto& out = figs.back()["contour"] = {{"x", finite_or_null(c->x)}, {"y", finite_or_null(c->y)}, {"z", z},
                                                {"z_label", c->z_label}, {"log_z", c->log_z}};
          if (c->design)
            out["design"] = {{"x", c->design->first}, {"y", c->design->second}, {"label", c->design_label}};
        }
      }
  return {{"title", doc.title}, {"warnings", warnings_json(doc.warnings)}, {"figures", figs}};
}

nlohmann::json warnings_json(const std::vector<Warning>& warnings) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& w : warnings) out.push_back({{"code", w.code}, {"message", w.message}, {"path", w.path}});
  return out;
}

void write_report(const Document& doc, const std::filesystem::path& dir, const std::string& stem,
                  const FigureRenderer& figure_svg, const FigureTitle& drawn_title) {
  std::set<std::string> ids;
  for (const auto& s : doc.sections)
    for (const auto& b : s.blocks)
      if (auto* f = std::get_if<Figure>(&b))
        if (!ids.insert(f->id).second) throw std::logic_error("duplicate figure id " + f->id);
  // Render everything in memory first so that a failure writes nothing.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (const auto& s : doc.sections)
    for (const auto& b : s.blocks)
      if (auto* f = std::get_if<Figure>(&b)) files.emplace_back(dir / "figures" / (f->id + ".svg"), figure_svg(*f));
  std::map<std::string, std::string> svg_by_id;
  for (const auto& [path, content] : files) svg_by_id[path.stem().string()] = content;
  files.emplace_back(dir / (stem + ".html"), to_html(doc, [&](const Figure& f) { return svg_by_id.at(f.id); }));
  files.emplace_back(dir / (stem + ".md"), to_markdown(doc, "figures", drawn_title));
  files.emplace_back(dir / (stem + ".txt"), to_text(doc, true, drawn_title));
  files.emplace_back(dir / (stem + ".json"), figures_json(doc).dump(1) + "\n");
  io::create_directories(dir / "figures");
  for (const auto& [path, content] : files) io::write_file_atomic(path, content);
}

}  // namespace dtes::report
