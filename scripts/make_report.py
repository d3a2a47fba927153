#!/usr/bin/env python3
"""Writes docs/validation.md and docs/figures/*.png from the results of `make validate`.
Every number in the report is read from a run's output; missing results are reported as missing."""
import csv
import json
import os
import shutil
import sys

import big_run_report  # scripts/: the big 3D run (issue 16)
import convergence_table  # scripts/: the mesh-convergence table
import domains_report  # scripts/: the 3D domains and placed stones (issue 18)
from report_values import get, num
import shockfrac_path  # noqa: F401 (puts the shockfrac package on sys.path)
import shockfrac

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

EXPERIMENT_LF = 7.6e-3  # m, physics.md 2.5: mean of T1..T8
EXPERIMENT_STD = 0.34e-3
L_SW = 14.49e-3  # m, c0 T for T = 10 us


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def run_summary(folder):
    """The summary of the run in `folder` (shockfrac.read_run), or None when it has none."""
    try:
        return shockfrac.read_run(folder).summary or None
    except (OSError, ValueError):
        return None


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return None


def axis_profiles(run_dir, probe, times, fields, png, title):
    try:
        rows = shockfrac.read_run(run_dir).probes.get(probe)
    except OSError:
        return False
    if rows is None or rows.empty:
        return False
    samples = rows["t"].unique()
    fig, axes = plt.subplots(len(fields), 1, figsize=(6.5, 2.6 * len(fields)), squeeze=False)
    for want in times:
        t = min(samples, key=lambda s: abs(s - want))
        sel = rows[rows["t"] == t]
        x = sel["x"] * 1e3
        for ax, (field, scale, label) in zip(axes[:, 0], fields):
            ax.plot(x, sel[field] * scale, label=f"t = {t * 1e6:.2f} us")
            ax.set_ylabel(label)
    for ax in axes[:, 0]:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0, 0].set_title(title)
    axes[-1, 0].set_xlabel("x (mm)")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return True


def study_figure(rows, x_key, y_keys, png, x_scale=1.0, x_label=None):
    rows = [r for r in rows if r["status"] == "completed"]
    if not rows:
        return False
    fig, axes = plt.subplots(1, len(y_keys), figsize=(4.2 * len(y_keys), 3.2), squeeze=False)
    for ax, (key, scale, label) in zip(axes[0], y_keys):
        pts = sorted((float(r[x_key]) * x_scale, float(r[key]) * scale) for r in rows if r[key] and r[x_key])
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-")
        ax.set_xlabel(x_label or x_key)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return True


def cell(text):
    """A study value on one table line: block-style YAML lists become [a, b]."""
    if "\n" in text or text.startswith("- "):
        return "[" + ", ".join(x.strip().lstrip("- ").strip() for x in text.split("\n") if x.strip()) + "]"
    return text.replace("|", "/")


SUMMARY_HEADER = ["| run | status | D_avg | sigma_max (MPa) | first fracture (us) | location (mm) (miss) "
                  "| critical zone x (mm), elements | largest crack at 10 us: mean x (range) (mm) | wall (s) |",
                  "|---|---|---|---|---|---|---|---|---|"]


def zone_cell(fr):
    z = fr.get("critical_zone")
    if not z:
        return "-"
    return f"{num(z['min'][0], 1e3, 3)} - {num(z['max'][0], 1e3, 3)}, {z['elements']}"


def crack_cell(fr):
    c = fr.get("largest_crack")
    if not c:
        return "-"
    return f"{num(c['x_mean'], 1e3, 3)} ({num(c['x_min'], 1e3, 3)} - {num(c['x_max'], 1e3, 3)})"


