#!/usr/bin/env python3
"""Maps of a calibration from calibration.csv over (s, alpha_bar): the predicted fracture
location (mm) with the target marked, and, for a two-target calibration (--shots), the
shots-to-fracture with the target shot count marked; one row of panels per scanned length l."""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402

import shockfrac_path  # noqa: E402,F401 (puts the shockfrac package on sys.path)
import shockfrac  # noqa: E402

ALPHA_LABEL = r"$\bar\alpha$ (Pa$^{-1}$ s$^{-1/s}$)"


def value(row, key):
    text = row.get(key, "")
    return float(text) if text not in ("", None) else None


def location_panel(ax, rows, a):
    """Scatter coloured by location (mm), the target's contour, the band and the best pair."""
    target_mm, band_mm = a.target * 1e3, a.band * 1e3
    frac = [r for r in rows if r["location_x"]]
    none = [r for r in rows if not r["location_x"]]
    s = [value(r, "s") for r in frac]
    al = [value(r, "alpha") for r in frac]
    x = [value(r, "location_x") * 1e3 for r in frac]
    sc = None
    if frac:
        lo, hi = min(x + [target_mm]), max(x + [target_mm])
        sc = ax.scatter(s, al, c=x, cmap="viridis", vmin=lo, vmax=hi, s=70, edgecolors="k",
                        linewidths=0.4)
        try:  # the line location = target through the scanned points
            # Triangles of the (s, log alpha) plane, drawn at the points' own coordinates.
            in_log = mtri.Triangulation(s, [math.log10(v) for v in al])
            tri = mtri.Triangulation(s, al, triangles=in_log.triangles)
            if lo < target_mm < hi:
                ax.tricontour(tri, x, levels=[target_mm], colors="red", linewidths=1.2)
                ax.plot([], [], color="red", lw=1.2, label=f"x = target {target_mm:.2f} mm")
        except (RuntimeError, ValueError):
            pass
        cbar = ax.figure.colorbar(sc, ax=ax, label="predicted fracture location x (mm)")
        cbar.ax.axhline(target_mm, color="red", lw=2)
    if none:
        ax.scatter([value(r, "s") for r in none], [value(r, "alpha") for r in none], marker="x",
                   c="grey", label="no fracture")
    inband = [r for r in frac if abs(value(r, "location_x") * 1e3 - target_mm) <= band_mm]
    if inband:
        ax.scatter([value(r, "s") for r in inband], [value(r, "alpha") for r in inband], s=160,
                   facecolors="none", edgecolors="red", linewidths=1.2,
                   label=f"x within {target_mm:.2f} +- {band_mm:.2f} mm")
    ax.set_title(f"fracture location (target {target_mm:.2f} mm: red line)", fontsize=10)


def shots_panel(ax, rows, a):
    """Scatter coloured by the first shot that fractured, numbers written, the target circled."""
    frac = [r for r in rows if r["first_shot"]]
    none = [r for r in rows if not r["first_shot"]]
    if frac:
        n = [int(value(r, "first_shot")) for r in frac]
        top = max(n + [a.shots, getattr(a, "top_shot", 1)])
        norm = mcolors.BoundaryNorm([k + 0.5 for k in range(top + 1)], 256)  # one colour a shot
        sc = ax.scatter([value(r, "s") for r in frac], [value(r, "alpha") for r in frac], c=n,
                        cmap="plasma_r", norm=norm, s=90, edgecolors="k", linewidths=0.4)
        for r, k in zip(frac, n):
            ax.annotate(str(k), (value(r, "s"), value(r, "alpha")), fontsize=6, ha="center",
                        va="center", color="white" if k > top / 2 else "black")
        cbar = ax.figure.colorbar(sc, ax=ax, label="shots to first fracture",
                                  ticks=range(1, top + 1))
        cbar.ax.axhline(a.shots, color="red", lw=2)
    if none:
        ax.scatter([value(r, "s") for r in none], [value(r, "alpha") for r in none], marker="x",
                   c="grey", label="no fracture within the shots run")
    hit = [r for r in frac if int(value(r, "first_shot")) == a.shots]
    if hit:
        ax.scatter([value(r, "s") for r in hit], [value(r, "alpha") for r in hit], s=190,
                   facecolors="none", edgecolors="red", linewidths=1.2,
                   label=f"fractures in shot {a.shots} (target)")
    ax.set_title(f"shots to fracture (target {a.shots}: red line)", fontsize=10)


def frame(ax, rows):
    """Limits with a margin around every run (a contour would clip them to its points)."""
    s = [value(r, "s") for r in rows]
    al = [value(r, "alpha") for r in rows]
    pad = 0.06 * (max(s) - min(s)) or 0.1
    ax.set_xlim(min(s) - pad, max(s) + pad)
    ratio = (max(al) / min(al)) ** 0.06 if max(al) > min(al) else 1.2
    ax.set_ylim(min(al) / ratio, max(al) * ratio)


def arguments(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("csv")
    p.add_argument("--target", type=float, required=True, help="target location, m")
    p.add_argument("--band", type=float, default=0.34e-3,
                   help="half width of the experiment's band (or the location tolerance), m")
    p.add_argument("--shots", type=int, help="target shots to fracture (two-target calibration)")
    p.add_argument("--best", type=float, nargs=2, metavar=("S", "ALPHA"))
    p.add_argument("--best-length", type=float, help="l of the best set, m (when l is searched)")
    p.add_argument("--out", required=True)
    return p.parse_args(argv)


def draw(rows, a):
    """The figure: per scanned l a row of panels (shots to fracture when --shots, location)."""
    two = a.shots is not None and rows and "first_shot" in rows[0]
    lengths = sorted({value(r, "length") or 0.0 for r in rows if r["stage"] == "scan"} or {0.0})

    def nearest(r):
        l = value(r, "length") or 0.0
        return min(lengths, key=lambda x: abs(math.log(x / l)) if x > 0 and l > 0 else abs(x - l))

    a.top_shot = max([int(value(r, "first_shot")) for r in rows if r.get("first_shot")] or [1])
    best_row = nearest({"length": str(a.best_length)}) if a.best_length else None
    ncols = 2 if two else 1
    fig, axes = plt.subplots(len(lengths), ncols, figsize=(6.4 * ncols, 4.6 * len(lengths)),
                             squeeze=False)
    for i, l in enumerate(lengths):
        sub = [r for r in rows if nearest(r) == l]
        panels = [shots_panel, location_panel] if two else [location_panel]
        for ax, panel in zip(axes[i], panels):
            panel(ax, sub, a)
            if a.best and best_row in (None, l):
                ax.plot([a.best[0]], [a.best[1]], "r*", ms=14, label="best")
            ax.set_yscale("log")
            frame(ax, rows)
            ax.set_xlabel("s")
            ax.set_ylabel(ALPHA_LABEL)
            if l > 0:
                ax.set_title(ax.get_title() + f", l = {l * 1e3:.3g} mm", fontsize=10)
            ax.legend(fontsize=7, loc="best")
    title = f"Tuler-Butcher calibration against x = {a.target * 1e3:.2f} mm"
    fig.suptitle(title + (f" after {a.shots} shots" if two else ""), fontsize=11)
    fig.tight_layout()
    return fig


def main():
    a = arguments()
    rows = shockfrac.read_calibration(a.csv).fillna("").astype(str).to_dict("records")
    draw(rows, a).savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
