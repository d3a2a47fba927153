// The load exchange of a distributed run (design.md 6): each rank computes the star states of
// the interface faces it owns (their fluid cell is in its box), and every rank then receives all
// of them in the one-rank order, so that every rank computes the same Gauss-point loads as one
// rank would, bit for bit, whatever the rank count (no sum of partial loads).
#pragma once

#include "coupling/intersector.hpp"
#include "coupling/load_transfer.hpp"
#include "coupling/rank_exchange.hpp"

#include <vector>

namespace shockfrac::coupling {

/// `own`: interface_stars() of this rank's intersector (its matched faces, in its order).
std::vector<InterfaceStar> gather_stars(const Intersector& x, const std::vector<InterfaceStar>& own,
                                        const RankExchange& ranks);

} // namespace shockfrac::coupling
