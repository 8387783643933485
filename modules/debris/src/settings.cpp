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
using detail::choose_or;
}  // namespace

void detail::set_table_geometry(FluxSource& src) {
  src.geometry_factor = tether_flux_factor(src.geometry, src.population);
  src.geometry_basis = src.population == Population::meteoroid && src.geometry == Geometry::tumbling_plate
                           ? "meteoroids arrive isotropically: a vertical wire sees π × the plate flux (factor π)"
                           : "as declared (" + to_string(src.geometry) + ")";
}

std::filesystem::path detail::locate_table(const std::string& name, const Common& common) {
  // "" resolved to the shipped tables' directory (the error then named that directory), as other file fields say it.
  if (name.empty()) throw InputError("input file name is empty");
  std::filesystem::path p(name);
  // A bare name: the mission's directory if the file is there, else the tables shipped in modules/debris/data.
  if (!p.has_parent_path() && !io::path_exists(common.resolve(name))) return io::data_file("debris/" + name);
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

TabulationGrid detail::parse_grid(JsonObject& o, double default_min_m, double default_max_m) {
  TabulationGrid g;
  g.min_diameter_m = o.number_or("table_min_diameter_m", default_min_m, Bound::positive(), doc::table_min_diameter_m);
  g.max_diameter_m = o.number_or("table_max_diameter_m", default_max_m, Bound::positive(), doc::table_max_diameter_m);
  if (!(g.max_diameter_m > g.min_diameter_m))
    o.fail("table_max_diameter_m", fmt::format("must be > table_min_diameter_m = {} m", g.min_diameter_m));
  g.points_per_decade = static_cast<int>(o.integer_or("points_per_decade", 20, 2, 1000, doc::points_per_decade));
  return g;
}

namespace {

FluxContext flux_context(const Common& common, Settings& s) {
  return {common, s.altitude_km, s.altitude_source, s.rule.allow_extrapolation, s.warnings};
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
    const FluxContext ctx = flux_context(common, s);
    for (const auto& [j, path] : items) {
      JsonObject o(*j, path);
      std::vector<FluxSource> parsed = detail::parse_flux_object(o, *j, ctx);
      o.finish();
      for (auto& src : parsed) {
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
  out.sources = detail::standard_model_sources(flux_context(common, out));
  return out;
}

}  // namespace dtes::debris
