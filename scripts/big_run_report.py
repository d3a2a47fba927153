#!/usr/bin/env python3
"""The report's section on the big 3D run (issue 16): the validation slice at the paper's fluid
h (0.05 mm) and solid h 0.06 mm, run end to end on the workstation (run validation-3d-big of
`make validate` with BIG=1, about 1.5 h on 2 cores), against the axisymmetric case at the same
h (validation-axi-h006), and the projection of the paper-resolution slice (solid h 0.03 mm)
from its measured costs. Called by make_report.py; alone: big_run_report.py OUT prints it."""
import os
import sys

from report_values import get, num
import shockfrac_path  # noqa: F401 (puts the shockfrac package on sys.path)
import shockfrac

PAPER_SOLID_H, BIG_SOLID_H = 0.03e-3, 0.06e-3  # m
PAPER_CORE_HOURS = 10000  # the paper's 3D slice on a cluster (issue 16)


def summary(folder):
    try:
        return shockfrac.read_run(folder).summary or None
    except (OSError, ValueError):
        return None


def first_erosion(s):
    if not get(s, "fracture.occurred"):
        return "none"
    return f"{num(get(s, 'fracture.first_time'), 1e6)} us at x = {num(get(s, 'fracture.location_x'), 1e3)} mm"


def projection(big):
    """The paper-resolution slice from the big run, by a stated model: the fluid (same h) costs
    what it cost; the solid's elements grow as h^-3 and its steps as h^-1 (the stable step follows
    the smallest element); the coupling (intersector, load transfer) grows with the wetted
    surface's faces, h^-2; output as measured. Memory: the preflight estimate (which the
    measured loop memory checks) with its solid and coupling part times the element ratio."""
    r = BIG_SOLID_H / PAPER_SOLID_H
    p = big["performance"]
    core_s = p["wall_s"] * p["threads"]
    share = p.get("share", {})
    fluid = core_s * share.get("fluid", 0.0)
    solid = core_s * share.get("solid", 0.0) * r ** 4
    coupling = core_s * (share.get("intersector", 0.0) + share.get("load_transfer", 0.0)) * r ** 2
    rest = core_s - core_s * sum(share.get(k, 0.0) for k in ("fluid", "solid", "intersector", "load_transfer"))
    fluid_mb = get(big, "fluid.memory_mb") or 0.0
    memory_gb = (fluid_mb + (p["memory_estimate_mb"] - fluid_mb) * r ** 3) / 1024
    return {"core_hours": (fluid + solid + coupling + rest) / 3600, "fluid_h": fluid / 3600,
            "solid_h": solid / 3600, "coupling_h": coupling / 3600, "memory_gb": memory_gb,
            "elements": get(big, "solid.elements") * r ** 3}


def whole_run(s):
    """A run restarted from a checkpoint written before session 12 carries the model's seconds of
    the whole run but the wall time of its last process only (its shares then add up to more than
    1): the wall time of the whole run's stepping is taken as the sum of the parts, and the shares
    over it. Later summaries have the whole run's wall time and pass unchanged."""
    p = s["performance"]
    parts = sum(p.get("share", {}).values())
    if parts > 1:
        wall = p["wall_s"] * parts
        p["share"] = {k: v / parts for k, v in p["share"].items()}
        p["wall_s"] = wall
        p["restarted"] = True
    return s


