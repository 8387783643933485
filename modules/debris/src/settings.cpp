// Parsing of the mission's /debris section: flux sources (tables from files or inline, analytic models), the cut
// rule, trades. Table files are read here so that run() is pure.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "dtes/debris/debris.hpp"
#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/geodesy.hpp"
#include "dtes/io.hpp"
#include "settings_detail.hpp"
#include "settings_doc.hpp"

namespace dtes::debris {

namespace {

using detail::choose;
using detail::choose_or;

double unit_scale(const std::string& u) {
  if (u == "m") return 1.0;
  if (u == "cm") return 1e-2;
  if (u == "mm") return 1e-3;
  return 1e-6;  // um
}

}  // namespace

void detail::set_table_geometry(FluxSource& src) {
  src.geometry_factor = tether_flux_factor(src.geometry, src.population);
  src.geometry_basis = src.population == Population::meteoroid && src.geometry == Geometry::tumbling_plate
                           ? "meteoroids arrive isotropically: a vertical wire sees π × the plate flux (factor π)"
                           : "as declared (" + to_string(src.geometry) + ")";
}

std::filesystem::path detail::locate_table(const std::string& name, const Common& common) {
  std::filesystem::path p(name);
  // A bare name: the mission's directory if the file is there, else the tables shipped in modules/debris/data.
  if (!p.has_parent_path() && !std::filesystem::exists(common.resolve(name))) return io::data_file("debris/" + name);
  return common.resolve(name);
}

std::vector<std::string> detail::file_notes(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] != '#') continue;
    std::string rest = line.substr(b + 1);
    auto c = rest.find_first_not_of(" \t");
    if (c == std::string::npos) continue;
    rest = rest.substr(c);
    if (rest.rfind("note:", 0) == 0) {
      rest = rest.substr(5);
      auto d = rest.find_first_not_of(" \t");
      if (d != std::string::npos) {
        rest = rest.substr(d);
        while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ')) rest.pop_back();
        out.push_back(rest);
      }
    }
  }
  return out;
}

