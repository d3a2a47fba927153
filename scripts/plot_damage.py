#!/usr/bin/env python3
"""Pictures of an axisymmetric run: damage D and sigma_1 in the (x, r) section of the stone,
mirrored about the axis, from a solid_NNNN.vtu snapshot (or a run folder: its last solid snapshot).
Usage: plot_damage.py SNAPSHOT.vtu|RUN_DIR OUT.png [TITLE]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

import shockfrac_path  # noqa: E402,F401 (puts the shockfrac package on sys.path)
import shockfrac  # noqa: E402


def main(vtu, png, title=None):
    a = shockfrac.read_run(vtu).solid[-1] if os.path.isdir(vtu) else shockfrac.Snapshot(vtu)
    if not np.all(a.cell_types == 5):
        raise SystemExit("plot_damage: expects an axisymmetric (triangle) mesh")
    pts = a.points * 1e3
    tri = a.cells
    keep = a["eroded"] < 0.5
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, (name, scale, label, cmap) in zip(axes, [("D", 1.0, "damage D", "magma_r"),
                                                      ("sigma1", 1e-6, "sigma_1 (MPa)", "RdBu_r")]):
        values = a[name] * scale
        for sign in (1, -1):
            t = mtri.Triangulation(pts[:, 0], sign * pts[:, 1], tri, mask=~keep)
            kw = {"vmin": 0, "vmax": 1} if name == "D" else {"vmin": -np.abs(values).max(), "vmax": np.abs(values).max()}
            pc = ax.tripcolor(t, facecolors=values, cmap=cmap, **kw)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("r (mm)")
        fig.colorbar(pc, ax=ax, label=label, shrink=0.8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=100)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
