// The flux kinds' shared dispatch (flux_kind.hpp): a source object parsed by its "kind" over the registered variant
// (flux_kinds.hpp), the JSON name table generated from it, and every question the shared code asks of a kind
// answered by std::visit on its members. No kind is named here.
#include <fmt/format.h>

#include <map>
#include <stdexcept>

#include "dtes/debris/debris.hpp"
#include "dtes/variant_kinds.hpp"
#include "settings_detail.hpp"

namespace dtes::debris {

namespace {

// Every kind's keys and the kinds that take each ("\"kind\": \"a\" or \"kind\": \"b\"", registration order): a key
// given with a kind that does not take it is an error naming them.
const std::map<std::string, std::string, std::less<>>& kinds_of_key() {
  static const auto map = [] {
    std::map<std::string, std::string, std::less<>> m;
    for_each_kind<FluxModel>([&]<class Spec>(std::type_identity<Spec>) {
      for (std::string_view k : Spec::kKeys) {
        std::string& owners = m[std::string(k)];
        owners += fmt::format("{}\"kind\": \"{}\"", owners.empty() ? "" : " or ", Spec::kName);
      }
    });
    return m;
  }();
  return map;
}

// The meaning of "kind": each kind's name and what it is, in registration order.
const Doc& kind_doc() {
  static const Doc doc = [] {
    std::string meaning;
    for_each_kind<FluxModel>([&]<class Spec>(std::type_identity<Spec>) {
      meaning += fmt::format("{}{} ({})", meaning.empty() ? "" : ", ", Spec::kName, Spec::kSummary);
    });
    return Doc{meaning};
  }();
  return doc;
}

template <std::size_t I = 0>
std::vector<FluxSource> parse_kind(std::string_view kind, JsonObject& o, const nlohmann::json& given,
                                   const FluxContext& ctx) {
  if constexpr (I == std::variant_size_v<FluxModel>) {
    throw std::logic_error("unregistered flux kind");
  } else {
    using Spec = std::variant_alternative_t<I, FluxModel>;
    if (kind != Spec::kName) return parse_kind<I + 1>(kind, o, given, ctx);
    // The keys given, not has(): a key probed before its read would be recorded as optional in the schema.
    for (const auto& item : given.items())
      if (const auto it = kinds_of_key().find(item.key()); it != kinds_of_key().end() && !takes_key<Spec>(item.key()))
        o.fail(item.key(), "only used with " + it->second);
    return Spec::parse(o, ctx);
  }
}

}  // namespace

std::vector<std::string> flux_kind_names() {
  return kind_names<FluxModel>();
}

std::string_view kind_name(const FluxSource& src) {
  return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kName; }, src.model);
}

bool is_analytic(const FluxSource& src) {
  return std::visit(
      [](const auto& m) {
        using Spec = std::decay_t<decltype(m)>;
        if constexpr (requires { Spec::kAnalytic; }) return Spec::kAnalytic;
        else return false;
      },
      src.model);
}

bool is_standard_model(const FluxSource& src) {
  return std::visit(
      [](const auto& m) {
        using Spec = std::decay_t<decltype(m)>;
        return requires(const FluxContext& ctx) { Spec::standard_model(ctx, std::string()); };
      },
      src.model);
}

bool retabulate_at(FluxSource& src, double altitude_km) {
  return std::visit(
      [&](const auto& m) {
        if constexpr (requires { m.retabulate(src, altitude_km); }) {
          m.retabulate(src, altitude_km);
          return true;
        } else {
          return false;
        }
      },
      src.model);
}

std::vector<FluxSource> detail::parse_flux_object(JsonObject& o, const nlohmann::json& given, const FluxContext& ctx) {
  const std::string kind = o.choice("kind", flux_kind_names(), kind_doc());
  std::vector<FluxSource> out = parse_kind(kind, o, given, ctx);
  for (auto& src : out) src.json_path = o.path();
  return out;
}

std::vector<FluxSource> detail::standard_model_sources(const FluxContext& ctx) {
  std::vector<FluxSource> out;
  for_each_kind<FluxModel>([&]<class Spec>(std::type_identity<Spec>) {
    if constexpr (requires { Spec::standard_model(ctx, std::string()); }) {
      const std::string path = fmt::format("/debris/standard_models/{}", Spec::kName);
      for (auto& src : Spec::standard_model(ctx, path)) {
        src.json_path = path;
        out.push_back(std::move(src));
      }
    }
  });
  return out;
}

}  // namespace dtes::debris
