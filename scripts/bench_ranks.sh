#!/usr/bin/env bash
# The 3D fluid stage on 2 ranks x 1 thread against 1 rank x 2 threads (design.md 6):
# bench/cases/fluid_3d_ranks.yaml, ROUNDS interleaved rounds; prints the fluid time per step,
# min and median, the halo share and bytes per rank and step (summary.json's performance block).
# Usage: scripts/bench_ranks.sh [build] [rounds]
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
bin="$build/bin/shockfrac"
case=bench/cases/fluid_3d_ranks.yaml
out=out/bench_ranks
mkdir -p "$out"
# On a shared machine MPI ranks waiting in the halo exchange yield the core (as OpenMP threads do).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=passive
export OMPI_MCA_mpi_yield_when_idle=1
for round in $(seq 1 "$rounds"); do
  OMP_NUM_THREADS=2 "$bin" run "$case" --out "$out/t2_$round" --overwrite --quiet >/dev/null
  OMP_NUM_THREADS=1 mpirun -n 2 --bind-to none "$bin" run "$case" --out "$out/r2_$round" \
    --overwrite --quiet >/dev/null
done
/usr/bin/python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
for tag, label in (("t2", "1 rank x 2 threads"), ("r2", "2 ranks x 1 thread")):
    runs = [json.load(open(f"{out}/{tag}_{r}/summary.json")) for r in range(1, rounds + 1)]
    per_step = [s["performance"]["wall_s"] / s["time"]["steps"] for s in runs]
    fluid = [s["performance"]["share"]["fluid"] * s["performance"]["wall_s"] / s["time"]["steps"]
             for s in runs]
    line = (f"{label}: wall per step min {min(per_step) * 1e3:.1f} ms, median "
            f"{statistics.median(per_step) * 1e3:.1f} ms; fluid per step min {min(fluid) * 1e3:.1f} "
            f"ms, median {statistics.median(fluid) * 1e3:.1f} ms")
    p = runs[0]["performance"]
    if "halo_s" in p:
        shares = [s["performance"]["share"]["halo"] for s in runs]
        waits = [s["performance"]["halo_wait_s"] / s["performance"]["wall_s"] for s in runs]
        line += (f"; halo share min {min(shares):.3f}, median {statistics.median(shares):.3f} "
                 f"(waiting: median {statistics.median(waits):.3f}), "
                 f"{p['halo_bytes_per_rank_step'] / 1e6:.2f} MB per rank and step")
    print(line, f"({runs[0]['fluid']['cells']} cells, {runs[0]['time']['steps']} steps)")
PY
