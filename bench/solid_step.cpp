// Core-ns per element per explicit solid step (internal force, stress, sigma_1 screening, damage,
// central-difference update) for tet4 (3D slice) and the axisymmetric tri3, 1 and 2 threads; and
// the cost of nonlocal damage (physics.md 6.1, l = 0.1 mm) against local damage in the validation
// body (h = 0.03 mm): with every element in tension above sigma_star (the worst case: every
// element averages its neighbours) and loaded on its proximal face (most elements skip it); and
// the 3D slice of it (h = 0.08 mm) in tension with nonlocal damage, what a loaded stone costs.
#include "solid/solid_model.hpp"

#include <benchmark/benchmark.h>
#include <chrono>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

SolidModel& model(Geometry g, Regularization r = Regularization::local) {
  static auto make = [](Geometry geo, double h, Regularization reg) {
    SolidOptions o;
    o.body.length = 4e-3, o.body.diameter = 4e-3, o.h = h;
    // The element kernel alone (issue 16's figures): local damage, no exact sigma_1 per element;
    // the nonlocal cost (sigma_1 of every element, every step) by BM_SolidStepTet4Nonlocal and
    // the validation-body benchmarks below.
    o.damage.regularization = {reg, 0.1e-3};
    SolidModel m(o, geo);
    m.set_uniform_pressure("proximal", 20e6);
    return m;
  };
  if (r == Regularization::nonlocal) {
    static SolidModel tet_nonlocal = make(Geometry::three_d, 0.08e-3, r);
    return tet_nonlocal;
  }
  static SolidModel tet = make(Geometry::three_d, 0.08e-3, r);
  static SolidModel tri = make(Geometry::axisymmetric, 0.008e-3, r);
  return g == Geometry::three_d ? tet : tri;
}

void step(benchmark::State& state, Geometry g, Regularization r = Regularization::local) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  auto& m = model(g, r);
  const double dt = m.stable_dt();
  m.step(dt); // buffers for this thread count
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) m.step(dt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double work = static_cast<double>(state.iterations()) * static_cast<double>(m.elements());
  state.counters["elements"] = static_cast<double>(m.elements());
  // core_ns: process CPU time (all threads) per element-step; wall_core_ns: wall x threads.
  state.counters["core_ns"] =
      benchmark::Counter(work, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["wall_core_ns"] = 1e9 * wall * threads / work;
}

/// The validation body (S3, axisymmetric, h = 0.03 mm; the 3D slice at h = 0.08 mm) in uniform
/// uniaxial tension of 30 MPa, with a rate coefficient so small that nothing erodes while the
/// benchmark runs: every element past sigma_star, its damage advanced every step, as in a
/// loaded stone (the kernel benchmarks above skip the damage).
SolidModel& tension_model(Regularization r, Geometry g = Geometry::axisymmetric) {
  static auto make = [](Regularization reg, Geometry geo) {
    SolidOptions o;
    o.h = geo == Geometry::three_d ? 0.08e-3 : 0.03e-3;
    o.damage.alpha = 1e-12;
    o.damage.regularization = {reg, 0.1e-3};
    SolidModel m(o, geo);
    const double eps = 30e6 / (m.material().lambda0() + 2 * m.material().mu0());
    const std::size_t nc = geo == Geometry::three_d ? 3 : 2;
    std::vector<double> u(nc * m.nodes(), 0.0);
    for (std::size_t i = 0; i < m.nodes(); ++i) u[nc * i] = eps * m.mesh().nodes[i][0];
    m.set_displacement(u);
    return m;
  };
  if (g == Geometry::three_d) {
    static SolidModel tet = make(Regularization::nonlocal, Geometry::three_d);
    return tet;
  }
  static SolidModel local = make(Regularization::local, g);
  static SolidModel nonlocal = make(Regularization::nonlocal, g);
  return r == Regularization::local ? local : nonlocal;
}

/// The same body at rest, loaded by 20 MPa on its proximal face (a typical state: most elements
/// below sigma_star, where the nonlocal average is skipped).
SolidModel& loaded_model(Regularization r) {
  static auto make = [](Regularization reg) {
    SolidOptions o;
    o.h = 0.03e-3;
    o.damage.regularization = {reg, 0.1e-3};
    SolidModel m(o, Geometry::axisymmetric);
    m.set_uniform_pressure("proximal", 20e6);
    return m;
  };
  static SolidModel local = make(Regularization::local);
  static SolidModel nonlocal = make(Regularization::nonlocal);
  return r == Regularization::local ? local : nonlocal;
}

void validation_body_step(benchmark::State& state, SolidModel& m) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  const double dt = m.stable_dt();
  m.step(dt);
  for (auto _ : state) m.step(dt);
  const double work = static_cast<double>(state.iterations()) * static_cast<double>(m.elements());
  state.counters["elements"] = static_cast<double>(m.elements());
  state.counters["core_ns"] =
      benchmark::Counter(work, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SolidStepAxiTensionLocal(benchmark::State& s) {
  validation_body_step(s, tension_model(Regularization::local));
}
void BM_SolidStepAxiTensionNonlocal(benchmark::State& s) {
  validation_body_step(s, tension_model(Regularization::nonlocal));
}
void BM_SolidStepTet4TensionNonlocal(benchmark::State& s) {
  validation_body_step(s, tension_model(Regularization::nonlocal, Geometry::three_d));
}
void BM_SolidStepAxiLoadedLocal(benchmark::State& s) {
  validation_body_step(s, loaded_model(Regularization::local));
}
void BM_SolidStepAxiLoadedNonlocal(benchmark::State& s) {
  validation_body_step(s, loaded_model(Regularization::nonlocal));
}

void BM_SolidStepTet4(benchmark::State& s) {
  step(s, Geometry::three_d);
}
void BM_SolidStepTet4Nonlocal(benchmark::State& s) {
  step(s, Geometry::three_d, Regularization::nonlocal);
}
void BM_SolidStepAxiTri3(benchmark::State& s) {
  step(s, Geometry::axisymmetric);
}

} // namespace

BENCHMARK(BM_SolidStepTet4)->Arg(1)->Arg(2)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepTet4Nonlocal)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepAxiTri3)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepAxiTensionLocal)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepAxiTensionNonlocal)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepTet4TensionNonlocal)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepAxiLoadedLocal)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepAxiLoadedNonlocal)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