def summary_row(name, s):
    if not s:
        return f"| {name} | (no result) | | | | | | | |"
    fr = s.get("fracture", {})
    loc = fr.get("location_x")
    miss = f"{(loc - EXPERIMENT_LF) / EXPERIMENT_LF * 100:+.1f} %" if loc is not None else "-"
    first = num(fr.get("first_time"), 1e6) if fr.get("occurred") else "none"
    return (f"| {name} | {s.get('status')} | {num(get(s, 'damage.D_avg'))} | "
            f"{num(get(s, 'stress.sigma_max.value'), 1e-6)} | {first} | {num(loc, 1e3)} ({miss}) | "
            f"{zone_cell(fr)} | {crack_cell(fr)} | {num(get(s, 'performance.wall_s'), 1, 3)} |")


def study_rows(out, name):
    return [r for r in read_csv(os.path.join(out, "studies", name, "study.csv")) or []
            if r.get("status") == "completed" and r.get("damage.D_avg")]


def shots_figure(shots, figs):
    """D_avg and the eroded count after each shot of the validation-shots run."""
    d = get(shots, "damage.D_avg_after_shot") or []
    eroded = get(shots, "fracture.eroded_after_shot") or []
    if not d:
        return []
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.2))
    n = list(range(1, len(d) + 1))
    for a, ys, label in [(ax[0], d, "D_avg after the shot"), (ax[1], eroded, "eroded elements (so far)")]:
        a.plot(n[:len(ys)], ys, "o-")
        a.set_xlabel("shot")
        a.set_ylabel(label)
        a.set_xticks(n)
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figs, "shots_D_avg.png"), dpi=100)
    plt.close(fig)
    return ["![D_avg and eroded elements after each shot](figures/shots_D_avg.png)", ""]


def ensemble_section(out, figs):
    """The eight-specimen ensemble (cases/studies/ensemble_s3.yaml): per seed and mean +- std."""
    rows = read_csv(os.path.join(out, "studies", "ensemble_s3", "study.csv")) or []
    if not rows:
        return []
    seed = "solid.damage.sigma_star.seed"
    md = ["### Statistical specimens: an ensemble of eight", "",
          "cases/studies/ensemble_s3.yaml: Weibull sigma_star fields (median 16.3 MPa, modulus 10, "
          "correlation length 0.3 mm: assumed), up to five shots each, stopping at the first fracture. "
          "The experiment: 7.6 +- 0.34 mm over 8 specimens after about five shots.", "",
          "| seed | first shot | first fracture (us) | location (mm) | D_avg | eroded |",
          "|---|---|---|---|---|---|"]
    for r in rows:
        label = r.get(seed) or r.get("run")
        md.append(f"| {label} | {r.get('fracture.first_shot')} | {num(r.get('fracture.first_time'), 1e6)} | "
                  f"{num(r.get('fracture.location_x'), 1e3)} | {num(r.get('damage.D_avg'))} | "
                  f"{num(r.get('fracture.eroded'), 1.0, 5)} |")
    done = [r for r in rows if r.get("status") == "completed"]
    if done:
        study_figure(done, seed, [("fracture.location_x", 1e3, "fracture location (mm)"),
                                  ("fracture.first_shot", 1.0, "shots to first fracture")],
                     os.path.join(figs, "ensemble_s3.png"), x_label="seed")
        md += ["", "![ensemble](figures/ensemble_s3.png)"]
    return md + [""]


def two_target_section(out, figs):
    """The two-target calibration of make validate (location and shots to fracture)."""
    txt = os.path.join(out, "calibration_shots.txt")
    if not os.path.exists(txt):
        return []
    md = ["### Two-target calibration (physics.md 6.7)", "", "```", open(txt).read().strip(), "```", ""]
    png = os.path.join(out, "calibration_shots", "calibration_map.png")
    if os.path.exists(png):
        shutil.copy(png, os.path.join(figs, "calibration_two_targets.png"))
        md += ["![two-target calibration map](figures/calibration_two_targets.png)", ""]
    return md


