// dtes density: evaluate one of the lifetime module's atmospheres at the points of a CSV file (density.hpp).
// The options are the mission's /lifetime/atmosphere object ("kind" = --model, each option its key, --set any key),
// read by the mission's own parser (lifetime::parse_atmosphere), and the models are the lifetime module's own objects
// (make_atmosphere), so what this prints is what a decay sees at that altitude. Three kinds are evaluated at the
// point instead of on the orbit average a decay uses: Harris-Priester, cos^n(ψ/2) with ψ the angle from the bulge
// apex (the Sun's declination, 2 h of local time after noon); NRLMSISE-00 (nrlmsise00::evaluate) and the F10.7 table
// on each point's space weather (its columns or a space-weather file).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "own_parser.hpp"
#include "dtes/cli/density.hpp"
#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/lifetime/model.hpp"
#include "dtes/lifetime/nrlmsise00.hpp"
#include "dtes/lifetime/sso_geometry.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::cli {
namespace {

using namespace dtes::lifetime;

const char* const kShippedSpaceWeather = "lifetime/space_weather/SW-All.csv";

struct DensityOptions {
  std::string model, points, level, space_weather;
  std::optional<std::string> out;  // none: standard output ("" is refused as a name left empty)
  std::optional<double> hp_exponent;  // Montenbruck & Gill §3.5.2: 2 (default) for low inclinations, up to 6 for polar
  std::optional<double> ref_altitude_km, ref_density, scale_height_km;
  std::vector<std::string> set;  // KEY=VALUE: any key of the kind (/lifetime/atmosphere)
};

// The point models of density_command.cpp's header: named here because this command evaluates them at a point.
bool is_kind(const DensityOptions& o, std::string_view kind) { return o.model == kind; }
bool msis_model(const DensityOptions& o) { return is_kind(o, Nrlmsise00Spec::kName); }
bool f107_model(const DensityOptions& o) { return is_kind(o, F107Spec::kName); }

// The points file: header, then one row per point; cells looked up by column name.
struct PointsTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line;  // the file line of each row
  std::map<std::string, std::size_t> index;
  bool has(const std::string& c) const { return index.count(c) > 0; }
  std::size_t column(const std::string& name, const std::string& why) const {
    const auto it = index.find(name);
    if (it == index.end())
      throw InputError(fmt::format("{}: column {} missing (needed by {})", file, name, why));
    return it->second;
  }
  double number(std::size_t r, const std::string& name, const std::string& why) const {
    const std::size_t c = column(name, why);
    const std::string& cell = rows[r][c];
    double v = 0;  // the tables' one number rule: decimal only (std::stod read 0x1p9 as 512), finite
    if (!io::parse_number(cell, v))
      throw InputError(fmt::format("{}:{}:{} ({}): expected a number, got \"{}\"", file, line[r], c + 1, name, cell));
    return v;
  }
  std::string where(std::size_t r, const std::string& name) const {
    return fmt::format("{}:{}:{} ({})", file, line[r], index.at(name) + 1, name);
  }
};

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// One line of the points file as its cells (RFC 4180 on one line): a quoted cell may hold commas and doubled quotes
// ("Kyushu, Japan", "say ""hi"""). Split at every comma first, a quoted cell with a comma was two cells ("expected
// 5 cells (as the header), got 6"), and one with "" lost a quote. Unquoted cells are trimmed, as the tables' are.
std::vector<std::string> points_cells(const std::string& text, const std::string& file, int line) {
  std::vector<std::string> cells;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    std::string cell;
    if (i < text.size() && text[i] == '"') {
      for (++i;; ++i) {
        if (i >= text.size())
          throw InputError(fmt::format("{}:{}: a quoted cell is not closed (a cell cannot span lines)", file, line));
        if (text[i] == '"' && i + 1 < text.size() && text[i + 1] == '"') cell += text[++i];
        else if (text[i] == '"') break;
        else cell += text[i];
      }
      for (++i; i < text.size() && (text[i] == ' ' || text[i] == '\t'); ++i) {}
      if (i < text.size() && text[i] != ',')
        throw InputError(fmt::format("{}:{}: text after a quoted cell's closing quote (expected a comma)", file, line));
    } else {
      const std::size_t end = std::min(text.find(',', i), text.size());
      cell = trimmed(text.substr(i, end - i));
      i = end;
    }
    cells.push_back(std::move(cell));
    if (i >= text.size()) return cells;
    ++i;  // the comma
  }
}