namespace {
using detail::file_notes;
using detail::locate_table;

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

FluxSource parse_table(JsonObject& o, const Common& common) {
  FluxSource src;
  src.kind = FluxKind::table;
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
  return src;
}

struct GridKeys { double lo, hi; int ppd; };
GridKeys parse_grid(JsonObject& o, double default_lo, double default_hi) {
  GridKeys g;
  g.lo = o.number_or("table_min_diameter_m", default_lo, Bound::positive(), doc::table_min_diameter_m);
  g.hi = o.number_or("table_max_diameter_m", default_hi, Bound::positive(), doc::table_max_diameter_m);
  if (!(g.hi > g.lo)) o.fail("table_max_diameter_m", fmt::format("must be > table_min_diameter_m = {} m", g.lo));
  g.ppd = static_cast<int>(o.integer_or("points_per_decade", 20, 2, 1000, doc::points_per_decade));
  return g;
}

FluxSource parse_kessler(JsonObject& o, const Common& common, Settings& s) {
  const double altitude_km = s.altitude_km;
  FluxSource src;
  src.kind = FluxKind::kessler;
  src.population = Population::debris;
  src.geometry = Geometry::tumbling_plate;  // k = 1 in the model
  src.geometry_factor = tether_flux_factor(Geometry::tumbling_plate);
  src.geometry_basis = "orbital debris arrives nearly horizontally: a vertical tether sees 4 × the plate flux (factor 4)";
  src.generated = true;
  src.label = o.string_or("label", "Kessler NASA-90/91 debris", doc::label);
  KesslerInputs in;
  in.altitude_km = altitude_km;
  in.year = o.number("year", Bound::in_closed(1988, 2100), doc::year);
  in.f107_sfu = o.number("f107_sfu", Bound::in_closed(50, 400), doc::f107_sfu);
  // The fit's validity (MODEL.md §8 "Validity"): an altitude outside it is an input error unless the mission allows
  // extrapolation (then a warning); a year past the growth fit is a warning.
  const bool outside = altitude_km < kKesslerMinAltitude_km || altitude_km > kKesslerMaxAltitude_km;
  if (outside && !s.rule.allow_extrapolation)
    throw InputError::at_pointer(
        s.altitude_source.rfind("/debris/", 0) == 0 ? s.altitude_source : std::string("/orbit"),
        fmt::format("expected an altitude in [{}, {}] km, the Kessler model's range (Kessler 1991; MODEL.md section 8), "
                    "for the source at {}; got {} km. Set /debris/allow_extrapolation to true to extrapolate it",
                    kKesslerMinAltitude_km, kKesslerMaxAltitude_km, o.path(), altitude_km));
  if (outside)
    s.warnings.push_back(fmt::format("Kessler model EXTRAPOLATED to {} km, outside its fitted range [{}, {}] km "
                                     "(allowed by /debris/allow_extrapolation)", altitude_km, kKesslerMinAltitude_km,
                                     kKesslerMaxAltitude_km));
  if (in.year > kKesslerFitEndYear)
    s.warnings.push_back(fmt::format("Kessler model used for {} ({}), past the end of its growth fit ({}): the flux "
                                     "is the model's projection (q' = 4 %/yr), not a fit to observations",
                                     in.year, o.path_of("year"), kKesslerFitEndYear));
  in.inclination_deg = o.number_or("inclination_deg", common.orbit.inclination_deg, Bound::in_closed(0, 180), doc::inclination_deg);
  if (auto psi = o.optional_number("psi", Bound::positive(), doc::psi)) {
    in.psi = *psi;
    src.notes.push_back(fmt::format("Kessler Psi(i) = {} given by the user", in.psi));
  } else {
    try {
      in.psi = kessler_psi(in.inclination_deg);
    } catch (const InputError& e) {
      o.fail(o.has("inclination_deg") ? "inclination_deg" : "", e.what());
    }
    src.notes.push_back(fmt::format(
        "Kessler Psi(i = {} deg) = {:.4g} from the Psi(i) table of MODEL.md section 8, which is UNCONFIRMED "
        "(recalled from SSP 30425, not checked against the source); give \"psi\" to override",
        in.inclination_deg, in.psi));
  }
  const GridKeys g = parse_grid(o, 1e-5, 0.1);
  src.table = tabulate([in](double d) { return kessler_flux(d, in); }, g.lo, g.hi, g.ppd);
  src.kessler = in;
  src.grid_min_diameter_m = g.lo, src.grid_max_diameter_m = g.hi, src.grid_points_per_decade = g.ppd;
  src.origin = fmt::format("Kessler model: h = {} km, i = {}°, Ψ = {:.4g}, year {}, F10.7 = {} sfu, tumbling plate; "
                           "tabulated {} points/decade over [{}, {}] m",
                           report::num(altitude_km, 5), report::num(in.inclination_deg, 4), in.psi, in.year, report::num(in.f107_sfu, 4), g.ppd, report::num(g.lo), report::num(g.hi));
  return src;
}

FluxSource parse_grun(JsonObject& o, double altitude_km) {
  FluxSource src;
  src.geometry_basis = "meteoroids arrive isotropically over the sky Earth does not hide";
  src.kind = FluxKind::grun;
  src.population = Population::meteoroid;
  src.geometry = Geometry::tumbling_plate;
  src.generated = true;
  src.label = o.string_or("label", "Gruen 1985 meteoroids", doc::label);
  GrunInputs in;
  in.altitude_km = altitude_km;
  in.particle_density_kg_m3 = o.number_or("particle_density_kg_m3", 2500, Bound::positive(), doc::particle_density_kg_m3);
  in.earth_focusing = o.boolean_or("earth_focusing", true, doc::earth_focusing);
  in.earth_shielding = o.boolean_or("earth_shielding", true, doc::earth_shielding);
  in.v_infinity_m_s = o.number_or("v_infinity_m_s", 20000, Bound::positive(), doc::v_infinity_m_s);
  src.geometry_factor = grun_wire_factor(in);
  src.geometry_basis += fmt::format(
      ": a vertical wire sees {} × the plate flux ({}; MODEL.md §8, isotropic flux on a wire)",
      fmt::format("{:.4g}", src.geometry_factor),
      in.earth_shielding ? fmt::format("π − (η − sin η cos η) = {:.4g} over the table's sphere shielding {:.4g}, "
                                       "η = {:.4g}°", isotropic_wire_factor(altitude_km),
                                       grun_shielding_factor(in), earth_shielding_half_angle_rad(altitude_km) * 180 /
                                       constants::pi)
                         : std::string("π, no Earth shielding"));
  const GridKeys g = parse_grid(o, 1e-6, 1e-2);
  src.notes.push_back(
      "Gruen focusing uses one meteoroid speed v_inf (ECSS-E-ST-10-04C eq. C-1), not the mean of G over the velocity "
      "distribution (C-5, C-6); the enhancement from the spacecraft's own motion (K, C.1.3.2) is not applied");
  src.table = tabulate([in](double d) { return grun_flux(d, in); }, g.lo, g.hi, g.ppd);
  src.grun = in;
  src.grid_min_diameter_m = g.lo, src.grid_max_diameter_m = g.hi, src.grid_points_per_decade = g.ppd;
  src.origin = fmt::format(
      "Gruen 1985 model at 1 AU: ρ_p = {} kg/m³, spheres; Earth focusing G = {:.4g}{}, shielding sf = {:.4g}{}; "
      "h = {} km; tumbling plate; tabulated {} points/decade over [{}, {}] m",
      in.particle_density_kg_m3, grun_focusing_factor(in),
      in.earth_focusing ? fmt::format(" (v_inf = {} m/s)", in.v_infinity_m_s) : " (off)", grun_shielding_factor(in),
      in.earth_shielding ? "" : " (off)", report::num(altitude_km, 5), g.ppd, report::num(g.lo),
      report::num(g.hi));
  return src;
}

std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) <= 1e-12 * b; }), v.end());
  return v;
}

}  // namespace