def soak_section(out):
    """The soak runs of scripts/soak.sh (issue 19): peak RSS at a quarter of the run and at its end."""
    soak = os.path.join(out, "soak")
    rows = []
    for name, label in (("fluid-20x", "free_pulse, 20x its steps (to 120 us)"),
                        ("coupled-fragmentation", "SW-A4 x 1.5 to 20 us (heavy fragmentation)")):
        hist = read_csv(os.path.join(soak, name, "history.csv"))
        s = run_summary(os.path.join(soak, name))
        if not hist or not s or "peak_rss_MB" not in hist[0]:
            continue
        t_end = float(hist[-1]["t"])
        quarter = next(r for r in hist if float(r["t"]) >= 0.25 * t_end)
        rss_q, rss_end = float(quarter["peak_rss_MB"]), float(hist[-1]["peak_rss_MB"])
        rows.append(f"| {label} | {len(hist) - 1} | {get(s, 'fracture.eroded') or 0} | "
                    f"{num(rss_q, 1, 4)} | {num(rss_end, 1, 4)} | {100 * (rss_end / rss_q - 1):+.1f} % | "
                    f"{num(get(s, 'performance.wall_s'), 1, 4)} |")
    if not rows:
        return []
    return ["## Soak runs (bounded memory)", "",
            "scripts/soak.sh, in `make validate`: each run at the case's own h with the peak resident "
            "memory in history.csv (`output.history_memory`); scripts/check_memory_growth.py fails a "
            "run whose end exceeds its value at a quarter of the run by more than 10 %.", "",
            "| run | history rows | eroded | peak RSS at 1/4 (MB) | at the end (MB) | growth | wall (s) |",
            "|---|---|---|---|---|---|---|", *rows, ""]


def monotone(pairs):
    ys = [y for _, y in sorted(pairs)]
    return all(b > a for a, b in zip(ys, ys[1:]))


def rise_sentence(label, pts, what, x_scale, unit):
    """'D_avg rises monotonically with <what>, from .. to ..' for (x, D_avg) points."""
    lo, hi = min(pts), max(pts)
    trend = "rises monotonically" if monotone(pts) else "is not monotone"
    return (f"- {label}: D_avg {trend} with {what}, from {lo[1]:.3g} at {lo[0] * x_scale:.3g} {unit} "
            f"to {hi[1]:.3g} at {hi[0] * x_scale:.3g} {unit}.")


def trends(out):
    """The studies' trends in words, each computed from its study.csv."""
    md = ["## Trends", ""]
    rows = study_rows(out, "tensile_phase")
    if rows:
        pts = [(float(r["energy.E_p_tensile"]), float(r["damage.D_avg"])) for r in rows]
        md.append(rise_sentence("Tensile phase (SW-A1..A5)", pts, "the tensile energy", 1e3, "mJ"))
    for name in ("magnitude_sw-a1", "magnitude_sw-a4"):
        rows = study_rows(out, name)
        if rows:
            pts = [(float(r["shock.p_max"]), float(r["damage.D_avg"])) for r in rows]
            md.append(rise_sentence(f"Magnitude ({name[-5:].upper()})", pts, "p_max", 1e-6, "MPa"))
    for name in ("body_size_sw-a1", "body_size_sw-a4"):
        rows = study_rows(out, name)
        if rows:
            pts = [(float(r["solid.body.length"].split()[0]) * 1e-3 / L_SW, float(r["damage.D_avg"])) for r in rows]
            top = max(pts, key=lambda p: p[1])
            md.append(f"- Body size ({name[-5:].upper()}): D_avg is largest at L / L_SW = {top[0]:.3g} ({top[1]:.3g}) "
                      f"over {min(pts)[0]:.3g}..{max(pts)[0]:.3g}.")
    rows = study_rows(out, "mesh_sensitivity")
    if rows:
        locs = ", ".join(f"{r['solid.h']}: {num(r['fracture.location_x'], 1e3)} mm" for r in rows)
        md.append(f"- Mesh sensitivity (solid h): first-fracture location {locs}.")
    rows = study_rows(out, "tensile_removed")
    if len(rows) == 2:
        a, b = rows
        md.append(f"- Tensile phase removed: first fracture at {num(b['fracture.first_time'], 1e6)} us, "
                  f"{num(b['fracture.location_x'], 1e3)} mm against {num(a['fracture.first_time'], 1e6)} us, "
                  f"{num(a['fracture.location_x'], 1e3)} mm with it; D_avg {num(b['damage.D_avg'])} against "
                  f"{num(a['damage.D_avg'])}.")
    return md + [""]