// A cell as the output CSV writes it: quoted when it holds a comma, a quote or edge spaces (as it came in).
std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"") == std::string::npos && trimmed(cell) == cell) return cell;
  std::string quoted = "\"";
  for (char c : cell) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

PointsTable read_points(const std::string& file) {
  PointsTable t;
  t.file = file;
  std::istringstream in(io::read_file(file));
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    auto cells = points_cells(text, file, n);
    if (t.header.empty()) {
      t.header = cells;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (!t.index.emplace(cells[i], i).second)
          throw InputError(fmt::format("{}:{}: column {} appears twice", file, n, cells[i]));
      continue;
    }
    if (cells.size() != t.header.size())
      throw InputError(fmt::format("{}:{}: expected {} cells (as the header), got {}", file, n, t.header.size(),
                                   cells.size()));
    t.rows.push_back(std::move(cells));
    t.line.push_back(n);
  }
  if (t.header.empty()) throw InputError(fmt::format("{}: empty (expected a header line and points)", file));
  return t;
}

// The column an NRLMSISE-00 range error is about ("NRLMSISE-00 input latitude_deg: ..."): that input's column when
// the points have it, the date for space weather read from a file, else the altitude.
std::string blamed_column(const PointsTable& t, const std::string& message, bool weather_from_file) {
  static const std::vector<std::pair<std::string, std::string>> input_column = {
      {"latitude_deg", "latitude_deg"}, {"longitude_deg", "longitude_deg"}, {"local_solar_time_h", "local_solar_time_h"},
      {"f107_sfu", "f107_sfu"}, {"f107a_sfu", "f107a_sfu"}, {"ap_daily", "ap"}, {"ut_s", "date_utc"},
      {"day_of_year", "date_utc"}, {"altitude_km", "altitude_km"}};
  for (const auto& [input, column] : input_column)
    if (message.find("input " + input + ":") != std::string::npos) {
      if (t.has(column)) return column;
      if (weather_from_file && t.has("date_utc")) return "date_utc";
    }
  return "altitude_km";
}

// A position in degrees, checked before any model sees it (Harris-Priester would take latitude 1000 silently).
double degrees(const PointsTable& t, std::size_t r, const std::string& column, double lo, double hi,
               const std::string& why) {
  const double v = t.number(r, column, why);
  if (!(v >= lo && v <= hi))
    throw InputError(fmt::format("{}: expected a number in [{}, {}] degrees, got {}", t.where(r, column), lo, hi, v));
  return v;
}

double unix_time(const PointsTable& t, std::size_t r, const std::string& why) {
  const std::string& cell = t.rows[r][t.column("date_utc", why)];
  const auto u = parse_utc(cell);
  if (!u) throw InputError(fmt::format("{}: expected an ISO 8601 UTC date (YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ), got "
                                       "\"{}\"", t.where(r, "date_utc"), cell));
  return *u;
}

// A computed cell: ten significant digits (the check cases print five or six).
std::string cell(double v) { return fmt::format("{:.10g}", v); }

