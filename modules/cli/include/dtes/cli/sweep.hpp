#pragma once
// Trade studies: a grid over numeric mission fields by JSON pointer, each point run through the chosen analyses,
// one CSV row per point. Shards (--shard K/N) take the interleaved points i with i % N == K-1; merge() joins shard
// CSVs into exactly the file a single run writes.
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dtes/cli/mission.hpp"

namespace dtes::cli {

struct Axis {
  std::string pointer;          // e.g. /tether/diameter_m
  std::vector<double> values;
};
// "PTR=FROM:TO:N" (N points, linear; "log:FROM:TO:N" for geometric), or "PTR=a,b,c" / "PTR=[a,b,c]".
Axis parse_axis(const std::string& spec);

// A trade-study file (schema "dtes-sweep/1"): the mission it varies (relative to the file), its --vary and --set
// strings and the analyses to run. nullopt when `doc` is not such a file; InputError naming FILE and the path.
struct TradeStudy {
  std::string mission_file;
  std::vector<std::string> vary, set, analyses;
};
inline constexpr const char* kSweepSchema = "dtes-sweep/1";
std::optional<TradeStudy> read_trade_study(const nlohmann::json& doc, const std::string& file);

struct SweepSpec {
  std::vector<Axis> axes;                 // cartesian product, first axis varies slowest
  std::vector<Analysis> analyses;         // empty: all the mission describes
  unsigned shard_index = 1, shard_count = 1;  // 1-based K of N
  unsigned threads = 0;
};
void parse_shard(const std::string& spec, SweepSpec& s);  // "K/N"

struct SweepTable {
  std::vector<std::string> columns;       // "point", inputs, then figures ("deployment.max_tension_N", ...)
  std::vector<std::vector<std::string>> rows;
};

std::size_t grid_size(const SweepSpec& s);
// Runs the points of this shard. Every point is validated before any runs (InputError names the point and path).
SweepTable run_sweep(const nlohmann::json& base, const std::string& source, const std::string& mission_dir,
                     const SweepSpec& s, const std::function<void(std::size_t, std::size_t)>& progress = {});
std::string to_csv(const SweepTable& t);
SweepTable parse_sweep_csv(const std::string& text, const std::string& name);
SweepTable merge(const std::vector<SweepTable>& shards);  // InputError on mismatched headers / missing points
report::Section sweep_section(const SweepSpec& s, const SweepTable& t);

}  // namespace dtes::cli
