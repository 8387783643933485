#pragma once
// Dispersion studies: Monte Carlo over uncertain mission inputs, run by the sweep engine (one CSV row per sample),
// then summarised (mean, standard deviation, 5/50/95 % quantiles with their sampling error, Spearman sensitivities,
// mission-success probabilities with Wilson intervals).
//
// Reproducibility: the uniform variate of sample j, input k is a pure function of (seed, j, k) (SplitMix64 chained
// over the three), and a Latin-hypercube stratum is the j-th entry of a permutation seeded by (seed, k) alone. No
// value depends on the shard, the thread count or which other samples run, so shards merge to the single run's bytes.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dtes/cli/proportion.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/report.hpp"

namespace dtes::cli {

struct SweepTable;
struct SweepSpec;

// ---- Distributions ---------------------------------------------------------------------------------------------
// "normal:MU:SIGMA", "lognormal:MEDIAN:FACTOR" (X = median·factor^Z, Z standard normal: FACTOR is the geometric
// standard deviation, so median/factor … median·factor holds 68 %), "uniform:A:B", "triangular:A:MODE:B",
// "choice:[a,b,c]" (equally likely values).
enum class DistributionKind { normal, lognormal, uniform, triangular, choice };
struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  std::vector<double> parameters;  // as written (choice: the values)
  double quantile(double u) const;  // inverse CDF at u in (0, 1)
  double mean() const;               // closed forms, for tests and the report
  double median() const { return quantile(0.5); }
};
double standard_normal_quantile(double u);  // Φ⁻¹(u), Acklam's rational approximation + one Halley step (≈1e-15)

struct DispersedInput {
  std::string pointer;  // /tether/diameter_m
  Distribution distribution;
  std::string spec;     // PTR=DIST as given (the CSV's "# sample" line)
};
DispersedInput parse_dispersed_input(const std::string& spec);  // InputError "--sample SPEC: ..." on bad input

enum class SampleDesignKind { monte_carlo, latin_hypercube };
SampleDesignKind parse_design(const std::string& name);        // "mc" | "lhs"
std::string design_name(SampleDesignKind d);                   // "mc" | "lhs"

struct SampleDesign {
  std::vector<DispersedInput> inputs;
  std::size_t samples = 0;  // 0: no dispersion (a plain grid)
  std::uint64_t seed = 1;
  SampleDesignKind design = SampleDesignKind::monte_carlo;
  bool active() const { return samples > 0; }
};
inline constexpr std::size_t kMaxSamples = 10'000'000;
// One sample has no spread: its standard deviation and every quantile interval are undefined, so a dispersion
// (--samples, a trade file's /samples, Python's samples) takes at least two.
inline constexpr std::size_t kMinSamples = 2;
inline constexpr const char* kMinSamplesWhy =
    "a dispersion needs at least 2 samples: one sample has no spread (no standard deviation, no percentile "
    "interval)";

// The values of every sample: value(j, k) is input k's value in sample j, rounded to the CSV's 10 significant
// digits (the mission runs with exactly the value the CSV shows, so a row can be rerun with --set).
class SamplePlan {
 public:
  explicit SamplePlan(const SampleDesign& d);
  double uniform(std::size_t j, std::size_t k) const;  // the design's u in (0, 1)
  double value(std::size_t j, std::size_t k) const;
 private:
  const SampleDesign* d_;
  std::vector<std::vector<std::uint32_t>> strata_;  // LHS: strata_[k][j], a permutation of 0..N-1
};
// Input k's variate from the stream of (seed, sample j, input k): uniform on (0, 1), 53 bits.
double sample_uniform(std::uint64_t seed, std::size_t j, std::size_t k, std::uint64_t stream = 0);

// ---- Mission success -------------------------------------------------------------------------------------------
// Each criterion is a per-sample flag column "success.<name>" (1/0; empty where its analysis did not run).
struct SuccessCriteria {
  bool stable_deployment = true;          // deployment.stable = 1 (the paper's reel-out criterion)
  double tension_margin_min = 2;          // deployment.tension_margin ≥ this (breaking load / max tension); 0: off
  std::optional<double> survival_min;     // ≥ this; none → the mission's /survivability/target
  bool survival_off = false;              // "survival_min": null
  std::string survival_model = "accumulating";  // survivability.<model>.mission_survival: accumulating | per_period | monte_carlo
  bool compliance = true;                 // every lifetime.compliance rule PASS (when the lifetime module gives it)
  std::optional<double> lifetime_min_days;  // lifetime.lifetime_days ≥ this (the orbit outlives the mission)
};
// The trade file's "success" object (keys as the struct); InputError naming /success/KEY.
SuccessCriteria parse_success(const nlohmann::json& j, const std::string& file);
std::string describe(const SuccessCriteria& c, double survival_target);  // canonical text: fingerprint, "# success"
// The flags of one sample from its results document ({"deployment": {...}, ...}); "success.all" is the AND of the
// criteria evaluated (empty when none could be).
std::vector<std::pair<std::string, std::string>> success_flags(const SuccessCriteria& c, double survival_target,
                                                               const nlohmann::json& results);

