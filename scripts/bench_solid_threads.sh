#!/usr/bin/env bash
# Issue 16 item 1: bench_solid_step's element kernels (tet4, tet4 nonlocal, tri3) on 1 and 2
# threads, two binaries interleaved for ROUNDS rounds; one line per run: round, binary, benchmark,
# core_ns (process CPU per element and step) and wall_core_ns (wall x threads per element and
# step). The 1-to-2-thread speed-up is 2 x wall_core_ns(1) / wall_core_ns(2).
#   scripts/bench_solid_threads.sh OLD/bench_solid_step NEW/bench_solid_step [ROUNDS]
set -euo pipefail
old=$1 new=$2 rounds=${3:-3}
filter='BM_SolidStep(Tet4|Tet4Nonlocal|AxiTri3)/[12]/'
for round in $(seq "$rounds"); do
  for b in "$old" "$new"; do
    "$b" --benchmark_filter="$filter" --benchmark_format=json 2>/dev/null |
      python3 -c '
import json, sys
for r in json.load(sys.stdin)["benchmarks"]:
    print(sys.argv[1], sys.argv[2], r["name"], "core_ns %.1f wall_core_ns %.1f"
          % (r["core_ns"] * 1e9, r["wall_core_ns"]))' "$round" "$b"
  done
done
