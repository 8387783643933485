// Dispersed inputs: distribution specs, their inverse CDFs, the seeded sample plan (plain Monte Carlo or Latin
// hypercube) and the per-sample mission-success flags. Statistics of the results are in dispersion_summary.cpp.
#include "dtes/cli/dispersion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <sstream>

#include "dtes/error.hpp"
#include "dtes/input_wording.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/random.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli {

namespace {
// Lemire's multiply-shift needs the 128-bit product (a GNU extension both GCC and Clang have; __extension__ keeps
// -Wpedantic quiet about it).
__extension__ using Uint128 = unsigned __int128;

// The CSV's text of a value, read back: the mission runs with exactly what the row shows.
double as_written(double v) { return std::strtod(detail::swept_cell(v).c_str(), nullptr); }

}  // namespace

double standard_normal_quantile(double u) {
  // Acklam's rational approximation (relative error < 1.15e-9), refined by one Halley step on erfc.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double lo = 0.02425;
  double x;
  if (u < lo) {
    const double q = std::sqrt(-2 * std::log(u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (u <= 1 - lo) {
    const double q = u - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log(1 - u));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - u;
  const double t = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
  return x - t / (1 + x * t / 2);
}

double Distribution::quantile(double u) const {
  const auto& p = parameters;
  switch (kind) {
    case DistributionKind::normal: return p[0] + p[1] * standard_normal_quantile(u);
    case DistributionKind::lognormal: return p[0] * std::exp(std::log(p[1]) * standard_normal_quantile(u));
    case DistributionKind::uniform: return p[0] + (p[1] - p[0]) * u;
    case DistributionKind::triangular: {
      const double a = p[0], m = p[1], b = p[2];
      const double fm = (m - a) / (b - a);  // CDF at the mode
      return u < fm ? a + std::sqrt(u * (b - a) * (m - a)) : b - std::sqrt((1 - u) * (b - a) * (b - m));
    }
    case DistributionKind::choice: {
      const auto i = std::min(p.size() - 1, static_cast<std::size_t>(u * static_cast<double>(p.size())));
      return p[i];
    }
  }
  return NAN;
}

double Distribution::mean() const {
  const auto& p = parameters;
  switch (kind) {
    case DistributionKind::normal: return p[0];
    case DistributionKind::lognormal: return p[0] * std::exp(0.5 * std::pow(std::log(p[1]), 2));
    case DistributionKind::uniform: return 0.5 * (p[0] + p[1]);
    case DistributionKind::triangular: return (p[0] + p[1] + p[2]) / 3;
    case DistributionKind::choice: return std::accumulate(p.begin(), p.end(), 0.0) / static_cast<double>(p.size());
  }
  return NAN;
}

DispersedInput parse_dispersed_input(const std::string& spec) {
  auto fail = [&](const std::string& what) -> InputError {
    return InputError(wording::entry(wording::Input::sample, spec), "", what);
  };
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || spec[0] != '/')
    throw fail(wording::pick("expected /json/pointer=DIST (normal:MU:SIGMA, lognormal:MEDIAN:FACTOR, uniform:A:B, "
                             "triangular:A:MODE:B or choice:[a,b,c])",
                             "expected a JSON pointer as the key (\"/section/field\", e.g. \"/tether/diameter_m\")"));
  for (unsigned char ch : spec)  // the spec is written into the CSV's "# sample" line: one printable line
    if (ch < 0x20 || ch == 0x7f) throw fail("a control character");
  DispersedInput in;
  in.pointer = spec.substr(0, eq);
  if (!is_json_pointer(in.pointer))
    throw fail(not_a_json_pointer(in.pointer));
  in.spec = spec;
  const std::string rhs = spec.substr(eq + 1);
  const auto colon = rhs.find(':');
  const std::string kind = rhs.substr(0, colon);
  std::string args = colon == std::string::npos ? "" : rhs.substr(colon + 1);
  auto numbers = [&](char sep) {
    std::vector<double> v;
    for (const auto& tok : detail::split_fields(args, sep)) {
      double x;
      if (!io::parse_number(tok, x) || !std::isfinite(x)) throw fail(fmt::format("\"{}\" is not a number", tok));
      v.push_back(x);
    }
    return v;
  };
  auto expect = [&](std::size_t n, const char* form) {
    in.distribution.parameters = numbers(':');
    if (in.distribution.parameters.size() != n) throw fail(fmt::format("expected {}", form));
    return in.distribution.parameters;
  };
  Distribution& d = in.distribution;
  if (kind == "normal") {
    d.kind = DistributionKind::normal;
    if (expect(2, "normal:MU:SIGMA")[1] <= 0) throw fail("SIGMA must be > 0");
  } else if (kind == "lognormal") {
    d.kind = DistributionKind::lognormal;
    const auto p = expect(2, "lognormal:MEDIAN:FACTOR");
    if (p[0] <= 0) throw fail("MEDIAN must be > 0");
    if (p[1] <= 1) throw fail("FACTOR (the geometric standard deviation) must be > 1");
  } else if (kind == "uniform") {
    d.kind = DistributionKind::uniform;
    const auto p = expect(2, "uniform:A:B");
    if (!(p[1] > p[0])) throw fail("B must be > A");
  } else if (kind == "triangular") {
    d.kind = DistributionKind::triangular;
    const auto p = expect(3, "triangular:A:MODE:B");
    if (!(p[2] > p[0]) || p[1] < p[0] || p[1] > p[2]) throw fail("expected A <= MODE <= B and A < B");
  } else if (kind == "choice") {
    d.kind = DistributionKind::choice;
    if (args.size() >= 2 && args.front() == '[' && args.back() == ']') args = args.substr(1, args.size() - 2);
    d.parameters = numbers(',');
    if (d.parameters.empty()) throw fail("choice needs at least one value");
  } else {
    throw fail(fmt::format("unknown distribution \"{}\" (expected normal, lognormal, uniform, triangular or choice)",
                           kind));
  }
  return in;
}

SampleDesignKind parse_design(const std::string& name) {
  if (name == "mc") return SampleDesignKind::monte_carlo;
  if (name == "lhs") return SampleDesignKind::latin_hypercube;
  throw InputError(wording::pick("--design " + name, fmt::format("design \"{}\"", name)), "",
                   wording::pick("expected mc (plain Monte Carlo) or lhs (Latin hypercube)",
                                 "expected \"mc\" (plain Monte Carlo) or \"lhs\" (Latin hypercube)"));
}

std::string design_name(SampleDesignKind d) { return d == SampleDesignKind::monte_carlo ? "mc" : "lhs"; }

double sample_uniform(std::uint64_t seed, std::size_t j, std::size_t k, std::uint64_t stream) {
  // Chained SplitMix64 over (seed, stream, sample, input): a pure function, no generator state to share.
  std::uint64_t h = splitmix64(seed ^ (stream * 0xD1B54A32D192ED03ULL));
  h = splitmix64(h + static_cast<std::uint64_t>(j));
  h = splitmix64(h ^ (static_cast<std::uint64_t>(k) * 0x9E3779B97F4A7C15ULL));
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;  // strictly inside (0, 1)
}

SamplePlan::SamplePlan(const SampleDesign& d) : d_(&d) {
  if (d.design != SampleDesignKind::latin_hypercube) return;
  // One permutation of the N strata per input, seeded by (seed, input) only (Fisher–Yates, Lemire's multiply for
  // the bounded draw): sample j of input k lies in stratum strata_[k][j] whatever the shard.
  strata_.resize(d.inputs.size());
  for (std::size_t k = 0; k < d.inputs.size(); ++k) {
    auto& perm = strata_[k];
    perm.resize(d.samples);
    std::iota(perm.begin(), perm.end(), 0u);
    std::uint64_t state = splitmix64(splitmix64(d.seed ^ 0x4C48535045524D55ULL) + k);  // "LHSPERMU"
    for (std::size_t i = d.samples; i-- > 1;) {
      const auto r = static_cast<std::size_t>(
          (static_cast<Uint128>(splitmix64_next(state)) * (i + 1)) >> 64);
      std::swap(perm[i], perm[r]);
    }
  }
}

double SamplePlan::uniform(std::size_t j, std::size_t k) const {
  const double v = sample_uniform(d_->seed, j, k);
  if (d_->design == SampleDesignKind::monte_carlo) return v;
  return (static_cast<double>(strata_[k][j]) + v) / static_cast<double>(d_->samples);
}

double SamplePlan::value(std::size_t j, std::size_t k) const {
  return as_written(d_->inputs[k].distribution.quantile(uniform(j, k)));
}

// ---- Success criteria ------------------------------------------------------------------------------------------

SuccessCriteria parse_success(const nlohmann::json& j, const std::string& file) {
  SuccessCriteria c;
  try {
    JsonObject o(j, "/success");
    c.stable_deployment =
        o.boolean_or("stable_deployment", true, Doc{"a point succeeds only if its deployment is stable"});
    // null switches a criterion off; absent keeps its default.
    auto is_off = [&](const char* key) {
      o.document(key, FieldType::any, Doc{"", "", "a number, or null to switch the criterion off"});
      return o.has(key) && o.raw(key).is_null();
    };
    if (is_off("tension_margin_min")) c.tension_margin_min = 0;
    else c.tension_margin_min = o.number_or("tension_margin_min", 2.0, Bound::positive(),
                                                       Doc{"least tension margin (breaking load ÷ peak tension); "
                                                           "null: not a criterion"});
    if (is_off("survival_min")) c.survival_off = true;
    else c.survival_min = o.optional_number("survival_min", Bound::in_open_closed(0, 1),
                                                  Doc{"least mission survival; null: not a criterion",
                                                      "the survivability target"});
    if (o.has("survival_model") && o.raw("survival_model") == "paper")  // renamed (issue #25 item 6): no alias
      o.fail("survival_model", "\"paper\" was renamed: did you mean \"per_period\" (the per-period model)?");
    c.survival_model = o.choice_or("survival_model", {"accumulating", "per_period", "monte_carlo"}, "accumulating",
                                   Doc{"which survival the criterion reads"});
    c.compliance = o.boolean_or("compliance", true, Doc{"a point succeeds only if every lifetime compliance rule passes"});
    c.lifetime_min_days = o.optional_number("lifetime_min_days", Bound::positive(),
                                               Doc{"least orbit lifetime", "none"});
    o.finish();
  } catch (const InputError& e) {
    throw e.in_source(file);
  }
  return c;
}

std::string describe(const SuccessCriteria& c, double survival_target) {
  std::string s;
  auto add = [&](const std::string& t) { s += (s.empty() ? "" : " ") + t; };
  if (c.stable_deployment) add("stable_deployment");
  if (c.tension_margin_min > 0) add(fmt::format("tension_margin>={:.10g}", c.tension_margin_min));
  if (!c.survival_off) add(fmt::format("survival.{}>={:.10g}", c.survival_model, c.survival_min.value_or(survival_target)));
  if (c.compliance) add("compliance");
  if (c.lifetime_min_days) add(fmt::format("lifetime_days>={:.10g}", *c.lifetime_min_days));
  return s.empty() ? "none" : s;
}

std::vector<std::pair<std::string, std::string>> success_flags(const SuccessCriteria& c, double survival_target,
                                                               const nlohmann::json& r) {
  std::vector<std::pair<std::string, std::string>> out;
  bool all = true, any = false;
  auto flag = [&](const std::string& name, bool ok) {
    out.emplace_back("success." + name, ok ? "1" : "0");
    all = all && ok;
    any = true;
  };
  auto number_at = [&](const char* ptr) -> std::optional<double> {
    const nlohmann::json::json_pointer p(ptr);
    if (!r.contains(p)) return std::nullopt;
    const auto& v = r.at(p);
    if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
    if (v.is_number()) return v.get<double>();
    return std::nullopt;
  };
  if (c.stable_deployment)
    if (auto v = number_at("/deployment/stable")) flag("stable_deployment", *v == 1);
  if (c.tension_margin_min > 0)
    if (auto v = number_at("/deployment/tension_margin")) flag("tension_margin", *v >= c.tension_margin_min);
  if (!c.survival_off) {
    const std::string ptr = "/survivability/" + c.survival_model + "/mission_survival";
    if (auto v = number_at(ptr.c_str())) flag("survival", *v >= c.survival_min.value_or(survival_target));
  }
  if (c.compliance && r.contains("lifetime") && r["lifetime"].contains("compliance") &&
      r["lifetime"]["compliance"].is_array() && !r["lifetime"]["compliance"].empty()) {
    bool pass = true;
    for (const auto& rule : r["lifetime"]["compliance"])
      pass = pass && rule.is_object() && rule.value("verdict", std::string()) == "PASS";
    flag("compliance", pass);
  }
  if (c.lifetime_min_days)
    if (auto v = number_at("/lifetime/lifetime_days")) flag("lifetime", *v >= *c.lifetime_min_days);
  if (any) out.emplace_back("success.all", all ? "1" : "0");
  return out;
}

}  // namespace dtes::cli
