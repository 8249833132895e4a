#!/usr/bin/env python3
"""Compares a fracas TPV3-2D run with the SEM2DPACK reference (standard library only).

tpv3_compare.py OUTPUT_DIR REFERENCE_DIR [limits...]

What is compared, and counted (each side of the hypocentre):
- rupture times t_peak_strength (against the reference's t_tau) and
  t_slip_rate (against t_r) over --x-min-km < |x| < --x-max-km (the
  propagation stretch: beyond the nucleation patch, where both are 0 by
  construction, up to the barrier), interpolated linearly onto the reference nodes
  (RMS in % of the reference's mean t_tau);
- the same at the run's own fault points, with no interpolation of the run
  (the dense reference is interpolated there instead), and the zigzag: the
  RMS of the change of the misfit from one own point to the next, which a
  point-to-point alternation shows and an interpolation would smooth away;
- symmetry: RMS of t(x) - t(-x) at the own points of x > 0;
- fault stations (receivers.csv) at --stations km: slip-rate RMS (% of the
  reference's peak), slip RMS (% of its final slip), peak slip-rate error (%);
- with --offfault, the particle velocity at the reference's four off-fault
  stations (stations/stations.csv of the run, at (3, 0.5), (6, 2), (12, 1),
  (12, 4) km): RMS misfit at the run's samples (% of the reference trace's
  peak) and the content above --hf-frequency Hz against the reference's
  (numpy needed for this part).

Fails (exit 1) when a needed file or column is missing, when more than
--max-missing of the compared points have no value (an arrested or missing
rupture), when a station is missing, short or holds a NaN, or when a figure
exceeds its limit. Prints `figure: name: value unit' lines and ok/FAIL lines.
"""
import argparse
import bisect
import csv
import math
import os
import sys


class CompareError(Exception):
    """Input that cannot be compared: a missing file or column."""


def read_csv(path, needed):
    if not os.path.isfile(path):
        raise CompareError(f"missing file {path}")
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#") and line.strip()]
    if not lines:
        raise CompareError(f"empty file {path}")
    reader = csv.reader(lines)
    header = [h.strip() for h in next(reader)]
    absent = [c for c in needed if c not in header]
    if absent:
        raise CompareError(f"{path} lacks the column(s) {', '.join(absent)} (has {', '.join(header)})")
    columns = {h: [] for h in header}
    for row in reader:
        for h, v in zip(header, row):
            columns[h].append(float(v) if v.strip().lower() != "nan" else math.nan)
    return columns


def interpolate(xs, ys, x):
    """Linear interpolation in sorted xs; NaN outside or next to a NaN."""
    i = bisect.bisect_left(xs, x)
    if i < len(xs) and xs[i] == x:
        return ys[i]
    if i == 0 or i >= len(xs):
        return math.nan
    x0, x1, y0, y1 = xs[i - 1], xs[i], ys[i - 1], ys[i]
    if math.isnan(y0) or math.isnan(y1):
        return math.nan
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0)


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


class Report:
    def __init__(self):
        self.failures = []

    def figure(self, name, value, unit, text=""):
        print(f"figure: {name}: {value:.6g} {unit}{(' ' + text) if text else ''}")

    def check(self, ok, message):
        print(("ok:   " if ok else "FAIL: ") + message)
        if not ok:
            self.failures.append(message)

    def limit(self, name, value, limit, unit):
        self.check(math.isfinite(value) and value <= limit, f"{name} {value:.4g} <= {limit:g} {unit}")


def misfits(points, reference_x, reference_t, sign):
    """Own minus reference at positions sign * reference_x (run interpolated)."""
    xs = [p[0] for p in points]
    ts = [p[1] for p in points]
    return [interpolate(xs, ts, sign * x) - t for x, t in zip(reference_x, reference_t)]


def in_range(a, x):
    """x in the compared stretch: beyond the nucleation patch (where both times are 0 by
    construction, and a point that straddles its edge cannot match either), up to the barrier."""
    return 1000 * a.x_min_km < x < 1000 * a.x_max_km if a.x_min_km > 0 else 0 <= x < 1000 * a.x_max_km


def own_point_misfits(points, reference_x, reference_t, sign, a):
    """At the run's own points on one side (reference interpolated), in order of |x|."""
    rows = sorted((abs(x), t) for x, t in points if sign * x >= 0 and in_range(a, abs(x)))
    return [(x, t - interpolate(reference_x, reference_t, x)) for x, t in rows]


