#include "dtes/report.hpp"

#include <fmt/format.h>
#include <plplot.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <mutex>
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

std::vector<std::size_t> thin_indices(std::size_t size, std::size_t n) {
  std::vector<std::size_t> idx;
  const std::size_t stride = std::max<std::size_t>(1, size / std::max<std::size_t>(n, 1));
  for (std::size_t i = 0; i < size; i += stride) idx.push_back(i);
  if (size && idx.back() != size - 1) idx.push_back(size - 1);
  return idx;
}

std::string num(double v, int sig) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e-3 && a < 1e6) {
    const int digits_before = static_cast<int>(std::floor(std::log10(a))) + 1;
    const int decimals = std::max(0, sig - digits_before);
    std::string s = fmt::format("{:.{}f}", v, decimals);
    if (s.find('.') != std::string::npos) {
      s.erase(s.find_last_not_of('0') + 1);
      if (s.back() == '.') s.pop_back();
    }
    return s;
  }
  return fmt::format("{:.{}g}", v, sig);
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

std::string to_markdown(const Document& doc, const std::string& figure_dir) {
  std::ostringstream o;
  o << "# " << doc.title << "\n\n";
  for (const auto& p : doc.preamble) o << p << "\n\n";
  for (const auto& s : doc.sections) {
    o << "## " << s.title << "\n\n";
    for (const auto& b : s.blocks) {
      if (auto* p = std::get_if<Paragraph>(&b)) o << p->text << "\n\n";
      else if (auto* n = std::get_if<Note>(&b)) o << "> **Assumption.** " << n->text << "\n\n";
      else if (auto* t = std::get_if<Table>(&b)) md_table(o, *t);
      else if (auto* f = std::get_if<Figure>(&b)) {
        o << "![" << f->title << "](" << figure_dir << "/" << f->id << ".svg)\n\n";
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

std::string to_text(const Document& doc) {
  std::ostringstream o;
  o << doc.title << "\n" << std::string(doc.title.size(), '=') << "\n\n";
  for (const auto& p : doc.preamble) o << wrap(p, 100) << "\n";
  int k = 0;
  for (const auto& s : doc.sections) {
    std::string h = fmt::format("{}. {}", ++k, s.title);
    o << h << "\n" << std::string(h.size(), '-') << "\n\n";
    for (const auto& b : s.blocks) {
      if (auto* p = std::get_if<Paragraph>(&b)) o << wrap(p->text, 100) << "\n";
      else if (auto* n = std::get_if<Note>(&b)) o << wrap("Assumption: " + n->text, 100, "  ") << "\n";
      else if (auto* t = std::get_if<Table>(&b)) text_table(o, *t);
      else if (auto* f = std::get_if<Figure>(&b)) {
        o << "  [Figure " << f->id << ": " << f->title << " -> figures/" << f->id << ".svg]\n";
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
                        {"caption", f->caption}, {"series", series}});
      }
  return {{"title", doc.title}, {"figures", figs}};
}

// ---------- SVG via PLplot ----------

namespace {
std::mutex plplot_mutex;  // PLplot keeps global state: one plot at a time

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); } }
  void finalize() {
    if (!std::isfinite(lo)) { lo = 0; hi = 1; return; }
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) { const double d = std::max(std::abs(hi) * 0.05, 1e-9); lo -= d; hi += d; }
    else { const double d = 0.04 * (hi - lo); lo -= d; hi += d; }
  }
};

