// Compute only what is asked (issue #24 item 1): a sweep, a dispersion or an optimization asks each analysis for the
// outputs its columns, flags, objectives and constraints read; the numbers it keeps are those of the full run.
#include <gtest/gtest.h>

#include <cmath>

#include "dtes/cli/registry.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/decay.hpp"
#include "dtes/lifetime/lifetime.hpp"

using namespace dtes::cli;
using dtes::apply_override;
namespace lt = dtes::lifetime;

namespace {

const std::string kBaseline = std::string(DTES_SOURCE_DIR) + "/mission_configs/dtes_baseline.json";
const std::string kDir = std::string(DTES_SOURCE_DIR) + "/mission_configs";

// The baseline on station at 20 km without a deployment run, with `cases` solar-cycle cases and `sets` on top.
nlohmann::json baseline(int cases, const std::vector<std::string>& sets = {}) {
  nlohmann::json doc = dtes::read_json_file(kBaseline);
  for (const char* s : {"/deployment=null", "/tether/length_m=20000", "/survivability/monte_carlo/trials=0"})
    apply_override(doc, s);
  apply_override(doc, cases > 0 ? "/lifetime/monte_carlo/cases=" + std::to_string(cases) : "/lifetime/monte_carlo=null");
  for (const auto& s : sets) apply_override(doc, s);
  return doc;
}

Mission mission(const nlohmann::json& doc) { return parse_mission(doc, kBaseline, kDir); }

}  // namespace

TEST(Requests, SweepOfDeploymentColumnsRunsNoLifetimeDecay) {
  nlohmann::json doc = dtes::read_json_file(kBaseline);
  apply_override(doc, "/deployment/stability=null");
  SweepSpec s;
  s.axes = {parse_axis("/tether/diameter_m=1e-4,2e-4")};
  s.columns = {"deployment.max_tension_N"};
  s.context.threads = 1;
  const std::uint64_t before = lt::decays_started();
  const SweepTable t = run_sweep(doc, kBaseline, kDir, s);
  EXPECT_EQ(lt::decays_started(), before) << "the lifetime ran for a sweep that reads only deployment columns";
  EXPECT_EQ(t.columns, (std::vector<std::string>{"point", "/tether/diameter_m", "deployment.max_tension_N"}));
  ASSERT_EQ(t.rows.size(), 2u);
  // The kept column is the deployment's own number at that diameter (a full run of point 1 gives the same cell).
  Mission m = mission([&] { auto d = doc; apply_override(d, "/tether/diameter_m=0.0002"); return d; }());
  const PointResults full = run_point(m, {Analysis::deployment}, {});
  for (const auto& [k, v] : full.cells)
    if (k == "deployment.max_tension_N") {
      EXPECT_EQ(t.rows[1][2], v);
    }
  EXPECT_THROW(analyses_of_columns({"nosuch.column"}), dtes::InputError);
  s.columns = {"deployment.no_such_result"};
  EXPECT_THROW(run_sweep(doc, kBaseline, kDir, s), dtes::InputError);
}

TEST(Requests, EverySweepColumnIsTheFullRunsAndFewerDecays) {
  // The sweep's request (every column) against `dtes lifetime`'s (everything): the same cells, byte for byte.
  const nlohmann::json doc = baseline(8);
  Mission everything = mission(doc), columns = mission(doc);
  request_outputs(columns, {{}, true});
  const std::vector<Analysis> which{Analysis::debris, Analysis::survivability, Analysis::lifetime};
  std::uint64_t n0 = lt::decays_started();
  const PointResults full = run_point(everything, which, {});
  const std::uint64_t full_decays = lt::decays_started() - n0;
  n0 = lt::decays_started();
  const PointResults kept = run_point(columns, which, {});
  const std::uint64_t kept_decays = lt::decays_started() - n0;
  EXPECT_EQ(kept.cells, full.cells);
  // Left out: by length (6), the bands (4 × 7), the paper comparison (16) and the large-object collisions' two piece
  // decays with histories (an array: no column); the worst case runs alone (1).
  EXPECT_EQ(full_decays - kept_decays, 6u + 28u + 16u + 2u - 1u);
  EXPECT_FALSE(kept.results["lifetime"].contains("large_object_collisions"));
  EXPECT_FALSE(kept.results["lifetime"].contains("paper_comparison"));
  EXPECT_FALSE(kept.results["lifetime"].contains("bands"));
  EXPECT_TRUE(kept.results["lifetime"].contains("severed"));
}

