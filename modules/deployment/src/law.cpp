// The deployment law's pieces (law.hpp), the phases the brake kinds share (law_phases.hpp) and what is generated
// from the open-loop kinds' variant (open_loop_laws.hpp): the name table, the doc's list and the stability maps' law.
#include "dtes/deployment/law.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

#include "dtes/variant_kinds.hpp"
#include "law_phases.hpp"

namespace dtes::deployment {

namespace detail {

LawPiece next_piece(const LawPiece& p, double t_end, std::string phase) {
  LawPiece q;
  q.phase = std::move(phase);
  q.t_start_s = t_end;
  q.free_length_m = p.free_length_at(t_end);
  q.exit_velocity_m_s = p.exit_velocity_at(t_end);
  q.acceleration_m_s2 = p.acceleration_m_s2 + (t_end - p.t_start_s) * p.jerk_m_s3;
  return q;
}

void add_cruise_brake_station(std::vector<LawPiece>& pieces, double v0, double l1, double lf,
                                     double& t_decel) {
  LawPiece& c = pieces.back();  // constant reel-out, starts at its t_start_s with l0 = free_length_m
  const double t1 = c.t_start_s + (l1 - c.free_length_m) / v0;
  t_decel = t1;
  if (lf > l1) {
    LawPiece b;
    b.phase = "brake";
    b.t_start_s = t1;
    b.free_length_m = l1;
    b.exit_velocity_m_s = v0;
    b.acceleration_m_s2 = -v0 * v0 / (2.0 * (lf - l1));  // −k, MODEL.md §4
    pieces.push_back(b);
    LawPiece s;
    s.phase = "on station";
    s.t_start_s = t1 + 2.0 * (lf - l1) / v0;  // t2 = t1 + v0/k, exact
    s.free_length_m = lf;
    pieces.push_back(s);
  } else {
    LawPiece s;
    s.phase = "on station";
    s.t_start_s = t1;
    s.free_length_m = lf;
    pieces.push_back(s);
  }
}

}  // namespace detail

DeploymentLaw::DeploymentLaw(OpenLoopLaw spec) {
  LawPhases p = std::visit([](const auto& k) { return k.phases(); }, spec);
  pieces_ = std::move(p.pieces);
  t_decel_start_s_ = p.t_decel_start_s;
  spec_ = std::move(spec);
}

DeploymentLaw DeploymentLaw::fixed_length(double length_m) {
  if (!(length_m > 0)) throw std::invalid_argument("fixed_length: need a length > 0");
  DeploymentLaw law;
  LawPiece s;
  s.phase = "on station";
  s.free_length_m = length_m;
  law.pieces_.push_back(s);
  return law;
}

std::size_t DeploymentLaw::piece_index(double t) const {
  // last piece with t_start_s <= t
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double x, const LawPiece& p) { return x < p.t_start_s; });
  return it == pieces_.begin() ? 0 : static_cast<std::size_t>(it - pieces_.begin() - 1);
}
const LawPiece& DeploymentLaw::piece_at(double t) const { return pieces_[piece_index(t)]; }
double DeploymentLaw::free_length_m(double t) const { return piece_at(t).free_length_at(t); }
double DeploymentLaw::exit_velocity_m_s(double t) const { return piece_at(t).exit_velocity_at(t); }

std::vector<double> DeploymentLaw::knot_times_s() const {
  std::vector<double> k;
  for (std::size_t i = 1; i < pieces_.size(); ++i) k.push_back(pieces_[i].t_start_s);
  return k;
}

namespace {

template <class Kind>
constexpr bool varied_by_stability_maps() {
  if constexpr (requires { Kind::kStabilityMaps; }) return Kind::kStabilityMaps;
  return false;
}

}  // namespace

std::vector<std::string> open_loop_law_kind_names() {
  return kind_names<OpenLoopLaw>();
}

std::optional<OpenLoopLaw> open_loop_law_named(std::string_view name) {
  std::optional<OpenLoopLaw> out;
  for_each_kind<OpenLoopLaw>([&](auto kind) {
    using Kind = typename decltype(kind)::type;
    if (!out && name == Kind::kName) out.emplace(Kind{});
  });
  return out;
}

std::string_view open_loop_law_kind_name(const OpenLoopLaw& spec) {
  return std::visit([](const auto& k) { return std::decay_t<decltype(k)>::kName; }, spec);
}

const char* law_kind_name(const DeploymentLaw& law) {
  // kName is a string literal: its data() is null-terminated.
  return law.spec() ? open_loop_law_kind_name(*law.spec()).data() : "fixed_length";
}

std::string open_loop_law_kinds_text() {
  std::vector<std::string> items;
  for_each_kind<OpenLoopLaw>([&](auto kind) {
    using Kind = typename decltype(kind)::type;
    std::string item = fmt::format("`{}`", Kind::kName);
    if constexpr (requires { Kind::kNote; }) item += fmt::format(", {}", Kind::kNote);
    items.push_back(std::move(item));
  });
  return fmt::format("{}", fmt::join(items, "; "));
}

DeploymentLaw StabilityMapLaw::with(double v0, double l1) const {
  return std::visit(
      [&](auto k) -> DeploymentLaw {
        if constexpr (varied_by_stability_maps<decltype(k)>()) {
          k.exit_velocity_m_s = v0;
          k.brake_length_m = l1;
          return DeploymentLaw(k);
        } else {
          throw std::logic_error("StabilityMapLaw of a kind the maps do not vary");
        }
      },
      spec);
}

std::optional<StabilityMapLaw> stability_map_law(const DeploymentLaw& law) {
  if (!law.spec()) return std::nullopt;
  return std::visit(
      [&](const auto& k) -> std::optional<StabilityMapLaw> {
        if constexpr (varied_by_stability_maps<std::decay_t<decltype(k)>>())
          return StabilityMapLaw{k, k.exit_velocity_m_s, k.brake_length_m};
        return std::nullopt;
      },
      *law.spec());
}

std::vector<std::string> stability_map_kind_names() {
  std::vector<std::string> names;
  for_each_kind<OpenLoopLaw>([&](auto kind) {
    using Kind = typename decltype(kind)::type;
    if constexpr (varied_by_stability_maps<Kind>()) names.emplace_back(Kind::kName);
  });
  return names;
}

std::string quoted_list(const std::vector<std::string>& names, std::string_view quote, std::string_view separator) {
  std::string out;
  for (const auto& n : names) out += fmt::format("{}{}{}{}", out.empty() ? "" : separator, quote, n, quote);
  return out;
}

}  // namespace dtes::deployment
