// table (laws/table.hpp): its rows, inline or from a CSV file (every error names its JSON path or file:line), and
// its pieces.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "dtes/deployment/law.hpp"
#include "dtes/io.hpp"
#include "dtes/mission_common.hpp"
#include "settings_detail.hpp"

namespace dtes::deployment {

namespace {

const Doc kTableDoc{"[[t_s, exit_velocity_m_s], ...]: first time 0, times increasing, velocities ≥ 0, last "
                    "velocity 0; linear interpolation, l₀ integrated exactly",
                    "this or `file`", "an array of [t_s, v_m_s] pairs"};
const Doc kFileDoc{"CSV with columns `t_s`, `exit_velocity_m_s`, relative to the mission's directory (errors name "
                   "FILE:LINE)",
                   "this or `table`"};
const Doc kScaledLengthDoc{"scale every row's exit velocity by one factor so that l₀ reaches this length at the "
                           "last row (the rows then give the profile's shape and duration, this its length: a "
                           "reconstructed reference whose shape is sampled keeps the flight's length and time)",
                           "the rows' own integral"};

// l₀ paid out over row i's linear piece: the exact integral of the interpolated exit velocity.
double piece_length_m(const std::vector<double>& t, const std::vector<double>& v, std::size_t i) {
  return 0.5 * (v[i] + v[i + 1]) * (t[i + 1] - t[i]);
}

// The rows' exit velocities times one factor, so that l₀ = l_init + ∫v dt ends at `final_length_m` (the rows keep
// their times: the shape and the duration stay, the speed scales).
void scale_to_final_length(JsonObject& o, double final_length_m, TableLaw& law) {
  const std::vector<double>& t = law.time_s;
  std::vector<double>& v = law.exit_velocity_m_s;
  double paid_out = 0;  // the rows' own ∫v dt (exact on the linear pieces)
  for (std::size_t i = 0; i + 1 < t.size(); ++i) paid_out += piece_length_m(t, v, i);
  if (!(final_length_m > law.initial_length_m))
    o.fail("final_length_m", fmt::format("{} m is not beyond the initial length {} m", final_length_m,
                                         law.initial_length_m));
  if (!(paid_out > 0))
    o.fail("final_length_m", "the rows pay out nothing (every exit velocity 0): there is no shape to scale");
  const double factor = (final_length_m - law.initial_length_m) / paid_out;
  for (double& vi : v) {
    vi *= factor;
    if (!std::isfinite(vi))  // rows paying out next to nothing, scaled past the largest number
      o.fail("final_length_m", fmt::format("scaling the rows' {} m to {} m overflows their exit velocities",
                                           paid_out, final_length_m - law.initial_length_m));
  }
}

// A tabulated law's rows: times from 0, increasing; exit velocities finite, ≥ 0, ending at 0. `where` names each row
// (its JSON path, or its file:line).
void check_law_rows(const std::vector<double>& t, const std::vector<double>& v, const std::vector<std::string>& where) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i == 0 && t[0] != 0.0) throw InputError(where[0] + ": the first time must be 0 (start of deployment)");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw InputError(fmt::format("{}: time {} s is not after the previous row's {} s (times must increase)",
                                   where[i], t[i], t[i - 1]));
    if (!(v[i] >= 0) || !std::isfinite(v[i]))
      throw InputError(fmt::format("{}: exit velocity {} m/s must be >= 0", where[i], v[i]));
  }
  if (v.back() != 0.0)
    throw InputError(fmt::format("{}: the last exit velocity must be 0 (the deployment must stop)", where.back()));
}

void read_inline_rows(JsonObject& o, TableLaw& law) {
  std::vector<std::string> where;  // each row's JSON path
  const nlohmann::json& tab = o.raw("table", kTableDoc);
  if (!tab.is_array() || tab.size() < 2)
    o.fail("table", fmt::format("expected an array of at least 2 [t_s, exit_velocity_m_s] pairs, got {}",
                                describe(tab)));
  for (std::size_t i = 0; i < tab.size(); ++i) {
    const auto& row = tab[i];
    where.push_back(fmt::format("{}/{}", o.path_of("table"), i));
    if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number())
      throw InputError(fmt::format("{}: expected [t_s, exit_velocity_m_s], got {}", where.back(), describe(row)));
    law.time_s.push_back(row[0].get<double>());
    law.exit_velocity_m_s.push_back(row[1].get<double>());
  }
  check_law_rows(law.time_s, law.exit_velocity_m_s, where);
}