void add_density_options(CLI::App& app, DensityOptions& o) {
  app.add_option("--model", o.model, fmt::format("The atmosphere kind (/lifetime/atmosphere/kind): {}.",
                                                 fmt::join(atmosphere_kind_names(), ", ")))
      ->required()->type_name("KIND");
  app.add_option("--points", o.points, "CSV with a header: altitude_km always; nrlmsise00 also date_utc (ISO 8601), "
                                       "latitude_deg, longitude_deg, optionally local_solar_time_h and f107_sfu (previous day), f107a_sfu (81-day), ap "
                                       "(daily); harris_priester date_utc, latitude_deg, longitude_deg; f107 "
                                       "f107a_sfu. Other columns are carried through.")
      ->required()->type_name("FILE");
  app.add_option("--space-weather", o.space_weather, "nrlmsise00 / f107: F10.7, F10.7a and Ap from a CelesTrak "
                                                     "SW-All.csv at each point's date instead of the columns "
                                                     "(default when the columns are absent: the shipped file).")
      ->type_name("FILE");
  app.add_option("--level", o.level, "activity_table: low, moderate, high_long_term or high_short_term.")
      ->type_name("LEVEL");
  using detail::decimal;  // the numbers decimal, as the points' cells
  decimal(app.add_option("--harris-priester-exponent", o.hp_exponent, "harris_priester: n in cos^n(psi/2), [1, 12] "
                                                                       "(default 2, low inclination; 6 for polar "
                                                                       "orbits)."))
      ->type_name("N");
  decimal(app.add_option("--reference-altitude-km", o.ref_altitude_km, "exponential: h0 [km]."))->type_name("KM");
  decimal(app.add_option("--reference-density-kg-m3", o.ref_density, "exponential: rho0 [kg/m3]."))->type_name("RHO");
  decimal(app.add_option("--scale-height-km", o.scale_height_km, "exponential: H [km]."))->type_name("KM");
  app.add_option("--set", o.set, "KEY=VALUE: any other key of the kind's /lifetime/atmosphere object (VALUE as JSON, "
                                 "else a string), e.g. --set min_altitude_km=100. Repeatable.")
      ->type_name("KEY=VALUE");
  app.add_option("-o,--out", o.out, "Write the CSV to FILE (atomically; default: standard output).")->type_name("FILE");
}

// The options as the mission's /lifetime/atmosphere object, read by the mission's parser (errors name the key under
// "dtes density"): the F10.7 and NRLMSISE-00 models take their space weather from each point instead.
AtmosphereSpec density_spec(const DensityOptions& o) {
  // JSON has no infinity or NaN: a non-finite option is refused here, by its option's name.
  auto finite = [](const char* option, double v) {
    if (!std::isfinite(v))
      throw InputError(fmt::format("dtes density: {}: expected a finite number, got {}", option, v));
    return v;
  };
  nlohmann::json a = {{"kind", o.model}};
  if (!o.level.empty()) a["level"] = o.level;
  // Given with another model, the key reaches that model's parser, which refuses it (as --level and the rest).
  if (o.hp_exponent) a["harris_priester_exponent"] = finite("--harris-priester-exponent", *o.hp_exponent);
  else if (is_kind(o, HarrisPriesterSpec::kName)) a["harris_priester_exponent"] = 2.0;
  if (o.ref_altitude_km) a["reference_altitude_km"] = finite("--reference-altitude-km", *o.ref_altitude_km);
  if (o.ref_density) a["reference_density_kg_m3"] = finite("--reference-density-kg-m3", *o.ref_density);
  if (o.scale_height_km) a["scale_height_km"] = finite("--scale-height-km", *o.scale_height_km);
  for (const auto& kv : o.set) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(fmt::format("dtes density: --set: expected KEY=VALUE, got \"{}\"", kv));
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    if (a.contains(key)) throw InputError(fmt::format("dtes density: --set {}: given twice (or by its own option)", key));
    a[key] = nlohmann::json::accept(value) ? nlohmann::json::parse(value) : nlohmann::json(value);
  }
  if (msis_model(o)) {  // nrlmsise00::evaluate at each point, on the point's space weather: nothing to parse
    if (a.size() > 1)
      throw InputError("dtes density: --model nrlmsise00 takes no model options (its inputs are each point's columns "
                       "and space weather)");
    return {Nrlmsise00Spec{}, shipped_atmosphere_tables()};
  }
  // The F10.7 table's flux is each point's F10.7a: a flux source given by --set was replaced without a word
  // (f107_sfu) or refused as the placeholder's ("--set f107_sfu: give exactly one of ..." for solar_cycle).
  for (const char* key : {"f107_sfu", "solar_cycle", "space_weather_file"})
    if (f107_model(o) && a.contains(key))
      throw InputError(fmt::format("dtes density: --set {}: the f107 model takes each point's F10.7a (its f107a_sfu "
                                   "column, or the --space-weather file's value at its date), not {}", key, key));
  if (f107_model(o)) a["f107_sfu"] = 140;  // a placeholder, replaced at each point by its F10.7a
  Common common;  // no orbit: Harris-Priester's exponent is the option's, its bulge geometry the point's
  JsonObject reader(a, "");
  try {
    return parse_atmosphere(reader, {common, 0.0});
  } catch (const InputError& e) {  // the key is an option's (or a --set KEY's), not a path of a file the user has
    const std::string key = e.location().substr(e.location().rfind('/') + 1);
    static const std::map<std::string, std::string> option_of = {
        {"reference_altitude_km", "--reference-altitude-km"}, {"reference_density_kg_m3", "--reference-density-kg-m3"},
        {"scale_height_km", "--scale-height-km"}, {"harris_priester_exponent", "--harris-priester-exponent"},
        {"level", "--level"}};
    if (!e.structured() || key.empty()) throw InputError("dtes density: " + std::string(e.what()));
    const auto it = option_of.find(key);
    throw InputError(fmt::format("dtes density: {}: {}", it != option_of.end() ? it->second : "--set " + key,
                                 e.message()));
  }
}

