// Cost of one coupled step (physics.md 3.5) on the axisymmetric cylinder: fluid ~ 600 x 150 cells
// (h = 0.05 mm), solid h = 0.05 mm; counters give the share of intersector + load transfer.
#include "coupling/staggered.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/initial_conditions.hpp"
#include "solid/solid_model.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace shockfrac;

void BM_CoupledStepAxisymmetric(benchmark::State& state) {
  fluid::FluidOptions fo;
  fo.geometry = Geometry::axisymmetric;
  fo.grid.min = {-8e-3, 0.0};
  fo.grid.max = {22e-3, 7.5e-3};
  fo.grid.h = 0.05e-3;
  fo.initial.type = fluid::InitialType::incident_shock;
  fluid::ShockOptions shock;
  shock.front = -0.5e-3;
  fluid::FluidSolver fluid(
      fo, fluid::incident_wave(fo, shock, waveform::make_waveform(shock.waveform)));
  solid::SolidOptions so;
  so.h = 0.05e-3;
  solid::SolidModel solid(so, Geometry::axisymmetric);
  coupling::StaggeredIntegrator run(fluid, solid, {});
  run.step(run.stable_dt()); // warm-up
  const coupling::CouplingTimes t0 = run.times();
  for (auto _ : state) run.step(run.stable_dt());
  const coupling::CouplingTimes& t = run.times();
  const double fl = t.fluid - t0.fluid, so_ = t.solid - t0.solid;
  const double ix = t.intersector - t0.intersector, lt = t.load_transfer - t0.load_transfer;
  const double total = fl + so_ + ix + lt, n = double(state.iterations());
  state.counters["fluid_ms"] = 1e3 * fl / n;
  state.counters["solid_ms"] = 1e3 * so_ / n;
  state.counters["intersector_ms"] = 1e3 * ix / n;
  state.counters["load_transfer_ms"] = 1e3 * lt / n;
  state.counters["coupling_share_pct"] = 100.0 * (ix + lt) / total;
  state.counters["fluid_cells"] = double(fluid.active_cells());
  state.counters["interface_faces"] = double(run.intersector().interface_faces().size());
  state.counters["solid_elements"] = double(solid.elements());
  state.counters["substeps"] = run.last_substeps();
  state.counters["ns_per_fluid_cell_step"] = 1e9 * fl / n / double(fluid.active_cells());
}

} // namespace

BENCHMARK(BM_CoupledStepAxisymmetric)->Iterations(20)->UseRealTime()->Unit(benchmark::kMillisecond);
