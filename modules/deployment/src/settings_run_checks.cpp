// Bounds that depend on the mission's common parts (E, the tether's area, the masses) and that run() would
// otherwise meet only mid-run (issue #14): checked once every section is parsed, so `dtes validate` and the run
// agree. run() keeps its own guards; these say the same thing before any computation starts.
#include <fmt/format.h>

#include <string>

#include "diagnostics.hpp"
#include "dtes/deployment/deployment.hpp"

namespace dtes::deployment {

namespace {

// The on-station length record holds one sample per 1/20 of the axial period 2π√(m_r l_f/(E A)) (diagnostics.hpp
// AxialRecord): a stiff tether (large E) or a long run asks for more records than it may hold.
void check_axial_records(const Settings& s, const Common& c, double span_s, const std::string& field,
                         const char* what) {
  if (!(span_s > 0)) return;
  // The bead model measures the axial period without the end damper (beads.cpp).
  const double k_d = s.damper.enabled && s.tether_model != TetherModel::beads ? s.damper.stiffness_N_m : 0.0;
  const double period_s = detail::axial_period_s(c, final_length_m(s), k_d);
  const double records = span_s / (period_s / 20.0);
  if (!(records <= detail::AxialRecord::kMaxRecords))
    throw InputError::at_pointer(
        field, fmt::format("{} s {} gives {:.3g} on-station length records (one per 1/20 of the axial period "
                           "{:.4g} s, from /tether/youngs_modulus_Pa = {:g} Pa and /tether/diameter_m = {:g} m), more "
                           "than {:.0e}: shorten the run or check E",
                           span_s, what, records, period_s, c.tether.youngs_modulus_Pa, c.tether.diameter_m,
                           detail::AxialRecord::kMaxRecords));
}

}  // namespace

void check_run_bounds(const Settings& s, const Common& c, bool stability_maps) {
  if (s.closed_loop && s.tether_model == TetherModel::beads)
    throw InputError::at_pointer("/deployment/tether_model",
                                 "the closed-loop laws and the deployer run with the massless tether only (they "
                                 "measure the end-body distance)");
  if (s.tether_model == TetherModel::beads) {
    // The bead model takes the paid-out beads' mass from the main body (beads.cpp): the whole tether must weigh less.
    const double lf = final_length_m(s), tether_kg = c.tether.density_kg_m3 * detail::load_bearing_area_m2(c.tether) * lf;
    if (!(tether_kg < c.main.mass_kg))
      throw InputError::at_pointer(
          "/tether/density_kg_m3",
          fmt::format("the tether (ρ·A·l_f = {} kg/m³ × {:.4g} m² (every strand) × {} m = {:.4g} kg) outweighs the main body ({} kg), "
                      "which carries the undeployed tether in the bead model",
                      c.tether.density_kg_m3, detail::load_bearing_area_m2(c.tether), lf, tether_kg, c.main.mass_kg));
  }
  check_axial_records(s, c, s.on_station_s, "/deployment/on_station_s", "on station");
  if (!stability_maps) return;
  const std::optional<StabilityMapLaw> mapped = stability_map_law(s.law);  // its kind says whether the maps vary it
  if (s.closed_loop || !mapped)
    throw InputError::at_pointer("/deployment/law/kind",
                                 fmt::format("the stability maps (/deployment/stability) vary the exit velocity and "
                                             "brake length of a {} law, this mission has \"{}\"",
                                             quoted_list(stability_map_kind_names(), "\"", " or "),
                                             s.closed_loop ? "a closed-loop law" : law_kind_name(s.law)));
  // A map run stops at horizon_s; the deployment ends soonest at the fastest exit velocity the map tries.
  const DeploymentLaw fastest = mapped->with(s.stability.exit_velocity_max_m_s, mapped->brake_length_m);
  check_axial_records(s, c, s.stability.horizon_s - fastest.t_deploy_end_s(), "/deployment/stability/horizon_s",
                      "of map horizon after the fastest deployment");
}

}  // namespace dtes::deployment
