#!/usr/bin/env python3
"""3D pictures of the damage D of a 3D stone (tetrahedra) from a solid_NNNN.vtu snapshot or a run
folder (its last solid snapshot): the surface of the intact elements (eroded ones left out, so
cracks show as gaps), coloured by each element's D and shaded by the face's tilt to the light.
Left: the stone seen from outside (z > 0, from the proximal side); right: the elements with
their centroid at z >= 0 seen from below, so the section z = 0 through the focal axis (a symmetry
plane in the half domain, a cut in the full domain) shows the crack inside. Matplotlib only (no
X server is needed). Usage: plot_damage_3d.py SNAPSHOT.vtu|RUN_DIR OUT.png [TITLE]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import cm, colors  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402
import numpy as np  # noqa: E402

import shockfrac_path  # noqa: E402,F401 (puts the shockfrac package on sys.path)
import shockfrac  # noqa: E402

VTK_TETRA = 10
# The faces of a tetrahedron (a b c d), each with the vertex it leaves out.
FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])


def outer_faces(tets):
    """Faces that belong to exactly one of `tets`: (k, 3) node indices and the owner of each."""
    f = tets[:, FACES].reshape(-1, 3)
    owner = np.repeat(np.arange(len(tets)), 4)
    key = np.sort(f, axis=1)
    _, first, count = np.unique(key, axis=0, return_index=True, return_counts=True)
    once = first[count == 1]
    return f[once], owner[once]


def draw(ax, pts, tri, values, view, light):
    """The triangles coloured by `values` (D in [0, 1]), dimmed by their tilt to `light`."""
    corners = pts[tri]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True) + 1e-300
    shade = 0.45 + 0.55 * np.abs(normal @ light)
    rgba = cm.get_cmap("magma_r")(colors.Normalize(0, 1)(values))
    rgba[:, :3] *= shade[:, None]
    ax.add_collection3d(Poly3DCollection(corners, facecolors=rgba, edgecolors="none"))
    lo, hi = corners.reshape(-1, 3).min(axis=0), corners.reshape(-1, 3).max(axis=0)
    ax.set_xlim(lo[0], hi[0]), ax.set_ylim(lo[1], hi[1]), ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(hi - lo)
    ax.view_init(*view)
    ax.set_xlabel("x (mm)"), ax.set_ylabel("y (mm)"), ax.set_zlabel("z (mm)")


def main(vtu, png, title=None):
    a = shockfrac.read_run(vtu).solid[-1] if os.path.isdir(vtu) else shockfrac.Snapshot(vtu)
    if not np.all(np.asarray(a.cell_types) == VTK_TETRA):
        raise SystemExit("plot_damage_3d: expects a 3D (tetrahedron) mesh")
    pts = a.points * 1e3
    tets = np.asarray(a.cells).reshape(-1, 4)
    D = np.asarray(a["D"], dtype=float)
    intact = np.asarray(a["eroded"]) < 0.5
    centroid_z = pts[tets, 2].mean(axis=1)
    fig = plt.figure(figsize=(12, 5.5))
    panels = [(intact, (25, -60), "outside, from the proximal side"),
              (intact & (centroid_z >= 0), (-55, -60), "section z = 0 from below")]
    for k, (keep, view, label) in enumerate(panels):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        idx = np.nonzero(keep)[0]
        tri, owner = outer_faces(tets[idx])
        elevation, azimuth = np.radians(view)
        light = np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                          np.sin(elevation)])
        draw(ax, pts, tri, D[idx[owner]], view, light)
        ax.set_title(label, fontsize=10)
    mappable = cm.ScalarMappable(norm=colors.Normalize(0, 1), cmap="magma_r")
    fig.colorbar(mappable, ax=fig.axes, label="damage D", shrink=0.6, pad=0.08)
    eroded = int((~intact).sum())
    fig.suptitle(f"{title + ': ' if title else ''}t = {a.time * 1e6:.2f} us, "
                 f"{eroded} of {len(tets)} elements eroded" if a.time is not None else (title or ""))
    fig.savefig(png, dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
