// "kind": "f107" (atmospheres/f107.hpp): the activity table interpolated in F10.7.
#include "dtes/lifetime/atmospheres/f107.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "../atmosphere_parsing.hpp"
#include "dtes/error.hpp"
#include "dtes/mission_common.hpp"
#include "../settings_doc.hpp"

namespace dtes::lifetime {

F107Spec F107Spec::parse(JsonObject& a, const AtmosphereContext& ctx) {
  F107Spec spec;
  // Keys read only when given (a file the mission names): documented here, so the schema has them either way.
  a.document("space_weather_file", FieldType::string, doc::space_weather_file);
  a.document("start_date", FieldType::string, doc::start_date);
  a.document("f107_column", FieldType::string, doc::f107_column);
  const int given = a.has("f107_sfu") + a.has("space_weather_file") + a.has("solar_cycle");
  if (given != 1) a.fail("f107_sfu", "give exactly one of \"f107_sfu\", \"space_weather_file\" or \"solar_cycle\"");
  if (a.has("f107_sfu")) {
    spec.source = FluxSource::constant;
    spec.f107_sfu = a.number("f107_sfu", Bound::in_closed(65, 300), doc::f107_sfu);
  } else if (a.has("solar_cycle")) {
    spec.source = FluxSource::solar_cycle;
    spec.cycle = parse_solar_cycle(a.object("solar_cycle", doc::solar_cycle), Bound::positive());
  } else {
    spec.source = FluxSource::space_weather_file;
    const std::string name = a.string("space_weather_file", doc::space_weather_file), column = a.string_or("f107_column", "F10.7_OBS_CENTER81", doc::f107_column);
    const std::string start = a.string("start_date", doc::start_date);
    if (long long day; !parse_date(start, day)) a.fail("start_date", fmt::format("expected YYYY-MM-DD, got \"{}\"", start));
    try {  // an unreadable or malformed file: the field that names it, then the file's line
      spec.series = space_weather_series(ctx.common.resolve(name), column, start);
    } catch (const InputError& e) { a.fail("space_weather_file", fmt::format("\"{}\": {}", name, e.what())); }
  }
  if (!a.has("space_weather_file") && (a.has("start_date") || a.has("f107_column")))
    a.fail(a.has("start_date") ? "start_date" : "f107_column", "only used with \"space_weather_file\"");
  return spec;
}

std::unique_ptr<Atmosphere> F107Spec::make(const AtmosphereTables& tables) const {
  std::shared_ptr<const SolarFlux> flux;
  switch (source) {
    case FluxSource::constant: flux = std::make_shared<ConstantFlux>(f107_sfu); break;
    case FluxSource::solar_cycle: flux = std::make_shared<CycleFlux>(cycle); break;
    case FluxSource::space_weather_file: flux = std::make_shared<SeriesFlux>(series); break;
    case FluxSource::forecast: flux = std::make_shared<ForecastFlux>(series, cycle); break;
  }
  return std::make_unique<F107Atmosphere>(tables, flux);
}

F107Spec F107Spec::on_cycle(const SolarCycle& c) {
  F107Spec spec;
  spec.source = FluxSource::solar_cycle;
  spec.cycle = c;
  return spec;
}

// The forecast basis on the table: the file's F10.7, then the record cycle from draw i's start phase.
void F107Spec::forecast_draw(double start_phase, std::uint64_t, std::size_t) { cycle.start_phase = start_phase; }

std::string F107Spec::forecast_draws_text(const std::string& name, std::size_t draws) const {
  return fmt::format("{} — over {} draws the record cycle's start phase after the file is drawn uniformly", name,
                     draws);
}

std::optional<SolarCycle> F107Spec::own_solar_cycle() const {
  if (source == FluxSource::solar_cycle) return cycle;
  return std::nullopt;
}

std::string cycle_clamp_note(const SolarCycle& c, const char* what) {
  const double f_lo = level_f107_sfu(ActivityLevel::low), f_hi = level_f107_sfu(ActivityLevel::high_short_term);
  if (c.min_sfu < f_lo || c.max_sfu > f_hi)
    return fmt::format("{} F10.7 {:g}–{:g} sfu exceeds the activity table's {:g}–{:g} sfu; clamped to its "
                       "end columns. ",
                       what, c.min_sfu, c.max_sfu, f_lo, f_hi);
  return "";
}

std::string F107Spec::clamp_note() const {
  if (source == FluxSource::solar_cycle) return cycle_clamp_note(cycle, "The solar cycle's");
  if (source != FluxSource::space_weather_file) return "";
  const double f_lo = level_f107_sfu(ActivityLevel::low), f_hi = level_f107_sfu(ActivityLevel::high_short_term);
  const auto& f = series->f107_sfu;
  const auto outside = std::count_if(f.begin(), f.end(), [&](double x) { return x < f_lo || x > f_hi; });
  if (outside == 0) return "";
  return fmt::format("{} of the {} F10.7 values in {} lie outside the activity table's {:g}–{:g} sfu; "
                     "clamped to its end columns. ",
                     outside, f.size(), series->file, f_lo, f_hi);
}

}  // namespace dtes::lifetime
