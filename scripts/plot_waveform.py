#!/usr/bin/python3
"""Plot incident shock waveforms written by `shockfrac waveform --csv/--plot`.

Input: a CSV with a header `t_s,<name>_Pa,...` (SI units), one column per waveform.
Output: a PNG with the full pulse (p in MPa against t in us) and a zoom on the rise.
Run with Debian's /usr/bin/python3 (numpy + matplotlib).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    ap.add_argument("--zoom", type=float, default=0.3, help="zoom window on the rise, us")
    a = ap.parse_args()

    with open(a.csv) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(a.csv, delimiter=",", skiprows=1, ndmin=2)
    t_us = data[:, 0] * 1e6
    names = [h[:-3] if h.endswith("_Pa") else h for h in header[1:]]

    fig, (full, zoom) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [2, 1]})
    for k, name in enumerate(names):
        p = data[:, k + 1] / 1e6
        full.plot(t_us, p, lw=1.3, label=name)
        zoom.plot(t_us, p, lw=1.3, marker="." if len(t_us) < 200 else None)
    for ax in (full, zoom):
        ax.axhline(0.0, color="0.5", lw=0.7)
        ax.grid(alpha=0.3)
        ax.set_xlabel("t (us)")
    full.set_ylabel("p (MPa, gauge)")
    full.set_xlim(t_us[0], t_us[-1])
    window = min(a.zoom, t_us[-1])
    zoom.set_xlim(0.0, window)
    shown = data[t_us <= window, 1:] / 1e6
    if shown.size:
        lo, hi = min(shown.min(), 0.0), max(shown.max(), 0.0)
        pad = 0.05 * (hi - lo if hi > lo else 1.0)
        zoom.set_ylim(lo - pad, hi + pad)
    zoom.set_title("rise", fontsize=10)
    full.legend(fontsize=9)
    if a.title:
        full.set_title(a.title, fontsize=11)
    fig.tight_layout()
    fig.savefig(a.png, dpi=130)


if __name__ == "__main__":
    main()
