#!/usr/bin/env python3
"""Asserts that a run's memory stayed bounded (issue 19, the soak runs of make validate).

Reads history.csv written with output.history_memory: true (column peak_rss_MB, the process's
peak resident set so far) and compares the last row with the first row at or past a quarter of
the run's end time: the last may exceed it by at most --tolerance (default 0.10, 10 %).

Usage: check_memory_growth.py HISTORY_CSV [--tolerance 0.10]
       check_memory_growth.py --self-test
"""
import csv
import io
import sys


def growth(rows, tolerance):
    """(ok, message) for the rows of a history.csv (dicts of strings)."""
    if not rows or "peak_rss_MB" not in rows[0]:
        return False, "no peak_rss_MB column: run the case with output.history_memory: true"
    t = [float(r["t"]) for r in rows]
    rss = [float(r["peak_rss_MB"]) for r in rows]
    quarter = next(i for i, ti in enumerate(t) if ti >= 0.25 * t[-1])
    reference, last = rss[quarter], rss[-1]
    ratio = last / reference if reference > 0 else float("inf")
    message = (f"peak RSS {reference:.1f} MB at t = {t[quarter]:.4g} s (a quarter of the run), "
               f"{last:.1f} MB at the end t = {t[-1]:.4g} s: growth {100 * (ratio - 1):+.1f} % "
               f"(allowed {100 * tolerance:.0f} %)")
    return ratio <= 1 + tolerance, message


def read_rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def self_test():
    flat = "t,dt,peak_rss_MB\n0,0,100\n1,1,150\n2,1,160\n3,1,161\n4,1,165\n"
    leak = "t,dt,peak_rss_MB\n0,0,100\n1,1,150\n2,1,170\n3,1,190\n4,1,210\n"
    ok_flat, _ = growth(read_rows(flat), 0.10)
    ok_leak, _ = growth(read_rows(leak), 0.10)
    ok_none, _ = growth(read_rows("t,dt\n0,0\n"), 0.10)
    if ok_flat and not ok_leak and not ok_none:
        print("self-test passed: a flat run passes, a leaking one and one without the column fail")
        return 0
    print(f"self-test FAILED: flat {ok_flat}, leak {ok_leak}, no column {ok_none}")
    return 1


def main():
    args = sys.argv[1:]
    if args == ["--self-test"]:
        return self_test()
    if not args:
        print(__doc__)
        return 2
    tolerance = 0.10
    if "--tolerance" in args:
        i = args.index("--tolerance")
        tolerance = float(args[i + 1])
        del args[i:i + 2]
    with open(args[0], encoding="utf-8") as f:
        ok, message = growth(read_rows(f.read()), tolerance)
    print(f"{args[0]}: {message}: {'OK' if ok else 'UNBOUNDED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
