"""A run folder (docs/user-guide.md section 4) as a Run: summary, history, probes, fields, shots."""
import json
import os

import pandas as pd

from .fields import FieldSeries


def _read_csv(path):
    return pd.read_csv(path) if os.path.exists(path) else None


class _Outputs:
    """What a run and each shot of a sequence share: probes and fields folders, read lazily."""

    def __init__(self, fields_dir, probes_dir):
        self.fields_dir, self.probes_dir = fields_dir, probes_dir
        self._probes, self._series = None, {}

    @property
    def probes(self):
        """{probe name: DataFrame with columns t, x, y, z and the probe's fields}."""
        if self._probes is None:
            names = sorted(f[:-4] for f in os.listdir(self.probes_dir)
                           if f.endswith(".csv")) if os.path.isdir(self.probes_dir) else []
            self._probes = {n: pd.read_csv(os.path.join(self.probes_dir, n + ".csv")) for n in names}
        return self._probes

    def _field(self, name):
        if name not in self._series:
            self._series[name] = FieldSeries.from_folder(self.fields_dir, name)
        return self._series[name]

    @property
    def solid(self):
        """The solid snapshots (FieldSeries of .vtu files), or None."""
        return self._field("solid")

    @property
    def fluid(self):
        """The fluid snapshots (FieldSeries of .vtr files), or None."""
        return self._field("fluid")

    @property
    def fields(self):
        """{'solid': FieldSeries, 'fluid': FieldSeries} for the series the folder has."""
        return {k: s for k in ("solid", "fluid") if (s := self._field(k)) is not None}


class Shot(_Outputs):
    """One shot of a shot sequence: its number (from 1), its entry of summary.json's `shots`, its
    rows of history.csv, and its own fields/shot_NN and probes/shot_NN."""

    def __init__(self, run, number, entry):
        tag = f"shot_{number:02d}"
        super().__init__(os.path.join(run.path, "fields", tag), os.path.join(run.path, "probes", tag))
        self.number, self.summary, self._run = number, entry, run

    def __repr__(self):
        return f"Shot({self.number}, status={self.summary.get('status')!r})"

    @property
    def history(self):
        h = self._run.history
        return None if h is None else h[h["shot"] == self.number].reset_index(drop=True)


class Run(_Outputs):
    """A run folder. summary: summary.json as a dict (SI); history: history.csv as a DataFrame;
    probes: {name: DataFrame}; solid, fluid: FieldSeries (None when absent); shots: [Shot] for a
    shot sequence (empty otherwise); case_text, log_text: case.resolved.yaml and log.txt."""

    def __init__(self, path):
        if not os.path.isdir(path):
            raise FileNotFoundError(f"shockfrac: no run folder {path}")
        super().__init__(os.path.join(path, "fields"), os.path.join(path, "probes"))
        self.path = path
        summary = os.path.join(path, "summary.json")
        if os.path.exists(summary):
            with open(summary) as f:
                self.summary = json.load(f)
        else:
            self.summary = {}
        self._history = None

    def __repr__(self):
        return f"Run({self.path!r}, case={self.name!r}, status={self.status!r})"

    name = property(lambda self: self.summary.get("case"))
    status = property(lambda self: self.summary.get("status"))
    geometry = property(lambda self: self.summary.get("geometry"))

    def get(self, key_path, default=None):
        """A summary value by its dotted path ('fracture.location_x'), or `default`."""
        value = self.summary
        for key in key_path.split("."):
            if not isinstance(value, dict) or key not in value:
                return default
            value = value[key]
        return value

    @property
    def history(self):
        if self._history is None:
            self._history = _read_csv(os.path.join(self.path, "history.csv"))
        return self._history

    @property
    def shots(self):
        return [Shot(self, int(e["shot"]), e) for e in self.summary.get("shots", [])]

    def _text(self, name):
        p = os.path.join(self.path, name)
        if not os.path.exists(p):
            return None
        with open(p) as f:
            return f.read()

    case_text = property(lambda self: self._text("case.resolved.yaml"))
    log_text = property(lambda self: self._text("log.txt"))


def read_run(path):
    """The run folder at `path` (or the folder of its summary.json) as a Run. Raises
    FileNotFoundError when the folder does not exist."""
    if os.path.basename(path) == "summary.json":
        path = os.path.dirname(path) or "."
    return Run(path)
