#!/usr/bin/env python3
"""Where a rupture stops in a prestress that falls below the residual strength.

A mode II crack on |x| <= a with stress drop Delta tau(x) = tau0(x) - tau_r
(symmetric) has the static stress intensity at its tips
    K(a) = 2 sqrt(a / pi) int_0^{pi/2} Delta tau(a sin theta) d theta.
Where K(a) <= 0 no energy flows to the tip, so the crack cannot extend
beyond a0, the first a where K(a) = 0 once Delta tau has turned negative;
and it reaches at least x1, the end of the region where Delta tau > 0 (the
rupture is driven everywhere inside it). The run passes if, on both sides,
the furthest fault point with final slip >= D_c lies in [x1, a0].
tau0 is given as piecewise-linear knots in |x| (a repeated |x| is a jump),
as the scene's Initial stress and nucleation patch define it.
Usage: arrest_check.py OUTPUT --knots "0:81.6e6,1500:81.6e6,1500:70e6,..."
       --residual 63e6 --dc 0.4
"""
import argparse
import csv
import math
import sys


def tau0_of(knots):
    def tau0(x):
        x = abs(x)
        for (xa, ta), (xb, tb) in zip(knots, knots[1:]):
            if xa <= x <= xb and xb > xa:
                return ta + (tb - ta) * (x - xa) / (xb - xa)
        return knots[-1][1] if x > knots[-1][0] else knots[0][1]
    return tau0


def k_integral(tau0, residual, a, n=20000):
    """int_0^{pi/2} (tau0(a sin theta) - tau_r) d theta, midpoint rule."""
    h = 0.5 * math.pi / n
    return h * sum(tau0(a * math.sin((i + 0.5) * h)) - residual for i in range(n))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--knots", required=True)
    p.add_argument("--residual", type=float, required=True, help="tau_r [Pa]")
    p.add_argument("--dc", type=float, required=True, help="D_c [m]")
    a = p.parse_args()
    knots = [tuple(float(v) for v in k.split(":")) for k in a.knots.split(",")]
    tau0 = tau0_of(knots)
    # x1: where tau0 first falls below tau_r (sampled at 1 m).
    x1 = next(x for x in range(0, int(knots[-1][0]) + 1) if tau0(x) < a.residual)
    lo, hi = float(x1), knots[-1][0]
    if k_integral(tau0, a.residual, hi) > 0:
        sys.exit(f"FAIL: K > 0 up to {hi} m: no static arrest inside the knots")
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if k_integral(tau0, a.residual, mid) > 0 else (lo, mid)
    a0 = 0.5 * (lo + hi)
    rows = list(csv.DictReader(open(f"{a.output}/fault/final_slip.csv")))
    slips = [(float(r["x"]), float(r["slip"])) for r in rows]
    failed = []
    if not slips or any(not math.isfinite(s) for _, s in slips):
        failed.append(f"{len(slips)} points, or a slip that is not finite")
    print(f"{len(slips)} fault points read; x1 = {x1} m (tau0 < tau_r beyond), "
          f"a0 = {a0:.1f} m (static K = 0)")
    for side, sign in (("right", 1), ("left", -1)):
        broken = [sign * x for x, s in slips if sign * x > 0 and s >= a.dc]
        stop = max(broken) if broken else float("nan")
        ok = x1 <= stop <= a0
        print(f"{'ok:  ' if ok else 'FAIL:'} {side}: slip >= D_c out to {stop:.0f} m, "
              f"bound [{x1}, {a0:.0f}] m")
        print(f"figure: arrest_{side}: {stop:.0f} m")
        if not ok:
            failed.append(side)
    print(f"figure: static_arrest_bound: {a0:.0f} m")
    if failed:
        sys.exit("FAIL: " + ", ".join(failed))
    print("all checks passed")


if __name__ == "__main__":
    main()
