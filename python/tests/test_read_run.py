"""shockfrac.read_run on real run folders: summary, history, probes, fields and shots."""
import math
import os

import numpy as np
import pytest

import shockfrac


def test_summary_and_history(coupled_run):
    run = shockfrac.read_run(coupled_run)
    assert run.status == "completed"
    assert run.name == "validation-coarse"
    assert run.geometry == "axisymmetric"
    assert math.isclose(run.get("time.reached"), 2e-6, rel_tol=1e-9)
    assert run.get("no.such.key", 7) == 7
    h = run.history
    assert {"t", "dt", "D_avg", "W_in", "interface_faces"} <= set(h.columns)
    assert h["t"].is_monotonic_increasing
    assert math.isclose(h["t"].iloc[-1], 2e-6, rel_tol=1e-9)
    assert "validation-coarse" in run.case_text and "completed" in run.log_text
    # the summary.json path names the same run
    assert shockfrac.read_run(os.path.join(coupled_run, "summary.json")).status == "completed"


def test_probes(coupled_run):
    probes = shockfrac.read_run(coupled_run).probes
    assert "L3" in probes
    l3 = probes["L3"]
    assert list(l3.columns[:4]) == ["t", "x", "y", "z"] and "sigma1" in l3
    assert l3["t"].max() <= 2e-6 * (1 + 1e-9)


def test_solid_fields_are_read_lazily_with_their_times(coupled_run):
    run = shockfrac.read_run(coupled_run)
    solid = run.solid
    np.testing.assert_allclose(solid.times, [0.0, 1e-6, 2e-6], rtol=1e-9)
    snap = solid.at(1.1e-6)
    assert snap.time == pytest.approx(1e-6)
    assert snap._data is None  # nothing read yet
    n_cells = snap.cell_types.size
    assert np.all(snap.cell_types == 5)  # axisymmetric triangles
    assert snap.cells.shape == (n_cells, 3)
    assert snap.points.shape[1] == 3 and snap.cells.max() < snap.points.shape[0]
    assert snap["D"].shape == (n_cells,) and snap.cell_data["stress"].shape == (n_cells, 6)
    assert snap.point_data["displacement"].shape == snap.points.shape
    assert np.all(np.isfinite(snap["sigma1"]))
    with pytest.raises(KeyError, match="no array 'nope'"):
        snap["nope"]
    with pytest.raises(AttributeError, match="rectilinear"):
        snap.x


def test_fluid_fields_on_the_grid(coupled_run):
    snap = shockfrac.read_run(coupled_run).fluid[-1]
    nx, ny, nz = snap.shape
    assert nz == 1 and len(snap.x) == nx + 1 and len(snap.y) == ny + 1
    p = snap.on_grid("p")
    assert p.shape == (nx, ny, 1)
    assert snap.on_grid("velocity").shape == (nx, ny, 1, 3)
    active = snap.on_grid("active")[:, :, 0] > 0.5
    # water above the cavitation cut-off (-27 MPa), the stone's cells inactive
    assert p[active].min() >= -27e6 and p.max() > 1e6 and not active.all()
    # x varies fastest in the file: on_grid(...)[i, j] is the cell at (x_i, y_j)
    assert snap["p"][1] == p[1, 0, 0] and snap["p"][nx] == p[0, 1, 0]


def test_a_shot_sequence(shot_run):
    run = shockfrac.read_run(shot_run)
    shots = run.shots
    assert [s.number for s in shots] == [1, 2]
    assert shots[1].summary["status"] == "completed"
    for shot in shots:
        assert len(shot.solid) == 3 and "L3" in shot.probes
        assert shot.history["shot"].eq(shot.number).all()
        assert shot.history["t"].iloc[-1] == pytest.approx(2e-6)
    assert run.fluid is None and run.solid is None  # the snapshots are per shot
    assert shots[1].solid[-1]["D"].max() >= shots[0].solid[-1]["D"].max()


def test_missing_folder():
    with pytest.raises(FileNotFoundError, match="no run folder"):
        shockfrac.read_run("/nonexistent/run")