def count_missing(report, label, values, max_missing):
    missing = sum(1 for v in values if math.isnan(v))
    report.check(len(values) > 0 and missing <= max_missing * len(values),
                 f"{label}: {len(values) - missing} of {len(values)} points compared, {missing} without a value "
                 f"(at most {100 * max_missing:g} % allowed)")
    return [v for v in values if not math.isnan(v)]


def compare_rupture_times(a, report, mean_time):
    ours = read_csv(os.path.join(a.output, "fault", "rupture_time.csv"), ["x", "t_peak_strength", "t_slip_rate"])
    ref = read_csv(os.path.join(a.reference, "rupture_time.csv"), ["x_m", "t_r_s", "t_tau_s"])
    x_min, x_max = 1000 * a.x_min_km, 1000 * a.x_max_km
    nodes = [(x, tr, tt) for x, tr, tt in zip(ref["x_m"], ref["t_r_s"], ref["t_tau_s"]) if in_range(a, x)]
    rx = [n[0] for n in nodes]
    worst = {"interpolated": 0.0, "rate": 0.0, "points": 0.0, "zigzag": 0.0}
    for column, ref_column, key in (("t_peak_strength", 2, "interpolated"), ("t_slip_rate", 1, "rate")):
        points = sorted(zip(ours["x"], ours[column]))
        rt = [n[ref_column] for n in nodes]
        for side, sign in (("x>0", 1), ("x<0", -1)):
            d = count_missing(report, f"{column} on {side}, reference nodes {a.x_min_km:g}-{a.x_max_km:g} km",
                              misfits(points, rx, rt, sign), a.max_missing)
            value = 100 * rms(d) / mean_time
            report.figure(f"rupture_time_rms_{column}_{side}", value, "%",
                          f"({rms(d):.5f} s over {len(d)} reference nodes, run interpolated)")
            worst[key] = max(worst[key], value)
            if column != "t_peak_strength":
                continue
            at_points = own_point_misfits(points, rx, rt, sign, a)
            d_own = count_missing(report, f"{column} on {side}, own fault points",
                                  [m for _, m in at_points], a.max_missing)
            value = 100 * rms(d_own) / mean_time
            report.figure(f"rupture_time_rms_own_points_{side}", value, "%",
                          f"({rms(d_own):.5f} s at {len(d_own)} own points)")
            worst["points"] = max(worst["points"], value)
            steps = [m1 - m0 for (_, m0), (_, m1) in zip(at_points, at_points[1:])
                     if not (math.isnan(m0) or math.isnan(m1))]
            zigzag = rms(steps)
            report.figure(f"rupture_time_zigzag_{side}", 1000 * zigzag, "ms",
                          f"(RMS change of the misfit between neighbouring own points; "
                          f"largest {1000 * max(abs(s) for s in steps) if steps else math.nan:.1f} ms)")
            worst["zigzag"] = max(worst["zigzag"], zigzag)
    # Symmetry at the own points of x > 0: t(x) - t(-x), the run interpolated at -x.
    points = sorted(zip(ours["x"], ours["t_peak_strength"]))
    xs, ts = [p[0] for p in points], [p[1] for p in points]
    sym = count_missing(report, f"symmetry t(x) - t(-x), own points {a.x_min_km:g}-{a.x_max_km:g} km",
                        [t - interpolate(xs, ts, -x) for x, t in points if x > 0 and in_range(a, x)],
                        a.max_missing)
    symmetry = rms(sym)
    report.figure("rupture_time_symmetry_rms", symmetry, "s")
    report.limit("rupture-time RMS (t_peak_strength, interpolated, worse side)", worst["interpolated"],
                 a.max_rupture_rms, "%")
    report.limit("rupture-time RMS (t_slip_rate, interpolated, worse side)", worst["rate"], a.max_rate_time_rms, "%")
    report.limit("rupture-time RMS at own points (worse side)", worst["points"], a.max_points_rms, "%")
    report.limit("rupture-time zigzag (worse side)", worst["zigzag"], a.max_zigzag, "s")
    report.limit("symmetry RMS", symmetry, a.max_symmetry_rms, "s")


