// Parsing and validating the mission's /survivability section (settings); the physics is in survivability.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "dtes/error.hpp"
#include "dtes/survivability/survivability.hpp"

namespace dtes::survivability {

Settings parse_settings(JsonObject& section, const Common& common) {
  Settings s;
  s.strands = common.tether.strands;
  s.knots = common.tether.knots;
  s.length_m = common.deployed_length_m;
  // A number of days, or "until_reentry" (the CLI then takes the lifetime and the cut rate along the decay).
  const Doc days_doc{"mission duration in days, or \"until_reentry\": the mission lasts the orbital lifetime (needs "
                     "`/lifetime`; the lifetime analysis runs first) and the cut rate follows the decaying altitude, "
                     "exposure Λ = ∫₀^T λ(h(t)) dt with λ(h) from the debris module along the decay history of the "
                     "Findings' lifetime basis (the solar-cycle Monte Carlo's median case when the lifetime has one); "
                     "output `mission_days` (the lifetime used) and `exposure_basis`",
                     "required", "a number > 0 or \"until_reentry\""};
  section.document("mission_days", FieldType::any, days_doc);
  if (section.has("mission_days") && section.raw("mission_days").is_string()) {
    const auto v = section.raw("mission_days").get<std::string>();
    if (v != kUntilReentry)
      section.fail("mission_days", fmt::format("expected a number > 0 (days) or \"{}\", got \"{}\"", kUntilReentry, v));
    s.until_reentry = true;
  } else {
    s.mission_days = section.number("mission_days", Bound::positive(), days_doc);
  }
  s.period_days = section.number_or("period_days", 1.0, Bound::positive(), Doc{"the paper's period τ (q is per period; periods = T/τ, may be "
                                                                         "fractional)"});
  s.target = section.number_or("target", 0.9,
                               Bound::in_open(0, 1, "a number in (0, 1) (open interval)"),
                               Doc{"survival the knot sizing must meet over the mission"});
  if (auto q = section.optional_number("cuts_per_strand_per_day", Bound::non_negative(),
                                          Doc{"q: cuts on one strand of length L per day (at f = 1); given here, "
                                              "it overrides the debris module (the report says which)",
                                              "from `/debris` (run() refuses a mission with neither)"})) {
    s.cuts_per_strand_per_day = *q;
    s.q_source = section.path_of("cuts_per_strand_per_day");
  }
  s.common_cause_per_day = section.number_or("common_cause_per_day", 0.0, Bound::non_negative(),
                                             Doc{"other events severing all strands at once (knot hits and large "
                                                 "particles are added to it)"});
  s.knot_length_m = common.tether.knot_length_m;
  if (auto l = section.optional_number("large_particle_cuts_per_day", Bound::non_negative(),
                                          Doc{"particles ≥ the strand separation cutting both strands (f = 1); "
                                              "absent without `/debris`: 0, and the report says so",
                                              "from `/debris`, else 0"})) {
    s.large_particle_cuts_per_day = *l;
    s.large_particle_source = section.path_of("large_particle_cuts_per_day");
  }

  if (auto p = section.optional_object("cut_rate_profile", Doc{"piecewise-linear factor f on every rate, held at the last factor after the "
                                         "last time", "none (f = 1)"})) {
    s.cut_rate_profile.time_days = p->number_array("time_days", Bound::non_negative(), 1,
                                                     Doc{"times of the profile's points: from 0, strictly increasing"});
    s.cut_rate_profile.factor = p->number_array("factor", Bound::non_negative(), 1,
                                                  Doc{"the factor at each time (one per `time_days` entry)"});
    const auto& t = s.cut_rate_profile.time_days;
    if (s.cut_rate_profile.factor.size() != t.size())
      p->fail("factor", fmt::format("expected {} numbers (one per /time_days entry), got {}", t.size(),
                                    s.cut_rate_profile.factor.size()));
    // fail() escapes '/' in keys, so array elements get their pointer here.
    if (t.front() != 0.0)
      throw InputError(fmt::format("{}/0: the profile must start at 0 days", p->path_of("time_days")));
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1]))
        throw InputError(fmt::format("{}/{}: times must be strictly increasing", p->path_of("time_days"), i));
    p->finish();
    if (s.until_reentry)
      section.fail("cut_rate_profile", fmt::format("not with mission_days = \"{}\": the cut rate then follows the "
                                                   "decaying altitude (remove the profile)", kUntilReentry));
  }

  if (auto mc = section.optional_object("monte_carlo", Doc{"the Monte Carlo of the knotted tether (every cut drawn; its work is "
                                                           "bounded: module README, Monte Carlo limits)", "100000 trials"})) {
    s.monte_carlo.trials = mc->integer_or("trials", s.monte_carlo.trials, 0, 10'000'000'000LL,
                                         Doc{"Monte Carlo trials, at least 2 (one has no spread); 0: not run (closed "
                                             "forms only); the expected work is bounded (an error says how many "
                                             "trials fit)"});
    // One trial is a survival of 0 or 1 with a standard error of 0: the report said "0 % ± 0 %".
    if (s.monte_carlo.trials == 1)
      mc->fail("trials", "1 trial has no spread (its standard error is 0, whatever the survival): give at least 2, or "
                         "0 to skip the Monte Carlo");
    s.monte_carlo.trials_path = mc->path_of("trials");
    s.monte_carlo.seed = static_cast<std::uint64_t>(
        mc->integer_or("seed", static_cast<long long>(s.monte_carlo.seed), 0, std::numeric_limits<long long>::max(),
                       Doc{"seed (same seed → same result on any thread count)"}));
    const std::vector<std::string> spacings(kKnotSpacingNames.begin(), kKnotSpacingNames.end());
    const std::string spacing = mc->choice_or("knot_spacing", spacings, spacings[0],
                                                  Doc{"`random`: knots at independent uniform positions (n ≤ 10⁷)"});
    s.monte_carlo.knot_spacing =
        static_cast<KnotSpacing>(std::find(spacings.begin(), spacings.end(), spacing) - spacings.begin());
    if (s.monte_carlo.knot_spacing == KnotSpacing::random && s.knots > kMaxRandomLayoutKnots)
      mc->fail("knot_spacing", fmt::format("\"random\" stores every knot position; /tether/knots = {} exceeds {}",
                                           s.knots, kMaxRandomLayoutKnots));
    mc->finish();
  } else {
    s.monte_carlo.trials_path = section.path_of("monte_carlo") + "/trials";
  }
  // μ ≥ 0, so without a cut rate yet this still bounds the trials; run() checks again with the rate it is given.
  const double mu =
      s.cuts_per_strand_per_day ? *s.cuts_per_strand_per_day * s.cut_rate_profile.integral(s.mission_days) : 0.0;
  check_monte_carlo_work(s.monte_carlo.trials, mu, s.strands, s.monte_carlo.trials_path);
  section.finish();
  return s;
}

}  // namespace dtes::survivability
