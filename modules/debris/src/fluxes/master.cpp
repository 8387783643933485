// "kind": "master" (fluxes/master.hpp; MODEL.md §16): a MASTER-8 size spectrum, its sources picked by header name,
// each a flux source of its own (so every table and report lists them apart), with the companion .sigm if asked for.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "dtes/debris/debris.hpp"
#include "dtes/debris/master.hpp"
#include "dtes/debris/fluxes/master.hpp"

#include "dtes/error.hpp"
#include "../settings_detail.hpp"
#include "../settings_doc.hpp"

namespace dtes::debris {

namespace doc {
namespace {
const Doc sources{"the MASTER columns to sum (case-insensitive; the total with any of its sources is counted twice: an "
                  "error)", "every column between the diameter and the total"};
const Doc meteoroid_sources{"columns of population meteoroid (the others are debris)",
                            "columns whose name starts with MET"};
const Doc uncertainty{"read the companion 1-σ file FILE.sigm (checked row by row)", "false (true with `sigma_file`)"};
const Doc sigma_file{"another name for the 1-σ file", "FILE.sigm"};
}  // namespace
}  // namespace doc

namespace {

using detail::choose;
using detail::file_notes;
using detail::locate_table;
using detail::set_table_geometry;

bool starts_with_ci(const std::string& s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  return true;
}

// Cumulative F(≥d_i) of one column: as read (cumulative) or the sum from that row up (differential: row i is the flux
// in [d_i, d_i+1), the last row all larger particles). A source with no particles above some size has F = 0 there,
// which a power law through the nodes cannot reach: those nodes get 10⁻¹² of the last positive value (the whole
// remaining flux then lies in the segment above that node, as it must; the error is 10⁻¹² relative).
std::vector<double> cumulative_column(const io::NumericTable& t, std::size_t k, SpectrumQuantity q) {
  std::vector<double> F = t.column(k);
  if (q == SpectrumQuantity::differential)
    for (std::size_t i = F.size() - 1; i-- > 0;) F[i] += F[i + 1];
  double last_positive = 0;
  for (double& f : F) {
    if (f > 0) last_positive = f;
    else if (last_positive > 0) f = 1e-12 * last_positive;
  }
  return F;
}

SpectrumQuantity spectrum_quantity(JsonObject& o, const MasterSpectrum& m) {
  const std::vector<std::string> names = {"cumulative", "differential"};
  auto said = [&](SpectrumQuantity q) { return names[static_cast<std::size_t>(q)]; };
  if (!o.has("quantity")) {
    if (!m.quantity)
      o.fail("quantity", fmt::format("the header of {} does not say whether the spectrum is cumulative or differential:"
                                     " state it (\"cumulative\" or \"differential\")", m.file));
    return *m.quantity;
  }
  const auto q = static_cast<SpectrumQuantity>(
      std::find(names.begin(), names.end(), o.choice("quantity", names, doc::quantity)) - names.begin());
  if (m.quantity && *m.quantity != q)
    o.fail("quantity", fmt::format("\"{}\" contradicts the file's header ({}:{} says {})", said(q), m.file,
                                   m.quantity_line, said(*m.quantity)));
  return q;
}

// A total column that is not the sum of the file's sources (beyond the 4-digit rounding of an export) is a warning.
void check_total(const MasterSpectrum& m, std::vector<std::string>& warnings) {
  const auto& rows = m.table.rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    double sum = 0;
    for (std::size_t k = 1; k + 1 < rows[i].size(); ++k) sum += rows[i][k];
    const double total = rows[i].back();
    if (std::abs(sum - total) > 1e-3 * std::max(total, sum)) {
      warnings.push_back(fmt::format("{}:{}: the total {} is not the sum of the sources {} (the file's total column "
                                     "is not used: the cut rate sums the picked sources)", m.file,
                                     m.table.line_of_row[i], total, sum));
      return;
    }
  }
}

// The spectrum's columns of the picked sources: each a source column (not the diameter), picked once, the total
// not beside the sources it sums; every named meteoroid column exists (file:line of the header otherwise).
std::vector<std::size_t> picked_columns(JsonObject& o, const MasterSpectrum& m, const std::vector<std::string>& picked,
                                        const std::vector<std::string>& meteoroids) {
  std::vector<std::size_t> columns;
  for (const auto& p : picked) {
    const std::size_t k = m.column(p);  // file:line of the header when there is no such column
    if (k == 0) o.fail("sources", fmt::format("\"{}\" is the diameter column, not a source", p));
    if (std::find(columns.begin(), columns.end(), k) != columns.end())
      o.fail("sources", fmt::format("\"{}\" is picked twice", p));
    columns.push_back(k);
  }
  const std::size_t total = m.columns.size() - 1;
  if (columns.size() > 1 && std::find(columns.begin(), columns.end(), total) != columns.end())
    o.fail("sources", fmt::format("\"{}\" is the total of the others: picking it with them counts them twice",
                                  m.columns[total]));
  for (const auto& name_m : meteoroids) m.column(name_m);  // a meteoroid name that is not a column is an error
  return columns;
}

}  // namespace