// ---- Statistics ------------------------------------------------------------------------------------------------
// Hyndman & Fan type 7 (linear between order statistics; NumPy's and R's default) on sorted data.
double quantile_sorted(const std::vector<double>& sorted, double p);
// Distribution-free 95 % interval for the p-quantile: the order statistics x_(l), x_(u) with
// l, u = np ∓ 1.96·√(np(1−p)) rounded outward (binomial count of samples below the true quantile, normal
// approximation; Conover, Practical Nonparametric Statistics, 3rd ed., §3.2). Conservative under LHS.
struct QuantileEstimate { double p, value, low, high; };
QuantileEstimate quantile_estimate(const std::vector<double>& sorted, double p);
// Spearman's ρ: Pearson correlation of the ranks (ties get their average rank); NaN when either column is constant.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

// summary.json of a dispersion sweep, from the table alone (so a merge of shards writes the same bytes).
// One group per grid point of --vary (one group without --vary).
nlohmann::json dispersion_summary(const SweepTable& t);
// The same summary built a row at a time, rows in point order (a grid point's rows together, as every sweep CSV has
// them), holding at most kSummaryExactRows rows of one grid point (issue #28 item 8). Up to that many samples per
// grid point every number is as dispersion_summary computes it from the whole table; beyond, n, mean (compensated
// sum), sd (Welford), min, max and the success counts are still over every sample, while the quantiles with their
// intervals, the percentiles and the Spearman ρ are of the first kSummaryExactRows samples ("quantile_rows" says so): an i.i.d.
// sample of the same distribution under mc, a random subset of the strata under lhs (index order is independent
// of the values), so the order-statistic intervals remain valid, only wider than the full sample's.
inline constexpr std::size_t kSummaryExactRows = 100'000;
class DispersionSummaryBuilder {
 public:
  explicit DispersionSummaryBuilder(const SweepTable& header);  // its header fields and columns (rows unused)
  ~DispersionSummaryBuilder();
  void add(const std::vector<std::string>& row);                // the cells under header.columns
  nlohmann::json finish();
  struct Column;  // one column's accumulators in the current grid point

 private:
  void close_group();
  nlohmann::json out_, groups_ = nlohmann::json::array();
  std::vector<std::string> columns_, input_order_;
  std::set<std::string> headline_;  // headline_sweep_columns(): their percentiles 0..100 % too (the CDF figures)
  std::vector<bool> is_axis_, is_input_;
  std::size_t samples_ = 0, group_ = 0, group_rows_ = 0;
  bool beyond_exact_ = false;
  std::vector<Column> acc_;
};
// Where the summary of the CSV `csv` goes: FILE.csv -> FILE.summary.json beside it; none when `csv` is a device
// (--out /dev/null: there is no "beside").
std::optional<std::filesystem::path> summary_path_for(const std::string& csv);
// The headline result columns every analysis names (AnalysisDescriptor::sweep_columns, registry order).
std::vector<std::string> headline_sweep_columns();
// A study's headline column's notes (AnalysisDescriptor::column_notes: its basis, its limits) for the study's
// figures: the swept mission's own, and whether the missions of its points (every grid point up to 1024, and the
// first 16 samples of a dispersion's first grid point) differ from them in the basis or in the limits.
struct StudyColumnNotes {
  ColumnNotes notes;
  bool basis_varies = false, limits_vary = false;
};
using StudyNotes = std::map<std::string, StudyColumnNotes>;
// `mission`: the swept mission's document (after --set), read from `source` in `mission_dir` (study_notes.cpp).
StudyNotes study_notes(const nlohmann::json& mission, const std::string& source, const std::string& mission_dir,
                       const SweepSpec& spec);
// The sweep report's dispersion section: statistics of the headline columns, success, tornado figures; `notes`
// mark their limits on the distributions (the disposal limits on the lifetime's).
report::Section dispersion_section(const nlohmann::json& summary, const std::vector<std::string>& headline_columns,
                                   const StudyNotes& notes = {});
// The study's report as `dtes sweep … --report DIR` writes it: a grid's section, or for a dispersion (`summary`, its
// dispersion_summary) the dispersion's section (its grid is in there). `mission`: the swept mission's document,
// `name` its /name, `notes` its study_notes.
report::Document study_report(const SweepSpec& spec, const SweepTable& t, const nlohmann::json& mission,
                              const std::string& name, const nlohmann::json* summary, const StudyNotes& notes = {});

}  // namespace dtes::cli
