// "kind": "table" (fluxes/table.hpp): a flux table from a file or inline, cumulative or per bin, range bins.
#include "dtes/debris/fluxes/table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "dtes/debris/debris.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "../settings_detail.hpp"
#include "../settings_doc.hpp"

namespace dtes::debris {

namespace doc {
namespace {
const Doc format{"CSV (`#` comments, a header line) or whitespace (MASTER / ORDEM exports: `#` or `!` comments, "
                 "Fortran exponents)", "required with `file`"};
const Doc diameter_column{"header name (CSV) or 1-based number", "CSV \"diameter_m\", whitespace 1",
                          "a string or an integer ≥ 1"};
const Doc flux_column{"header name (CSV) or 1-based number (one source per ORDEM material-class column)",
                      "CSV \"flux_m2_yr\", whitespace 2", "a string or an integer ≥ 1"};
const Doc upper_edge_column{"range bins (ORDEM-style): row i is the flux in [lower_i, upper_i), bins contiguous", "none",
                            "a string or an integer ≥ 1"};
const Doc diameter_unit{"unit of the file's diameter column (flux always m⁻² yr⁻¹)"};
const Doc inline_table{"the table in the JSON", "one of file/inline"};
const Doc inline_diameter_m{"diameters, > 0 and strictly increasing"};
const Doc inline_flux_m2_yr{"fluxes, > 0 (cumulative: non-increasing)"};
}  // namespace
}  // namespace doc

namespace {

using detail::choose;
using detail::file_notes;
using detail::locate_table;

double unit_scale(const std::string& u) {
  if (u == "m") return 1.0;
  if (u == "cm") return 1e-2;
  if (u == "mm") return 1e-3;
  return 1e-6;  // um
}

// A column given as a header name (CSV) or a 1-based index (CSV or whitespace).
std::size_t column_of(JsonObject& o, std::string_view key, const io::NumericTable& t, bool csv,
                      const std::string& default_name, std::size_t default_index) {
  std::size_t index;
  o.document(key, FieldType::any, key == "diameter_column" ? doc::diameter_column
                                  : key == "flux_column"   ? doc::flux_column
                                                           : doc::upper_edge_column);
  if (!o.has(key)) {
    index = csv ? t.column_index(default_name) : default_index - 1;
  } else {
    const auto& v = o.raw(key);
    if (v.is_string()) {
      if (!csv) o.fail(key, "a whitespace table has no header: give the column as a 1-based number");
      index = t.column_index(v.get<std::string>());
    } else if (v.is_number_integer() && v.get<long long>() >= 1) {
      index = static_cast<std::size_t>(v.get<long long>()) - 1;
    } else {
      o.fail(key, fmt::format("expected a column name or a 1-based column number, got {}", describe(v)));
    }
  }
  const std::size_t width = t.rows.front().size();
  if (index >= width)
    throw_file_error(t.file, t.line_of_row.front(),
                     fmt::format("no column {} (the table has {} columns; {} is set at {})", index + 1, width,
                                 std::string(key), o.path_of(key)));
  return index;
}

}  // namespace

std::vector<FluxSource> TableFlux::parse(JsonObject& o, const FluxContext& ctx) {
  const Common& common = ctx.common;
  FluxSource src;
  src.model = TableFlux{};
  src.population = choose<Population>(o, "source", kPopulationNames);
  src.geometry = choose<Geometry>(o, "geometry", kGeometryNames);
  const bool per_bin = o.choice("quantity", {"cumulative", "per_bin"}, doc::quantity) == "per_bin";
  const bool has_file = o.has("file"), has_inline = o.has("inline");
  if (has_file == has_inline) o.fail("", "give exactly one of \"file\" and \"inline\"");

  std::vector<double> d, F;
  std::function<std::string(std::size_t)> where;
  bool closed_bins = false;
  if (has_file) {
    const std::string name = o.string("file", doc::file);
    const bool csv = o.choice("format", {"csv", "whitespace"}, doc::format) == "csv";
    const double scale = unit_scale(o.choice_or("diameter_unit", {"m", "cm", "mm", "um"}, "m", doc::diameter_unit));
    // A table that cannot be found or read is named as the user wrote it, with the JSON path and where it was
    // looked for (the mission's directory, then the shipped tables for a bare name).
    std::filesystem::path path;
    std::string text;
    try {
      path = locate_table(name, common);
      text = io::read_file(path);
    } catch (const InputError& e) {
      const bool bare = !std::filesystem::path(name).has_parent_path();
      std::error_code ec;
      if (bare && !std::filesystem::exists(common.resolve(name), ec))
        o.fail("file", fmt::format("\"{}\": no such file beside the mission ({}) nor among the tables shipped with "
                                   "DTES ({})", name, common.resolve(name), e.what()));
      o.fail("file", fmt::format("\"{}\": {}", name, e.what()));
    }
    const io::NumericTable t =
        csv ? io::parse_csv_table(text, path.string()) : io::parse_whitespace_table(text, path.string());
    const std::size_t dc = column_of(o, "diameter_column", t, csv, "diameter_m", 1);
    const std::size_t fc = column_of(o, "flux_column", t, csv, "flux_m2_yr", 2);
    d = t.column(dc);
    for (double& x : d) x *= scale;
    F = t.column(fc);
    const std::string file = path.string();
    auto lines = t.line_of_row;
    o.document("upper_edge_column", FieldType::any, doc::upper_edge_column);  // per-bin range tables only
    if (o.has("upper_edge_column")) {  // range bins [lower, upper) (ORDEM-style): closed at the top
      if (!per_bin) o.fail("upper_edge_column", "only with \"quantity\": \"per_bin\" (range bins)");
      std::vector<double> upper = t.column(column_of(o, "upper_edge_column", t, csv, "", 1));
      for (double& x : upper) x *= scale;
      for (std::size_t i = 0; i < d.size(); ++i)
        if (!(upper[i] > d[i]) || (i + 1 < d.size() && std::abs(upper[i] - d[i + 1]) > 1e-9 * d[i + 1]))
          throw_file_error(file, lines[i], fmt::format("range bin [{}, {}) m: bins must be contiguous and upper > lower"
                                                       " (next lower edge {} m)", d[i], upper[i],
                                                       i + 1 < d.size() ? d[i + 1] : upper[i]));
      d.push_back(upper.back());
      F.push_back(0.0);  // nothing above the top edge
      lines.push_back(lines.back());
      closed_bins = true;
    }
    where = [file, lines](std::size_t i) { return fmt::format("{}:{}", file, lines.at(i)); };
    // A shipped table is named by its place in the project, so reports do not depend on the checkout's path.
    src.origin = path == common.resolve(name) ? file : "modules/debris/data/" + name + " (shipped with DTES)";
    src.label = o.string_or("label", std::filesystem::path(name).filename().string(), doc::label);
    src.notes = file_notes(text);
  } else {
    JsonObject in = o.object("inline", doc::inline_table);
    d = in.number_array("diameter_m", Bound::any(), 2, doc::inline_diameter_m);
    F = in.number_array("flux_m2_yr", Bound::any(), 2, doc::inline_flux_m2_yr);
    const std::string dpath = in.path_of("diameter_m"), fpath = in.path_of("flux_m2_yr");
    if (d.size() != F.size())
      in.fail("flux_m2_yr", fmt::format("has {} values but diameter_m has {}", F.size(), d.size()));
    in.finish();
    where = [dpath](std::size_t i) { return fmt::format("{}/{}", dpath, i); };
    src.origin = "inline";
    src.label = o.string_or("label", "inline table", doc::label);
  }
  detail::set_table_geometry(src);
  if (closed_bins) {
    // F(≥ top edge) = 0, which a power law cannot reach: 10⁻¹² of the top bin (the top bin's flux then lies in the
    // last segment, as it must; 10⁻¹² relative error).
    std::vector<double> cum(F.size());
    double sum = 0;
    for (std::size_t k = F.size(); k-- > 0;) cum[k] = (sum += F[k]);
    cum.back() = 1e-12 * cum[cum.size() - 2];
    src.table = CumulativeFlux::from_nodes(std::move(d), std::move(cum), where);
    src.notes.push_back("range-bin table: each row is the flux in [lower edge, upper edge); nothing above the top "
                        "edge; cumulative F(≥d) is the sum from that row up");
  } else {
    src.table = per_bin ? CumulativeFlux::from_bins(std::move(d), F, where)
                        : CumulativeFlux::from_nodes(std::move(d), std::move(F), where);
  }
  if (per_bin && !closed_bins)
    src.notes.push_back("per-bin table: each row is the flux in [its diameter, next row's diameter), the last row "
                        "the flux of all larger particles; cumulative F(≥d) is the sum from that row up");
  return {std::move(src)};
}

}  // namespace dtes::debris
