// Core-ns per element per explicit solid step (internal force, stress, sigma_1 screening, damage,
// central-difference update) for tet4 (3D slice) and the axisymmetric tri3, 1 and 2 threads.
#include "solid/solid_model.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

SolidModel& model(Geometry g) {
  static auto make = [](Geometry geo, double h) {
    SolidOptions o;
    o.body.length = 4e-3, o.body.diameter = 4e-3, o.h = h;
    SolidModel m(o, geo);
    m.set_uniform_pressure("proximal", 20e6);
    return m;
  };
  static SolidModel tet = make(Geometry::three_d, 0.08e-3);
  static SolidModel tri = make(Geometry::axisymmetric, 0.008e-3);
  return g == Geometry::three_d ? tet : tri;
}

void step(benchmark::State& state, Geometry g) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  auto& m = model(g);
  const double dt = m.stable_dt();
  m.step(dt); // buffers for this thread count
  for (auto _ : state) m.step(dt);
  const double steps = static_cast<double>(state.iterations());
  state.counters["elements"] = static_cast<double>(m.elements());
  state.counters["core_ns_per_element_step"] =
      benchmark::Counter(steps * static_cast<double>(m.elements()) / threads,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SolidStepTet4(benchmark::State& s) {
  step(s, Geometry::three_d);
}
void BM_SolidStepAxiTri3(benchmark::State& s) {
  step(s, Geometry::axisymmetric);
}

} // namespace

BENCHMARK(BM_SolidStepTet4)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidStepAxiTri3)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