TEST(Requests, VerdictsAloneReuseTheMonteCarloCases) {
  // An optimization constraining the FCC verdict: the verdicts on the Monte Carlo basis are the percentile of the
  // intact decays, which are the Monte Carlo's own cases: history (1) + the chosen short-term level (1) + 8 cases.
  const nlohmann::json doc = baseline(8);
  Mission full = mission(doc), verdicts = mission(doc);
  request_outputs(verdicts, {{"/lifetime/compliance/0/verdict"}, false});
  EXPECT_EQ(verdicts.lifetime->outputs, lt::outputs_for({"compliance"}));
  const auto a = lt::run(*full.lifetime, full.common);
  const std::uint64_t n0 = lt::decays_started();
  const auto b = lt::run(*verdicts.lifetime, verdicts.common);
  EXPECT_EQ(lt::decays_started() - n0, 10u);
  ASSERT_EQ(a.compliance.size(), b.compliance.size());
  for (std::size_t k = 0; k < a.compliance.size(); ++k) {
    EXPECT_EQ(a.compliance[k].decay_unix_s, b.compliance[k].decay_unix_s);
    EXPECT_EQ(a.compliance[k].basis, b.compliance[k].basis);
    EXPECT_EQ(a.compliance[k].pass, b.compliance[k].pass);
  }
  EXPECT_TRUE(b.severed.draws.empty());
  const nlohmann::json j = lt::to_json(b);
  EXPECT_FALSE(j.contains("severed"));
  EXPECT_FALSE(j.contains("compliance_matrix"));
  EXPECT_EQ(j["lifetime_days"], lt::to_json(a)["lifetime_days"]);
}

TEST(Requests, PaperComparisonOnlyForThePapersCase) {
  // The paper's 450 d / 60 d belong to the mission that says it is the paper's case (/reference_case "AAS 97-406",
  // Common::is_paper_case): 2 lengths × 4 levels × (mission's strands, one strand) = 16 decays, else none.
  nlohmann::json doc = baseline(0, {"/lifetime/compliance={\"basis\": \"nominal\"}"});
  const Mission paper = mission(doc);
  std::uint64_t n0 = lt::decays_started();
  const nlohmann::json with = lt::to_json(lt::run(*paper.lifetime, paper.common));
  const std::uint64_t paper_decays = lt::decays_started() - n0;
  ASSERT_TRUE(with.contains("paper_comparison"));
  ASSERT_EQ(with["paper_comparison"].size(), 2u);
  EXPECT_EQ(with["paper_comparison"][0]["paper_days"], 450);
  doc.erase("reference_case");
  const Mission own = mission(doc);
  n0 = lt::decays_started();
  const nlohmann::json without = lt::to_json(lt::run(*own.lifetime, own.common));
  EXPECT_EQ(paper_decays - (lt::decays_started() - n0), 16u);
  EXPECT_FALSE(without.contains("paper_comparison"));
  EXPECT_EQ(without["lifetime_days"], with["lifetime_days"]);
}

TEST(Requests, NominalBasisReusesTheHistoryDecay) {
  // A dispersion sample's lifetime (mission_configs/dispersion_baseline.json: one constant-F10.7 atmosphere, the
  // nominal compliance basis): the severed draw's intact decay has the history's inputs, so the history's decay is
  // reused, not run again. History (1) + worst case (1) + the two pieces (2); no large-object flux asked for.
  const nlohmann::json doc =
      baseline(0, {"/lifetime/tether_lengths_m=[20000]", "/lifetime/atmosphere={\"kind\": \"f107\", \"f107_sfu\": 150}",
                   "/lifetime/compliance={\"basis\": \"nominal\"}"});
  Mission m = mission(doc);
  request_outputs(m, {{}, true});
  const std::uint64_t n0 = lt::decays_started();
  const lt::Result r = lt::run(*m.lifetime, m.common);
  EXPECT_EQ(lt::decays_started() - n0, 4u);
  ASSERT_EQ(r.severed.intact_decays.size(), 1u);
  ASSERT_EQ(r.severed.draws.size(), 1u);
  // The draw is the one run_severed gives when it runs the intact decay itself, to the bit.
  const lt::SeveredResult own = lt::run_severed(*m.lifetime, m.common,
                                                {{lt::long_term_spec(*m.lifetime), std::nan("")}}, 1, {}, "", 0.5);
  EXPECT_EQ(own.intact_decays[0].time_s, r.severed.intact_decays[0].time_s);
  EXPECT_EQ(own.intact_decays[0].cm_altitude_m, r.severed.intact_decays[0].cm_altitude_m);
  EXPECT_EQ(own.draws[0].intact_days, r.severed.draws[0].intact_days);
  for (int p = 0; p < 2; ++p) EXPECT_EQ(own.draws[0].piece_days[p], r.severed.draws[0].piece_days[p]);
  EXPECT_EQ(r.severed.draws[0].intact_days, r.time_days.back());
}
