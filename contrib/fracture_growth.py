#!/usr/bin/env python3
"""How the off-fault fracture network grew: where fractures nucleated and how
far behind the main rupture front they activated, by distance from the fault.

Reads OUTPUT_DIR/fractures.csv (postprocessor `fractures`) and
OUTPUT_DIR/fault/rupture_time.csv (postprocessor `fault`). For each activated
interface (D >= --min-damage) the lag is its activation time minus the main
fault's rupture time (slip-rate threshold) at the same x, in R_0 / c_s. An
interface is "isolated" when, at its activation, none of the interfaces
activated before it shares a vertex with it (a new fracture rather than the
growth of one). Prints, per band of |y| (in R_0): the count, the median lag,
the isolated count; per |x| station: the 90th percentile of |y|; and
`figure:` lines (the outward growth speed, from the median lags, in c_s).

Usage: fracture_growth.py OUTPUT_DIR --r0 R0 --cs CS [--band 2] [--stations 5,10,15,20]
"""
import argparse
import sys

import numpy as np


def isolated_flags(d):
    key = lambda x, y: (round(float(x), 1), round(float(y), 1))
    seen, flags = set(), np.zeros(len(d), bool)
    for i in np.argsort(d["t_activation"], kind="stable"):
        a, b = key(d["x0"][i], d["y0"][i]), key(d["x1"][i], d["y1"][i])
        flags[i] = a not in seen and b not in seen
        seen.update((a, b))
    return flags


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--r0", type=float, required=True, help="R_0 [m]")
    parser.add_argument("--cs", type=float, required=True, help="c_s [m/s]")
    parser.add_argument("--band", type=float, default=2.0, help="half-width of the breakable band [R_0]")
    parser.add_argument("--stations", default="5,10,15,20", help="|x| stations [R_0], each +-1 R_0")
    parser.add_argument("--min-damage", type=float, default=0.01)
    a = parser.parse_args()
    d = np.genfromtxt(f"{a.output}/fractures.csv", delimiter=",", names=True, ndmin=1)
    rupture = np.genfromtxt(f"{a.output}/fault/rupture_time.csv", delimiter=",", names=True)
    d = d[d["D"] >= a.min_damage]
    if len(d) == 0:
        print("figure: fractures: 0 -")
        return
    ok = np.isfinite(rupture["t_slip_rate"])
    if ok.sum() < 2:
        sys.exit("FAIL: no rupture times on the fault")
    x = 0.5 * (d["x0"] + d["x1"]) / a.r0
    y = np.abs(0.5 * (d["y0"] + d["y1"])) / a.r0
    t_rupture = np.interp(x * a.r0, rupture["x"][ok], rupture["t_slip_rate"][ok])
    lag = (d["t_activation"] - t_rupture) * a.cs / a.r0
    isolated = isolated_flags(d)
    edges = np.linspace(0, a.band, 9)
    print(f"{len(d)} fractures, {isolated.sum()} isolated")
    print("|y| [R_0]      count  median lag [R_0/c_s]  isolated")
    centres, lags = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (y >= lo) & (y < hi)
        median = float(np.median(lag[m])) if m.any() else float("nan")
        print(f"{lo:5.2f}-{hi:5.2f}  {m.sum():7d}  {median:10.2f}  {np.sum(m & isolated):8d}")
        if m.sum() >= 10:
            centres.append(0.5 * (lo + hi))
            lags.append(median)
    for s in (float(v) for v in a.stations.split(",")):
        m = np.abs(np.abs(x) - s) <= 1
        reach = float(np.percentile(y[m], 90)) if m.sum() >= 10 else float("nan")
        print(f"figure: reach_90_percent_at_{s:g}_R0: {reach:.2f} R_0 ({m.sum()} fractures)")
    near = float(np.mean(y[isolated] < 0.25 * a.band))
    print(f"figure: isolated_fractures: {isolated.sum()} of {len(d)}")
    print(f"figure: isolated_within_quarter_band: {near:.2f} -")
    if len(centres) >= 3:
        slope = np.polyfit(lags, centres, 1)[0]
        print(f"figure: outward_growth_speed: {slope:.2f} c_s (|y| against the median lag)")


if __name__ == "__main__":
    main()