def section(out):
    big = summary(os.path.join(out, "validation-3d-big"))
    if not big:
        return []
    big = whole_run(big)
    axi = summary(os.path.join(out, "validation-axi-h006"))
    p = big["performance"]
    md = ["## The big 3D run (issue 16)", "",
          "cases/validation-3d.yaml with `fluid.grid.h = 0.05 mm` (the paper's fluid h) and "
          "`solid.h = 0.06 mm`, 10 us asked, on the 2-core workstation "
          f"({p['threads']} threads; status {big.get('status')}).", "",
          "| | 3D slice | axisymmetric (cases/validation.yaml, solid h 0.06 mm) |", "|---|---|---|",
          f"| fluid cells (active) | {get(big, 'fluid.cells'):,} ({get(big, 'fluid.active_cells'):,}) | "
          f"{get(axi, 'fluid.cells') or '-'} |",
          f"| solid elements, nodes | {get(big, 'solid.elements'):,}, {get(big, 'solid.nodes'):,} | "
          f"{get(axi, 'solid.elements') or '-'} |",
          f"| smallest element (mm), solid / fluid step (ns) | {num(get(big, 'solid.min_element_size'), 1e3)}, "
          f"{num(get(big, 'time.dt_solid'), 1e9)} / {num(get(big, 'time.dt_fluid'), 1e9)} | "
          f"{num(get(axi, 'solid.min_element_size'), 1e3)}, {num(get(axi, 'time.dt_solid'), 1e9)} / "
          f"{num(get(axi, 'time.dt_fluid'), 1e9)} |",
          f"| fluid steps, solid steps | {get(big, 'time.steps')}, {get(big, 'coupling.solid_steps')} | "
          f"{get(axi, 'time.steps')}, {get(axi, 'coupling.solid_steps')} |",
          f"| first erosion | {first_erosion(big)} | {first_erosion(axi) if axi else '-'} |",
          f"| eroded elements at the end | {get(big, 'fracture.eroded')} | {get(axi, 'fracture.eroded')} |",
          f"| D_avg, sigma_max (MPa) | {num(get(big, 'damage.D_avg'))}, {num(get(big, 'stress.sigma_max.value'), 1e-6)} | "
          f"{num(get(axi, 'damage.D_avg'))}, {num(get(axi, 'stress.sigma_max.value'), 1e-6)} |",
          f"| wall time (s) | {num(p['wall_s'], 1, 4)}"
          + (" (restarted once: the sum of its parts, without set-up and checkpoints)" if p.get("restarted") else "")
          + f" | {num(get(axi, 'performance.wall_s'), 1, 3)} |",
          f"| peak resident memory (MB; preflight estimate) | {num(p.get('peak_rss_mb'), 1, 4)} "
          f"({num(p.get('memory_estimate_mb'), 1, 4)}; {num(p.get('memory_estimate_checkpoint_mb'), 1, 4)} "
          "while a checkpoint is written) | "
          f"{num(get(axi, 'performance.peak_rss_mb'), 1, 3)} |",
          f"| core-ns per fluid cell and stage, per solid element and step | "
          f"{num(p.get('ns_per_cell_stage'), 1, 3)}, {num(p.get('ns_per_element_step'), 1, 3)} | "
          f"{num(get(axi, 'performance.ns_per_cell_stage'), 1, 3)}, "
          f"{num(get(axi, 'performance.ns_per_element_step'), 1, 3)} |",
          "| shares of the wall time | " + ", ".join(f"{k} {v:.3f}" for k, v in p.get("share", {}).items())
          + " | " + ", ".join(f"{k} {v:.3f}" for k, v in (get(axi, "performance.share") or {}).items()) + " |", ""]
    if big.get("status") != "completed":
        md += [f"The run stopped at t = {num(get(big, 'time.reached'), 1e6)} us: {big.get('error', '')} "
               "(the figures above are those of the run up to the stop).", ""]
    md += ["What stopped the earlier runs and what was changed: docs/model.md 7.2.2 (\"Corners\") and "
           "docs/notes/session-13.md to session-15.md.", ""]
    pr = projection(big)
    md += ["Projection of the paper-resolution slice (solid h 0.03 mm, fluid h 0.05 mm) from this run. "
           "Model: the fluid costs what it cost here (same h); the solid's elements grow as h^-3 and its "
           "steps as h^-1 (the stable step follows the smallest element), so its time grows 16-fold; the "
           "coupling grows with the wetted faces (h^-2, 4-fold); output as measured. Memory: the preflight "
           "estimate, its fluid part as it is and the rest (solid and coupling) times the element ratio (8); "
           "checkpoints add their copy of the state.", "",
           f"- about {pr['elements'] / 1e6:.0f} million tetrahedra; "
           f"**{pr['core_hours']:.1f} core-hours** (fluid {pr['fluid_h']:.1f}, solid {pr['solid_h']:.1f}, "
           f"coupling {pr['coupling_h']:.1f}) against the paper's {PAPER_CORE_HOURS:,}; "
           f"**about {pr['memory_gb']:.0f} GB** of memory (one process: beyond this 24 GB machine; on "
           "several ranks the solid's pieces divide it, docs/scaling.md).", ""]
    return md


if __name__ == "__main__":
    print("\n".join(section(sys.argv[1])))
