"""A study's study.csv and a calibration's calibration.csv as pandas DataFrames."""
import os

import pandas as pd


def _table(path, name):
    file = os.path.join(path, name) if os.path.isdir(path) else path
    if not os.path.exists(file):
        raise FileNotFoundError(f"shockfrac: no {name} in {path}")
    # Varied values stay text ("0.03 mm", "[16.5 mm, 8 mm]"; shockfrac.to_si reads the first kind);
    # empty summary cells (no fracture) are NaN.
    table = pd.read_csv(file, keep_default_na=False, na_values=[""], dtype={"message": str})
    table.attrs["path"] = file
    return table


def read_study(path):
    """A study folder's study.csv (or the file itself) as a DataFrame, one row per run: run,
    status, the varied keys, the summary columns, message. A calibration folder (with
    calibration.csv and no study.csv) gives its calibration table (read_calibration)."""
    if os.path.isdir(path) and not os.path.exists(os.path.join(path, "study.csv")) and \
            os.path.exists(os.path.join(path, "calibration.csv")):
        return read_calibration(path)
    table = _table(path, "study.csv")
    folder = os.path.dirname(table.attrs["path"])
    if "run" in table:
        # an ensemble's closing mean and std rows have no folder
        table["folder"] = [os.path.join(folder, "runs", f"{int(r):03d}") if str(r).isdigit() else ""
                           for r in table["run"]]
    return table


def read_calibration(path):
    """A calibration folder's calibration.csv (or the file) as a DataFrame: stage, s, alpha,
    location_x, residual (NaN where a run did not fracture)."""
    return _table(path, "calibration.csv")
