#!/usr/bin/env python3
"""Compares a fracas TPV3-2D run with the SEM2DPACK reference (standard library only).

tpv3_compare.py OUTPUT_DIR REFERENCE_DIR [--max-rupture-rms PERCENT] [--max-rate-rms PERCENT]
                [--max-slip-rms PERCENT] [--max-symmetry-rms SECONDS]
Prints the figures; exits 1 if one exceeds its tolerance.
"""
import argparse
import bisect
import csv
import math
import os
import sys


def read_csv(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    reader = csv.reader(lines)
    header = next(reader)
    columns = {h: [] for h in header}
    for row in reader:
        for h, v in zip(header, row):
            columns[h].append(float(v) if v.lower() != "nan" else math.nan)
    return columns


def interpolate(xs, ys, x):
    """Linear interpolation in sorted xs; NaN outside or next to NaN."""
    i = bisect.bisect_left(xs, x)
    if i == 0:
        return ys[0] if xs[0] == x else math.nan
    if i >= len(xs):
        return math.nan
    x0, x1, y0, y1 = xs[i - 1], xs[i], ys[i - 1], ys[i]
    if math.isnan(y0) or math.isnan(y1):
        return math.nan
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0)


def rms(values):
    values = [v for v in values if not math.isnan(v)]
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


def main():
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("reference")
    p.add_argument("--max-rupture-rms", type=float, default=math.inf, help="% of the mean rupture time")
    p.add_argument("--max-rate-rms", type=float, default=math.inf, help="% of the peak slip rate")
    p.add_argument("--max-slip-rms", type=float, default=math.inf, help="% of the final slip")
    p.add_argument("--max-symmetry-rms", type=float, default=math.inf, help="s")
    a = p.parse_args()

    ours = read_csv(os.path.join(a.output, "fault", "rupture_time.csv"))
    ref = read_csv(os.path.join(a.reference, "rupture_time.csv"))
    pos = sorted((x, tp, tr) for x, tp, tr in zip(ours["x"], ours["t_peak_strength"], ours["t_slip_rate"]) if x >= 0)
    neg = sorted((-x, tp) for x, tp in zip(ours["x"], ours["t_peak_strength"]) if x < 0)
    xs = [r[0] for r in pos]
    d_peak, d_rate, ref_peak = [], [], []
    for x, t_rate, t_tau in zip(ref["x_m"], ref["t_r_s"], ref["t_tau_s"]):
        if 0 <= x <= 15000:
            d_peak.append(interpolate(xs, [r[1] for r in pos], x) - t_tau)
            d_rate.append(interpolate(xs, [r[2] for r in pos], x) - t_rate)
            ref_peak.append(t_tau)
    mean_time = sum(ref_peak) / len(ref_peak)
    rupture_rms = rms(d_peak)
    rate_time_rms = rms(d_rate)
    sym = rms([interpolate([n[0] for n in neg], [n[1] for n in neg], x) - tp for x, tp, _ in pos if x <= 15000])
    print(f"mean reference rupture time (0-15 km): {mean_time:.4f} s")
    print(f"figure: rupture_time_rms_peak_strength: {rupture_rms:.5f} s ({100 * rupture_rms / mean_time:.3f} %)")
    print(f"figure: rupture_time_rms_slip_rate: {rate_time_rms:.5f} s ({100 * rate_time_rms / mean_time:.3f} %)")
    print(f"figure: rupture_time_symmetry_rms: {sym:.5f} s")

    receivers = read_csv(os.path.join(a.output, "fault", "receivers.csv"))
    worst_rate = worst_slip = 0.0
    for km in (3, 6, 9, 12):
        rows = [(t, s, r) for t, x, s, r in zip(receivers["t"], receivers["x"], receivers["slip"], receivers["slip_rate"])
                if abs(x - 1000 * km) < 1e-6]
        st = read_csv(os.path.join(a.reference, f"station_x{km:02d}km.csv"))
        rt, rs, rr = st["t_s"], st["slip_m"], st["slip_rate_m_s"]
        d_rate = [r - interpolate(rt, rr, t) for t, s, r in rows]
        d_slip = [s - interpolate(rt, rs, t) for t, s, r in rows]
        peak_ref, peak_ours = max(rr), max(r for _, _, r in rows)
        rate_rms = 100 * rms(d_rate) / peak_ref
        slip_rms = 100 * rms(d_slip) / rs[-1]
        worst_rate, worst_slip = max(worst_rate, rate_rms), max(worst_slip, slip_rms)
        print(f"figure: station_{km}km_slip_rate_rms: {rate_rms:.2f} % of peak {peak_ref:.3f} m/s")
        print(f"figure: station_{km}km_peak_slip_rate_error: {100 * (peak_ours - peak_ref) / peak_ref:.2f} %")
        print(f"figure: station_{km}km_slip_rms: {slip_rms:.2f} % of final {rs[-1]:.3f} m")

    failures = []
    for name, value, limit in (("rupture time RMS [%]", 100 * rupture_rms / mean_time, a.max_rupture_rms),
                               ("slip-rate RMS [%]", worst_rate, a.max_rate_rms),
                               ("slip RMS [%]", worst_slip, a.max_slip_rms),
                               ("symmetry RMS [s]", sym, a.max_symmetry_rms)):
        ok = value <= limit
        print(("ok:   " if ok else "FAIL: ") + f"{name} {value:.4g} <= {limit:g}")
        if not ok:
            failures.append(name)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
