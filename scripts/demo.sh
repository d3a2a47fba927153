#!/usr/bin/env bash
# make demo: the waveform table of SW-A1..A5 with a plot, then (when the coupled solver is built)
# a coarse validation run and its fracture summary.
set -euo pipefail
bin=${1:-build/bin/shockfrac}
cd "$(dirname "$0")/.."
mkdir -p out
echo "== Incident waveforms of the parametric study (physics.md 2.4)"
"$bin" waveform --table --plot out/waveforms.png
echo "plot: out/waveforms.png"
if [ -f cases/validation-coarse.yaml ]; then
  echo "== Coarse validation case (axisymmetric S3 BegoStone, em-lithotripter shock)"
  "$bin" run cases/validation-coarse.yaml --out out/demo-validation --overwrite --plain-progress
  /usr/bin/python3 scripts/print_summary.py out/demo-validation/summary.json
fi
