#!/usr/bin/env bash
# make bench: every Google Benchmark executable, 1 and 2 threads; results in out/bench/.
set -euo pipefail
build=${1:-build}
mkdir -p out/bench
shopt -s nullglob
for b in "$build"/bin/bench_*; do
  name=$(basename "$b")
  for threads in 1 2; do
    echo "== $name, OMP_NUM_THREADS=$threads"
    OMP_NUM_THREADS=$threads "$b" --benchmark_out="out/bench/${name}_t${threads}.json" \
      --benchmark_out_format=json --benchmark_counters_tabular=true
  done
done
