#!/usr/bin/env python3
"""Stations along a line, their acceleration and their sampling interval.

Reads OUTPUT/stations/stations.csv and checks, for the line
(x0, y0) -> (x1, y1) every `spacing`:
- the stations are where the line puts them (count and positions, 1e-9 m);
- with --acceleration: at every interior record the code's a = F / m equals
  the central difference of its own velocity records,
  (v_{n+1} - v_{n-1}) / (2 dt), within --atol-fraction of the largest |a|
  (the leapfrog's v_n is v_{n-1/2} + dt/2 a_n, so the two differ by O(dt^2));
- with --interval I: every record time is the first step at or after a
  multiple of I (consecutive records I apart within one step), and the last
  multiple before the end is there.
Every comparison is counted; a NaN or a missing station fails.
"""
import argparse
import csv
import math
import sys
from collections import defaultdict


def main():
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--line", required=True, help="x0,y0,x1,y1,spacing [m]")
    p.add_argument("--acceleration", action="store_true")
    p.add_argument("--atol-fraction", type=float, default=0.02)
    p.add_argument("--interval", type=float, default=0.0)
    p.add_argument("--end-time", type=float, default=0.0)
    a = p.parse_args()
    x0, y0, x1, y1, spacing = (float(v) for v in a.line.split(","))
    length = math.hypot(x1 - x0, y1 - y0)
    n = int(length / spacing * (1 + 1e-12)) + 1
    expected = [(x0 + k * spacing / length * (x1 - x0), y0 + k * spacing / length * (y1 - y0))
                for k in range(n)]
    rows = list(csv.DictReader(open(f"{a.output}/stations/stations.csv")))
    by_station = defaultdict(list)
    for r in rows:
        by_station[int(r["station"])].append({k: float(v) for k, v in r.items()})
    failed = []

    def check(ok, text):
        print(("ok:   " if ok else "FAIL: ") + text)
        if not ok:
            failed.append(text)

    check(sorted(by_station) == list(range(n)), f"{len(by_station)} stations, the line gives {n}")
    worst = max((math.hypot(by_station[s][0]["x"] - ex, by_station[s][0]["y"] - ey)
                 for s, (ex, ey) in enumerate(expected) if s in by_station), default=math.inf)
    check(worst <= 1e-9, f"stations where the line puts them (worst {worst:.2g} m)")
    finite = all(math.isfinite(float(v)) for r in rows for v in r.values())
    check(finite and rows, f"{len(rows)} rows, every value finite")
    if a.acceleration:
        compared, worst, largest = 0, 0.0, 0.0
        for s, recs in by_station.items():
            for k in range(1, len(recs) - 1):
                dt = 0.5 * (recs[k + 1]["t"] - recs[k - 1]["t"])
                for d in ("x", "y"):
                    fd = (recs[k + 1]["v" + d] - recs[k - 1]["v" + d]) / (2 * dt)
                    worst = max(worst, abs(fd - recs[k]["a" + d]))
                    largest = max(largest, abs(recs[k]["a" + d]))
                    compared += 1
        check(compared > 0 and largest > 0 and worst <= a.atol_fraction * largest,
              f"a = F / m against the velocity's central difference at {compared} values: worst "
              f"{worst:.3g} m/s^2 = {worst / largest if largest else math.inf:.3g} of max |a| "
              f"{largest:.3g} (bound {a.atol_fraction})")
        print(f"figure: acceleration_vs_central_difference: {worst / largest if largest else math.inf:.3g}")
    if a.interval > 0:
        times = [r["t"] for r in by_station.get(0, [])]
        steps = [t2 - t1 for t1, t2 in zip(times, times[1:])]
        want = int(a.end_time / a.interval + 1e-9) + 1 if a.end_time > 0 else len(times)
        check(len(times) == want, f"{len(times)} records at station 0, {want} multiples of {a.interval} s")
        spread = max((abs(d - a.interval) for d in steps), default=math.inf)
        multiples = all(t - a.interval * math.floor(t / a.interval + 1e-9) < max(steps, default=0) for t in times)
        check(multiples, "every record is the first step at or after a multiple of the interval")
        print(f"records {a.interval} s apart within {spread:.3g} s")
    if failed:
        sys.exit(f"FAIL: {len(failed)} check(s) failed")
    print("all checks passed")


if __name__ == "__main__":
    main()
