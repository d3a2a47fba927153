#!/usr/bin/env bash
# The soak runs of make validate (issue 19): a fluid-only case for 20x its steps and a coupled
# case past heavy fragmentation (SW-A4 x 1.5 to 20 us), each with peak RSS in history.csv and
# checked for bounded memory (scripts/check_memory_growth.py: the end within 10 % of the value
# after the first quarter). SOAK_SHORT=1: a smoke version of a minute or two (1 us each, coarse
# h).
# Usage: soak.sh BIN OUT_DIR
set -euo pipefail
bin=${1:-build/bin/shockfrac}
out=${2:-out/validate/soak}
cd "$(dirname "$0")/.."
mkdir -p "$out"
memory=(--set output.history_memory=true --set output.fields=[D,sigma1,p])
if [ "${SOAK_SHORT:-0}" = 1 ]; then
  fluid_end=1us coupled_end=1us coarse_fluid=0.1mm coarse_solid=0.1mm
else
  fluid_end=120us coupled_end=20us coarse_fluid=0.05mm coarse_solid=0.03mm # the cases' own h
fi
status=0
soak() {  # name, case, extra args...
  local name=$1 case=$2; shift 2
  echo "== soak $name"
  if "$bin" run "$case" --out "$out/$name" --overwrite --plain-progress "${memory[@]}" "$@"; then
    /usr/bin/python3 scripts/check_memory_growth.py "$out/$name/history.csv" || status=1
  else
    echo "== soak $name FAILED (see $out/$name/log.txt)"
    status=1
  fi
}
# free_pulse ends at 6 us; 120 us is 20x its steps (the CFL step stays that of still water), after
# the pulse has left through the far field.
# Its 561-point axis probe would hold 20x its rows in memory: only the sensor is kept.
soak fluid-20x cases/free_pulse.yaml --set time.end=$fluid_end --set output.every=10us \
  --set fluid.grid.h=$coarse_fluid \
  --set 'output.probes=[{name: sensor, from: [5 mm, 0 mm], fields: [p], every: 0.01 us}]'
# SW-A4 at 1.5x its magnitude fragments the body heavily before 10 us; 20 us runs on past it.
soak coupled-fragmentation cases/sw-a4.yaml --set shock.waveform.scale=1.5 \
  --set time.end=$coupled_end --set output.every=2us --set fluid.grid.h=$coarse_fluid \
  --set solid.h=$coarse_solid
exit $status
