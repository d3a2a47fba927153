// A partitioned solid's set-up sent between ranks (design.md 6): rank 0 alone builds the whole
// body, then sends each rank its piece's inputs and, to coupled runs, the whole mesh, as byte
// strings of one build (core::StateArchive's to_bytes).
#pragma once

#include "solid/partitioned_solid.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::solid {

std::vector<std::uint8_t> to_bytes(const PieceInputs& inputs);
PieceInputs piece_inputs_from_bytes(std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> to_bytes(const Mesh& mesh);
Mesh mesh_from_bytes(std::span<const std::uint8_t> bytes);

} // namespace shockfrac::solid
