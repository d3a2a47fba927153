#!/usr/bin/env bash
# Coupled runs on 2 ranks x 1 thread against 1 rank x 2 threads (design.md 6; the solid on every
# rank, the fluid in boxes): cases/validation-coarse.yaml at h = 0.2 mm to 10 us and
# cases/validation-3d.yaml at h = 0.5 mm to 7.4 us, ROUNDS interleaved rounds; prints the wall
# time, min and median, and the halo and load-exchange shares (summary.json's performance block).
# Usage: scripts/bench_coupled_ranks.sh [build] [rounds]
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
bin="$build/bin/shockfrac"
out=out/bench_coupled_ranks
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=passive
export OMPI_MCA_mpi_yield_when_idle=1 # waiting ranks yield the core, as OpenMP threads do
axi=(cases/validation-coarse.yaml --set "solid.h=0.2 mm" --set "fluid.grid.h=0.2 mm"
  --set "time.end=10 us" --set "output.every=10 us" --set "output.at=[]" --set "output.probes=[]")
slice=(cases/validation-3d.yaml --set "solid.h=0.5 mm" --set "fluid.grid.h=0.5 mm"
  --set "time.end=7.4 us" --set "output.every=8 us" --set "output.probes=[]")
for round in $(seq 1 "$rounds"); do
  for name in axi slice; do
    declare -n args=$name
    OMP_NUM_THREADS=2 "$bin" run "${args[@]}" --out "$out/${name}_t2_$round" --overwrite \
      --quiet >/dev/null
    OMP_NUM_THREADS=1 mpirun -n 2 --oversubscribe --bind-to none "$bin" run "${args[@]}" \
      --out "$out/${name}_r2_$round" --overwrite --quiet >/dev/null
  done
done
/usr/bin/python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
for name in ("axi", "slice"):
    for tag, label in (("t2", "1 rank x 2 threads"), ("r2", "2 ranks x 1 thread")):
        runs = [json.load(open(f"{out}/{name}_{tag}_{r}/summary.json")) for r in range(1, rounds + 1)]
        wall = [s["performance"]["wall_s"] for s in runs]
        line = f"{name} {label}: wall min {min(wall):.1f} s, median {statistics.median(wall):.1f} s"
        if "halo_s" in runs[0]["performance"]:
            share = lambda k: [s["performance"]["share"][k] for s in runs]
            line += (f"; halo share min {min(share('halo')):.3f} median "
                     f"{statistics.median(share('halo')):.3f}; load exchange share min "
                     f"{min(share('load_exchange')):.3f} median "
                     f"{statistics.median(share('load_exchange')):.3f} "
                     f"({runs[0]['performance']['load_exchange_bytes_per_rank_step'] / 1e3:.1f} kB "
                     "per rank and step)")
        f = runs[0]["fracture"]
        print(line, f"(first fracture {f['first_time'] * 1e6:.4f} us, {f['eroded']} eroded, "
              f"{runs[0]['time']['steps']} steps)")
PY