// The NRLMSISE-00 inputs of point `r` at time `u` (unix seconds) and altitude `h_km`.
nrlmsise00::Inputs msis_inputs(const PointsTable& t, std::size_t r, const std::string& why, double u,
                               const MsisSpaceWeather& w, double h_km) {
  const long long day = static_cast<long long>(std::floor(u / 86400.0));
  nrlmsise00::Inputs in;
  in.day_of_year = day_of_year(day);
  in.ut_s = u - 86400.0 * static_cast<double>(day);
  in.altitude_km = h_km;
  in.latitude_deg = degrees(t, r, "latitude_deg", -90, 90, why);
  in.longitude_deg = degrees(t, r, "longitude_deg", -360, 360, why);
  in.f107_sfu = w.f107_previous_day_sfu;
  in.f107a_sfu = w.f107a_sfu;
  in.ap_daily = w.ap_daily;
  // The model takes local solar time as an input of its own (the official check cases set it apart from UT
  // and longitude); absent, it is the mean solar time from them.
  if (t.has("local_solar_time_h")) in.local_solar_time_h = t.number(r, "local_solar_time_h", why);
  return in;
}

// Harris-Priester's diurnal factor cos^n(ψ/2) at point `r`: ψ the angle from the bulge apex.
double harris_priester_factor(const PointsTable& t, std::size_t r, const std::string& why, double exponent) {
  const double u = unix_time(t, r, why);
  const double lat = degrees(t, r, "latitude_deg", -90, 90, why) * constants::pi / 180;
  const double lon = degrees(t, r, "longitude_deg", -360, 360, why);
  const SunDirection sun = sun_direction(u);
  // Hour angle from the apex: mean local solar time from UT and longitude, the apex at 14 h (30° after noon).
  const double lst_h = std::fmod(std::fmod((u / 3600.0) + lon / 15.0, 24.0) + 24.0, 24.0);
  const double hour_angle = (lst_h - 12.0) * constants::pi / 12.0 - kBulgeLag_rad;
  const double cos_psi = std::sin(sun.declination_rad) * std::sin(lat) +
                         std::cos(sun.declination_rad) * std::cos(lat) * std::cos(hour_angle);
  return std::pow(std::max(0.0, (1 + cos_psi) / 2), exponent / 2);
}

