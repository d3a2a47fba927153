#!/usr/bin/env python3
"""Solid-only runs on several ranks (design.md 6, the partitioned solid) against the serial run.

compare_solid_ranks.py BINARY CASE RANKS WORKDIR [--erodes] [SETTING...]: `shockfrac run` on one
process and under `mpirun -n RANKS`, with each SETTING given as --set (shots.count=2: a shot
sequence, each shot's snapshots and probes compared). Every snapshot's point and cell fields
(.vtu, VTK's reader; on several ranks the .pvtu of the ranks' pieces, VTK's parallel reader) and
the probes are equal to the bit; the history and the summary's energies agree to 1e-12 relative of
each column's largest value (the ranks' energy shares are summed in another order); the eroded
count, first fracture and peak stress are equal. --erodes: the run must erode elements.
"""
import csv
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np


def run(args, timeout=240, check=True):
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1",
               OMPI_MCA_mpi_yield_when_idle="1")
    p = subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=env)
    if check and p.returncode != 0:
        sys.exit(f"FAILED ({p.returncode}): {' '.join(args)}\n{p.stdout}\n{p.stderr}")
    return p


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def read_vtu(path):
    """A .vtu, or the .pvtu of a partitioned solid's pieces (VTK's parallel reader joins them),
    as its fields per cell: cell fields as they are, point fields and the points per cell corner
    (the pieces repeat the nodes they share), with the cells in the order of their corners'
    coordinates (the pieces hold them in another order)."""
    from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else \
        vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    cells = grid.GetNumberOfCells()
    corners = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(cells, -1)
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    key = points[corners].reshape(cells, -1)
    order = np.lexsort(key.T[::-1])
    out = {"points": key[order]}
    for kind, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData())):
        for i in range(data.GetNumberOfArrays()):
            values = vtk_to_numpy(data.GetArray(i)).astype(float)
            values = values[corners].reshape(cells, -1) if kind == "point" else values
            out[f"{kind}:{data.GetArrayName(i)}"] = values[order]
    return out


def relative(a, b):
    scale = max(np.nanmax(np.abs(b)) if b.size else 0.0, 1e-300)
    return (np.nanmax(np.abs(a - b)) if a.size else 0.0) / scale


def collections(fields):
    """The solid.pvd files under fields/ (a shot sequence: one per shot), relative to it."""
    return sorted(os.path.relpath(os.path.join(d, "solid.pvd"), fields)
                  for d, _, files in os.walk(fields) if "solid.pvd" in files)


def probe_files(probes):
    """The probe tables under probes/ (a shot sequence: per shot), relative to it."""
    return sorted(os.path.relpath(os.path.join(d, f), probes)
                  for d, _, files in os.walk(probes) for f in files if f.endswith(".csv"))


