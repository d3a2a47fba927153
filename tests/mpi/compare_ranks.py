#!/usr/bin/env python3
"""Distributed fluid runs (design.md 6) against the serial run of the same case.

compare_ranks.py equal BINARY CASE RANKS WORKDIR: `shockfrac run` on one process and under
`mpirun -n RANKS`; the probes, the history and every snapshot's cell fields (the serial .vtr read
by VTK's vtkXMLRectilinearGridReader, the ranks' .pvtr by vtkXMLPRectilinearGridReader) agree to
1e-12 relative (the probes and history to their 10 printed digits).
compare_ranks.py coupled BINARY CASE RANKS WORKDIR SETTING...: a coupled case (with the --set
SETTINGs, solid.h among them) gives on RANKS ranks the first fracture of the serial run in
WORKDIR/serial (per shot for a shot sequence) and its history within 1e-12 relative (one shot:
with the solid partitioned, parallel.solid's default); RANKS 0 makes that serial run.
compare_ranks.py restart BINARY CASE RANKS SHORT END WORKDIR [SETTING...]: a run on RANKS ranks
checkpointed at SHORT and restarted to END writes the same files, byte for byte, as the
uninterrupted run (one checkpoint file per rank, the manifest naming the ranks, the decomposition
and how the files hold the solid); a restart on another rank count, or from a checkpoint whose
solid is laid out otherwise, is refused naming both; on 2 ranks, SIGTERM once the first
snapshot exists and a restart give the same files, and (fluid-only) a one-process checkpoint is
refused.
compare_ranks.py shots BINARY CASE RANKS EVERY WORKDIR SETTING...: a shot sequence on RANKS ranks
with a checkpoint every EVERY of each shot: its newest checkpoint is in the last shot; with that
one removed and what the run wrote after the one before it deleted (a crash in the last shot),
--restart from the latter writes the same files as the uninterrupted run.
compare_ranks.py faults BINARY CASE WORKDIR: a run failing on one rank stops every rank with that
rank's message (no hang); too many ranks are refused with a message; `check --ranks` prints the
decomposition.
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np

from compare_solid_ranks import probe_files


def environment():
    return dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
                OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")


def run(args, timeout=120, check=True):
    p = subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=environment())
    if check and p.returncode != 0:
        sys.exit(f"FAILED ({p.returncode}): {' '.join(args)}\n{p.stdout}\n{p.stderr}")
    return p


def mpirun(ranks):
    return ["mpirun", "-n", str(ranks), "--oversubscribe"]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def close(a, b, rel, what):
    scale = max(np.nanmax(np.abs(b)) if b.size else 0.0, 1e-300)
    diff = np.nanmax(np.abs(a - b)) if a.size else 0.0
    if a.shape != b.shape or not np.array_equal(np.isnan(a), np.isnan(b)) or diff > rel * scale:
        sys.exit(f"FAILED: {what}: shapes {a.shape} {b.shape}, max difference {diff:.3g} "
                 f"of {scale:.3g} (allowed {rel:g} relative)")
    return diff / scale


def datasets(run_dir):
    tree = ET.parse(os.path.join(run_dir, "fields", "fluid.pvd"))
    return [(float(d.get("timestep")), os.path.join(run_dir, "fields", d.get("file")))
            for d in tree.getroot().iter("DataSet")]


def read_grid(path):
    from vtkmodules.vtkIOXML import vtkXMLPRectilinearGridReader, vtkXMLRectilinearGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkXMLPRectilinearGridReader() if path.endswith(".pvtr") else \
        vtkXMLRectilinearGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    coords = [vtk_to_numpy(c) for c in (grid.GetXCoordinates(), grid.GetYCoordinates(),
                                        grid.GetZCoordinates())]
    cells = grid.GetCellData()
    fields = {cells.GetArrayName(i): vtk_to_numpy(cells.GetArray(i)).astype(float)
              for i in range(cells.GetNumberOfArrays())}
    return grid.GetDimensions(), coords, fields


def equal(binary, case, ranks, work):
    serial, parallel = os.path.join(work, "serial"), os.path.join(work, f"ranks{ranks}")
    run([binary, "run", case, "--out", serial, "--overwrite", "--quiet"])
    run(mpirun(ranks) + [binary, "run", case, "--out", parallel, "--overwrite", "--quiet"])
    worst = 0.0
    for name in sorted(os.listdir(os.path.join(serial, "probes"))):
        hs, a = read_csv(os.path.join(serial, "probes", name))
        hp, b = read_csv(os.path.join(parallel, "probes", name))
        assert hs == hp, f"probe {name}: columns {hs} vs {hp}"
        worst = max(worst, close(b, a, 1e-9, f"probe {name}"))
    hs, a = read_csv(os.path.join(serial, "history.csv"))
    hp, b = read_csv(os.path.join(parallel, "history.csv"))
    assert hs == hp
    for c, column in enumerate(hs):
        close(b[:, c], a[:, c], 1e-9, f"history {column}")
    ds, dp = datasets(serial), datasets(parallel)
    assert [t for t, _ in ds] == [t for t, _ in dp] and len(ds) >= 2, (ds, dp)
    for (t, fs), (_, fp) in zip(ds, dp):
        if ranks > 1:  # one rank writes the one-process .vtr
            assert fp.endswith(".pvtr"), fp
            pieces = len(ET.parse(fp).getroot().findall(".//Piece"))
            assert pieces == ranks, f"{fp}: {pieces} pieces for {ranks} ranks"
        dims_s, xs, fields_s = read_grid(fs)
        dims_p, xp, fields_p = read_grid(fp)
        assert dims_s == dims_p, (dims_s, dims_p)
        for a in range(3):
            close(xp[a], xs[a], 0.0, f"t = {t}: coordinates {a}")
        assert sorted(fields_s) == sorted(fields_p), (fields_s.keys(), fields_p.keys())
        for name in fields_s:
            worst = max(worst, close(fields_p[name], fields_s[name], 1e-12, f"t = {t}: {name}"))
    ss = json.load(open(os.path.join(serial, "summary.json")))
    sp = json.load(open(os.path.join(parallel, "summary.json")))
    assert ss["time"]["steps"] == sp["time"]["steps"]
    assert ss["fluid"]["cells"] == sp["fluid"]["cells"]
    halo = ""
    if ranks > 1:
        assert sp["performance"]["ranks"] == ranks and "halo" in sp["performance"]["share"]
        halo = f"; halo {sp['performance']['halo_bytes_per_rank_step'] / 1e3:.1f} kB per rank " \
            "and step"
    print(f"compare_ranks: {ranks} ranks equal the serial run ({len(ds)} snapshots, "
          f"{sp['time']['steps']} steps, largest relative difference {worst:.3g}){halo}")


def coupled(binary, case, ranks, work, settings):
    """A coupled case under mpirun -n RANKS against the serial run in WORK/serial (RANKS 0: make
    that run): the same first fracture time (within one solid step), place (within one solid
    element size, solid.h) and eroded count (within 1 %); the history's columns and the probes
    agree."""
    sets = [a for s in settings for a in ("--set", s)]
    serial = os.path.join(work, "serial")
    if ranks == 0:
        run([binary, "run", case, "--out", serial, "--overwrite", "--quiet"] + sets, timeout=900)
        fs = json.load(open(os.path.join(serial, "summary.json")))["fracture"]
        assert fs["occurred"] and fs["eroded"] > 0, "the serial run must erode for this test"
        print(f"compare_ranks: serial run: first fracture {fs['first_time'] * 1e6:.4f} us, "
              f"{fs['eroded']} eroded")
        return
    ss = json.load(open(os.path.join(serial, "summary.json")))
    out = os.path.join(work, f"ranks{ranks}")
    run(mpirun(ranks) + [binary, "run", case, "--out", out, "--overwrite", "--quiet"] + sets,
        timeout=900)
    sp = json.load(open(os.path.join(out, "summary.json")))
    assert sp["status"] == "completed", sp.get("error")
    if "shots" in ss:
        pairs = list(zip(ss["shots"], sp["shots"]))
        assert len(ss["shots"]) == len(sp["shots"]), (len(ss["shots"]), len(sp["shots"]))
    else:
        pairs = [(ss, sp)]
    dt_solid = ss["time"]["dt_solid"]
    size = settings_value(settings, "solid.h")
    for k, (a, b) in enumerate(pairs):
        fs, fp = a["fracture"], b["fracture"]
        what = f"{ranks} ranks" + (f", shot {k + 1}" if len(pairs) > 1 else "")
        assert fp["occurred"] == fs["occurred"], f"{what}: fracture {fp['occurred']}"
        if not fs["occurred"]:
            continue
        dt = abs(fp["first_time"] - fs["first_time"])
        assert dt <= dt_solid * (1 + 1e-9), f"{what}: first fracture at {fp['first_time']} s " \
            f"against {fs['first_time']} s (one solid step: {dt_solid} s)"
        dx = max(abs(p - q) for p, q in zip(fp["first_position"], fs["first_position"]))
        assert dx <= size * (1 + 1e-9), f"{what}: first fracture at {fp['first_position']} " \
            f"against {fs['first_position']} (one element: {size} m)"
        eroded_s = a["eroded"] if "eroded" in a else fs["eroded"]
        eroded_p = b["eroded"] if "eroded" in b else fp["eroded"]
        assert abs(eroded_p - eroded_s) <= 0.01 * eroded_s, f"{what}: {eroded_p} eroded " \
            f"against {eroded_s}"
    hs, ha = read_csv(os.path.join(serial, "history.csv"))
    hp, hb = read_csv(os.path.join(out, "history.csv"))
    assert hs == hp and ha.shape == hb.shape, (hs, hp, ha.shape, hb.shape)
    worst = max(np.nanmax(np.abs(hb[:, c] - ha[:, c])) / max(np.nanmax(np.abs(ha[:, c])), 1e-300)
                for c in range(ha.shape[1]))
    for key in ("cells", "active_cells"):
        assert ss["fluid"][key] == sp["fluid"][key], (key, ss["fluid"][key], sp["fluid"][key])
    probes = probe_files(os.path.join(serial, "probes"))  # a shot sequence: per shot
    for name in probes:  # the solid's and the fluid's answers, batched (one collective each)
        ps, pa = read_csv(os.path.join(serial, "probes", name))
        pp, pb = read_csv(os.path.join(out, "probes", name))
        assert ps == pp and pa.shape == pb.shape, (name, ps, pp, pa.shape, pb.shape)
        assert np.array_equal(np.isnan(pa), np.isnan(pb)), f"probe {name}: other NaN samples"
        for c in range(pa.shape[1]):
            d = np.nanmax(np.abs(pb[:, c] - pa[:, c]), initial=0.0) / \
                max(np.nanmax(np.abs(pa[:, c]), initial=0.0), 1e-300)
            assert d <= 1e-9, f"probe {name} column {ps[c]}: {d:.3g} relative"
    # Every history value the serial one (partitioned: energies are sums of the ranks' shares,
    # round-off allowed).
    assert worst <= 1e-12, f"{ranks} ranks: history differs by {worst:.3g} relative"
    exchange = ""
    if ranks > 1:
        share = sp["performance"]["share"]
        assert sp["performance"]["ranks"] == ranks
        exchange = f"; halo {share['halo']:.1%}, load exchange {share['load_exchange']:.1%} of " \
            "the wall time"
        part = sp["solid"].get("partition")
        if "parallel.solid=replicated" in settings:
            assert part is None, part
            exchange += "; solid replicated"
        else:
            assert part and part["ranks"] == ranks, part
            exchange += f"; solid partitioned ({part['rank0_elements']} + {part['rank0_ghosts']} " \
                f"elements on rank 0), surface gather " \
                f"{sp['performance']['surface_gather_bytes_per_rank_step']:.0f} B per rank and step"
    fs, fp = ss["fracture"], sp["fracture"]
    print(f"compare_ranks: {ranks} ranks: first fracture {fp['first_time'] * 1e6:.4f} us "
          f"(serial {fs['first_time'] * 1e6:.4f}), eroded {fp['eroded']} ({fs['eroded']}), "
          f"history within {worst:.3g} relative, {len(probes)} probe files{exchange}")


def settings_value(settings, key):
    value = next(s.split("=", 1)[1] for s in settings if s.startswith(key + "="))
    number, unit = value.split()
    return float(number) * {"mm": 1e-3, "m": 1.0, "um": 1e-6}[unit]


def assert_same_bytes(files, ref, other, what):
    """Each of `files` (relative) in `other` holds the bytes it holds in `ref`."""
    for f in files:
        with open(os.path.join(ref, f), "rb") as x, open(os.path.join(other, f), "rb") as y:
            assert x.read() == y.read(), f"{f} differs {what}"


def result_files(run_dir):
    """What a run writes as results (not its log, checkpoints or summary), relative paths."""
    found = []
    for root, _, files in os.walk(run_dir):
        for f in files:
            rel = os.path.relpath(os.path.join(root, f), run_dir)
            if rel.split(os.sep)[0] not in ("log.txt", "checkpoint", "summary.json"):
                found.append(rel)
    return sorted(found)


def comparable_summary(run_dir):
    s = json.load(open(os.path.join(run_dir, "summary.json")))
    s.pop("performance", None)
    s.pop("provenance", None)
    return s


def children(pid):
    """The processes whose parent is `pid` (mpirun's ranks on this machine)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    if int(f.read().rsplit(")", 1)[1].split()[1]) == pid:
                        found.append(int(entry))
            except (OSError, IndexError, ValueError):
                pass
    return found


def refused(args, *needles):
    p = run(args, timeout=60, check=False)
    assert p.returncode != 0, f"{' '.join(args)} ran"
    for n in needles:
        assert n in p.stderr, f"'{n}' not in: {p.stderr}"
    return next(line for line in p.stderr.splitlines() if needles[0] in line)


def first_snapshot(run_dir, index):
    """Snapshot `index`'s fluid .pvtr, or the solid's .pvtu (or .vtu) in a solid-only run."""
    for name in (f"fluid_{index:04d}.pvtr", f"solid_{index:04d}.pvtu", f"solid_{index:04d}.vtu"):
        if os.path.exists(os.path.join(run_dir, "fields", name)):
            return os.path.join(run_dir, "fields", name)
    return None


def check_manifest(manifest, ranks, case_text):
    assert manifest["ranks"] == ranks and len(manifest["files"]) == ranks, manifest
    has_fluid = "fluid:" in case_text
    if has_fluid:
        assert len(manifest["decomposition"]["fluid_boxes"]) == 3, manifest
    layout = manifest.get("solid", {}).get("layout")
    if "solid:" in case_text:  # parallel.solid beside a fluid, else partitioned
        replicated = has_fluid and "\n  solid: replicated" in case_text
        assert layout == ("replicated" if replicated else "partitioned"), manifest
        if layout == "replicated":
            assert "model.solid." in manifest["solid"]["shared"]["entries"], manifest
        else:
            assert manifest["solid"]["partition"].startswith("fnv1a64:"), manifest
    else:
        assert layout is None, manifest
    return layout


def restart(binary, case, ranks, short, end, work, settings):
    sets = ["--set", f"output.checkpoint.every={short}"] + \
        [a for s in settings for a in ("--set", s)]
    ref, cut = os.path.join(work, "uninterrupted"), os.path.join(work, "restarted")
    run(mpirun(ranks) + [binary, "run", case, "--out", ref, "--overwrite", "--quiet"] + sets +
        ["--set", f"time.end={end}"])
    run(mpirun(ranks) + [binary, "run", case, "--out", cut, "--overwrite", "--quiet"] + sets +
        ["--set", f"time.end={short}"])
    manifest = json.load(open(os.path.join(cut, "checkpoint", "checkpoint_0000.json")))
    layout = check_manifest(manifest, ranks, open(os.path.join(cut, "case.resolved.yaml")).read())
    if layout == "replicated":  # rank 0's file alone holds the solid
        sizes = [e["bytes"] for e in manifest["files"]]
        assert sizes[0] > max(sizes[1:]), f"state files of {sizes} bytes"
    for r, entry in enumerate(manifest["files"]):
        assert entry["rank"] == r and os.path.exists(os.path.join(cut, "checkpoint",
                                                                  entry["file"])), entry
    other = ranks + 1
    message = refused(mpirun(other) + [binary, "run", "--restart", cut, "--quiet"],
                      f"written on {ranks} ranks, this run has {other} ranks")
    run(mpirun(ranks) + [binary, "run", "--restart", cut, "--quiet", "--set", f"time.end={end}"])
    a, b = result_files(ref), result_files(cut)
    assert a == b, (a, b)
    assert_same_bytes(a, ref, cut, "after the restart")
    assert comparable_summary(ref) == comparable_summary(cut), "summary.json differs"
    if layout:  # a checkpoint whose solid is laid out otherwise is refused naming both
        path = os.path.join(cut, "checkpoint", "checkpoint_0000.json")
        other = json.load(open(path))
        other["solid"] = {"layout": "partitioned", "partition": "fnv1a64:0"} \
            if layout == "replicated" else dict(other["solid"], partition="fnv1a64:0")
        for stale in [f for f in os.listdir(os.path.dirname(path)) if f.endswith(".json")]:
            os.remove(os.path.join(os.path.dirname(path), stale))
        with open(path, "w") as f:
            json.dump(other, f)
        refused(mpirun(ranks) + [binary, "run", "--restart", cut, "--quiet"],
                "holds the solid partitioned (partition fnv1a64:0), this run steps it")
    serial = ""
    if ranks == 2:  # SIGTERM to the ranks: every rank checkpoints at the same step and stops
        signalled = os.path.join(work, "sigterm")
        shutil.rmtree(signalled, ignore_errors=True)
        args = mpirun(ranks) + [binary, "run", case, "--out", signalled, "--quiet"] + sets + \
            ["--set", f"time.end={end}"]
        p = subprocess.Popen(args, env=environment(), stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
        for _ in range(6000):  # the first snapshot: before the first step
            if first_snapshot(signalled, 0) or p.poll() is not None:
                break
            time.sleep(0.02)
        ranks_of_run = children(p.pid)  # as a scheduler signals every task (mpirun forwards late)
        for pid in ranks_of_run or [p.pid]:
            os.kill(pid, signal.SIGTERM)
        err = p.communicate(timeout=120)[1]
        status = json.load(open(os.path.join(signalled, "summary.json")))["status"]
        assert status == "interrupted", f"the run ended before the signal ({status}): {err}"
        assert "MPI_ABORT" not in err, err
        run(mpirun(ranks) + [binary, "run", "--restart", signalled, "--quiet"])
        assert_same_bytes(a, ref, signalled, "after SIGTERM and the restart")
        serial = "; stopped by SIGTERM and restarted: the same files"
    if ranks == 2 and layout is None:
        one = os.path.join(work, "one_process")
        run([binary, "run", case, "--out", one, "--overwrite", "--quiet"] + sets +
            ["--set", f"time.end={short}"])
        serial += "; " + refused(mpirun(2) + [binary, "run", "--restart", one, "--quiet"],
                                "written on 1 rank, this run has 2 ranks", "mpirun -n 1")
    print(f"compare_ranks: {ranks} ranks restarted at {short} equal the uninterrupted run "
          f"({len(a)} files, solid {layout or 'none'}); {message}{serial}")


def manifests(run_dir):
    folder = os.path.join(run_dir, "checkpoint")
    found = sorted(f for f in os.listdir(folder) if f.endswith(".json"))
    return [(os.path.join(folder, f), json.load(open(os.path.join(folder, f)))) for f in found]


def shots(binary, case, ranks, every, work, settings):
    sets = ["--set", f"output.checkpoint.every={every}"] + \
        [a for s in settings for a in ("--set", s)]
    ref, cut = os.path.join(work, "uninterrupted"), os.path.join(work, "crashed")
    for folder in (ref, cut):
        run(mpirun(ranks) + [binary, "run", case, "--out", folder, "--overwrite", "--quiet"] + sets,
            timeout=900)
    summary = json.load(open(os.path.join(ref, "summary.json")))
    count = summary["time"]["shots"]
    assert summary["damage"]["D_avg_after_shot"][0] > 0, "the first shot must damage the body"
    (newest, last), (_, before) = manifests(cut)[-1], manifests(cut)[-2]
    assert count > 1 and last["shot"] == count and before["shot"] == count, (last, before)
    check_manifest(before, ranks, open(os.path.join(cut, "case.resolved.yaml")).read())
    # A crash after the checkpoint before the newest: that one removed, and what the run wrote
    # after it (the last shot's later snapshots and collections, the tables, the summary).
    os.remove(newest)
    shot_dir = f"shot_{count:02d}"
    for pvd in [f for f in os.listdir(os.path.join(cut, "fields", shot_dir)) if f.endswith(".pvd")]:
        path = os.path.join(cut, "fields", shot_dir, pvd)
        for d in ET.parse(path).getroot().iter("DataSet"):
            if float(d.get("timestep")) > before["time"] * (1 + 1e-9):
                stem, kind = d.get("file").rsplit(".", 1)  # a .pvtr or .pvtu and its pieces
                for f in [d.get("file")] + [f"{stem}_r{r}.{kind[1:]}" for r in range(ranks)]:
                    target = os.path.join(cut, "fields", shot_dir, f)
                    if os.path.exists(target):
                        os.remove(target)
        os.remove(path)
    for f in ("history.csv", "summary.json"):
        os.remove(os.path.join(cut, f))
    shutil.rmtree(os.path.join(cut, "probes", shot_dir), ignore_errors=True)
    run(mpirun(ranks) + [binary, "run", "--restart", cut, "--quiet"], timeout=900)
    a, b = result_files(ref), result_files(cut)
    assert a == b, (a, b)
    assert_same_bytes(a, ref, cut, f"after the restart in shot {count}")
    assert comparable_summary(ref) == comparable_summary(cut), "summary.json differs"
    print(f"compare_ranks: {count} shots on {ranks} ranks restarted in shot {count} at "
          f"t = {before['time'] * 1e6:.3g} us equal the uninterrupted run ({len(a)} files)")


def faults(binary, case, work):
    out = os.path.join(work, "fails")
    p = run(mpirun(2) + [binary, "run", case, "--out", out, "--overwrite", "--quiet"],
            timeout=60, check=False)
    assert p.returncode != 0, "the failing run succeeded"
    assert "rank 1 of 2" in p.stderr and "every rank stopped" in p.stderr, p.stderr
    assert "pressure" in p.stderr or "non-finite" in p.stderr, p.stderr
    p = run(mpirun(4) + [binary, "run", case, "--out", out, "--overwrite", "--quiet",
                         "--set", "fluid.grid.h=1 mm"], timeout=60, check=False)
    assert p.returncode != 0 and "4 ranks" in p.stderr and "along x" in p.stderr, p.stderr
    p = run([binary, "check", case, "--ranks", "3"])
    assert "decomposition: 3 ranks, fluid boxes 3 x 1 x 1" in p.stdout, p.stdout
    print("compare_ranks: faults stop every rank; refusals name the count and the axis")


if __name__ == "__main__":
    if sys.argv[1] == "equal":
        equal(sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5])
    elif sys.argv[1] == "coupled":
        coupled(sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5], sys.argv[6:])
    elif sys.argv[1] == "restart":
        restart(sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5], sys.argv[6], sys.argv[7],
                sys.argv[8:])
    elif sys.argv[1] == "shots":
        shots(sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5], sys.argv[6], sys.argv[7:])
    else:
        faults(sys.argv[2], sys.argv[3], sys.argv[4])
