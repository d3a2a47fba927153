"""Python access to shockfrac's outputs (docs/user-guide.md, "Python access").

    import shockfrac
    run = shockfrac.read_run("out/validation-coarse")
    run.summary["fracture"]["location_x"]      # summary.json as a dict (SI units)
    run.history[["t", "D_avg"]]                # history.csv as a pandas DataFrame
    run.probes["L3"]                           # probes/L3.csv as a DataFrame
    snap = run.solid[-1]                       # the last solid snapshot, read on first use
    snap.cell_data["D"], snap.points           # numpy arrays
    study = shockfrac.read_study("out/studies/tensile_phase")   # study.csv as a DataFrame
"""
from .fields import FieldSeries, Snapshot
from .run import Run, Shot, read_run
from .study import read_calibration, read_study
from .units import to_si

__all__ = ["read_run", "read_study", "read_calibration", "to_si", "Run", "Shot", "FieldSeries",
           "Snapshot"]
