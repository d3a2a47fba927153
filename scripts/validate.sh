#!/usr/bin/env bash
# make validate: the long validation runs (not CI). Runs the validation case, the calibration and
# the published studies, then writes docs/validation.md with figures from the actual results.
# Everything is resumable: runs whose summary exists and whose case is unchanged are skipped.
# FINEST=1 adds the validation case at fluid h = 0.0125 mm; BIG=1 the big 3D run (issue 16).
# RESOLUTION=coarse (default: the studies and calibration at solid h = 0.06 mm, fluid h = 0.1 mm)
# or full (the paper's h, much longer).
set -euo pipefail
bin=${1:-build/bin/shockfrac}
cd "$(dirname "$0")/.."
out=${VALIDATE_OUT:-out/validate}
mkdir -p "$out"
resolution=${RESOLUTION:-coarse}
if [ "$resolution" = full ]; then
  coarse=()
else
  coarse=(--set solid.h=0.06mm --set fluid.grid.h=0.1mm)
fi

run_once() {  # name, case, extra args...
  local name=$1 case=$2; shift 2
  if [ -f "$out/$name/summary.json" ]; then echo "== $name: done"; return; fi
  echo "== $name"
  # A failed run keeps its summary up to the stop (the report shows it); the others go on.
  "$bin" run "$case" --out "$out/$name" --overwrite --plain-progress "$@" ||
    echo "== $name FAILED (see $out/$name/log.txt)"
}

"$bin" waveform --table --json > "$out/waveforms.json"
"$bin" waveform --table --plot "$out/waveforms.png" > "$out/waveforms.txt"
run_once validation cases/validation.yaml
# The fluid scheme and resolution behind the incident peak (docs/validation.md): the paper's
# MUSCL (van Leer) at the same h, and MP5 at half the fluid h.
run_once validation-van-leer cases/validation.yaml --set fluid.scheme.limiter=van_leer
[ "${SKIP_FINE:-0}" = 1 ] || run_once validation-fluid-h025 cases/validation.yaml --set fluid.grid.h=0.025mm
if [ "${FINEST:-0}" = 1 ]; then  # about 40 min on 2 cores
  run_once validation-fluid-h0125 cases/validation.yaml --set fluid.grid.h=0.0125mm --set output.every=2us
fi
[ "${SKIP_3D:-0}" = 1 ] || run_once validation-3d cases/validation-3d.yaml
run_once validation-coarse cases/validation-coarse.yaml  # axisymmetric at the 3D slice's h
# The big 3D run (issue 16): the slice at the paper's fluid h and solid h 0.06 mm, and the
# axisymmetric case at the same h; about 1.5 h on the 2 quiet cores and 11 GB of memory.
if [ "${BIG:-0}" = 1 ]; then
  run_once validation-3d-big cases/validation-3d.yaml --set "fluid.grid.h=0.05 mm" --set "solid.h=0.06 mm"
  run_once validation-axi-h006 cases/validation.yaml --set "solid.h=0.06 mm"
fi
# Issue 18: the slice, the off-axis and tilted S3 (half domain) and the irregular stone (full
# domain) at one h (DOMAINS_H; about 15 min each at 0.25 mm on 1 loaded core), for the report's
# 3D section and pictures (scripts/domains_report.py).
if [ "${SKIP_3D:-0}" != 1 ]; then
  for c in validation-3d offaxis-3d tilted-3d irregular-3d; do
    run_once "domains-$c" "cases/$c.yaml" --set "solid.h=${DOMAINS_H:-0.25mm}" \
      --set "fluid.grid.h=${DOMAINS_H:-0.25mm}" --set output.probes=[]
  done
fi
# Five identical shots with the damage carried over (docs/model.md 5.6): about 5 min on 2 cores.
run_once validation-shots cases/validation.yaml --set "shots={count: 5}" --set output.every=0us \
  --set output.at=[]
# Mesh convergence of fracture (solid h = 0.06 / 0.03 / 0.015 mm, local and nonlocal damage):
# about 15 min on 2 cores.
[ "${SKIP_CONVERGENCE:-0}" = 1 ] || bash scripts/convergence.sh "$bin" "$out/convergence"
# Soak (issue 19): 20x a fluid case's steps and SW-A4 x 1.5 to 20 us with bounded memory; about
# 10 min on 2 cores (estimated from the validation run, not measured). Its verdict is the
# script's exit status, given after the report.
soak_status=0
[ "${SKIP_SOAK:-0}" = 1 ] || bash scripts/soak.sh "$bin" "$out/soak" || soak_status=$?

for study in cases/studies/*.yaml; do
  name=$(basename "$study" .yaml)
  echo "== study $name"
  tmp="$out/studies/$name.yaml"
  mkdir -p "$out/studies"
  # the same study at the validation resolution chosen above, in $out
  /usr/bin/python3 scripts/study_at_resolution.py "$study" "$tmp" "$out/studies/$name" "$resolution"
  "$bin" study "$tmp" || echo "study $name had failed runs (see its study.csv)"
done

echo "== calibration"
"$bin" calibrate cases/validation.yaml --target 7.6mm --out "$out/calibration" "${coarse[@]}" \
  --s "${CAL_S:-3,4,3}" --alpha "${CAL_ALPHA:-2e-6,8e-6,4}" --iterations "${CAL_ITERATIONS:-4}" | tee "$out/calibration.txt"
best=$(awk '/best:/ {gsub(",", ""); print $4, $7}' "$out/calibration.txt")
read -r s_best alpha_best <<< "$best"
run_once validation-calibrated cases/validation.yaml --set solid.damage.s="$s_best" --set solid.damage.alpha="$alpha_best"

# Two-target calibration (physics.md 6.7): the location and about five shots to first fracture,
# each set a shot sequence of up to 8 shots (hours at the validation resolution on 2 cores;
# SKIP_CAL_SHOTS=1 skips it).
if [ "${SKIP_CAL_SHOTS:-0}" != 1 ]; then
  echo "== two-target calibration"
  "$bin" calibrate cases/validation.yaml --target 7.6mm --shots 5 --max-shots 8 \
    --out "$out/calibration_shots" "${coarse[@]}" --s "${CAL2_S:-3,4,3}" \
    --alpha "${CAL2_ALPHA:-1e-6,4e-6,3}" --iterations "${CAL_ITERATIONS:-4}" |
    tee "$out/calibration_shots.txt"
fi


/usr/bin/python3 scripts/make_report.py "$out" docs
[ "$soak_status" = 0 ] || echo "== soak FAILED: memory grew or a soak run stopped (see $out/soak)"
exit "$soak_status"
