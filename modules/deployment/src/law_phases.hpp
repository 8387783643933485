#pragma once
// The phases the open-loop kinds share (law.cpp): the kinds' sources build their pieces from these.
#include <string>
#include <vector>

#include "dtes/deployment/law_kind.hpp"

namespace dtes::deployment::detail {

// The piece that starts at t_end where `p` ends (its l0, l0', l0'' there), named `phase`.
LawPiece next_piece(const LawPiece& p, double t_end, std::string phase);
// Appends the constant-v0 run from the last piece's end to l1, the brake to lf and the on-station piece (MODEL.md
// §4: the brake's constant deceleration k = v0²/(2(lf − l1)), t2 = t1 + 2(lf − l1)/v0 exact); t_decel = t1.
void add_cruise_brake_station(std::vector<LawPiece>& pieces, double v0, double l1, double lf, double& t_decel);

}  // namespace dtes::deployment::detail