def main(out, docs):
    figs = os.path.join(docs, "figures")
    os.makedirs(figs, exist_ok=True)
    md = ["# shockfrac verification and validation report", "",
          "Generated by `scripts/make_report.py` from the outputs of `make validate` "
          f"(folder `{out}`). Every number below is read from those outputs. Wall times were measured "
          "on a 2-core workstation, at times shared with compilations: read them as upper bounds.", ""]

    md += ["## Incident waveforms (model.md 6.2-6.3)", ""]
    table = load_json(os.path.join(out, "waveforms.json"))
    if os.path.exists(os.path.join(out, "waveforms.png")):
        shutil.copy(os.path.join(out, "waveforms.png"), os.path.join(figs, "waveforms.png"))
        md += ["![SW-A1..A5](figures/waveforms.png)", ""]
    if table:
        rows = table if isinstance(table, list) else table.get("waveforms", table.get("rows", []))
        md += ["| shock | K | p_min (MPa) | t_r (ns) | E_p (mJ, d = 9.43 mm) |", "|---|---|---|---|---|"]
        for r in rows:
            md.append(f"| {r.get('name', r.get('preset', '?'))} | {num(r.get('K'), 1, 4)} | {num(r.get('p_min'), 1e-6)} "
                      f"| {num(r.get('t_r'), 1e9, 3)} | {num(r.get('E_p'), 1e3)} |")
        md.append("")

    md += ["## The validation case (model.md 6.6)", ""]
    v = run_summary(os.path.join(out, "validation"))
    vc = run_summary(os.path.join(out, "validation-calibrated"))
    v3 = run_summary(os.path.join(out, "validation-3d"))
    md += [f"Experiment: fracture plane at L_f = {EXPERIMENT_LF * 1e3:.1f} +- {EXPERIMENT_STD * 1e3:.2f} mm "
           "from the proximal face (8 specimens); the paper's simulation with the default parameters: 6.85 mm. "
           "The axisymmetric runs use solid h = 0.03 mm and fluid h = 0.05 mm with MP5 unless stated.", "",
           *SUMMARY_HEADER,
           summary_row("axisymmetric, default damage parameters", v),
           summary_row("axisymmetric, calibrated parameters", vc),
           summary_row("3D slice (solid and fluid h = 0.1 mm)", v3),
           summary_row("axisymmetric at the 3D slice's h (validation-coarse)",
                       run_summary(os.path.join(out, "validation-coarse"))), ""]
    for label, run in (("The 3D slice", v3), ("The calibrated run", vc), ("The default run", v)):
        if run and run.get("status") != "completed":
            md += [f"{label} stopped at t = {num(get(run, 'time.reached'), 1e6)} us: "
                   f"{cell(run.get('error', ''))} Its summary up to the stop is in the table.", ""]
    vl = run_summary(os.path.join(out, "validation-van-leer"))
    vf = run_summary(os.path.join(out, "validation-fluid-h025"))
    vff = run_summary(os.path.join(out, "validation-fluid-h0125"))
    md += ["### Fluid scheme and resolution", "",
           "The predicted fracture hinges on the incident peak the fluid delivers to the stone. Van Leer "
           "MUSCL (model.md 7.1, the paper's scheme) flattens the peak of the steepening 52 MPa wave at "
           "fluid h = 0.05 mm; MP5 keeps it (docs: README, tests/verification/fluid/test_incident_pulse.cpp). "
           "Default damage parameters:", "",
           *SUMMARY_HEADER,
           summary_row("van Leer MUSCL, fluid h = 0.05 mm", vl),
           summary_row("MP5, fluid h = 0.05 mm", v),
           summary_row("MP5, fluid h = 0.025 mm", vf),
           *([summary_row("MP5, fluid h = 0.0125 mm", vff)] if vff else []), "",
           "The critical zone is where every element was within 90 % of D_c when the first one eroded: "
           "a wide zone means the first crack could almost equally have formed anywhere in it, and the "
           "predicted location (the mean x of the first five erosions) is ill-conditioned. The largest "
           "crack is the connected set of eroded elements with the most volume at the end of the run "
           "(at the stop for a failed run).", ""]
    if v and "energy" in v:
        e = v["energy"]
        md += [f"Energy budget (axisymmetric, default parameters): E_p = {num(e['E_p'], 1e3)} mJ, "
               f"E_T = {num(e['E_T'], 1e3)} mJ, E_fr = {num(e['E_fr'], 1e3)} mJ, efficiency = {num(e['efficiency'])} "
               "(the paper: E_p ~ 40.0 mJ, E_T ~ 20.3 mJ).", ""]
    if axis_profiles(os.path.join(out, "validation"), "L3", [4.21e-6, 6.45e-6, 7.25e-6],
                     [("sigma1", 1e-6, "sigma_1 (MPa)"), ("D", 1.0, "D")],
                     os.path.join(figs, "axis_profiles.png"), "L3: on the axis, default parameters"):
        md += ["![sigma_1 and D on the axis](figures/axis_profiles.png)", ""]
    if v:
        p = v.get("performance", {})
        md += [f"Performance of the axisymmetric validation run: wall {num(p.get('wall_s'), 1, 4)} s on "
               f"{p.get('threads')} threads, {num(p.get('ns_per_cell_stage'), 1, 3)} core-ns per fluid cell and "
               f"stage, {num(p.get('ns_per_element_step'), 1, 3)} core-ns per solid element and step, peak memory "
               f"{num(p.get('peak_rss_mb'), 1, 4)} MB; shares of the wall time: "
               + ", ".join(f"{k} {v:.2f}" for k, v in p.get("share", {}).items()) + ".", ""]

    conv = os.path.join(out, "convergence")
    if os.path.isdir(conv):
        md += ["## Mesh convergence of fracture (docs/model.md 5.2)", "",
               "The validation case at solid h = 0.06, 0.03 and 0.015 mm (fluid h = 0.05 mm, MP5), with the "
               "paper's local damage and with the default nonlocal damage (l = 0.1 mm, release and dangling "
               "rule on). Volumes and areas for the full body; efficiency = E_fr / W_in.", "",
               *convergence_table.table(conv), ""]

    shots = run_summary(os.path.join(out, "validation-shots"))
    if shots and shots.get("shots"):
        md += ["## Many shots (docs/model.md 5.6)", "",
               "The validation case shot five times, the damage carried from shot to shot; D_avg and "
               "the eroded elements are those of the body after each shot, the fracture columns that "
               "shot's own first erosion.", "",
               "| shot | status | D_avg | eroded (so far) | first fracture (us) | location (mm) | largest crack (mm^3) | W_in (mJ) |",
               "|---|---|---|---|---|---|---|---|"]
        for k in shots["shots"]:
            fr, lc = k.get("fracture", {}), k.get("largest_crack") or {}
            md.append(f"| {k['shot']} | {k['status']} | {num(k.get('D_avg'))} | {k.get('eroded')} | "
                      f"{num(fr.get('first_time'), 1e6)} | {num(fr.get('location_x'), 1e3)} | "
                      f"{num(lc.get('volume'), 1e9)} | {num(k.get('W_in'), 1e3)} |")
        first = get(shots, "fracture.first_shot")
        md += ["", f"First fracture in shot {first if first is not None else '(none)'}; wall "
               f"{num(get(shots, 'performance.wall_s'), 1, 4)} s on {get(shots, 'performance.threads')} "
               "threads for the sequence.", ""]

    if shots and shots.get("shots"):
        md += shots_figure(shots, figs)
    md += ensemble_section(out, figs)
    md += two_target_section(out, figs)
    md += domains_report.section(out, figs)
    md += big_run_report.section(out)

    md += ["## Calibration (model.md 6.6)", ""]
    cal_txt = os.path.join(out, "calibration.txt")
    if os.path.exists(cal_txt):
        md += ["```", open(cal_txt).read().strip(), "```", ""]
        png = os.path.join(out, "calibration", "calibration_map.png")
        if os.path.exists(png):
            shutil.copy(png, os.path.join(figs, "calibration_map.png"))
            md += ["![calibration map](figures/calibration_map.png)", ""]
    else:
        md += ["(no calibration result)", ""]

    md += ["## Studies", ""]
    studies = [
        ("tensile_phase", "energy.E_p_tensile", 1e3, "E_p of the tensile phase (mJ)"),
        ("body_size_sw-a1", "solid.body.length", None, "L / L_SW"),
        ("body_size_sw-a4", "solid.body.length", None, "L / L_SW"),
        ("magnitude_sw-a1", "shock.p_max", 1e-6, "p_max (MPa)"),
        ("magnitude_sw-a4", "shock.p_max", 1e-6, "p_max (MPa)"),
        ("mesh_sensitivity", "solid.h", None, "solid h"),
        ("tensile_removed", "energy.E_p_tensile", 1e3, "E_p of the tensile phase (mJ)"),
    ]
    for name, x_key, x_scale, x_label in studies:
        rows = read_csv(os.path.join(out, "studies", name, "study.csv"))
        md += [f"### {name}", ""]
        if not rows:
            md += ["(no result)", ""]
            continue
        for r in rows:  # lengths and sizes as numbers (mm) for plotting
            for k in ("solid.body.length", "solid.h"):
                if k in r and r[k].endswith("mm"):
                    r[k] = f"{float(r[k].split()[0]) * (1e-3 / L_SW if k == 'solid.body.length' else 1.0):.4g}"
        summary_keys = ("damage.", "stress.", "fracture.", "energy.", "performance.", "shock.p_max", "shock.p_min")
        varied = [k for k in rows[0].keys() if k not in ("run", "status", "message") and "." in k
                  and not k.startswith(summary_keys)]
        labels = {"solid.body.length": "L / L_SW", "solid.h": "solid h (mm)"}
        md += ["| run | " + " | ".join(labels.get(k, k) for k in varied) + " | status | D_avg | sigma_max (MPa) | fracture at (mm) | E_p (mJ) | E_p tensile (mJ) |",
               "|---|" + "---|" * len(varied) + "---|---|---|---|---|---|"]
        for r in rows:
            md.append(f"| {r['run']} | " + " | ".join(cell(r[k]) for k in varied) +
                      f" | {r['status']} | {num(r['damage.D_avg'])} | {num(r['stress.sigma_max.value'], 1e-6)} | "
                      f"{num(r['fracture.location_x'], 1e3)} | {num(r['energy.E_p'], 1e3)} | {num(r['energy.E_p_tensile'], 1e3)} |")
        md.append("")
        for r in rows:
            if r["status"] != "completed":
                md += [f"Run {r['run']} {r['status']} (its summary up to the stop is in the table): "
                       f"{cell(r.get('message', ''))}", ""]
        png = os.path.join(figs, f"study_{name}.png")
        if study_figure(rows, x_key, [("damage.D_avg", 1.0, "D_avg"), ("stress.sigma_max.value", 1e-6, "sigma_max (MPa)")],
                        png, x_scale or 1.0, x_label):
            md += [f"![{name}](figures/study_{name}.png)", ""]

    md += soak_section(out)
    md += trends(out)
    with open(os.path.join(docs, "validation.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print(os.path.join(docs, "validation.md"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/validate", sys.argv[2] if len(sys.argv) > 2 else "docs")
