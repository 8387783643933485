// Reading ESA MASTER-8 size spectra (*.dia and the companion *.dia.sigm): the column names and the spectrum's kind
// from the '#' header, the rows through the whitespace table reader (Fortran exponents, FILE:LINE errors).
#include "dtes/debris/master.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "dtes/error.hpp"

namespace dtes::debris {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

struct CommentLine {
  std::size_t line = 0;
  std::vector<std::string> tokens;  // after the '#', split at blanks
  std::string text;
};

// The '#' lines before the first data row, and the line of that row.
std::vector<CommentLine> header_comments(const std::string& text, std::size_t& first_data_line) {
  std::vector<CommentLine> out;
  std::istringstream in(text);
  std::size_t lineno = 0;
  first_data_line = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    if (line[b] != '#') {
      first_data_line = lineno;
      break;
    }
    CommentLine c;
    c.line = lineno;
    c.text = line.substr(b + 1);
    std::istringstream ss(c.text);
    for (std::string t; ss >> t;) c.tokens.push_back(t);
    out.push_back(std::move(c));
  }
  return out;
}

bool is_number(const std::string& t) {
  double v;
  return io::parse_number(t, v);
}

}  // namespace

bool same_master_column(const std::string& a, const std::string& b) { return lower(a) == lower(b); }

std::size_t MasterSpectrum::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (same_master_column(columns[i], name)) return i;
  std::string have;
  for (const auto& c : columns) have += (have.empty() ? "" : ", ") + c;
  throw_file_error(file, columns_line, fmt::format("no column \"{}\" in the MASTER spectrum (columns: {})", name, have));
}

std::vector<std::string> MasterSpectrum::source_columns() const {
  return {columns.begin() + 1, columns.end() - 1};
}

MasterSpectrum parse_master_spectrum(const std::string& text, const std::string& name) {
  MasterSpectrum m;
  m.file = name;
  m.table = io::parse_whitespace_table(text, name);  // rows: numbers, all as wide as the first
  std::size_t first_data_line = 0;
  const auto comments = header_comments(text, first_data_line);
  const std::size_t width = m.table.rows.front().size();

  // The column names: the last comment line before the data that starts with the diameter ("Diameter", "diam[m]",
  // ...) and holds no number; failing that, the last comment line of words as many as the rows are wide.
  const CommentLine* names = nullptr;
  for (const auto& c : comments)
    if (!c.tokens.empty() && lower(c.tokens.front()).rfind("diam", 0) == 0 &&
        std::none_of(c.tokens.begin(), c.tokens.end(), is_number))
      names = &c;
  if (!names)
    for (const auto& c : comments)
      if (c.tokens.size() == width && std::none_of(c.tokens.begin(), c.tokens.end(), is_number)) names = &c;
  if (!names)
    throw_file_error(name, first_data_line,
                     fmt::format("no '#' header line names the {} columns of this MASTER spectrum (expected a line "
                                 "such as \"# Diameter  EXPL  COLL ...  TOTAL\" before the data)", width));
  m.columns = names->tokens;
  m.columns_line = names->line;
  if (m.columns.size() != width)
    throw_file_error(name, m.table.line_of_row.front(),
                     fmt::format("the header (line {}) names {} columns but this row has {}: a column is missing",
                                 m.columns_line, m.columns.size(), width));
  if (width < 3)
    throw_file_error(name, m.columns_line,
                     fmt::format("a MASTER spectrum has the diameter, at least one source and the total; this header "
                                 "names {} column{}", width, width == 1 ? "" : "s"));

  // Differential or cumulative: a header line that says one of the two words (and not both).
  for (const auto& c : comments) {
    const std::string t = lower(c.text);
    const bool cum = t.find("cumulative") != std::string::npos, diff = t.find("differential") != std::string::npos;
    if (cum == diff) continue;
    const auto q = cum ? SpectrumQuantity::cumulative : SpectrumQuantity::differential;
    if (m.quantity && *m.quantity != q) {  // the header says both, on different lines: nothing is said
      m.quantity.reset();
      m.quantity_line = 0;
      break;
    }
    if (!m.quantity) m.quantity = q, m.quantity_line = c.line;
  }

  const auto& rows = m.table.rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!(rows[i][0] > 0))
      throw_file_error(name, m.table.line_of_row[i], fmt::format("diameter {} m is not > 0", rows[i][0]));
    if (i > 0 && !(rows[i][0] > rows[i - 1][0]))
      throw_file_error(name, m.table.line_of_row[i],
                       fmt::format("diameters must increase: {} m after {} m", rows[i][0], rows[i - 1][0]));
    for (std::size_t k = 1; k < width; ++k)
      if (rows[i][k] < 0)
        throw_file_error(name, m.table.line_of_row[i],
                         fmt::format("column {} ({}): a flux cannot be negative, got {}", k + 1, m.columns[k],
                                     rows[i][k]));
  }
  return m;
}

std::string master_sigma_path(const std::string& dia_path) { return dia_path + ".sigm"; }

void check_sigma_matches(const MasterSpectrum& s, const MasterSpectrum& sigma) {
  if (lower(fmt::format("{}", fmt::join(s.columns, " "))) != lower(fmt::format("{}", fmt::join(sigma.columns, " "))))
    throw_file_error(sigma.file, sigma.columns_line,
                     fmt::format("the uncertainty file's columns ({}) differ from the spectrum's ({}, {}:{})",
                                 fmt::join(sigma.columns, " "), fmt::join(s.columns, " "), s.file, s.columns_line));
  const auto &a = s.table.rows, &b = sigma.table.rows;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i >= b.size())
      throw_file_error(sigma.file, sigma.table.line_of_row.back(),
                       fmt::format("the uncertainty file ends after {} rows; the spectrum has {}", b.size(), a.size()));
    if (i >= a.size())
      throw_file_error(sigma.file, sigma.table.line_of_row[i],
                       fmt::format("the uncertainty file has more rows than the spectrum ({})", a.size()));
    if (std::abs(a[i][0] - b[i][0]) > 1e-9 * a[i][0])
      throw_file_error(sigma.file, sigma.table.line_of_row[i],
                       fmt::format("diameter {} m differs from the spectrum's {} m ({}:{})", b[i][0], a[i][0], s.file,
                                   s.table.line_of_row[i]));
  }
}

}  // namespace dtes::debris
