// How a checkpoint of a distributed run holds the solid (design.md 6): what the model steps on
// each rank, which of its entries rank 0 alone writes, and what a restart must match.
#pragma once

#include <string>
#include <vector>

namespace shockfrac::run {

/// How a checkpoint holds the solid (design.md 6; the manifest's "solid" block records it).
struct SolidLayout {
  std::string kind;                // "" (no solid), "whole" (one rank), "replicated" (every rank
                                   // steps the whole solid), "partitioned" (each rank its piece)
  std::vector<std::string> shared; // replicated: entry prefixes equal on every rank (rank 0 alone
                                   // writes them; every rank reads them from rank 0's file)
  std::string partition;           // partitioned: digest of the element owners (a restart needs it)
};

} // namespace shockfrac::run
