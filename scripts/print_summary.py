#!/usr/bin/env python3
"""Prints the fracture, damage and performance summary of a run (its folder or summary.json)."""
import sys

import shockfrac_path  # noqa: F401 (puts the shockfrac package on sys.path)
import shockfrac  # noqa: E402


def fmt(value, scale=1.0, unit="", digits=4):
    if value is None:
        return "-"
    return f"{value * scale:.{digits}g}{(' ' + unit) if unit else ''}"


def main(path):
    s = shockfrac.read_run(path).summary
    if not s:
        raise SystemExit(f"print_summary: no summary.json in {path}")
    print(f"case {s.get('case')} ({s.get('geometry')}): {s.get('status')}, "
          f"t = {fmt(s['time'].get('reached'), 1e6, 'us')}, {s['time'].get('steps')} steps")
    if "damage" in s:
        print(f"  D_avg = {fmt(s['damage']['D_avg'])}, D_max = {fmt(s['damage']['D_max'])}")
    if "stress" in s:
        sm = s["stress"]["sigma_max"]
        pos = ", ".join(fmt(x, 1e3, digits=3) for x in sm["position"])
        print(f"  sigma_max = {fmt(sm['value'], 1e-6, 'MPa')} at ({pos}) mm, t = {fmt(sm['time'], 1e6, 'us')}")
    if "fracture" in s:
        fr = s["fracture"]
        if fr.get("occurred"):
            print(f"  fracture: first at t = {fmt(fr['first_time'], 1e6, 'us')}, predicted location "
                  f"x = {fmt(fr['location_x'], 1e3, 'mm')} (experiment 7.6 +- 0.34 mm), "
                  f"{fr['eroded']} eroded elements, {fr['cracks']} crack(s), area {fmt(fr['area'], 1e6, 'mm2')}")
            zone = fr.get("critical_zone")
            if zone:
                print(f"  critical zone at the first erosion: {zone['elements']} elements with D >= "
                      f"{fmt(zone.get('damage_fraction'))} D_c, x from {fmt(zone['min'][0], 1e3)} to "
                      f"{fmt(zone['max'][0], 1e3, 'mm')}")
            crack = fr.get("largest_crack")
            if crack:
                print(f"  largest crack: {crack['elements']} elements, {fmt(crack['volume'], 1e9, 'mm3')}, "
                      f"x = {fmt(crack['x_mean'], 1e3)} ({fmt(crack['x_min'], 1e3)} to "
                      f"{fmt(crack['x_max'], 1e3)}) mm")
        else:
            print("  fracture: none")
        if fr.get("first_shot") is not None or "shots" in s:
            print(f"  shots: {len(s.get('shots', []))} run, first fracture in shot "
                  f"{fr.get('first_shot') if fr.get('first_shot') is not None else '(none)'}; D_avg after each: "
                  + ", ".join(fmt(d) for d in s["damage"].get("D_avg_after_shot", [])))
    if "energy" in s:
        e = s["energy"]
        print(f"  energy: E_p = {fmt(e.get('E_p'), 1e3, 'mJ')}, E_T = W_in = {fmt(e.get('E_T'), 1e3, 'mJ')} "
              f"(acoustic estimate {fmt(e.get('E_T_estimate'), 1e3, 'mJ')}), "
              f"E_fr = {fmt(e.get('E_fr'), 1e3, 'mJ')}, efficiency = {fmt(e.get('efficiency'))}")
        if "W_in" in e:
            parts = ", ".join(f"{k} {fmt(e.get(k), 1e3, 'mJ')}" for k in ("E_k", "E_s", "E_d", "E_er", "E_q"))
            print(f"  solid budget: {parts}; closure {fmt(e.get('closure'))} of max W_in")
    p = s.get("performance", {})
    print(f"  wall {fmt(p.get('wall_s'), 1, 's')}, {p.get('threads')} threads, "
          f"{fmt(p.get('ns_per_cell_stage'), 1, 'ns/cell/stage', 3)}, "
          f"{fmt(p.get('ns_per_element_step'), 1, 'ns/element/step', 3)}, peak RSS {fmt(p.get('peak_rss_mb'), 1, 'MB', 4)}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "summary.json")