def compare_stations(a, report):
    receivers = read_csv(os.path.join(a.output, "fault", "receivers.csv"), ["t", "x", "slip", "slip_rate"])
    worst_rate = worst_slip = worst_peak = 0.0
    for km in a.stations:
        rows = [(t, s, r) for t, x, s, r in zip(receivers["t"], receivers["x"], receivers["slip"],
                                                receivers["slip_rate"]) if abs(x - 1000 * km) < 1e-6]
        st = read_csv(os.path.join(a.reference, f"station_x{round(km):02d}km.csv"), ["t_s", "slip_m", "slip_rate_m_s"])
        rt, rs, rr = st["t_s"], st["slip_m"], st["slip_rate_m_s"]
        report.check(len(rows) > 0, f"station {km:g} km: {len(rows)} rows in receivers.csv")
        if not rows:
            continue
        nans = sum(1 for row in rows if any(math.isnan(v) for v in row))
        report.check(nans == 0, f"station {km:g} km: no NaN ({nans} rows with one)")
        span = max(t for t, _, _ in rows) - min(t for t, _, _ in rows)
        report.check(span >= 0.99 * (rt[-1] - rt[0]),
                     f"station {km:g} km: covers {span:.3f} s of the reference's {rt[-1] - rt[0]:.3f} s")
        compared = [(t, s, r) for t, s, r in rows if rt[0] <= t <= rt[-1]]
        d_rate = [r - interpolate(rt, rr, t) for t, s, r in compared]
        d_slip = [s - interpolate(rt, rs, t) for t, s, r in compared]
        peak_ref, peak_ours = max(rr), max(r for _, _, r in rows)
        rate_rms = 100 * rms(d_rate) / peak_ref
        slip_rms = 100 * rms(d_slip) / rs[-1]
        peak_error = 100 * (peak_ours - peak_ref) / peak_ref
        worst_rate, worst_slip = max(worst_rate, rate_rms), max(worst_slip, slip_rms)
        worst_peak = max(worst_peak, abs(peak_error))
        report.figure(f"station_{km:g}km_slip_rate_rms", rate_rms, "%",
                      f"of the reference peak {peak_ref:.3f} m/s, {len(compared)} samples")
        report.figure(f"station_{km:g}km_peak_slip_rate_error", peak_error, "%")
        report.figure(f"station_{km:g}km_slip_rms", slip_rms, "%", f"of the final slip {rs[-1]:.3f} m")
    report.limit("slip-rate RMS (worst station)", worst_rate, a.max_rate_rms, "%")
    report.limit("slip RMS (worst station)", worst_slip, a.max_slip_rms, "%")
    report.limit("|peak slip-rate error| (worst station)", worst_peak, a.max_peak_rate_error, "%")


OFFFAULT_STATIONS = [(3000, 500), (6000, 2000), (12000, 1000), (12000, 4000)]


def spectral_content_above(times, values, frequency):
    """RMS amplitude of the part of a trace above @p frequency [Hz] (one-sided FFT)."""
    import numpy as np
    t, v = np.asarray(times), np.asarray(values)
    dt = float(np.median(np.diff(t)))
    grid = np.arange(t[0], t[-1], dt)
    u = np.interp(grid, t, v)
    spectrum = np.fft.rfft(u) * dt
    f = np.fft.rfftfreq(len(u), dt)
    df = f[1] - f[0]
    return float(np.sqrt(2 * np.sum(np.abs(spectrum[f > frequency]) ** 2) * df / (grid[-1] - grid[0])))