void scale_flux(FluxSource& src, double factor) {
  std::vector<double> F = src.table.flux_m2_yr();
  for (double& f : F) f *= factor;
  src.table = CumulativeFlux::from_nodes(src.table.diameter_m(), std::move(F),
                                         [where = src.json_path](std::size_t) { return where; });
  if (src.sigma_high) {
    std::vector<double> H = src.sigma_high->flux_m2_yr();
    for (double& f : H) f *= factor;
    src.sigma_high = CumulativeFlux::from_nodes(src.sigma_high->diameter_m(), std::move(H),
                                                [where = src.json_path](std::size_t) { return where; });
  }
}

// Flux sources: an array of source objects, or one object.
std::vector<FluxSource> detail::parse_flux_sources(JsonObject& sec, std::string_view key, const Common& common,
                                                   Settings& s) {
  std::vector<FluxSource> out;
  {
    const auto& fl = sec.raw(key, key == "flux" ? doc::flux : doc::alternative);
    const std::string base = sec.path_of(key);
    std::vector<std::pair<const nlohmann::json*, std::string>> items;
    if (fl.is_array()) {
      if (fl.empty()) sec.fail(key, "expected at least one flux source");
      for (std::size_t i = 0; i < fl.size(); ++i) items.emplace_back(&fl[i], fmt::format("{}/{}", base, i));
    } else {
      items.emplace_back(&fl, base);
    }
    for (const auto& [j, path] : items) {
      JsonObject o(*j, path);
      const FluxKind kind = choose<FluxKind>(o, "kind", kFluxKindNames);
      std::vector<FluxSource> parsed;
      if (kind == FluxKind::master) parsed = detail::parse_master(o, common, s.warnings);
      else parsed.push_back(kind == FluxKind::table     ? parse_table(o, common)
                            : kind == FluxKind::kessler ? parse_kessler(o, common, s)
                                                        : parse_grun(o, s.altitude_km));
      o.finish();
      for (auto& src : parsed) {
        src.json_path = path;
        // flux_scale multiplies every source's flux (a dispersion's cut-rate factor): cut rates scale with it exactly.
        if (s.flux_scale != 1) scale_flux(src, s.flux_scale);
        out.push_back(std::move(src));
      }
    }
  }
  return out;
}