// Every error in the file names the field that points at it and the file's line ("/deployment/law/file:
// law.csv:4: ..."), as the flux tables' errors do.
void read_file_rows(JsonObject& o, const std::string& mission_dir, TableLaw& law) {
  const std::string file = o.string("file", kFileDoc);
  try {
    const std::string full = resolve_path(mission_dir, file);
    const io::NumericTable tab = io::read_csv_table(full);
    law.time_s = tab.column(tab.column_index("t_s"));
    law.exit_velocity_m_s = tab.column(tab.column_index("exit_velocity_m_s"));
    std::vector<std::string> where;  // each row's file:line
    for (std::size_t i = 0; i < law.time_s.size(); ++i) where.push_back(fmt::format("{}:{}", full, tab.line_of_row[i]));
    if (law.time_s.size() < 2)
      throw InputError(fmt::format("{}: expected at least 2 rows, found {}", full, law.time_s.size()));
    check_law_rows(law.time_s, law.exit_velocity_m_s, where);
  } catch (const InputError& e) {
    o.fail("file", fmt::format("\"{}\": {}", file, e.what()));
  }
}

}  // namespace

TableLaw TableLaw::parse(JsonObject& o, const LawContext& ctx) {
  TableLaw law;
  law.initial_length_m = ctx.initial_length_m;
  o.document("file", FieldType::string, kFileDoc);  // read only when given: documented either way
  if (o.has("table") == o.has("file"))
    o.fail(o.has("table") ? "file" : "table", "give exactly one of \"table\" (inline [[t_s, v_m_s], ...]) or \"file\"");
  if (o.has("table"))
    read_inline_rows(o, law);
  else
    read_file_rows(o, ctx.mission_dir, law);
  if (const auto lf = o.optional_number("final_length_m", Bound::positive(), kScaledLengthDoc))
    scale_to_final_length(o, *lf, law);
  return law;
}

LawPhases TableLaw::phases() const {
  const std::vector<double>& t = time_s;
  const std::vector<double>& v = exit_velocity_m_s;
  if (t.size() != v.size() || t.size() < 2 || t.front() != 0.0 || v.back() != 0.0 || !(initial_length_m > 0))
    throw std::invalid_argument("table law: need >= 2 rows, t[0] = 0, last exit velocity 0, l_init > 0");
  for (std::size_t i = 0; i < t.size(); ++i)
    if ((i > 0 && !(t[i] > t[i - 1])) || !(v[i] >= 0))
      throw std::invalid_argument("table law: times must increase and exit velocities be >= 0");
  // Deployment ends at the last row after which l0' stays 0 (none moves: on station from t = 0).
  std::size_t stop = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    if (v[i] != 0.0 || v[i + 1] != 0.0) stop = i + 1;
  LawPhases law;
  double l = initial_length_m;
  for (std::size_t i = 0; i < stop; ++i) {
    LawPiece p;
    p.phase = "table";
    p.t_start_s = t[i];
    p.free_length_m = l;
    p.exit_velocity_m_s = v[i];
    p.acceleration_m_s2 = (v[i + 1] - v[i]) / (t[i + 1] - t[i]);
    l += piece_length_m(t, v, i);
    law.pieces.push_back(p);
  }
  LawPiece s;
  s.phase = "on station";
  s.t_start_s = t[stop];
  s.free_length_m = l;
  law.pieces.push_back(s);
  // Deceleration start: beginning of the run of decelerating segments that ends at the stop.
  std::size_t k = law.pieces.size() - 1;
  while (k > 0 && law.pieces[k - 1].acceleration_m_s2 < 0.0) --k;
  law.t_decel_start_s = law.pieces[k].t_start_s;
  return law;
}

}  // namespace dtes::deployment
