#!/usr/bin/env python3
"""Pictures of damage D and sigma_1 from a solid_NNNN.vtu snapshot. Axisymmetric: the (x, r)
section of the stone, mirrored about the axis. 3D: the sections y = 0 (the (x, z) section) and
z = 0 (the (x, y) section): the faces of the elements on the plane (a symmetry plane, or a plane
the mirrored cylinder is built on), mirrored about the axis where the section is one-sided (the
slice, the half domain); without such faces (a Gmsh body in the full domain), the elements whose
centroid lies within half an element of the plane, as dots. The snapshot is a solid_NNNN.vtu or a run folder (its last solid
snapshot). Usage: plot_damage.py SNAPSHOT.vtu|RUN_DIR OUT.png [TITLE]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

import shockfrac_path  # noqa: E402,F401 (puts the shockfrac package on sys.path)
import shockfrac  # noqa: E402

VTK_TRIANGLE, VTK_TETRA = 5, 10
FIELDS = [("D", 1.0, "damage D", "magma_r"), ("sigma1", 1e-6, "sigma_1 (MPa)", "RdBu_r")]


def colour_limits(name, values):
    if name == "D":
        return {"vmin": 0, "vmax": 1}
    top = float(np.abs(values).max()) if values.size else 1.0
    return {"vmin": -top, "vmax": top or 1.0}


def draw_section(ax, fig, x, r, tri, values, keep, name, label, cmap, mirror=True):
    """tripcolor of triangles (x, r) and (if mirror) their image (x, -r), eroded ones left out."""
    pc = None
    for sign in (1, -1) if mirror else (1,):
        t = mtri.Triangulation(x, sign * r, tri, mask=~keep)
        pc = ax.tripcolor(t, facecolors=values, cmap=cmap, **colour_limits(name, values))
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    fig.colorbar(pc, ax=ax, label=label, shrink=0.8)


def plane_faces(pts, tets, axis, tol):
    """The faces of tetrahedra lying on the plane pts[:, axis] = 0: (triangles, element of each)."""
    on = np.abs(pts[:, axis]) <= tol
    faces, owner = [], []
    for drop in range(4):
        local = [a for a in range(4) if a != drop]
        f = tets[:, local]
        hit = on[f].all(axis=1)
        faces.append(f[hit])
        owner.append(np.nonzero(hit)[0])
    return np.concatenate(faces), np.concatenate(owner)


def plot_axisymmetric(a, title):
    pts = a.points * 1e3
    tri = np.asarray(a.cells).reshape(-1, 3)
    keep = a["eroded"] < 0.5
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, (name, scale, label, cmap) in zip(axes, FIELDS):
        draw_section(ax, fig, pts[:, 0], pts[:, 1], tri, a[name] * scale, keep, name, label, cmap)
        ax.set_ylabel("r (mm)")
    return fig


def plot_slice(a, title):
    pts = a.points * 1e3
    tets = np.asarray(a.cells).reshape(-1, 4)
    tol = 1e-9 * max(1.0, float(np.abs(pts).max()))
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    # plane y = 0 shows (x, z); plane z = 0 shows (x, y)
    centroids = pts[tets].mean(axis=1)
    size = float(np.cbrt(np.abs(np.linalg.det(pts[tets[:, 1:]] - pts[tets[:, :1]])).mean() / 6 * 8.5))
    for col, (axis, other, plane, across) in enumerate([(1, 2, "y = 0", "z"), (2, 1, "z = 0", "y")]):
        tri, owner = plane_faces(pts, tets, axis, tol)
        near = np.nonzero(np.abs(centroids[:, axis]) <= 0.5 * size)[0]
        mirror = float(pts[:, other].min()) >= -tol
        for row, (name, scale, label, cmap) in enumerate(FIELDS):
            ax = axes[row, col]
            if len(tri):
                keep = a["eroded"][owner] < 0.5
                values = a[name][owner] * scale
                draw_section(ax, fig, pts[:, 0], pts[:, other], tri, values, keep, name, label,
                             cmap, mirror)
            else:
                e = near[a["eroded"][near] < 0.5]
                values = a[name][e] * scale
                pc = ax.scatter(centroids[e, 0], centroids[e, other], c=values, s=4, cmap=cmap,
                                **colour_limits(name, values))
                ax.set_aspect("equal")
                ax.set_xlabel("x (mm)")
                fig.colorbar(pc, ax=ax, label=label, shrink=0.8)
            ax.set_ylabel(f"{across} (mm)")
            ax.set_title(f"section {plane}", fontsize=10)
    return fig


def main(vtu, png, title=None):
    a = shockfrac.read_run(vtu).solid[-1] if os.path.isdir(vtu) else shockfrac.Snapshot(vtu)
    types = np.asarray(a.cell_types)
    if np.all(types == VTK_TRIANGLE):
        fig = plot_axisymmetric(a, title)
    elif np.all(types == VTK_TETRA):
        fig = plot_slice(a, title)
    else:
        raise SystemExit("plot_damage: expects an axisymmetric (triangle) or 3D (tetrahedron) mesh")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
