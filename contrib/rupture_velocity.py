#!/usr/bin/env python3
"""Rupture velocity along the fault and the supershear transition (standard library only).

rupture_velocity.py OUTPUT_DIR --r0 R0 --cs CS [--window 1.0] [--sustain 2.0]
                    [--x-min X] [--column t_slip_rate] [--csv FILE]

Reads OUTPUT_DIR/fault/rupture_time.csv (the run's own fault points). On each
side of the hypocentre, the rupture speed at each point x_i is the inverse of
the least-squares slope of t_r(x) over |x - x_i| <= window/2 (in R_0), with
its standard error; a slope <= 0 (a daughter crack ahead that ruptured
earlier) counts as an infinite speed. The supershear transition is the
first x (beyond --x-min, in R_0) from which the speed stays above c_s over
--sustain R_0. Prints `figure:' lines in R_0 units; --csv writes the speed
profile (side, x/R0, speed/c_s, standard error/c_s).
"""
import argparse
import csv
import math
import os
import sys


def read_times(directory, column):
    path = os.path.join(directory, "fault", "rupture_time.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or column not in rows[0]:
        sys.exit(f"{path}: no column {column}")
    return [(float(r["x"]), float(r[column])) for r in rows]


def fit_speed(points, centre, half_window):
    """Least-squares slope dt/dx over the window: (speed, standard error of the speed)."""
    sel = [(x, t) for x, t in points if abs(x - centre) <= half_window]
    if len(sel) < 3:
        return math.nan, math.nan
    n = len(sel)
    mx = sum(x for x, _ in sel) / n
    mt = sum(t for _, t in sel) / n
    sxx = sum((x - mx) ** 2 for x, _ in sel)
    if sxx <= 0:
        return math.nan, math.nan
    slope = sum((x - mx) * (t - mt) for x, t in sel) / sxx
    residual = sum((t - mt - slope * (x - mx)) ** 2 for x, t in sel)
    slope_error = math.sqrt(residual / (n - 2) / sxx) if n > 2 else math.nan
    if slope <= 0:
        return math.inf, math.nan
    return 1 / slope, slope_error / slope ** 2


def side_profile(times, sign, r0, half_window):
    """(x, speed, error) on one side, in metres and m/s, up to the first unruptured point."""
    points = sorted((sign * x, t) for x, t in times if sign * x >= 0)
    ruptured = []
    for x, t in points:
        if math.isnan(t):
            break
        ruptured.append((x, t))
    return [(x,) + fit_speed(ruptured, x, half_window * r0) for x, _ in ruptured], (
        ruptured[-1][0] if ruptured else 0.0)


def transition(profile, cs, x_min, sustain):
    """First x >= x_min from which every speed over [x, x + sustain] exceeds cs."""
    for i, (x, speed, _) in enumerate(profile):
        if x < x_min or math.isnan(speed):
            continue
        ahead = [s for xx, s, _ in profile[i:] if xx <= x + sustain]
        if profile[-1][0] < x + sustain:
            return math.nan  # not enough fault left to tell
        if ahead and all(s > cs for s in ahead):
            return x
    return math.nan


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output")
    p.add_argument("--r0", type=float, required=True, help="R_0 [m]")
    p.add_argument("--cs", type=float, required=True, help="c_s [m/s]")
    p.add_argument("--window", type=float, default=1.0, help="fit window [R_0]")
    p.add_argument("--sustain", type=float, default=2.0, help="[R_0]")
    p.add_argument("--x-min", type=float, default=0.0, help="search the transition beyond this |x| [R_0]")
    p.add_argument("--column", default="t_slip_rate")
    p.add_argument("--csv")
    a = p.parse_args()
    times = read_times(a.output, a.column)
    rows = []
    for name, sign in (("right", 1), ("left", -1)):
        profile, reach = side_profile(times, sign, a.r0, a.window / 2)
        x_tr = transition(profile, a.cs, a.x_min * a.r0, a.sustain * a.r0)
        print(f"figure: rupture_reach_{name}: {reach / a.r0:.3f} R_0")
        print(f"figure: supershear_transition_{name}: {x_tr / a.r0 if math.isfinite(x_tr) else math.nan:.3f} R_0"
              + ("" if math.isfinite(x_tr) else " (none)"))
        finite = [(x, s) for x, s, _ in profile if math.isfinite(s) and x >= a.x_min * a.r0]
        before = [s for x, s in finite if not math.isfinite(x_tr) or x < x_tr]
        if before:
            print(f"figure: max_subshear_speed_{name}: {max(before) / a.cs:.3f} c_s")
        rows += [(name, x / a.r0, s / a.cs, e / a.cs) for x, s, e in profile]
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("side,x_over_R0,speed_over_cs,error_over_cs\n")
            for r in rows:
                f.write(f"{r[0]},{r[1]:.6g},{r[2]:.6g},{r[3]:.6g}\n")


if __name__ == "__main__":
    main()