std::vector<std::string> output_header(const PointsTable& t, const std::vector<std::string>& weather_columns,
                                       bool add_weather, bool msis) {
  std::vector<std::string> header = t.header;
  if (add_weather) for (const auto& c : weather_columns) header.push_back(c);
  header.push_back("density_kg_m3");
  if (msis) {
    header.push_back("mass_density_kg_m3");
    header.push_back("temperature_K");
    header.push_back("exospheric_temperature_K");
  }
  return header;
}

InputError usage(const std::string& what) { return InputError(fmt::format("dtes density: {}", what)); }

// --model as an atmosphere kind, and the options only the weather-driven kinds take checked against it.
void checked_model(const DensityOptions& o) {
  const std::vector<std::string> kinds = atmosphere_kind_names();
  if (std::find(kinds.begin(), kinds.end(), o.model) == kinds.end())
    throw usage(fmt::format("--model: expected one of {}; got \"{}\"", fmt::join(kinds, ", "), o.model));
  if (!o.space_weather.empty() && !msis_model(o) && !f107_model(o))
    throw usage(fmt::format("--space-weather: not used by the {} model", o.model));
}

// The columns this command adds: an input column of the same name would appear twice in the output.
void check_no_added_column(const PointsTable& t, bool msis, const std::string& points) {
  std::vector<std::string> added{"density_kg_m3"};
  if (msis)
    added.insert(added.end(), {"mass_density_kg_m3", "temperature_K", "exospheric_temperature_K"});
  for (const auto& c : added)
    if (t.has(c))
      throw InputError(fmt::format("{}: has a column {}, which dtes density writes (rename or remove it)", points, c));
}

// A model that reads space weather: the --space-weather file, or the shipped one when the points have none of its
// columns; nullopt when the points' columns give it. Both at once is an error.
std::optional<SpaceWeatherTable> space_weather_file(const DensityOptions& o, const PointsTable& t,
                                                    const std::vector<std::string>& weather_columns) {
  bool any_column = false;
  for (const auto& c : weather_columns) any_column = any_column || t.has(c);
  if (o.space_weather.empty() && any_column) return std::nullopt;
  if (!o.space_weather.empty() && any_column)
    throw usage(fmt::format("--space-weather and the points' {} columns: give one source of space weather",
                            fmt::join(weather_columns, "/")));
  const std::string file = o.space_weather.empty() ? io::data_file(kShippedSpaceWeather).string() : o.space_weather;
  return parse_space_weather_table(io::read_file(file), file);
}

// Point r's space weather: the file's at its date, else its own columns (F10.7a; NRLMSISE-00 also F10.7 and Ap).
MsisSpaceWeather weather_at(const PointsTable& t, std::size_t r, const std::optional<SpaceWeatherTable>& sw, bool msis,
                            const std::string& why) {
  MsisSpaceWeather w;
  if (sw) {
    const double u = unix_time(t, r, why + " with a space-weather file");
    const long long day = static_cast<long long>(std::floor(u / 86400.0));
    if (!sw->lookup(day, w))
      throw InputError(fmt::format("{}: {} is outside the space-weather file {} ({} to {})", t.where(r, "date_utc"),
                                   format_date(day), sw->file, sw->first_date, sw->last_date));
    return w;
  }
  w.f107a_sfu = t.number(r, "f107a_sfu", why);
  if (msis) {
    w.f107_previous_day_sfu = t.number(r, "f107_sfu", why);
    w.ap_daily = t.number(r, "ap", why);
  }
  return w;
}

}  // namespace

