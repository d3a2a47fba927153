// Residual + Runge-Kutta stage cost of the fluid solver (HLLC, RK4; MUSCL van Leer or MP5) on a
// 3D box of 128^3 cells, an axisymmetric box of 1000 x 500 and a cache-resident 32^3 box (the
// cost without main-memory traffic), with 1 and 2 threads, with the cavitation cut-off
// (physics.md 6.3, the default; nothing clips here) and without; BM_Stage3DMasked: the 3D box
// with the active flags read in every block (the sweep next to an embedded body). Counter
// core_ns_per_cell_stage = wall time x threads / (cells x stages).
#include "fluid/fluid_solver.hpp"

#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <ctime>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::fluid;

namespace {

double process_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

FluidOptions box(Geometry g, std::vector<double> max, double h) {
  FluidOptions o;
  o.geometry = g;
  o.grid.min.assign(max.size(), 0.0);
  o.grid.max = std::move(max);
  o.grid.h = h;
  o.initial.type = InitialType::ambient;
  return o;
}

void run(benchmark::State& state, FluidOptions o, bool masked = false) {
  const int threads = int(state.range(0));
  o.scheme.limiter = state.range(1) ? Limiter::mp5 : Limiter::van_leer;
  o.cavitation.model = state.range(2) ? CavitationModel::cutoff : CavitationModel::none;
  omp_set_num_threads(threads);
  FluidSolver s(o, std::nullopt);
  // A pressure bump and a step so that the kernels see varied data.
  s.set_state([](const std::array<double, 3>& x) {
    const double r2 = (x[0] - 2e-3) * (x[0] - 2e-3) + x[1] * x[1] + x[2] * x[2];
    const double p = 1e5 + 2e7 * std::exp(-r2 / 1e-6) + (x[0] < 1e-3 ? 5e6 : 0.0);
    return Primitive{1000.0 * std::pow((p + 343e6) / (1e5 + 343e6), 1 / 6.12), 0, 0, 0, p};
  });
  if (masked) {
    // The first interior plane x = 0 inactive (a body's face): every block's stencils meet an
    // inactive cell, and the sweep takes the masked kernels everywhere, as next to a body.
    std::vector<std::uint8_t> active(s.active().begin(), s.active().end());
    const Grid& g = s.grid();
    const auto gh = g.ghosts();
    const auto n = g.cells_per_axis();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j) active[g.index(gh[0], gh[1] + j, gh[2] + k)] = 0;
    s.set_active(active);
  }
  const double dt = 0.5 * s.stable_dt();
  s.advance(dt); // warm-up: first touch, workspaces
  double ns = 0;
  const double cpu0 = process_cpu_ns();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    s.advance(dt);
    const auto t1 = std::chrono::steady_clock::now();
    ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  const double cpu = process_cpu_ns() - cpu0;
  const double cell_stages = double(state.iterations()) * double(s.cells()) * s.stages_per_step();
  state.counters["core_ns_per_cell_stage"] = ns * threads / cell_stages;
  // CPU time of all threads per cell-stage: the same figure, less sensitive to a shared machine.
  state.counters["cpu_ns_per_cell_stage"] = cpu / cell_stages;
  state.counters["cells"] = double(s.cells());
  state.counters["threads"] = threads;
}

void BM_Stage3D(benchmark::State& state) {
  run(state, box(Geometry::three_d, {6.4e-3, 6.4e-3, 6.4e-3}, 0.05e-3));
}
void BM_Stage3DMasked(benchmark::State& state) {
  run(state, box(Geometry::three_d, {6.4e-3, 6.4e-3, 6.4e-3}, 0.05e-3), true);
}
void BM_Stage3DSmall(benchmark::State& state) {
  run(state, box(Geometry::three_d, {1.6e-3, 1.6e-3, 1.6e-3}, 0.05e-3));
}
void BM_StageAxisymmetric(benchmark::State& state) {
  run(state, box(Geometry::axisymmetric, {50e-3, 25e-3}, 0.05e-3));
}

} // namespace

void configure(benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads", "mp5", "cutoff"})
      ->ArgsProduct({{1, 2}, {0, 1}, {1, 0}})
      ->Iterations(4)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Stage3D)->Apply(configure);
BENCHMARK(BM_StageAxisymmetric)->Apply(configure);
BENCHMARK(BM_Stage3DMasked)
    ->ArgNames({"threads", "mp5", "cutoff"})
    ->ArgsProduct({{1, 2}, {0, 1}, {1}})
    ->Iterations(4)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Stage3DSmall)->Apply(configure);
