// The sweep's inputs: a trade-study file, a --vary axis, a --shard (split from sweep.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/input_wording.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/study_mission.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli {

namespace {

// A refusal of the axis `spec`, named as its caller gave it (--vary SPEC, or vary["PTR"] in Python).
InputError axis_error(const std::string& spec, const std::string& why) {
  return InputError(wording::entry(wording::Input::vary, spec), "", why);
}

double number_or_throw(const std::string& token, const std::string& spec) {
  double v;
  if (!io::parse_number(token, v) || !std::isfinite(v))
    throw axis_error(spec, fmt::format("\"{}\" is not a number", token));
  return v;
}

}  // namespace

std::optional<TradeStudy> read_trade_study(const nlohmann::json& doc, const std::string& file) {
  if (!doc.is_object() || !doc.contains("schema") || doc["schema"] != kSweepSchema) return std::nullopt;
  try {
    JsonObject t(doc, "");
    TradeStudy ts;
    t.string("schema", Doc{"the file's format: \"dtes-sweep/1\""});
    ts.mission_file = study_mission_file(t, file);
    const Doc vary{"grid axes, each \"/json/pointer=FROM:TO:N\" (log:FROM:TO:N geometric) or \"/pointer=a,b,c\"",
                   "required unless `sample` is given"};
    // An empty list is no grid: said as such (the reader's "at least 1 strings, got an array" did not say why).
    if (t.has("vary") && doc["vary"].is_array() && doc["vary"].empty())
      throw InputError::at_pointer("/vary", "an empty list has no grid axis: give at least one "
                                            "\"/pointer=FROM:TO:N\" (or \"/pointer=[a,b,c]\"), or leave vary out of a "
                                            "dispersion (one with `sample` and `samples`)");
    ts.vary = t.has("vary") || !t.has("sample") ? t.string_array("vary", vary) : std::vector<std::string>{};
    if (t.has("sample"))
      ts.sample = t.string_array("sample", Doc{"dispersion inputs, each \"/pointer=normal:MEAN:SD\" (lognormal, "
                                               "uniform, triangular:A:MODE:B, choice:[a,b,c])"});
    if (t.has("samples")) {
      // 0 or 1 said with the reason (the reader's range alone does not give it); the range stays the schema's.
      if (const auto& n = doc["samples"]; n.is_number_integer() && n.get<long long>() >= 0 &&
                                          n.get<long long>() < static_cast<long long>(kMinSamples))
        throw InputError::at_pointer("/samples", fmt::format("{}: {}", n.get<long long>(), kMinSamplesWhy));
      ts.samples = static_cast<std::size_t>(
          t.integer("samples", kMinSamples, kMaxSamples, Doc{"Monte Carlo draws of `sample` (at least 2)"}));
    }
    if (t.has("seed"))
      ts.seed = static_cast<std::uint64_t>(
          t.integer("seed", 0, static_cast<long long>(kMaxSeed), Doc{"seed of the draws"}));
    if (t.has("design"))
      ts.design = t.choice("design", {"mc", "lhs"}, Doc{"plain Monte Carlo or Latin hypercube draws", "mc"});
    if (t.has("success"))
      ts.success = parse_success(t.raw("success", Doc{"what makes a drawn point a success (the success fraction)"}),
                                 file);
    if (t.has("set")) ts.set = t.string_array("set", 0, Doc{"\"/json/pointer=VALUE\" changes to the mission"});
    if (t.has("columns")) ts.columns = t.string_array("columns", Doc{"result columns of the CSV (sweep column names)"});
    if (t.has("analyses")) ts.analyses = t.string_array("analyses", Doc{"analyses to run (default: every present one)"});
    t.string_or("description", "", Doc{"what the study is for (not read otherwise)"});
    t.finish();
    return ts;
  } catch (const InputError& e) {
    throw e.in_source(file);  // the JSON paths are of the trade-study file
  }
}