def main(binary, case, ranks, work, erodes, settings):
    serial, parallel = os.path.join(work, "serial"), os.path.join(work, f"ranks{ranks}")
    sets = [a for s in settings for a in ("--set", s)]
    run([binary, "run", case, "--out", serial, "--overwrite", "--quiet"] + sets)
    run(["mpirun", "-n", str(ranks), "--oversubscribe", binary, "run", case, "--out", parallel,
         "--overwrite", "--quiet"] + sets)
    pvds = collections(os.path.join(serial, "fields"))
    assert pvds and pvds == collections(os.path.join(parallel, "fields")), pvds
    snapshots = []
    for pvd in pvds:
        here = os.path.dirname(pvd)
        names = [os.path.join(here, d.get("file")) for d in
                 ET.parse(os.path.join(serial, "fields", pvd)).getroot().iter("DataSet")]
        assert len(names) >= 2, names
        pieces = [os.path.join(here, d.get("file")) for d in
                  ET.parse(os.path.join(parallel, "fields", pvd)).getroot().iter("DataSet")]
        expected = [n.replace(".vtu", ".pvtu") for n in names] if ranks > 1 else names
        assert pieces == expected, (pieces, expected)  # several ranks: a .pvtu of pieces
        snapshots += list(zip(names, pieces))
    for name, joined in snapshots:
        a = read_vtu(os.path.join(serial, "fields", name))
        b = read_vtu(os.path.join(parallel, "fields", joined))
        assert sorted(a) == sorted(b), (sorted(a), sorted(b))
        for key in a:
            if not np.array_equal(a[key], b[key], equal_nan=True):
                sys.exit(f"FAILED: {name} {key}: largest relative difference "
                         f"{relative(b[key], a[key]):.3g} (expected the same bits)")
    probes = probe_files(os.path.join(serial, "probes"))
    assert probes == probe_files(os.path.join(parallel, "probes")), probes
    for name in probes:
        ha, a = read_csv(os.path.join(serial, "probes", name))
        hb, b = read_csv(os.path.join(parallel, "probes", name))
        assert ha == hb and np.array_equal(a, b, equal_nan=True), f"probe {name} differs"
    ha, a = read_csv(os.path.join(serial, "history.csv"))
    hb, b = read_csv(os.path.join(parallel, "history.csv"))
    assert ha == hb and a.shape == b.shape, (ha, hb, a.shape, b.shape)
    worst = 0.0
    for c, column in enumerate(ha):
        d = relative(b[:, c], a[:, c])
        if d > 1e-12:
            sys.exit(f"FAILED: history {column}: relative difference {d:.3g} > 1e-12")
        worst = max(worst, d)
    ss = json.load(open(os.path.join(serial, "summary.json")))
    sp = json.load(open(os.path.join(parallel, "summary.json")))
    assert ss["time"]["steps"] == sp["time"]["steps"]
    for block, key in (("fracture", "eroded"), ("fracture", "first_time"),
                       ("fracture", "first_position"), ("fracture", "area"),
                       ("damage", "D_avg"), ("damage", "D_max"), ("stress", "sigma_max")):
        assert ss[block][key] == sp[block][key], (block, key, ss[block][key], sp[block][key])
    for key in ("W_in", "E_k", "E_s", "E_d", "E_er", "E_q"):
        x, y = ss["energy"][key], sp["energy"][key]
        # Finite (summary.json writes null otherwise): E_d of an element released to k = 0 was
        # 0 / 0 before explicit_dynamics took its undamaged energy from the strains.
        assert x is not None and y is not None, (key, x, y)
        scale = max(abs(ss["energy"]["W_in_max"]), 1e-300)
        assert abs(x - y) <= 1e-12 * scale, (key, x, y)
        worst = max(worst, abs(x - y) / scale)
    if erodes:
        assert ss["fracture"]["eroded"] > 0, "the case did not erode"
    if "shots" in ss:  # each shot's outcome, and the damage carried from one to the next
        assert len(ss["shots"]) == len(sp["shots"]) >= 2, (ss["shots"], sp["shots"])
        assert ss["damage"]["D_avg_after_shot"] == sp["damage"]["D_avg_after_shot"]
        assert ss["fracture"]["eroded_after_shot"] == sp["fracture"]["eroded_after_shot"]
        assert ss["fracture"]["first_shot"] == sp["fracture"]["first_shot"]
    if ranks > 1:
        assert sp["solid"]["partition"]["ranks"] == ranks, sp["solid"]
        p = run(["mpirun", "-n", str(ranks), "--oversubscribe", binary, "run", case, "--out",
                 os.path.join(work, "wetted"), "--overwrite", "--quiet", "--set",
                 "solid.load.faces=wetted"] + sets, timeout=60, check=False)
        assert p.returncode != 0 and "solid.load.faces = wetted" in p.stderr, p.stderr
        p = run([binary, "check", case, "--ranks", str(ranks)])
        assert f"solid partition: {ranks} ranks by" in p.stdout, p.stdout
    print(f"compare_solid_ranks: {ranks} ranks equal the serial run ({len(snapshots)} snapshots, "
          f"{sp['time']['steps']} steps, {ss['fracture']['eroded']} eroded; fields and probes "
          f"to the bit, energies and history within {worst:.3g} relative)")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], "--erodes" in sys.argv[5:],
         [a for a in sys.argv[5:] if a and a != "--erodes"])
