#pragma once
// What the parsers of the /debris section share (settings.cpp: the section; flux_kinds.cpp: a source object by its
// kind; src/fluxes/*.cpp: the kinds; settings_environment.cpp: the environment's uncertainty).
#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dtes/debris/debris.hpp"

namespace dtes::debris::detail {

// An enum read through its name table (index = enum value): the JSON spelling lives in one place.
template <class Enum, std::size_t N>
Enum choose(JsonObject& o, std::string_view key, const std::array<std::string_view, N>& names, const Doc& doc = {}) {
  const std::vector<std::string> options(names.begin(), names.end());
  const std::string chosen = o.choice(key, options, doc);
  return static_cast<Enum>(std::find(options.begin(), options.end(), chosen) - options.begin());
}
template <class Enum, std::size_t N>
Enum choose_or(JsonObject& o, std::string_view key, const std::array<std::string_view, N>& names, Enum fallback,
               const Doc& doc = {}) {
  const std::vector<std::string> options(names.begin(), names.end());
  const std::string chosen = o.choice_or(key, options, options[static_cast<std::size_t>(fallback)], doc);
  return static_cast<Enum>(std::find(options.begin(), options.end(), chosen) - options.begin());
}

// A table file by name: a bare name not in the mission's directory is looked up in the shipped tables.
std::filesystem::path locate_table(const std::string& name, const Common& common);
// Comment lines "# note: ..." in a table file are carried into the report (e.g. "this table is a reconstruction").
std::vector<std::string> file_notes(const std::string& text);
// The geometry factor of a table of declared geometry and population, and the words the report gives for it.
void set_table_geometry(FluxSource& src);

// An analytic model's tabulation grid: table_min_diameter_m, table_max_diameter_m (defaults the model's), and
// points_per_decade (20).
TabulationGrid parse_grid(JsonObject& o, double default_min_m, double default_max_m);

// One source object `o` (`given`, its JSON): "kind" (a registered kind, flux_kinds.hpp) and that kind's keys, another
// kind's key an error naming the kinds that take it; the source(s) it makes, json_path set. Does not finish() `o`.
std::vector<FluxSource> parse_flux_object(JsonObject& o, const nlohmann::json& given, const FluxContext& ctx);
// The standard models (the kinds with standard_model, registration order) at the mission's conditions, their
// json_path /debris/standard_models/KIND.
std::vector<FluxSource> standard_model_sources(const FluxContext& ctx);

// The source objects at sec/key (an array of them, or one): each parsed by its kind, flux_scale applied.
std::vector<FluxSource> parse_flux_sources(JsonObject& sec, std::string_view key, const Common& common, Settings& s);

// /debris/environment (MODEL.md §16): its keys (parse_environment, before the section is finished) and then, once
// the sources have been checked, its distribution from the cut rates and the percentile's scale on every source.
void parse_environment(JsonObject& env, const Common& common, Settings& s);
void finish_environment(const Common& common, Settings& s);

}  // namespace dtes::debris::detail
