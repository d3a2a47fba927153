#!/usr/bin/env python3
"""The report's section on the 3D domains and placed stones (issue 18), from the runs
domains-validation-3d (the slice), domains-offaxis-3d, domains-tilted-3d (half domain) and
domains-irregular-3d (full domain) of `make validate`: their summaries, their cost against the
slice, and the pictures of D (plot_damage_3d.py: the surface; plot_damage.py: the sections) in
docs/figures/. Called by make_report.py; alone: domains_report.py OUT DOCS prints the section."""
import os
import sys

import plot_damage
import plot_damage_3d
from report_values import get, num
import shockfrac_path  # noqa: F401 (puts the shockfrac package on sys.path)
import shockfrac

CASES = [("validation-3d", "slice [y, z]", "the centred S3"),
         ("offaxis-3d", "half [z]", "S3, axis 2 mm off in y"),
         ("tilted-3d", "half [z]", "S3 turned 20 degrees about z"),
         ("irregular-3d", "full []", "irregular stone (cases/stones/irregular.geo)")]


def summary(folder):
    try:
        return shockfrac.read_run(folder).summary or None
    except (OSError, ValueError):
        return None


def to_256_colours(png):
    """The picture in a 256-colour palette (a third of the size); as it is without PIL."""
    try:
        from PIL import Image
    except ImportError:
        return
    Image.open(png).convert("RGB").quantize(256).save(png)


def first_erosion(s):
    if not get(s, "fracture.occurred"):
        return "none"
    p = get(s, "fracture.first_position") or [None] * 3
    return (f"{num(get(s, 'fracture.first_time'), 1e6)} us at "
            f"({', '.join(num(c, 1e3, 3) for c in p)}) mm")


def row(name, domain, s, slice_wall):
    if not s:
        return f"| {name} | {domain} | (no result) | | | | | | | | |"
    wall = get(s, "performance.wall_s")
    cost = f"{wall / slice_wall:.2f}" if wall and slice_wall else "-"
    return (f"| {name} | {domain} | {s.get('status')} | {get(s, 'fluid.cells'):,} | "
            f"{get(s, 'solid.elements'):,} | {num(get(s, 'energy.E_p'), 1e3)} | {first_erosion(s)} | "
            f"{get(s, 'fracture.eroded')} | {num(get(s, 'damage.D_avg'), 1, 3)} | "
            f"{num(get(s, 'stress.sigma_max.value'), 1e-6)} | {num(wall, 1, 4)} ({cost}) |")


def section(out, figs):
    runs = {name: os.path.join(out, f"domains-{name}") for name, _, _ in CASES}
    found = {name: summary(folder) for name, folder in runs.items()}
    md = ["## Off-axis, tilted and irregular stones (issue 18)", ""]
    if not any(found.values()):
        return md + ["(no result: `make validate` runs them unless SKIP_3D=1)", ""]
    slice_wall = get(found["validation-3d"], "performance.wall_s")
    md += ["The S3 cylinder in the slice, off the axis and tilted in the half domain, and an irregular "
           "stone in the full domain, at one solid and fluid h (`DOMAINS_H`, default 0.25 mm), to 10 us "
           "on the threads of `make validate` (OMP_NUM_THREADS). E_p is Eq. 20 over each stone's own "
           "shadow; the cost column is the wall time over the slice's.", "",
           "| case | domain | status | fluid cells | tetrahedra | E_p (mJ) | first erosion | eroded "
           "| D_avg | sigma_max (MPa) | wall (s) (x slice) |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    md += [row(name, domain, found[name], slice_wall) for name, domain, _ in CASES]
    md.append("")
    for name, _, label in CASES:
        if not found[name]:
            continue
        surface, sections = f"damage3d_{name}.png", f"damage_{name}.png"
        plot_damage_3d.main(runs[name], os.path.join(figs, surface), label)
        plot_damage.main(runs[name], os.path.join(figs, sections), label)
        for png in (surface, sections):
            to_256_colours(os.path.join(figs, png))
        md += [f"![{label}: D on the intact elements' surface and on the section z = 0]"
               f"(figures/{surface})", "",
               f"![{label}: D and sigma_1 on the sections y = 0 and z = 0](figures/{sections})", ""]
    return md


if __name__ == "__main__":
    os.makedirs(os.path.join(sys.argv[2], "figures"), exist_ok=True)
    print("\n".join(section(sys.argv[1], os.path.join(sys.argv[2], "figures"))))
