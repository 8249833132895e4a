#!/usr/bin/env python3
"""Checks of the interface dashpot (Interfaces/Dashpot fraction) on station
records (stations/stations.csv: t,station,x,y,ux,uy,vx,vy).

spring-mode RUN --reference UNDAMPED [--periods 5] [--max-ratio 0.01]
    Stations 0 and 1 sit on either side of one interface (0.01 m from it): their displacement
    difference is its jump. The spring mode's period T is the dominant period
    of the undamped run's jump (its spectrum's peak, measured, not assumed);
    the mode's amplitude over a window is that of the cos/sin pair at T in a
    least-squares fit that also takes a cubic (the cells' slow elastic
    motion). Fails unless RUN's amplitude over [periods T, (periods + 1) T]
    is below max-ratio times the undamped run's over [0, T].
plane-wave RUN --reference UNDAMPED --station K [--max-loss 0.01]
    The peak |u_y| at station K of RUN against the same in the undamped run:
    fails if it is lower by more than max-loss (relative), or higher.

Every check fails on a missing file, a NaN, or too few samples.
"""
import argparse
import cmath
import csv
import math
import os
import sys

failures = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


def read_stations(directory):
    path = os.path.join(directory, "stations", "stations.csv")
    if not os.path.exists(path):
        check(False, f"missing file {path}")
        return {}
    series = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            values = [float(r[k]) for k in ("t", "ux", "uy")]
            if not all(map(math.isfinite, values)):
                check(False, f"{path}: a non-finite value at t = {r['t']}")
                return {}
            series.setdefault(int(r["station"]), []).append(values)
    return series


def jump(series):
    """The normal and tangential jump of the diagonal interface (normal
    (1, -1) / sqrt 2) between station 0 (below) and 1 (above)."""
    below, above = series.get(0, []), series.get(1, [])
    n = min(len(below), len(above))
    check(n >= 100, f"{n} samples of both stations (at least 100)")
    t = [below[k][0] for k in range(n)]
    j = [(above[k][1] - below[k][1], above[k][2] - below[k][2]) for k in range(n)]
    normal = [(x - y) / math.sqrt(2) for x, y in j]
    return t, normal


def dominant_period(t, x):
    """The period of the largest DFT amplitude of the second differences
    x_k+1 - 2 x_k + x_k-1 (which weight a mode by its frequency squared: the
    fast spring mode stands out of the cells' slow motion)."""
    x = [a - 2 * b + c for a, b, c in zip(x, x[1:], x[2:])]
    t = t[1:-1]
    n = len(x)
    mean = sum(x) / n
    dt = (t[-1] - t[0]) / (n - 1)
    best, best_k = 0.0, 1
    for k in range(1, n // 2):
        a = abs(sum((x[m] - mean) * cmath.exp(-2j * math.pi * k * m / n) for m in range(n)))
        if a > best:
            best, best_k = a, k
    return n * dt / best_k


def solve(a, b):
    """Gaussian elimination with partial pivoting (a small dense system)."""
    n = len(b)
    m = [row[:] + [v] for row, v in zip(a, b)]
    for i in range(n):
        p = max(range(i, n), key=lambda r: abs(m[r][i]))
        m[i], m[p] = m[p], m[i]
        for r in range(i + 1, n):
            f = m[r][i] / m[i][i]
            for c in range(i, n + 1):
                m[r][c] -= f * m[i][c]
    x = [0.0] * n
    for i in reversed(range(n)):
        x[i] = (m[i][n] - sum(m[i][c] * x[c] for c in range(i + 1, n))) / m[i][i]
    return x


def mode_amplitude(t, x, period, start, end):
    """The amplitude sqrt(A^2 + B^2) of A cos(w t) + B sin(w t), w = 2 pi /
    period, in the least-squares fit of a cubic in t + A cos + B sin to x
    over start <= t < end (the cubic takes the cells' slow motion)."""
    w = 2 * math.pi / period
    rows = [(tk, xk) for tk, xk in zip(t, x) if start <= tk < end]
    if len(rows) < 10:
        return math.nan
    mid = 0.5 * (start + end)
    scale = 1 / (end - start)
    basis = [[((tk - mid) * scale) ** k for k in range(4)] + [math.cos(w * tk), math.sin(w * tk)]
             for tk, _ in rows]
    n = len(basis[0])
    normal = [[sum(b[i] * b[j] for b in basis) for j in range(n)] for i in range(n)]
    right = [sum(b[i] * xk for b, (_, xk) in zip(basis, rows)) for i in range(n)]
    c = solve(normal, right)
    return math.hypot(c[-2], c[-1])


def spring_mode(args):
    t0, x0 = jump(read_stations(args.reference))
    t, x = jump(read_stations(args.run))
    if failures:
        return
    period = dominant_period(t0, x0)
    steps = period / (t0[1] - t0[0])
    check(steps >= 10, f"the spring period {period:.4e} s is resolved by {steps:.1f} samples (at least 10)")
    # The mode's initial amplitude: the undamped run's over its first period
    # (both runs start alike; the damped one loses some within it).
    first = mode_amplitude(t0, x0, period, t0[0], t0[0] + period)
    later = mode_amplitude(t, x, period, args.periods * period, (args.periods + 1) * period)
    undamped_later = mode_amplitude(t0, x0, period, args.periods * period, (args.periods + 1) * period)
    check(first > 0 and math.isfinite(later) and t[-1] >= (args.periods + 1) * period,
          f"a mode to follow over {args.periods + 1} periods (first amplitude {first:.3e} m, "
          f"record to {t[-1]:.4g} s)")
    print(f"figure: undamped_mode_ratio: {undamped_later / first:.4e} - (the reference run itself)")
    ratio = later / first if first > 0 else math.inf
    print(f"figure: spring_period: {period:.6e} s")
    print(f"figure: spring_mode_ratio: {ratio:.4e} - (after {args.periods} periods)")
    check(ratio <= args.max_ratio,
          f"the spring mode's amplitude after {args.periods} periods is {ratio:.3e} of the first "
          f"period's (bound {args.max_ratio:g})")


def peak(series, station):
    record = series.get(station, [])
    check(len(record) >= 10, f"station {station}: {len(record)} samples (at least 10)")
    return max((abs(r[2]) for r in record), default=0.0)


def plane_wave(args):
    reference = peak(read_stations(args.reference), args.station)
    value = peak(read_stations(args.run), args.station)
    if failures:
        return
    loss = 1 - value / reference if reference > 0 else math.inf
    print(f"figure: peak_uy: {value:.6e} m (undamped {reference:.6e} m)")
    print(f"figure: amplitude_loss: {loss:.4e} -")
    check(-args.max_loss <= loss <= args.max_loss,
          f"peak |u_y| within {100 * args.max_loss:g} % of the undamped run's ({100 * loss:+.3f} %)")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("spring-mode")
    p.add_argument("run")
    p.add_argument("--reference", required=True)
    p.add_argument("--periods", type=float, default=5)
    p.add_argument("--max-ratio", type=float, default=0.01)
    p = sub.add_parser("plane-wave")
    p.add_argument("run")
    p.add_argument("--reference", required=True)
    p.add_argument("--station", type=int, required=True)
    p.add_argument("--max-loss", type=float, default=0.01)
    args = parser.parse_args()
    {"spring-mode": spring_mode, "plane-wave": plane_wave}[args.command](args)
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