int run_density(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  DensityOptions o;
  CLI::App app("Evaluate an atmosphere of the lifetime module at the points of a CSV file (for checking a model): "
               "writes the points' columns plus density_kg_m3 (NRLMSISE-00: the drag density, anomalous O "
               "included; also mass_density_kg_m3 without it, the model's total as its check cases print it, "
               "temperature_K at the altitude and exospheric_temperature_K).",
               "dtes density");
  app.set_help_flag("-h,--help", "Print this command's options and exit.");
  app.get_formatter()->column_width(30);
  add_density_options(app, o);
  if (auto done = detail::parse_own_command(app, args, out, err)) return *done;
  checked_model(o);
  const bool msis = msis_model(o);
  const bool uses_weather = msis || f107_model(o);
  const AtmosphereSpec spec = density_spec(o);
  const PointsTable t = read_points(o.points);
  const std::string why = "--model " + o.model;
  check_no_added_column(t, msis, o.points);
  // Space weather: the file (given, or the shipped one when the columns are absent), or the columns.
  const std::vector<std::string> weather_columns =
      msis ? std::vector<std::string>{"f107_sfu", "f107a_sfu", "ap"} : std::vector<std::string>{"f107a_sfu"};
  const std::optional<SpaceWeatherTable> sw =
      uses_weather ? space_weather_file(o, t, weather_columns) : std::nullopt;

  // Every other model is built once, evaluated at the altitude (at t = 0: its time dependence is its flux, fixed).
  const auto* harris_priester = std::get_if<HarrisPriesterSpec>(&spec.model);
  const std::unique_ptr<Atmosphere> fixed = uses_weather || harris_priester ? nullptr : make_atmosphere(spec);

  const bool add_weather = sw.has_value();
  const std::vector<std::string> header = output_header(t, weather_columns, add_weather, msis);
  // Not onto --points or --space-weather; `--out ""` (a name left empty, a shell variable unset) is refused there,
  // not taken as standard output.
  if (o.out) io::check_outputs_distinct({{"--out", *o.out}});
  std::string csv;
  auto write_line = [&csv](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) csv += (c ? "," : "") + csv_cell(cells[c]);
    csv += "\n";
  };
  write_line(header);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double h_km = t.number(r, "altitude_km", why);
    std::vector<std::string> cells = t.rows[r];
    // The lifetime module's range errors ("<model>: altitude X km is outside ...") with the point's place.
    auto located = [&](auto&& f) {
      try { return f(); } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", t.where(r, blamed_column(t, e.what(), sw.has_value())), e.what()));
      }
    };
    double rho = 0, mass_density = 0, temperature = 0, exospheric = 0;
    MsisSpaceWeather w;
    if (uses_weather) w = weather_at(t, r, sw, msis, why);
    if (msis) {
      const double u = unix_time(t, r, why);
      const nrlmsise00::Inputs in = msis_inputs(t, r, why, u, w, h_km);
      const nrlmsise00::Output m = located([&] { return nrlmsise00::evaluate(in); });
      rho = m.drag_mass_density_kg_m3;
      mass_density = m.mass_density_kg_m3;
      temperature = m.temperature_K;
      exospheric = m.exospheric_temperature_K;
    } else if (uses_weather) {  // the F10.7 table on the point's F10.7a
      F107Spec f = std::get<F107Spec>(spec.model);
      f.source = FluxSource::constant;
      f.f107_sfu = w.f107a_sfu;
      rho = located([&] { return f.make(*spec.tables)->density_kg_m3(h_km * 1e3, 0); });
    } else if (harris_priester) {
      const double n = harris_priester->exponent;
      const double f = harris_priester_factor(t, r, why, n);
      rho = located([&] { return HarrisPriesterAtmosphere(*spec.tables, n, f).density_kg_m3(h_km * 1e3, 0); });
    } else {
      rho = located([&] { return fixed->density_kg_m3(h_km * 1e3, 0); });
    }
    if (add_weather) {
      if (msis) cells.push_back(cell(w.f107_previous_day_sfu));
      cells.push_back(cell(w.f107a_sfu));
      if (msis) cells.push_back(cell(w.ap_daily));
    }
    cells.push_back(cell(rho));
    if (msis) cells.insert(cells.end(), {cell(mass_density), cell(temperature), cell(exospheric)});
    write_line(cells);
  }
  if (!o.out) out << csv;
  else io::write_file_atomic(*o.out, csv);
  return 0;
}

}  // namespace dtes::cli
