// FluidHalo: pack the layers next to each cut, post every receive and send (start), wait and
// unpack the ghosts (finish).
#include "run/fluid_halo.hpp"

#include <chrono>

namespace shockfrac::run {
namespace {

// Storage-index ranges [lo, hi) of the cells sent (`ghost` false) or received (true) through
// side s: Grid::ghost_layers layers along the side's axis, the interior along the others.
fluid::IndexBox layers(const fluid::Grid& grid, int s, bool ghost) {
  fluid::IndexBox b = grid.interior();
  const int a = s / 2, g = fluid::Grid::ghost_layers;
  if (s % 2 == 0) {
    b.lo[a] = ghost ? b.lo[a] - g : b.lo[a];
    b.hi[a] = b.lo[a] + g;
  } else {
    b.lo[a] = ghost ? b.hi[a] : b.hi[a] - g;
    b.hi[a] = b.lo[a] + g;
  }
  return b;
}

template <class Visit>
void for_cells(const fluid::Grid& grid, const fluid::IndexBox& b, Visit&& visit) {
  std::size_t m = 0;
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) visit(grid.index(i, j, k), m++);
}

std::size_t count(const fluid::IndexBox& b) {
  return std::size_t(b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]);
}

} // namespace

FluidHalo::FluidHalo(par::Communicator comm, const par::CartesianPlace& place)
    : comm_(std::move(comm)), place_(place), batch_(comm_), send_(6), receive_(6) {}

fluid::SharedSides FluidHalo::shared_sides() const {
  fluid::SharedSides shared{};
  for (std::size_t s = 0; s < 6; ++s) shared[s] = place_.neighbours[s] >= 0;
  return shared;
}

void FluidHalo::start(const fluid::Grid& grid, const fluid::Fields& w) {
  const auto begin = std::chrono::steady_clock::now();
  for (int s = 0; s < 6; ++s) {
    const int peer = place_.neighbours[std::size_t(s)];
    if (peer < 0) continue;
    const fluid::IndexBox out = layers(grid, s, false);
    const std::size_t n = count(out);
    auto& buffer = send_[std::size_t(s)];
    buffer.resize(5 * n);
    for_cells(grid, out, [&](std::size_t c, std::size_t m) {
      for (std::size_t q = 0; q < 5; ++q) buffer[q * n + m] = w[q][c];
    });
    receive_[std::size_t(s)].resize(5 * count(layers(grid, s, true)));
    // The message through my side s arrives at the neighbour's opposite side (s ^ 1).
    batch_.receive(std::span<double>(receive_[std::size_t(s)]), peer, s ^ 1);
    batch_.send(std::span<const double>(buffer), peer, s);
    bytes_sent_ += double(buffer.size() * sizeof(double));
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

void FluidHalo::finish(const fluid::Grid& grid, fluid::Fields& w) {
  const auto begin = std::chrono::steady_clock::now();
  batch_.wait();
  const auto waited = std::chrono::steady_clock::now();
  wait_seconds_ += std::chrono::duration<double>(waited - begin).count();
  for (int s = 0; s < 6; ++s) {
    if (place_.neighbours[std::size_t(s)] < 0) continue;
    const fluid::IndexBox in = layers(grid, s, true);
    const std::size_t n = count(in);
    const auto& buffer = receive_[std::size_t(s)];
    for_cells(grid, in, [&](std::size_t c, std::size_t m) {
      for (std::size_t q = 0; q < 5; ++q) w[q][c] = buffer[q * n + m];
    });
  }
  ++exchanges_;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

} // namespace shockfrac::run
