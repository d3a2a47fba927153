#!/usr/bin/env python3
"""Plots study.csv columns: one panel per --y against --x (a varied key or a summary column)."""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv")
    parser.add_argument("--x", required=True)
    parser.add_argument("--y", action="append", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    with open(args.csv, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("status") == "completed"]
    missing = [k for k in [args.x] + args.y if rows and k not in rows[0]]
    if missing:
        raise SystemExit(f"plot_study: no column {missing} in {args.csv}")
    xs = [r[args.x] for r in rows]
    numeric = all(number(x) is not None for x in xs)
    fig, axes = plt.subplots(len(args.y), 1, figsize=(6, 2.6 * len(args.y)), squeeze=False)
    for ax, key in zip(axes[:, 0], args.y):
        ys = [number(r[key]) for r in rows]
        if numeric:
            pairs = sorted((number(x), y) for x, y in zip(xs, ys) if y is not None)
            ax.plot([p[0] for p in pairs], [p[1] for p in pairs], "o-")
        else:
            ax.plot(range(len(xs)), ys, "o-")
            ax.set_xticks(range(len(xs)))
            ax.set_xticklabels(xs, rotation=20, fontsize=7)
        ax.set_ylabel(key)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel(args.x)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
