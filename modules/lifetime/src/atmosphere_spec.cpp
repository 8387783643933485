// The atmosphere kinds' shared dispatch (atmosphere_spec.hpp): parsing by "kind" over the registered variant, and
// every question the shared code asks of a kind answered by std::visit on its members (atmosphere_kind.hpp).
#include "dtes/lifetime/atmosphere_spec.hpp"

#include <fmt/format.h>

#include <map>
#include <stdexcept>

#include "dtes/json_reader.hpp"
#include "dtes/variant_kinds.hpp"
#include "settings_doc.hpp"

namespace dtes::lifetime {

namespace {

// Every kind's keys and the first kind (registration order) that takes each: a key given with a kind that does not
// take it is an error naming that kind.
const std::map<std::string, std::string_view, std::less<>>& kind_of_key() {
  static const auto map = [] {
    std::map<std::string, std::string_view, std::less<>> m;
    for_each_kind<AtmosphereModel>([&]<class Spec>(std::type_identity<Spec>) {
      for (std::string_view k : Spec::kKeys) m.emplace(std::string(k), Spec::kName);
    });
    return m;
  }();
  return map;
}

template <std::size_t I = 0>
AtmosphereModel parse_kind(std::string_view kind, JsonObject& a, const AtmosphereContext& ctx) {
  if constexpr (I == std::variant_size_v<AtmosphereModel>) {
    throw std::logic_error("unregistered atmosphere kind");
  } else {
    using Spec = std::variant_alternative_t<I, AtmosphereModel>;
    if (kind != Spec::kName) return parse_kind<I + 1>(kind, a, ctx);
    for (const auto& [key, owner] : kind_of_key())
      if (a.has(key) && !takes_key<Spec>(key)) a.fail(key, fmt::format("only used with \"kind\": \"{}\"", owner));
    return AtmosphereModel(std::in_place_index<I>, Spec::parse(a, ctx));
  }
}

}  // namespace

std::vector<std::string> atmosphere_kind_names() {
  return kind_names<AtmosphereModel>();
}

std::string_view kind_name(const AtmosphereSpec& spec) {
  return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kName; }, spec.model);
}

AtmosphereSpec parse_atmosphere(JsonObject& a, const AtmosphereContext& ctx) {
  const std::string kind = a.choice("kind", atmosphere_kind_names(), doc::kind);
  AtmosphereSpec spec{parse_kind(kind, a, ctx), shipped_atmosphere_tables()};
  a.finish();
  return spec;
}

std::unique_ptr<Atmosphere> make_atmosphere(const AtmosphereSpec& spec) {
  return std::visit([&](const auto& m) { return m.make(*spec.tables); }, spec.model);
}

AtmosphereSpec activity_level_spec(const AtmosphereSpec& base, ActivityLevel level) {
  ActivityTableSpec table;
  table.level = level;
  return {table, base.tables};
}

AtmosphereSpec cycle_spec(const AtmosphereSpec& base, const SolarCycle& cycle) {
  return std::visit(
      [&](const auto& m) -> AtmosphereSpec {
        if constexpr (requires { m.driven_by(cycle); }) return {m.driven_by(cycle), base.tables};
        else return {F107Spec::on_cycle(cycle), base.tables};
      },
      base.model);
}

AtmosphereSpec long_term_counterpart(const AtmosphereSpec& spec) {
  return std::visit(
      [&](const auto& m) -> AtmosphereSpec {
        if constexpr (requires { m.long_term(); })
          if (auto l = m.long_term()) return {*l, spec.tables};
        return spec;
      },
      spec.model);
}

bool has_long_term_counterpart(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) {
        if constexpr (requires { m.long_term(); }) return m.long_term().has_value();
        else return false;
      },
      spec.model);
}

std::optional<std::string> long_term_basis(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) -> std::optional<std::string> {
        if constexpr (requires { m.long_term_basis(); }) return m.long_term_basis();
        else return std::nullopt;
      },
      spec.model);
}

double relative_decay_cost(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) {
        using Spec = std::decay_t<decltype(m)>;
        if constexpr (requires { Spec::kRelativeDecayCost; }) return Spec::kRelativeDecayCost;
        else return 1.0;
      },
      spec.model);
}

bool averages_orbit_latitudes(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) {
        using Spec = std::decay_t<decltype(m)>;
        if constexpr (requires { Spec::kAveragesOrbitLatitudes; }) return Spec::kAveragesOrbitLatitudes;
        else return false;
      },
      spec.model);
}

void use_geodetic_heights(AtmosphereSpec& spec, bool geodetic) {
  std::visit(
      [&](auto& m) {
        if constexpr (requires { m.use_geodetic_heights(geodetic); }) m.use_geodetic_heights(geodetic);
      },
      spec.model);
}

std::shared_ptr<const SpaceWeatherTable> space_weather_file(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) -> std::shared_ptr<const SpaceWeatherTable> {
        if constexpr (requires { m.space_weather_file(); }) return m.space_weather_file();
        else return nullptr;
      },
      spec.model);
}

std::optional<std::string_view> weather_model(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) -> std::optional<std::string_view> {
        using Spec = std::decay_t<decltype(m)>;
        if constexpr (requires { Spec::kWeatherModel; }) return Spec::kWeatherModel;
        else return std::nullopt;
      },
      spec.model);
}

void forecast_draw(AtmosphereSpec& spec, double start_phase, std::uint64_t seed, std::size_t i) {
  std::visit(
      [&](auto& m) {
        if constexpr (requires { m.forecast_draw(start_phase, seed, i); }) m.forecast_draw(start_phase, seed, i);
        else throw std::logic_error(fmt::format("the {} atmosphere is not a forecast basis", m.kName));
      },
      spec.model);
}

std::string forecast_draws_text(const AtmosphereSpec& spec, const std::string& name, std::size_t draws) {
  return std::visit(
      [&](const auto& m) -> std::string {
        if constexpr (requires { m.forecast_draws_text(name, draws); }) return m.forecast_draws_text(name, draws);
        else throw std::logic_error(fmt::format("the {} atmosphere is not a forecast basis", m.kName));
      },
      spec.model);
}

std::string_view forecast_model(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) -> std::string_view {
        using Spec = std::decay_t<decltype(m)>;
        if constexpr (requires { Spec::kForecastModel; }) return Spec::kForecastModel;
        else throw std::logic_error(fmt::format("the {} atmosphere is not a forecast basis", m.kName));
      },
      spec.model);
}

std::optional<SolarCycle> own_solar_cycle(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) -> std::optional<SolarCycle> {
        if constexpr (requires { m.own_solar_cycle(); }) return m.own_solar_cycle();
        else return std::nullopt;
      },
      spec.model);
}

std::string clamp_note(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) -> std::string {
        if constexpr (requires { m.clamp_note(); }) return m.clamp_note();
        else return "";
      },
      spec.model);
}

std::vector<AtmosphereWarning> atmosphere_warnings(const AtmosphereSpec& spec) {
  return std::visit(
      [](const auto& m) -> std::vector<AtmosphereWarning> {
        if constexpr (requires { m.warnings(); }) return m.warnings();
        else return {};
      },
      spec.model);
}

}  // namespace dtes::lifetime