def compare_offfault(a, report):
    """Particle velocity at the four off-fault stations against the reference: RMS
    misfit at the run's own samples (% of the reference trace's peak) and the content
    above --hf-frequency Hz relative to the reference's."""
    ours = read_csv(os.path.join(a.output, "stations", "stations.csv"), ["t", "x", "y", "vx", "vy"])
    ref = read_csv(os.path.join(a.reference, "offfault_stations.csv"), ["t_s"])
    worst_rms, worst_ratio = 0.0, 1.0
    for k, (xs, ys) in enumerate(OFFFAULT_STATIONS, start=1):
        rows = [(t, vx, vy) for t, x, y, vx, vy in zip(ours["t"], ours["x"], ours["y"], ours["vx"], ours["vy"])
                if abs(x - xs) < 1e-6 and abs(y - ys) < 1e-6]
        report.check(len(rows) > 0, f"off-fault station ({xs:g}, {ys:g}) m: {len(rows)} rows in stations.csv")
        if not rows:
            continue
        report.check(all(math.isfinite(v) for r in rows for v in r), f"off-fault station {k}: no NaN")
        for component, column, index in (("fault-parallel", f"vx_{k}", 1), ("fault-normal", f"vz_{k}", 2)):
            if column not in ref:
                raise CompareError(f"offfault_stations.csv lacks the column {column}")
            rt, rv = ref["t_s"], ref[column]
            compared = [(r[0], r[index]) for r in rows if rt[0] <= r[0] <= rt[-1]]
            misfit = rms([v - interpolate(rt, rv, t) for t, v in compared])
            peak = max(abs(v) for v in rv)
            rms_percent = 100 * misfit / peak
            hf_ours = spectral_content_above([t for t, _ in compared], [v for _, v in compared], a.hf_frequency)
            hf_ref = spectral_content_above(rt, rv, a.hf_frequency)
            ratio = hf_ours / hf_ref
            worst_rms = max(worst_rms, rms_percent)
            worst_ratio = max(worst_ratio, ratio, 1 / ratio) if ratio > 0 else math.inf
            name = f"offfault_{xs / 1000:g}_{ys / 1000:g}km_{component}"
            report.figure(f"{name}_rms", rms_percent, "%", f"of the reference peak {peak:.3f} m/s, {len(compared)} samples")
            report.figure(f"{name}_content_above_{a.hf_frequency:g}Hz_ratio", ratio, "-",
                          f"(ours {hf_ours:.4g}, reference {hf_ref:.4g} m/s)")
    report.limit("off-fault velocity RMS (worst trace)", worst_rms, a.max_offfault_rms, "%")
    report.limit(f"off-fault content above {a.hf_frequency:g} Hz, worst factor from the reference's", worst_ratio,
                 a.max_hf_factor, "-")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output")
    p.add_argument("reference")
    inf = math.inf
    p.add_argument("--max-rupture-rms", type=float, default=inf, help="t_peak_strength, interpolated [%% of mean]")
    p.add_argument("--max-rate-time-rms", type=float, default=inf, help="t_slip_rate, interpolated [%% of mean]")
    p.add_argument("--max-points-rms", type=float, default=inf, help="t_peak_strength at own points [%% of mean]")
    p.add_argument("--max-zigzag", type=float, default=inf, help="[s]")
    p.add_argument("--max-symmetry-rms", type=float, default=inf, help="[s]")
    p.add_argument("--max-rate-rms", type=float, default=inf, help="[%% of the peak slip rate]")
    p.add_argument("--max-slip-rms", type=float, default=inf, help="[%% of the final slip]")
    p.add_argument("--max-peak-rate-error", type=float, default=inf, help="|error| of the peak slip rate [%%]")
    p.add_argument("--max-missing", type=float, default=0.01, help="fraction of compared points without a value")
    p.add_argument("--x-min-km", type=float, default=0.0,
                   help="compare beyond this |x| (exclusive; the nucleation patch's half-length)")
    p.add_argument("--x-max-km", type=float, default=15.0, help="up to this |x| (exclusive; the barrier)")
    p.add_argument("--stations", default="3,6,9,12", help="km, comma-separated")
    p.add_argument("--offfault", action="store_true",
                   help="also compare stations/stations.csv with the reference's four off-fault stations")
    p.add_argument("--hf-frequency", type=float, default=4.0, help="[Hz]")
    p.add_argument("--max-offfault-rms", type=float, default=inf, help="[%% of each trace's peak]")
    p.add_argument("--max-hf-factor", type=float, default=inf,
                   help="content above --hf-frequency within this factor of the reference's [-]")
    a = p.parse_args()
    a.stations = [float(s) for s in a.stations.split(",")]
    report = Report()
    try:
        ref = read_csv(os.path.join(a.reference, "rupture_time.csv"), ["x_m", "t_tau_s"])
        taus = [t for x, t in zip(ref["x_m"], ref["t_tau_s"]) if 0 <= x <= 1000 * a.x_max_km]
        mean_time = sum(taus) / len(taus)
        print(f"mean reference rupture time (0-{a.x_max_km:g} km, {len(taus)} nodes, the unit of the RMS): "
              f"{mean_time:.4f} s; compared over {a.x_min_km:g} < |x| < {a.x_max_km:g} km")
        compare_rupture_times(a, report, mean_time)
        compare_stations(a, report)
        if a.offfault:
            compare_offfault(a, report)
    except CompareError as e:
        report.check(False, str(e))
    print(f"{len(report.failures)} check(s) failed" if report.failures else "all checks passed")
    sys.exit(1 if report.failures else 0)


if __name__ == "__main__":
    main()
