#!/usr/bin/env python3
"""Regenerates tests/data/regression_reference.json: the summary scalars of the eroding coarse
validation run (cases/validation-coarse.yaml at solid and fluid h = 0.2 mm to 10 us, the run of
tests/support/eroding_run.hpp), which tests/regression/coupling/test_regression_values.cpp
compares against.

Usage: scripts/regenerate_regression_reference.py [path/to/shockfrac] [--note "why"]

A change that moves these values must regenerate the file on purpose and say why in --note
(kept in the file) and in the commit message. The run takes about a minute on one thread.
It is run twice: as the test runs it (one thread; the reference), and with the fluid CFL number
0.49 instead of 0.5, a 2 % smaller step that changes no physics: the spread it causes is printed
next to the tolerances, which must stay above it. (Threads do not perturb: the reductions are
deterministic, two threads reproduce one bit for bit.)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = "cases/validation-coarse.yaml"
# Must equal tests/support/eroding_run.hpp's overrides (the test checks it), output.dir aside.
OVERRIDES = ["solid.h=0.2 mm", "fluid.grid.h=0.2 mm", "time.end=10 us", "output.every=10 us",
             "output.at=[]", "output.probes=[]"]

# Tolerances: |value - reference| <= abs + rel * |reference|. They are meant to catch a drift of
# the physics (a few per cent), not the step size: the CFL 0.49 run moves every value by less
# (printed below). Element-count and position values are discrete: one element (0.2 mm) of
# position, 5 % of the eroded count (erosion near the threshold flips single elements).
TOLERANCES = {
    "fracture.first_time": {"rel": 0.01, "abs": 0.0},      # s: 1 % (~60 ns, ~4 fluid steps)
    "fracture.first_position.x": {"rel": 0.0, "abs": 0.2e-3},  # m: one element
    "fracture.first_position.r": {"rel": 0.0, "abs": 0.2e-3},  # m: one element
    "fracture.location_x": {"rel": 0.0, "abs": 0.2e-3},    # m: one element
    "fracture.eroded": {"rel": 0.05, "abs": 2.0},          # elements
    "damage.D_avg": {"rel": 0.03, "abs": 0.0},
    "stress.sigma_max.value": {"rel": 0.02, "abs": 0.0},   # Pa
    "energy.E_T": {"rel": 0.005, "abs": 0.0},              # J: the transmitted work, smooth
}


def value(summary, key):
    parts = key.split(".")
    if parts[-1] in ("x", "r") and parts[-2] == "first_position":
        return summary["fracture"]["first_position"][0 if parts[-1] == "x" else 1]
    node = summary
    for p in parts:
        node = node[p]
    return node


def run(binary, extra):
    with tempfile.TemporaryDirectory(prefix="shockfrac_reference_") as out:
        cmd = [binary, "run", os.path.join(ROOT, CASE), "--out", out, "--overwrite", "--quiet"]
        for o in OVERRIDES + extra:
            cmd += ["--set", o]
        env = dict(os.environ, OMP_NUM_THREADS="1")
        subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    if summary.get("status") != "completed":
        sys.exit(f"the reference run did not complete: {summary.get('error')}")
    return summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary", nargs="?", default=os.path.join(ROOT, "build/bin/shockfrac"))
    ap.add_argument("--note", default="", help="why the values changed (kept in the file)")
    ap.add_argument("--output", default=os.path.join(ROOT, "tests/data/regression_reference.json"))
    args = ap.parse_args()
    one, two = run(args.binary, []), run(args.binary, ["time.cfl=0.49"])
    values = {}
    print(f"{'key':28s} {'reference':>14s} {'CFL 0.49':>14s} {'spread':>10s} {'tolerance':>10s}")
    for key, tol in TOLERANCES.items():
        ref, other = value(one, key), value(two, key)
        allowed = tol["abs"] + tol["rel"] * abs(ref)
        print(f"{key:28s} {ref:14.7g} {other:14.7g} {abs(other - ref):10.3g} {allowed:10.3g}")
        values[key] = {"value": ref, "rel": tol["rel"], "abs": tol["abs"],
                       "cfl_0.49": other}
    reference = {
        "about": "Summary scalars of the eroding coarse validation run; regenerate with "
                 "scripts/regenerate_regression_reference.py, never by hand.",
        "case": CASE,
        "overrides": OVERRIDES,
        "threads": 1,
        "shockfrac_version": one.get("shockfrac_version"),
        "note": args.note,
        "values": values,
    }
    with open(args.output, "w") as f:
        json.dump(reference, f, indent=2)
        f.write("\n")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
