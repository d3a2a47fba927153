#!/usr/bin/env python3
"""Writes RUN_DIR/report.html: one self-contained page (PNG figures embedded as base64 data URIs,
no network) on a shockfrac run: the case summary, the energy budget and D_avg, D_avg, eroded count
and sigma_1 max over time (history.csv), the axis profiles at the output times (probes/), the damage
and sigma_1 picture at the last snapshot (plot_damage.py), D_avg per shot, and the performance.
Usage: make_run_report.py RUN_DIR [OUT.html]"""
import base64
import csv
import html
import io
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_damage  # noqa: E402

MAX_PROFILE_TIMES = 8


def read_csv(path):
    """{column: [float]} of a CSV with a header row."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    cols = {name: [] for name in header}
    for row in body:
        for name, value in zip(header, row):
            try:
                cols[name].append(float(value))
            except ValueError:
                cols[name].append(math.nan)
    return cols


def png_uri(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def file_uri(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def fmt(value, scale=1.0, unit="", digits=4):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        text = f"{value * scale:.{digits}g}"
        return text + (" " + unit if unit else "")
    return html.escape(str(value))


def table(rows, head=None):
    out = ["<table>"]
    if head:
        out.append("<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>")
    for row in rows:
        out.append("<tr>" + "".join(f"<td>{cell}</td>" for cell in row) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def figure(uri, caption):
    return (f'<figure><img src="{uri}" alt="{html.escape(caption)}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def case_section(s):
    fr = s.get("fracture", {})
    rows = [
        ("case", fmt(s.get("case"))), ("geometry", fmt(s.get("geometry"))),
        ("status", fmt(s.get("status")) + (f" ({fmt(s.get('error'))})" if s.get("error") else "")),
        ("time reached", fmt(s.get("time", {}).get("reached"), 1e6, "us") + " of "
         + fmt(s.get("time", {}).get("end"), 1e6, "us")),
        ("steps", fmt(s.get("time", {}).get("steps"))),
    ]
    if "fluid" in s:
        rows.append(("fluid cells", f"{fmt(s['fluid'].get('cells'))}, smallest spacing "
                     f"{fmt(s['fluid'].get('min_spacing'), 1e3, 'mm')}"))
    if "solid" in s:
        rows.append(("solid mesh", f"{fmt(s['solid'].get('elements'))} elements, "
                     f"{fmt(s['solid'].get('nodes'))} nodes, volume "
                     f"{fmt(s['solid'].get('volume'), 1e9, 'mm3')}"))
    if "shock" in s:
        rows.append(("incident wave", f"peak {fmt(s['shock'].get('p_max'), 1e-6, 'MPa')}, tensile "
                     f"{fmt(s['shock'].get('p_min'), 1e-6, 'MPa')}, rise "
                     f"{fmt(s['shock'].get('t_r'), 1e9, 'ns')}"))
    if "damage" in s:
        rows.append(("damage", f"D_avg {fmt(s['damage'].get('D_avg'))}, "
                     f"D_max {fmt(s['damage'].get('D_max'))}"))
    if "stress" in s:
        sm = s["stress"].get("sigma_max", {})
        rows.append(("sigma_1 max", f"{fmt(sm.get('value'), 1e-6, 'MPa')} at t = "
                     f"{fmt(sm.get('time'), 1e6, 'us')}"))
    if fr:
        if fr.get("occurred"):
            rows.append(("fracture", f"first erosion at t = {fmt(fr.get('first_time'), 1e6, 'us')}, "
                         f"location x = {fmt(fr.get('location_x'), 1e3, 'mm')}; "
                         f"{fmt(fr.get('eroded'))} eroded elements, {fmt(fr.get('cracks'))} crack(s), "
                         f"area {fmt(fr.get('area'), 1e6, 'mm2')}"))
        else:
            rows.append(("fracture", "none"))
    return "<h2>Case</h2>\n" + table(rows)


def energy_section(s):
    e = s.get("energy")
    if not e:
        return ""
    names = [("E_p", "incident, over the body's cross-section (Eq. 20)"),
             ("E_p_tensile", "its tensile phase"),
             ("E_T", "received by the solid (measured W_in)"),
             ("E_T_estimate", "normal-incidence acoustic estimate"),
             ("E_fr", "Griffith fracture energy A_fr gamma_s"),
             ("E_k", "solid kinetic"), ("E_s", "solid strain"), ("E_d", "dissipated by damage"),
             ("E_er", "removed with eroded elements"), ("E_q", "bulk viscosity")]
    rows = [(n, fmt(e.get(n), 1e3, "mJ"), what) for n, what in names if n in e]
    rows.append(("efficiency", fmt(e.get("efficiency")), "E_fr / E_T"))
    rows.append(("closure", fmt(e.get("closure")), "max |residual| / max W_in over the run"))
    return "<h2>Energy budget</h2>\n" + table(rows, ["quantity", "value", "meaning"])


def history_section(run_dir, s):
    path = os.path.join(run_dir, "history.csv")
    if not os.path.exists(path):
        return "<h2>Over time</h2><p>No history.csv.</p>"
    h = read_csv(path)
    panels = [(c, label, scale) for c, label, scale in
              [("D_avg", "D_avg", 1.0), ("eroded", "eroded elements", 1.0),
               ("sigma1_max", "sigma_1 max (MPa)", 1e-6), ("max_overpressure",
                                                           "max |p - p0| in water (MPa)", 1e-6)]
              if c in h]
    if "t" not in h or not panels:
        return ""
    panels = panels[:3] if "D_avg" in h else panels
    shots = h.get("shot")
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4), squeeze=False)
    for ax, (c, label, scale) in zip(axes[0], panels):
        groups = sorted(set(shots)) if shots else [None]
        for g in groups:
            idx = [i for i in range(len(h["t"])) if g is None or shots[i] == g]
            ax.plot([h["t"][i] * 1e6 for i in idx], [h[c][i] * scale for i in idx],
                    label=None if g is None else f"shot {int(g)}")
        ax.set_xlabel("t (us)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if shots and len(groups) > 1:
            ax.legend(fontsize=7)
    fig.tight_layout()
    return "<h2>Over time</h2>\n" + figure(png_uri(fig), "history.csv: " + ", ".join(p[1] for p in panels))


def shots_section(s):
    shots = s.get("shots")
    if not shots:
        return ""
    rows = []
    for k in shots:
        fr = k.get("fracture", {})
        rows.append((fmt(k.get("shot")), fmt(k.get("D_avg")), fmt(k.get("D_max")), fmt(k.get("eroded")),
                     fmt(fr.get("first_time"), 1e6, "us") if fr.get("occurred") else "none",
                     fmt(k.get("status"))))
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot([k.get("shot") for k in shots], [k.get("D_avg") for k in shots], "o-")
    ax.set_xlabel("shot")
    ax.set_ylabel("D_avg after the shot")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return ("<h2>Shots</h2>\n" + table(rows, ["shot", "D_avg", "D_max", "eroded", "first erosion", "status"])
            + figure(png_uri(fig), "D_avg per shot"))


def last_folder(base):
    """base, or its last shot_NN folder in a shot sequence."""
    if not os.path.isdir(base):
        return None
    shots = sorted(d for d in os.listdir(base) if re.fullmatch(r"shot_\d+", d))
    return os.path.join(base, shots[-1]) if shots else base


def field_scale(field):
    return (1e-6, " (MPa)") if field == "p" or field.startswith("sigma") else (1.0, "")


def point_probe_figure(name, p, fields):
    fig, axes = plt.subplots(1, len(fields), figsize=(4.2 * len(fields), 3.4), squeeze=False)
    for ax, field in zip(axes[0], fields):
        scale, unit = field_scale(field)
        ax.plot([t * 1e6 for t in p["t"]], [v * scale for v in p[field]])
        ax.set_xlabel("t (us)")
        ax.set_ylabel(field + unit)
        ax.grid(alpha=0.3)
    x0, y0, z0 = p["x"][0], p["y"][0], p["z"][0]
    fig.suptitle(f"probe {name} at ({x0 * 1e3:.3g}, {y0 * 1e3:.3g}, {z0 * 1e3:.3g}) mm", fontsize=10)
    fig.tight_layout()
    return figure(png_uri(fig), f"probe {name} over time")


def probe_figures(run_dir):
    folder = last_folder(os.path.join(run_dir, "probes"))
    if not folder:
        return []
    out = []
    for name in sorted(f for f in os.listdir(folder) if f.endswith(".csv")):
        p = read_csv(os.path.join(folder, name))
        fields = [c for c in p if c not in ("t", "x", "y", "z")]
        if not p.get("t") or not fields:
            continue
        if len(set(zip(p["x"], p["y"], p["z"]))) == 1:  # a point probe: its time series
            out.append(point_probe_figure(name[:-4], p, fields))
            continue
        times = sorted(set(p["t"]))
        if len(times) > MAX_PROFILE_TIMES:
            step = (len(times) - 1) / (MAX_PROFILE_TIMES - 1)
            times = [times[round(i * step)] for i in range(MAX_PROFILE_TIMES)]
        x0, y0, z0 = p["x"][0], p["y"][0], p["z"][0]
        dist = [math.dist((x, y, z), (x0, y0, z0)) * 1e3 for x, y, z in zip(p["x"], p["y"], p["z"])]
        fig, axes = plt.subplots(1, len(fields), figsize=(4.2 * len(fields), 3.4), squeeze=False)
        cmap = plt.get_cmap("viridis")
        for ax, field in zip(axes[0], fields):
            scale, unit = field_scale(field)
            for k, t in enumerate(times):
                idx = [i for i, ti in enumerate(p["t"]) if ti == t]
                ax.plot([dist[i] for i in idx], [p[field][i] * scale for i in idx],
                        color=cmap(k / max(1, len(times) - 1)), label=f"{t * 1e6:.3g} us")
            ax.set_xlabel("distance along the probe (mm)")
            ax.set_ylabel(field + unit)
            ax.grid(alpha=0.3)
        axes[0][-1].legend(fontsize=7)
        fig.suptitle(f"probe {name[:-4]} from ({x0 * 1e3:.3g}, {y0 * 1e3:.3g}, {z0 * 1e3:.3g}) mm",
                     fontsize=10)
        fig.tight_layout()
        out.append(figure(png_uri(fig), f"probe {name[:-4]} at the output times"))
    return out


def damage_section(run_dir, work):
    folder = last_folder(os.path.join(run_dir, "fields"))
    if not folder:
        return ""
    snaps = sorted(f for f in os.listdir(folder) if re.fullmatch(r"solid_\d+\.vtu", f))
    if not snaps:
        return ""
    vtu = os.path.join(folder, snaps[-1])
    png = os.path.join(work, "report_damage.png")
    try:
        plot_damage.main(vtu, png)
        uri = file_uri(png)
    except (SystemExit, Exception) as e:  # a picture that cannot be drawn is reported, not fatal
        return f"<h2>Damage at the last snapshot</h2><p>Not drawn: {html.escape(str(e))}</p>"
    finally:
        if os.path.exists(png):
            os.remove(png)
    rel = os.path.relpath(vtu, run_dir)
    return ("<h2>Damage at the last snapshot</h2>\n"
            + figure(uri, f"damage D and sigma_1 in {rel} (eroded elements left out)"))


def performance_section(s):
    p = s.get("performance", {})
    pv = s.get("provenance", {})
    rows = [("wall time", fmt(p.get("wall_s"), 1, "s")), ("threads", fmt(p.get("threads"))),
            ("peak memory", fmt(p.get("peak_rss_mb"), 1, "MB") + " (estimate "
             + fmt(p.get("memory_estimate_mb"), 1, "MB") + ")"),
            ("fluid cost", fmt(p.get("ns_per_cell_stage"), 1, "core-ns per cell and stage", 3)),
            ("solid cost", fmt(p.get("ns_per_element_step"), 1, "core-ns per element and step", 3))]
    share = p.get("share", {})
    if share:
        rows.append(("wall-time shares", ", ".join(f"{k} {v * 100:.1f} %" for k, v in share.items())))
    for k in ("version", "commit", "compiler", "cpu", "host", "start_time", "end_time"):
        if k in pv:
            rows.append((k.replace("_", " "), fmt(pv[k])))
    return "<h2>Performance</h2>\n" + table(rows)


STYLE = """body{font-family:sans-serif;max-width:1150px;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:3px 8px;
text-align:left;vertical-align:top}th{background:#eee}figure{margin:0.8em 0}
img{max-width:100%}figcaption{font-size:0.85em;color:#555}pre{background:#f6f6f6;padding:0.5em;
overflow-x:auto;font-size:0.8em}"""


def main(run_dir, out=None):
    summary = os.path.join(run_dir, "summary.json")
    try:
        with open(summary) as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        raise SystemExit(f"make_run_report: cannot read {summary}: {e}")
    out = out or os.path.join(run_dir, "report.html")
    parts = [case_section(s), energy_section(s), history_section(run_dir, s), shots_section(s)]
    profiles = probe_figures(run_dir)
    if profiles:
        parts.append("<h2>Probes: profiles at the output times, point probes over time</h2>\n" + "\n".join(profiles))
    parts.append(damage_section(run_dir, os.path.dirname(os.path.abspath(out))))
    parts.append(performance_section(s))
    resolved = os.path.join(run_dir, "case.resolved.yaml")
    if os.path.exists(resolved):
        with open(resolved) as f:
            parts.append("<h2>Resolved case</h2>\n<details><summary>case.resolved.yaml</summary><pre>"
                         + html.escape(f.read()) + "</pre></details>")
    title = f"shockfrac run: {html.escape(str(s.get('case')))}"
    page = (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{title}</title>'
            f"<style>{STYLE}</style></head><body>\n<h1>{title}</h1>\n"
            + "\n".join(p for p in parts if p) + "\n</body></html>\n")
    tmp = out + ".part"
    with open(tmp, "w") as f:
        f.write(page)
    os.replace(tmp, out)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