namespace {
constexpr const char* kEnvironmentDoc =
    "the environment's uncertainty (MODEL.md §16): the cut rate, survival and knots are reported at its 5/50/95 % "
    "points (`debris.environment`), survivability the survival and knots there; every mission also carries the "
    "flight calibration's band (`debris.flight_calibrated`) beside its own rates";
}  // namespace

Settings parse_settings(JsonObject& sec, const Common& common) {
  Settings s;
  if (auto h = sec.optional_number("altitude_km", Bound::physical(100, 1e5, "an Earth orbit's altitude", "km",
                                                                  {{1e-3, "m"}}),
                                      Doc{"altitude for the analytic models and the report (the paper's Table 2 "
                                          "says 750 km for a 700 km orbit)",
                                          "the orbit-averaged height of /orbit above the WGS-84 ellipsoid"})) {
    s.altitude_km = *h;
    s.altitude_source = sec.path_of("altitude_km");
  } else {
    s.altitude_km = geodesy::orbit_mean_geodetic_height_m(common.orbit.radius_m, common.orbit.inclination_deg * M_PI / 180) / 1e3;
    s.altitude_source = "the orbit-averaged height of /orbit above the WGS-84 ellipsoid";
    // The debris flux is evaluated on the circle of the semi-major axis: only the lifetime follows the ellipse.
    if (common.orbit.eccentricity > 0.01)
      s.warnings.push_back(fmt::format("eccentric orbit (e = {:.4f}, {:.0f} x {:.0f} km): the debris flux is evaluated "
                                       "at the mean radius a (semi-major axis), not along the ellipse",
                                       common.orbit.eccentricity, common.orbit.perigee_altitude_m() / 1e3,
                                       common.orbit.apogee_altitude_m() / 1e3));
  }

  s.rule.lethal_ratio = sec.number_or("lethal_ratio", 1.0 / 3.0, Bound::in_open_closed(0, 10),
                                        Doc{"k_c in d_c = k_c·D: particles with d ≥ d_c cut a strand", "default 1/3"});
  s.rule.width = choose_or(sec, "collision_width", kCollisionWidthNames, CollisionWidth::diameter_plus_particle,
                           Doc{"W = D + d, W = D (`diameter`: the paper's \"hit straight from the side\"), or "
                               "W = D + d − 2 d_c (`lethal_overlap`); the rate under all three is reported"});
  s.rule.min_diameter_m = sec.number_or("min_diameter_m", 0.0, Bound::non_negative(),
                                          Doc{"floor on the particle size: d_lo = max(d_c, this)"});
  s.rule.max_diameter_m = sec.optional_number("max_diameter_m", Bound::positive(),
                                                Doc{"upper particle size; must exceed d_lo", "each table's largest diameter"});
  s.rule.allow_extrapolation = sec.boolean_or(
      "allow_extrapolation", false,
      Doc{"allow [d_lo, d_hi] outside a table (end power laws) and a Kessler altitude outside [200, 2000] km "
          "(both then warned); else they are errors"});
  s.mission_days = sec.optional_number("mission_days", Bound::positive(),
                                         Doc{"if given: single-strand survival exp(−N) over this time"});
  s.uncertainty_factor = sec.number_or("uncertainty_factor", 3.0, Bound::at_least(1),
                                        Doc{"band [rate/f, rate·f] of the cut rate"});
  s.flux_scale = sec.number_or("flux_scale", 1.0, Bound::positive(),
                                Doc{"multiplies every source's flux before integration (tables written by "
                                    "`--flux-out` included), so every cut rate scales by it exactly: the cut-rate "
                                    "factor a dispersion study samples (`--sample /debris/flux_scale=lognormal:1:2`)"});

  s.sources = detail::parse_flux_sources(sec, "flux", common, s);
  const double D = common.tether.diameter_m, L = common.deployed_length_m;
  std::vector<double> diam = {0.05e-3, 0.1e-3, 0.2e-3, 0.3e-3, 0.5e-3, 0.75e-3, 1e-3, 2e-3};
  std::vector<double> len = {1e3, 2e3, 5e3, 1e4, 2e4, 5e4, 1e5};
  if (auto t = sec.optional_object("trade", Doc{"diameters and lengths of the trade plots; the mission's D and L are "
                                                          "always added"})) {
    if (t->has("diameters_m")) diam = t->number_array("diameters_m", Bound::positive(), 1,
                                                                     Doc{"tether diameters of the trade plots",
                                                                         "0.05 to 2 mm (8 values)"});
    if (t->has("lengths_m")) len = t->number_array("lengths_m", Bound::positive(), 1,
                                                                 Doc{"tether lengths of the trade plots",
                                                                     "1 to 100 km (7 values)"});
    t->finish();
  }
  diam.push_back(D);
  len.push_back(L);
  s.trade_diameters_m = sorted_unique(diam);
  s.trade_lengths_m = sorted_unique(len);

  if (auto ob = sec.optional_object("observed", Doc{"a flight outcome to hold the prediction against"})) {
    Observation x;
    x.outcome = ob->choice("outcome", {"cut", "survived"}, Doc{"what the flight's tether did (`cut` or `survived`)"});
    x.days = ob->number("days", Bound::positive(), Doc{"when it was cut, or how long it survived"});
    x.text = ob->string_or("text", "", Doc{"the flight's account, printed in the report"});
    x.flight = ob->string_or("flight", "", Doc{"the shipped flight this mission stands for in the joint flight "
                                                        "calibration, \"SEDS-2\" or \"TiPS\" (other names are added as a "
                                                        "third flight)"});
    ob->finish();
    s.observed = x;
  }
  if (auto env = sec.optional_object("environment", Doc{kEnvironmentDoc})) detail::parse_environment(*env, common, s);
  sec.finish();

  // Cross-field checks for the mission's own tether.
  const double lower = std::max(s.rule.lethal_ratio * D, s.rule.min_diameter_m);
  if (s.rule.max_diameter_m && !(*s.rule.max_diameter_m > lower))
    sec.fail("max_diameter_m", fmt::format("{} m is not above the lower size limit {} m (max of lethal_ratio x D and "
                                           "min_diameter_m)", *s.rule.max_diameter_m, lower));
  for (const auto& src : s.sources) source_cut_rate(src, s.rule, D, L);  // InputError if a table is too short
  if (s.environment) detail::finish_environment(common, s);  // the band needs the rates: after the checks above
  return s;
}

Settings standard_model_settings(const Settings& s, const Common& common) {
  Settings out = s;
  out.sources.clear();
  out.warnings.clear();
  out.observed.reset();
  out.environment.reset();  // the standard models at K = 1: the row beside the mission's rate is the model's own
  out.environment_scale = 1;
  out.alternative_sources.clear();
  const nlohmann::json kessler = {{"kind", "kessler"}, {"year", kStandardModelYear},
                                  {"f107_sfu", kStandardModelF107_sfu}};
  const nlohmann::json grun = {{"kind", "grun"}};
  JsonObject k(kessler, "/debris/standard_models/kessler"), g(grun, "/debris/standard_models/grun");
  out.sources.push_back(parse_kessler(k, common, out));
  out.sources.back().json_path = k.path();
  out.sources.push_back(parse_grun(g, out.altitude_km));
  out.sources.back().json_path = g.path();
  return out;
}

}  // namespace dtes::debris
