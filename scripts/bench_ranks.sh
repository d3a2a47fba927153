#!/usr/bin/env bash
# The 3D fluid stage on 2 ranks x 1 thread against 1 rank x 2 threads (design.md 6):
# bench/cases/fluid_3d_ranks.yaml, ROUNDS interleaved rounds of every setting; prints the fluid
# time per step, min and median, the halo share, its waiting part and bytes per rank and step
# (summary.json's performance block). The 2-rank settings: waiting ranks yield the core
# (OMPI_MCA_mpi_yield_when_idle=1) or spin, ranks unbound or bound to a core.
# Usage: scripts/bench_ranks.sh [build] [rounds]
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
bin="$build/bin/shockfrac"
case=bench/cases/fluid_3d_ranks.yaml
out=out/bench_ranks
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=passive
ranks() { # TAG YIELD BIND ROUND
  OMP_NUM_THREADS=1 OMPI_MCA_mpi_yield_when_idle=$2 mpirun -n 2 --bind-to "$3" "$bin" run \
    "$case" --out "$out/$1_$4" --overwrite --quiet >/dev/null
}
for round in $(seq 1 "$rounds"); do
  OMP_NUM_THREADS=2 "$bin" run "$case" --out "$out/t2_$round" --overwrite --quiet >/dev/null
  ranks r2_yield 1 none "$round"
  ranks r2_spin 0 none "$round"
  ranks r2_core_yield 1 core "$round"
  ranks r2_core_spin 0 core "$round"
done
/usr/bin/python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
settings = (("t2", "1 rank x 2 threads"),
            ("r2_yield", "2 ranks x 1 thread, yield, unbound"),
            ("r2_spin", "2 ranks x 1 thread, spin, unbound"),
            ("r2_core_yield", "2 ranks x 1 thread, yield, --bind-to core"),
            ("r2_core_spin", "2 ranks x 1 thread, spin, --bind-to core"))
for tag, label in settings:
    runs = [json.load(open(f"{out}/{tag}_{r}/summary.json")) for r in range(1, rounds + 1)]
    fluid = [s["performance"]["share"]["fluid"] * s["performance"]["wall_s"] / s["time"]["steps"]
             for s in runs]
    line = (f"{label}: fluid per step min {min(fluid) * 1e3:.1f} ms, median "
            f"{statistics.median(fluid) * 1e3:.1f} ms")
    p = runs[0]["performance"]
    if "halo_s" in p:
        shares = [s["performance"]["share"]["halo"] for s in runs]
        waits = [s["performance"]["share"]["halo_wait"] for s in runs]
        line += (f"; halo share min {min(shares):.3f}, median {statistics.median(shares):.3f} "
                 f"(waiting: min {min(waits):.3f}, median {statistics.median(waits):.3f}), "
                 f"{p['halo_bytes_per_rank_step'] / 1e6:.2f} MB per rank and step")
    print(line, f"({runs[0]['fluid']['cells']} cells, {runs[0]['time']['steps']} steps)")
PY