std::vector<FluxSource> MasterFlux::parse(JsonObject& o, const FluxContext& ctx) {
  const Common& common = ctx.common;
  const std::string name = o.string("file", doc::file);
  // A file that cannot be found or read is named as the user wrote it, at its JSON path (as the flux tables are).
  auto read_named = [&](const char* key, const std::string& given, std::filesystem::path& located) {
    try {
      located = locate_table(given, common);
      return io::read_file(located);
    } catch (const InputError& e) {
      o.fail(key, fmt::format("\"{}\": {}", given, e.what()));
    }
  };
  std::filesystem::path path;
  const std::string text = read_named("file", name, path);
  const MasterSpectrum m = parse_master_spectrum(text, path.string());
  const Geometry geometry = choose<Geometry>(o, "geometry", kGeometryNames);
  const SpectrumQuantity quantity = spectrum_quantity(o, m);
  const std::vector<std::string> picked = o.has("sources") ? o.string_array("sources", doc::sources) : m.source_columns();
  std::vector<std::string> meteoroids;
  if (o.has("meteoroid_sources")) meteoroids = o.string_array("meteoroid_sources", doc::meteoroid_sources);
  else
    for (const auto& c : m.source_columns())
      if (starts_with_ci(c, "met")) meteoroids.push_back(c);  // MASTER names its meteoroid columns MET...
  const std::string label = o.string_or("label", std::filesystem::path(name).filename().string(), doc::label);

  std::optional<MasterSpectrum> sigma;
  const bool want_sigma = o.boolean_or("uncertainty", o.has("sigma_file"), doc::uncertainty);
  if (want_sigma) {
    std::filesystem::path sp;
    std::string sigma_text;
    if (o.has("sigma_file")) {
      sigma_text = read_named("sigma_file", o.string("sigma_file", doc::sigma_file), sp);
    } else {
      sp = master_sigma_path(path.string());
      try {
        sigma_text = io::read_file(sp);
      } catch (const InputError& e) {
        o.fail("uncertainty", fmt::format("true needs the spectrum's sigma file beside it (or give sigma_file): {}",
                                          e.what()));
      }
    }
    sigma = parse_master_spectrum(sigma_text, sp.string());
    check_sigma_matches(m, *sigma);
  } else if (o.has("sigma_file")) {
    o.fail("sigma_file", "given with \"uncertainty\": false");
  }

  const std::vector<std::size_t> columns = picked_columns(o, m, picked, meteoroids);
  if (!o.has("sources")) check_total(m, ctx.warnings);

  std::vector<FluxSource> out;
  std::vector<std::string> empty;
  const auto& lines = m.table.line_of_row;
  for (std::size_t k : columns) {
    const std::string& col = m.columns[k];
    std::vector<double> F = cumulative_column(m.table, k, quantity);
    if (!(F.front() > 0)) {  // no particle of this source in the file's size range
      empty.push_back(col);
      continue;
    }
    FluxSource src;
    src.model = MasterFlux{};
    src.label = fmt::format("{}: {}", label, col);
    const bool met = std::any_of(meteoroids.begin(), meteoroids.end(),
                                 [&](const std::string& x) { return same_master_column(x, col); });
    src.population = met ? Population::meteoroid : Population::debris;
    src.geometry = geometry;
    set_table_geometry(src);
    auto where = [file = m.file, lines](std::size_t i) { return fmt::format("{}:{}", file, lines.at(i)); };
    src.table = CumulativeFlux::from_nodes(m.table.column(0), F, where);
    if (sigma) {
      std::vector<double> S = cumulative_column(sigma->table, k, quantity);
      for (std::size_t i = 0; i < F.size(); ++i) S[i] += F[i];
      auto swhere = [file = sigma->file, l = sigma->table.line_of_row](std::size_t i) {
        return fmt::format("{}:{} (flux + 1σ)", file, l.at(i));
      };
      src.sigma_high = CumulativeFlux::from_nodes(m.table.column(0), std::move(S), swhere);
    }
    src.origin = fmt::format("MASTER spectrum {}, column {} \"{}\" ({}, header line {}){}", m.file, k + 1, col,
                             quantity == SpectrumQuantity::cumulative ? "cumulative" : "differential: flux per size bin",
                             m.columns_line, sigma ? fmt::format("; 1σ from {}", sigma->file) : "");
    src.notes = file_notes(text);
    if (quantity == SpectrumQuantity::differential)
      src.notes.push_back("differential spectrum: each row is the flux in [its diameter, the next row's diameter), "
                          "the last row the flux of all larger particles; F(≥d) is the sum from that row up");
    if (met && !o.has("meteoroid_sources"))
      src.notes.push_back(fmt::format("column \"{}\" taken as meteoroids (its name starts with MET); give "
                                      "\"meteoroid_sources\" to say otherwise", col));
    out.push_back(std::move(src));
  }
  if (out.empty())
    o.fail("sources", fmt::format("no picked source has any flux in {} ({})", m.file, fmt::join(empty, ", ")));
  if (!empty.empty())
    out.front().notes.push_back(fmt::format("sources with no flux in the file's size range (left out): {}",
                                            fmt::join(empty, ", ")));
  return out;
}

}  // namespace dtes::debris
