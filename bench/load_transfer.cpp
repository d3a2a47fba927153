// Cost of the Gauss-point loads (physics.md 3.3) in a fragmented 3D body: 20,000 stars on a
// sphere of radius 5 mm (bin 0.15 mm) and 40,000 faces with their Gauss points within 1.5 mm of
// it, half of them crack faces that face away from every star (they search the widest rings).
// Counter ns_per_gauss_point.
#include "coupling/load_transfer.hpp"

#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <random>

namespace {

using namespace shockfrac;

Vec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Vec3 d{n(rng), n(rng), n(rng)};
  const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {d[0] / l, d[1] / l, d[2] / l};
}

void BM_GaussLoadsFragmented3D(benchmark::State& state) {
  const double radius = 5e-3, bin = 0.15e-3;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<coupling::InterfaceStar> stars;
  for (int s = 0; s < 20000; ++s) {
    const auto n = random_direction(rng);
    stars.push_back({{radius * n[0], radius * n[1], radius * n[2]}, n, 2e7, 1.5e6});
  }
  std::vector<solid::SurfaceFace> faces;
  std::uint32_t next = 0;
  for (int k = 0; k < 40000; ++k) {
    const auto n = random_direction(rng);
    solid::SurfaceFace f;
    f.normal = k % 2 ? Vec3{-n[0], -n[1], -n[2]} : n; // crack faces face inwards
    f.n_gauss = 3;
    f.first_gauss = next;
    next += 3;
    const double r = radius - 1.5e-3 * u(rng);
    for (int g = 0; g < 3; ++g)
      f.gauss[g].x = {r * n[0] + g * 0.3 * bin, r * n[1], r * n[2] - g * 0.3 * bin};
    faces.push_back(f);
  }
  double ns = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(coupling::gauss_loads(faces, stars, bin, 1e5));
    ns += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["ns_per_gauss_point"] = ns / (double(next) * double(state.iterations()));
}

} // namespace

BENCHMARK(BM_GaussLoadsFragmented3D)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);
