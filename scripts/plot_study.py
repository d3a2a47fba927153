#!/usr/bin/env python3
"""Plots study.csv columns: one panel per --y against --x (a varied key or a summary column),
in mm, us, MPa and mJ with labelled axes; --target KEY=VALUE marks a measured value."""
import argparse
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import shockfrac_path  # noqa: E402,F401 (puts the shockfrac package on sys.path)
import shockfrac  # noqa: E402

# Summary columns (SI in study.csv): the display unit, its factor from SI and a readable name.
SUMMARY_UNITS = [
    (r"(^|\.)location_x$", "mm", 1e3, "fracture location x"),
    (r"(^|\.)first_position$", "mm", 1e3, "first erosion position"),
    (r"^fracture\.area$", "mm$^2$", 1e6, "fracture area"),
    (r"(^|\.)(first_time|time)$", "us", 1e6, None),
    (r"^stress\.sigma_max\.value$", "MPa", 1e-6, "sigma_max"),
    (r"^shock\.p_(max|min)$", "MPa", 1e-6, None),
    (r"^energy\.E_", "mJ", 1e3, None),
    (r"^fluid\.cavitation\.energy_added$", "mJ", 1e3, "energy added by the cut-off"),
    (r"^energy\.efficiency$", "%", 1e2, "efficiency E_fr / E_T"),
    (r"^performance\.wall_s$", "s", 1.0, "wall time"),
    (r"^fracture\.first_shot$", "shot", 1.0, "first shot that fractured"),
    (r"^fracture\.eroded$", "elements", 1.0, "eroded elements"),
]
# Units a varied value may carry ("0.05 mm"): factor to SI, and the display unit of its kind.
VALUE_UNITS = {
    "m": (1.0, "mm"), "mm": (1e-3, "mm"), "um": (1e-6, "mm"), "cm": (1e-2, "mm"),
    "s": (1.0, "us"), "ms": (1e-3, "us"), "us": (1e-6, "us"), "ns": (1e-9, "us"),
    "Pa": (1.0, "MPa"), "kPa": (1e3, "MPa"), "MPa": (1e6, "MPa"), "GPa": (1e9, "MPa"),
    "J": (1.0, "mJ"), "mJ": (1e-3, "mJ"),
}
QUANTITY = re.compile(r"^\s*([-+0-9.eE]+)\s*([A-Za-z]+)?\s*$")


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def summary_unit(key):
    """(unit, factor from SI, label) of a summary column; unitless columns keep their name."""
    for pattern, unit, factor, name in SUMMARY_UNITS:
        if re.search(pattern, key):
            return unit, factor, f"{name or key} ({unit})"
    return "", 1.0, key


def quantity(text):
    """'0.05 mm' -> (0.05, 'mm') in the display unit of its kind; a bare number -> (x, '')."""
    m = QUANTITY.match(text or "")
    if not m or number(m.group(1)) is None:
        return None
    value, unit = float(m.group(1)), m.group(2) or ""
    if not unit:
        return value, ""
    if unit not in VALUE_UNITS:
        return None
    to_si, shown = VALUE_UNITS[unit]
    return value * to_si / VALUE_UNITS[shown][0], shown


def column(rows, key):
    """The values of a column in display units, and its axis label; None when not numeric."""
    values = [r.get(key) or "" for r in rows]
    if all(v == "" or number(v) is not None for v in values):  # SI numbers (summary columns)
        unit, factor, label = summary_unit(key)
        return [number(v) * factor if v else None for v in values], label
    parsed = [quantity(v) for v in values]
    units = {p[1] for p in parsed if p}
    if all(parsed) and len(units) == 1:
        unit = units.pop()
        return [p[0] for p in parsed], f"{key} ({unit})" if unit else key
    return None, key


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv")
    parser.add_argument("--x", required=True)
    parser.add_argument("--y", action="append", required=True)
    parser.add_argument("--target", action="append", default=[], metavar="KEY=VALUE",
                        help="a measured value of a --y column, in SI (fracture.location_x=7.6e-3)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    table = shockfrac.read_study(args.csv).fillna("").astype(str)
    rows = [r for r in table.to_dict("records") if r.get("status") == "completed"]
    missing = [k for k in [args.x] + args.y if rows and k not in rows[0]]
    if missing:
        raise SystemExit(f"plot_study: no column {missing} in {args.csv}")
    targets = {}
    for t in args.target:
        key, _, value = t.partition("=")
        if number(value) is None:
            raise SystemExit(f"plot_study: --target {t}: expected KEY=NUMBER (SI)")
        targets[key] = number(value)
    xs, x_label = column(rows, args.x)
    fig, axes = plt.subplots(len(args.y), 1, figsize=(6, 2.6 * len(args.y)), squeeze=False)
    for ax, key in zip(axes[:, 0], args.y):
        ys, y_label = column(rows, key)
        ys = ys or [None] * len(rows)
        if xs is not None:
            pairs = sorted((x, y) for x, y in zip(xs, ys) if x is not None and y is not None)
            ax.plot([p[0] for p in pairs], [p[1] for p in pairs], "o-")
        else:
            ax.plot(range(len(rows)), ys, "o-")
            ax.set_xticks(range(len(rows)))
            ax.set_xticklabels([r[args.x] for r in rows], rotation=20, fontsize=7)
        if key in targets:
            _, factor, _ = summary_unit(key)
            ax.axhline(targets[key] * factor, color="red", ls="--", lw=1, label="target")
            ax.legend(fontsize=8)
        ax.set_ylabel(y_label)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel(x_label)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
