"""Real run folders for the tests: tiny cases run through the built program (SHOCKFRAC_BINARY,
set by ctest; else build/bin/shockfrac), once per session."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))

BINARY = os.environ.get("SHOCKFRAC_BINARY", os.path.join(ROOT, "build", "bin", "shockfrac"))
COARSE = ["--set", "solid.h=0.4 mm", "--set", "time.end=2 us", "--set", "output.every=1 us",
          "--set", "output.at=[]"]


def shockfrac(*args, cwd=None):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    done = subprocess.run([BINARY, *args], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, f"shockfrac {' '.join(args)} failed:\n{done.stderr}"
    return done


@pytest.fixture(scope="session")
def coupled_run(tmp_path_factory):
    """cases/validation-coarse.yaml at h = 0.4 mm to 2 us: fluid and solid fields, three probes."""
    out = tmp_path_factory.mktemp("runs") / "coupled"
    shockfrac("run", os.path.join(ROOT, "cases", "validation-coarse.yaml"), "--out", str(out),
              "--quiet", *COARSE, "--set", "fluid.grid.h=0.4 mm", "--set", "coupling.min_gap_cells=1")
    return str(out)


@pytest.fixture(scope="session")
def shot_run(tmp_path_factory):
    """cases/solid_pulse.yaml at h = 0.4 mm, two shots of 2 us."""
    out = tmp_path_factory.mktemp("runs") / "shots"
    shockfrac("run", os.path.join(ROOT, "cases", "solid_pulse.yaml"), "--out", str(out), "--quiet",
              *COARSE, "--set", "shots={count: 2}")
    return str(out)


@pytest.fixture(scope="session")
def study_dir(tmp_path_factory):
    """A two-run study of 1D water (time.end 1 and 2 us)."""
    folder = tmp_path_factory.mktemp("study")
    (folder / "water.yaml").write_text(
        "name: water\ngeometry: 1d\ntime: {end: 1 us}\n"
        "fluid:\n  grid: {min: [0 mm], max: [2 mm], h: 0.05 mm}\noutput: {every: 1 us}\n")
    (folder / "study.yaml").write_text(
        "name: ends\nbase: water.yaml\ndir: out\njobs: 1\nvary:\n  time.end: [1 us, 2 us]\n")
    shockfrac("study", "study.yaml", cwd=str(folder))
    return str(folder / "out")
