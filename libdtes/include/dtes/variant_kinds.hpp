#pragma once
// The registered kinds of an extension point — a std::variant of per-kind specs, each with a static kName (the
// atmospheres, the debris flux models, the open-loop and closed-loop deployment laws) — visited in registration
// order without an instance: for the name tables, choice lists and key maps generated from the registration.
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace dtes {

// f(std::type_identity<Kind>{}) for every alternative Kind of Variant, in registration order.
template <class Variant, class F>
void for_each_kind(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (..., f(std::type_identity<std::variant_alternative_t<I, Variant>>{}));
  }(std::make_index_sequence<std::variant_size_v<Variant>>{});
}

// Whether Kind reads `key` (one of its kKeys): a key another kind reads is refused naming the kinds that take it.
template <class Kind>
bool takes_key(std::string_view key) {
  for (std::string_view k : Kind::kKeys)
    if (k == key) return true;
  return false;
}

// Every alternative's kName, in registration order.
template <class Variant>
std::vector<std::string> kind_names() {
  std::vector<std::string> names;
  for_each_kind<Variant>([&](auto kind) { names.emplace_back(decltype(kind)::type::kName); });
  return names;
}

}  // namespace dtes
