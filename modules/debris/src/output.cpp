// Output of the debris result: its JSON (modules/debris/README.md "JSON output") and the CSV of a generated table.
#include <fmt/format.h>

#include "dtes/debris/debris.hpp"

namespace dtes::debris {

namespace {

nlohmann::json rates_json(const Rates& r) {
  return {{"cuts_per_day", r.cuts_per_day},
          {"cuts_per_year", r.cuts_per_year()},
          {"mean_days_between_cuts", finite_or_null(r.mean_days_between_cuts())}};
}

nlohmann::json trade_json(const std::vector<TradePoint>& v) {
  auto a = nlohmann::json::array();
  for (const auto& p : v) {
    nlohmann::json j = {{"tether_diameter_m", p.tether_diameter_m},
                        {"length_m", p.length_m},
                        {"lethal_diameter_m", p.lethal_diameter_m},
                        {"computed", p.computed}};
    if (p.computed) {
      j["debris_cuts_per_day"] = p.debris_cuts_per_day;
      j["meteoroid_cuts_per_day"] = p.meteoroid_cuts_per_day;
      j["cuts_per_day"] = p.total();
    }
    a.push_back(j);
  }
  return a;
}

// An environment band: its basis, the rate factor K and the rates at 5/50/95 %, the percentile the mission uses.
nlohmann::json band_json(const EnvironmentBand& b) {
  auto arr = [](const std::array<double, 3>& a) { return nlohmann::json(std::vector<double>(a.begin(), a.end())); };
  nlohmann::json j = {{"basis", std::string(kEnvironmentBasisNames[static_cast<std::size_t>(b.basis)])},
                      {"description", b.description},
                      {"percentiles", arr(kBandPercentiles)},
                      {"rate_factor", arr(b.factor)},
                      {"cuts_per_day", arr(b.cuts_per_day)},
                      {"pair_cuts_per_day", arr(b.pair_cuts_per_day)},
                      {"nominal_cuts_per_day", b.nominal_cuts_per_day}};
  if (b.percentile) {  // only when the mission's rates are taken at a percentile (a sweep column then means something)
    j["percentile"] = *b.percentile;
    j["rate_factor_at_percentile"] = b.factor_at_percentile;
  }
  return j;
}
}  // namespace

nlohmann::json to_json(const Result& r) {
  nlohmann::json j;
  j["tether_diameter_m"] = r.tether_diameter_m;
  j["length_m"] = r.length_m;
  j["length_source"] = r.length_source;
  j["lethal_diameter_m"] = r.lethal_diameter_m;
  j["cuts_per_day"] = r.total.cuts_per_day;
  j["cuts_per_year"] = r.total.cuts_per_year();
  j["mean_days_between_cuts"] = finite_or_null(r.total.mean_days_between_cuts());
  j["cuts_per_day_band"] = {r.band_low_cuts_per_day, r.band_high_cuts_per_day};
  if (r.mission_days) {
    j["mission_days"] = *r.mission_days;
    j["single_strand_survival"] = *r.single_strand_survival;
  }
  j["extrapolated"] = r.extrapolated;
  // Size-driven common cause for survivability: particles ≥ the strand separation cutting both strands at once.
  j["both_strands"] = {{"strand_separation_m", r.strand_separation_m},
                       {"pair_cuts_per_day", r.pair_cuts_per_day}};
  nlohmann::json by_width = nlohmann::json::object();
  for (std::size_t w = 0; w < kCollisionWidthNames.size(); ++w)
    by_width[std::string(kCollisionWidthNames[w])] = r.cuts_per_day_by_width[w];
  j["cuts_per_day_by_collision_width"] = by_width;
  j["warnings"] = r.warnings;
  nlohmann::json by_pop = nlohmann::json::object();
  if (r.has_debris) by_pop["debris"] = rates_json(r.debris);
  if (r.has_meteoroid) by_pop["meteoroid"] = rates_json(r.meteoroid);
  j["by_population"] = by_pop;
  auto src = nlohmann::json::array();
  for (const auto& s : r.sources) {
    Rates one{s.rate.cuts_per_day()};
    nlohmann::json e = rates_json(one);
    e["label"] = s.label;
    e["kind"] = s.kind;
    e["population"] = to_string(s.population);
    e["geometry"] = to_string(s.geometry);
    e["geometry_factor"] = s.geometry_factor;
    e["geometry_basis"] = s.geometry_basis;
    e["lower_limit_m"] = s.rate.lower_m;
    e["upper_limit_m"] = s.rate.upper_m;
    e["extrapolated"] = s.rate.extrapolated;
    src.push_back(e);
  }
  j["sources"] = src;
  auto dec = nlohmann::json::array();
  for (const auto& d : r.decades)
    dec.push_back({{"from_m", d.from_m},
                   {"to_m", d.to_m},
                   {"debris_cuts_per_day", d.debris_cuts_per_day},
                   {"meteoroid_cuts_per_day", d.meteoroid_cuts_per_day},
                   {"cuts_per_day", d.total()},
                   {"fraction", r.total.cuts_per_day > 0 ? d.total() / r.total.cuts_per_day : 0.0}});
  j["by_decade"] = dec;
  j["trade"] = {{"vs_diameter", trade_json(r.vs_diameter)}, {"vs_length", trade_json(r.vs_length)}};
  auto gen = nlohmann::json::array();
  for (const auto& g : r.generated_tables)
    gen.push_back({{"label", g.label},
                   {"model", g.model},
                   {"geometry", g.geometry},
                   {"notes", g.notes},
                   {"diameter_m", g.diameter_m},
                   {"cumulative_flux_m2_yr", g.cumulative_flux_m2_yr}});
  j["generated_tables"] = gen;
  if (r.observed)
    j["observed"] = {{"outcome", r.observed->outcome},
                     {"days", r.observed->days},
                     {"text", r.observed->text},
                     {"flight", r.observed->flight},
                     {"model_probability", *r.observed_probability}};
  if (r.environment) j["environment"] = band_json(*r.environment);
  j["flight_calibrated"] = band_json(r.calibrated);
  if (r.flight_calibration) {
    const auto& c = *r.flight_calibration;
    auto fl = nlohmann::json::array();
    for (std::size_t i = 0; i < c.flights.size(); ++i)
      fl.push_back({{"flight", c.flights[i].flight},
                    {"outcome", c.flights[i].outcome},
                    {"days", c.flights[i].days},
                    {"model_cuts_per_day", c.flights[i].model_cuts_per_day},
                    {"basis", c.flights[i].basis},
                    {"probability", c.probability[i]}});
    auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
    j["flight_calibration"] = {{"flights", fl},
                               {"joint_probability", c.joint_probability},
                               {"scale_factor_mle", opt(c.scale_mle)},
                               {"scale_factor_95", {opt(c.scale_low), opt(c.scale_high)}},
                               {"basis", "joint likelihood of every flight's outcome under k x the model rate; "
                                         "95 % likelihood-ratio interval (null = unbounded)"}};
  }
  return j;
}

std::string generated_table_csv(const GeneratedTable& t) {
  std::string out = fmt::format("# {}\n# {}\n", t.label, t.model);
  for (const auto& n : t.notes) out += fmt::format("# note: {}\n", n);
  out += fmt::format("# cumulative flux F(>=d), geometry {}, diameter in m, flux in m^-2 yr^-1\n", t.geometry);
  out += "diameter_m,flux_m2_yr\n";
  for (std::size_t i = 0; i < t.diameter_m.size(); ++i)
    out += fmt::format("{:.9e},{:.9e}\n", t.diameter_m[i], t.cumulative_flux_m2_yr[i]);
  return out;
}

}  // namespace dtes::debris