Axis parse_axis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || spec[0] != '/')
    throw axis_error(spec, wording::pick("expected /json/pointer=FROM:TO:N or /json/pointer=a,b,c",
                                         "expected a JSON pointer as the key (\"/section/field\", e.g. "
                                         "\"/tether/diameter_m\")"));
  // The spec is written into the CSV's "# vary" line: one line, printable.
  for (unsigned char c : spec)
    if (c < 0x20 || c == 0x7f)
      throw InputError(wording::name(wording::Input::vary), "",
                       fmt::format("a control character in \"{}\"", spec.substr(0, eq)));
  Axis a;
  a.pointer = spec.substr(0, eq);
  if (!is_json_pointer(a.pointer))
    throw axis_error(spec, not_a_json_pointer(a.pointer));
  std::string rhs = spec.substr(eq + 1);
  if (!rhs.empty() && rhs.front() == '[' && rhs.back() == ']') rhs = rhs.substr(1, rhs.size() - 2);
  if (rhs.find(':') != std::string::npos) {
    bool geometric = false;
    if (rhs.rfind("log:", 0) == 0) { geometric = true; rhs = rhs.substr(4); }
    auto parts = detail::split_fields(rhs, ':');
    if (parts.size() != 3) throw axis_error(spec, "expected FROM:TO:N");
    const double from = number_or_throw(parts[0], spec), to = number_or_throw(parts[1], spec);
    const double nd = number_or_throw(parts[2], spec);
    if (nd < 1 || nd != std::floor(nd) || nd > 1e6)
      throw axis_error(spec, "N must be an integer in [1, 1000000]");
    if (geometric && (from <= 0 || to <= 0))
      throw axis_error(spec, "log spacing needs FROM, TO > 0");
    // N = 1 would drop TO, and FROM = TO repeat one point N times: both say something else than was meant.
    if (nd == 1 && from != to)
      throw axis_error(spec, fmt::format("N = 1 gives FROM alone (TO would be dropped): write {}, or N ≥ 2",
                                         wording::pick("/pointer=FROM", "[FROM]")));
    if (nd > 1 && from == to)
      throw axis_error(spec,
                       fmt::format("FROM = TO gives {} identical points: give different ends, or N = 1", parts[2]));
    const auto n = static_cast<std::size_t>(nd);
    // Whole ends a whole number of steps apart: whole points, exactly (from + (to − from)·i/(N − 1) gave
    // 7369.000000000001 for 1000:99967:3000, which an integer field such as /tether/knots refuses).
    const double span = to - from, steps = static_cast<double>(n - 1);
    const bool whole_steps = !geometric && n > 1 && from == std::floor(from) && to == std::floor(to) &&
                             std::abs(from) < 9e15 && std::abs(to) < 9e15 && std::fmod(span, steps) == 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / steps;
      a.values.push_back(whole_steps ? from + static_cast<double>(i) * (span / steps)
                         : geometric ? from * std::pow(to / from, f)
                                     : from + span * f);
    }
  } else {
    for (const auto& tok : detail::split_fields(rhs, ',')) {
      const double v = number_or_throw(tok, spec);
      // A value listed twice runs the same point twice, as FROM = TO above would.
      if (std::find(a.values.begin(), a.values.end(), v) != a.values.end())
        throw axis_error(spec, fmt::format("{} is listed twice (each value is one point of the axis)", tok));
      a.values.push_back(v);
    }
  }
  if (a.values.empty()) throw axis_error(spec, "no values");
  return a;
}

void parse_shard(const std::string& spec, SweepSpec& s) {
  const auto slash = spec.find('/');
  std::uint64_t k = 0, n = 0;
  if (slash == std::string::npos || !detail::parse_count(spec.substr(0, slash), kMaxShardCount, k) ||
      !detail::parse_count(spec.substr(slash + 1), kMaxShardCount, n) || k < 1 || k > n)
    throw InputError(fmt::format("--shard {}: expected K/N with 1 <= K <= N <= {}", spec, kMaxShardCount));
  s.shard_index = static_cast<unsigned>(k);
  s.shard_count = static_cast<unsigned>(n);
}

}  // namespace dtes::cli
