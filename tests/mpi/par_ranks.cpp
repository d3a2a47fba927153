// par on several ranks (run by ctest under mpirun -n 3 and 4): reductions, gather, the Cartesian
// neighbours and a ring of non-blocking messages. Prints "par_ranks: OK" on rank 0.
#include "par/communicator.hpp"

#include <cstdio>
#include <vector>

using namespace shockfrac::par;

namespace {
int failures = 0;
void expect(bool ok, const char* what, int rank) {
  if (ok) return;
  std::fprintf(stderr, "rank %d: FAILED %s\n", rank, what);
  ++failures;
}
} // namespace

int main(int argc, char** argv) {
  Session session(argc, argv);
  const Communicator& w = Communicator::world();
  const int r = w.rank(), n = w.size();
  expect(built_with_mpi(), "built with MPI", r);
  expect(w.sum(double(r)) == n * (n - 1) / 2.0, "sum", r);
  expect(w.min(double(r)) == 0 && w.max(double(r)) == n - 1, "min/max", r);
  std::vector<double> v{1.0, double(r)};
  w.sum(std::span<double>(v));
  expect(v[0] == n && v[1] == n * (n - 1) / 2.0, "vector sum", r);
  const std::vector<double> mine(std::size_t(r + 1), double(r));
  const std::vector<double> all = w.gather(mine);
  expect(r != 0 || all.size() == std::size_t(n * (n + 1) / 2), "gather size", r);
  expect(r != 0 || all.back() == n - 1, "gather order", r);

  CartesianPlace place;
  const Communicator cart = w.cartesian({n, 1, 1}, place);
  expect(cart.rank() == r && place.coords[0] == r, "cartesian keeps ranks", r);
  expect(place.neighbours[0] == (r > 0 ? r - 1 : -1), "x- neighbour", r);
  expect(place.neighbours[1] == (r + 1 < n ? r + 1 : -1), "x+ neighbour", r);
  expect(place.neighbours[2] == -1 && place.neighbours[5] == -1, "no y/z neighbours", r);

  // Ring: send r to the right, receive the left's.
  std::vector<double> out{double(r), 0.5}, in(2, -1.0);
  {
    MessageBatch batch(cart);
    batch.receive(std::span<double>(in), (r + n - 1) % n, 7);
    batch.send(std::span<const double>(out), (r + 1) % n, 7);
    batch.wait();
  }
  expect(in[0] == (r + n - 1) % n && in[1] == 0.5, "ring message", r);
  std::vector<std::uint8_t> flags{std::uint8_t(r)}, got{255};
  {
    MessageBatch batch(cart);
    batch.receive(std::span<std::uint8_t>(got), (r + 1) % n, 8);
    batch.send(std::span<const std::uint8_t>(flags), (r + n - 1) % n, 8);
  } // completed by the destructor
  expect(got[0] == (r + 1) % n, "byte message", r);
  const double bad = w.sum(double(failures));
  if (r == 0 && bad == 0) std::printf("par_ranks: OK on %d ranks\n", n);
  return bad == 0 ? 0 : 1;
}
