#!/usr/bin/env python3
"""Map of the predicted fracture location over (s, alpha_bar) from calibration.csv."""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("csv")
    p.add_argument("--target", type=float, required=True, help="m")
    p.add_argument("--band", type=float, default=0.34e-3, help="half width of the experiment's band, m")
    p.add_argument("--best", type=float, nargs=2, metavar=("S", "ALPHA"))
    p.add_argument("--out", required=True)
    a = p.parse_args()
    rows = list(csv.DictReader(open(a.csv)))
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    frac = [r for r in rows if r["location_x"]]
    none = [r for r in rows if not r["location_x"]]
    sc = ax.scatter([float(r["s"]) for r in frac], [float(r["alpha"]) for r in frac],
                    c=[float(r["location_x"]) * 1e3 for r in frac], cmap="viridis", s=70,
                    marker="o", edgecolors="k", linewidths=0.4)
    if none:
        ax.scatter([float(r["s"]) for r in none], [float(r["alpha"]) for r in none], marker="x",
                   c="grey", label="no fracture")
    inband = [r for r in frac if abs(float(r["location_x"]) - a.target) <= a.band]
    if inband:
        ax.scatter([float(r["s"]) for r in inband], [float(r["alpha"]) for r in inband], s=160,
                   facecolors="none", edgecolors="red", linewidths=1.2,
                   label=f"within {a.target * 1e3:.2f} +- {a.band * 1e3:.2f} mm")
    if a.best:
        ax.plot([a.best[0]], [a.best[1]], "r*", ms=14, label="best")
    ax.set_yscale("log")
    ax.set_xlabel("s")
    ax.set_ylabel("alpha_bar (Pa^-1 s^(-1/s))")
    fig.colorbar(sc, ax=ax, label="predicted fracture location x (mm)")
    ax.legend(fontsize=8, loc="best")
    ax.set_title("Tuler-Butcher calibration: predicted fracture location")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