const int kPalette[][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                           {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
}  // namespace

std::string figure_svg(const Figure& fig) {
  std::lock_guard lock(plplot_mutex);
  // Transform data for log axes (PLplot plots log10 values with log-labelled axes).
  auto tx = [&](double v) { return fig.log_x ? (v > 0 ? std::log10(v) : NAN) : v; };
  auto ty = [&](double v) { return fig.log_y ? (v > 0 ? std::log10(v) : NAN) : v; };
  Range xr, yr;
  for (const auto& s : fig.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double x = tx(s.x[i]), y = ty(s.y[i]);
      if (std::isfinite(x) && std::isfinite(y)) { xr.add(x); yr.add(y); }
    }
  xr.finalize();
  yr.finalize();

  char tmpl[] = "/tmp/dtes-figXXXXXX";
  int fd = mkstemp(tmpl);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for a figure");
  ::close(fd);
  const std::string file = tmpl;

  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev("svg");
  plsfnam(file.c_str());
  plspage(0, 0, 800, 560, 0, 0);
  plscolbg(255, 255, 255);
  plscmap0n(16);
  plscol0(0, 255, 255, 255);
  plscol0(1, 0, 0, 0);
  for (int k = 0; k < 8; ++k) plscol0(2 + k, kPalette[k][0], kPalette[k][1], kPalette[k][2]);
  plscol0(10, 215, 215, 215);  // grid
  plinit();
  plfontld(1);
  plcol0(1);
  pladv(0);
  // Equal scales only where they leave a readable plot (a 14 km x 1 km locus would be a sliver).
  const double aspect = (yr.hi - yr.lo) / (xr.hi - xr.lo);
  if (fig.equal_axes && aspect > 0.25 && aspect < 4) {
    plvpas(0.12, 0.95, 0.12, 0.9, aspect);
  } else {
    plvpor(0.12, 0.95, 0.12, 0.9);
  }
  plwind(xr.lo, xr.hi, yr.lo, yr.hi);
  // Light grid first, then the black frame with ticks and labels ("l": log-labelled axis).
  const std::string xopt = fig.log_x ? "l" : "", yopt = fig.log_y ? "l" : "";
  plcol0(10);
  plwidth(0.5);
  plbox(("g" + xopt).c_str(), 0, 0, ("g" + yopt).c_str(), 0, 0);
  plcol0(1);
  plwidth(1.0);
  plbox(("bcnst" + xopt).c_str(), 0, 0, ("bcnstv" + yopt).c_str(), 0, 0);
  pllab(fig.x_label.c_str(), fig.y_label.c_str(), fig.title.c_str());

  std::vector<PLINT> opts, colors, styles, symcolors, symnumbers;
  std::vector<PLFLT> widths, symscales;
  std::vector<const char*> texts, symbols;
  for (std::size_t k = 0; k < fig.series.size(); ++k) {
    const auto& s = fig.series[k];
    const PLINT col = 2 + static_cast<PLINT>(k % 8);
    plcol0(col);
    plwidth(1.5);
    // Split the line at non-finite points.
    std::vector<PLFLT> xs, ys;
    auto flush = [&] {
      if (xs.empty()) return;
      if (s.points) plpoin(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), 17);
      else if (xs.size() > 1) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      else plpoin(1, xs.data(), ys.data(), 17);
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
    styles.push_back(1);
    widths.push_back(1.5);
    symcolors.push_back(col);
    symnumbers.push_back(1);
    symscales.push_back(1.0);
    texts.push_back(s.name.c_str());
    symbols.push_back("#(728)");
  }
  if (fig.series.size() > 1 || (fig.series.size() == 1 && !fig.series[0].name.empty())) {
    PLFLT lw, lh;
    plcol0(1);
    plwidth(1.0);
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE,
             0.02, 0.02, 0.1, 0, 1, 1, 0, 0, static_cast<PLINT>(opts.size()), opts.data(), 1.0, 0.8, 2.0, 0.0,
             colors.data(), texts.data(), nullptr, nullptr, nullptr, nullptr, colors.data(), styles.data(),
             widths.data(), symcolors.data(), symscales.data(), symnumbers.data(), symbols.data());
  }
  plend1();
  std::string svg = io::read_file(file);
  std::filesystem::remove(file);
  return svg;
}

void write_report(const Document& doc, const std::filesystem::path& dir, const std::string& stem) {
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
  files.emplace_back(dir / (stem + ".md"), to_markdown(doc));
  files.emplace_back(dir / (stem + ".txt"), to_text(doc));
  files.emplace_back(dir / (stem + ".json"), figures_json(doc).dump(1) + "\n");
  io::create_directories(dir / "figures");
  for (const auto& [path, content] : files) io::write_file_atomic(path, content);
}

}  // namespace dtes::report
