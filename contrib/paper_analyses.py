#!/usr/bin/python3
"""The paper's analyses of a run's outputs (numpy from Debian; no scipy).

Functions (imported by contrib/ scripts and tested on synthetic data in
tests/analyses/) and a command line:

  paper_analyses.py spectrum OUTPUT --station K [--component ay] [--t-start T]
      amplitude spectrum of one station's record (stations/stations.csv):
      from T (default: the record's start) to its end, 0.1-100 Hz band-pass
      (4th-order Butterworth magnitude, zero phase), Tukey window (alpha
      0.1); prints f_crit, the frequency where the spectrum, smoothed over
      1/3 octave, falls to half its mean level in the low band (default the
      lowest decade above the band-pass corner), and writes spectrum.csv.
  paper_analyses.py density OUTPUT --r0 R0 [--cell 0.2] [--threshold 0.01]
      fracture density P21 = (trace length in a square cell / cell area) R_0
      on a grid of --cell R_0 (fractures.csv, D >= threshold; each trace
      clipped exactly at the cell edges); writes density.csv (x, y of the
      cell centres in R_0, P21).
  paper_analyses.py rose OUTPUT [--bins 18] [--threshold 0.01]
      orientation of the fracture traces (angle to the fault, [0, 180) deg),
      length-weighted, per type (tensile D_T >= 0.9, shear D_T <= 0.1, mixed),
      normalised by the total length of all types; writes rose.csv.
"""
import argparse
import csv
import math
import os
import sys

import numpy as np


# --- spectra ----------------------------------------------------------------

def tukey(n, alpha=0.1):
    """The Tukey (tapered cosine) window of n points."""
    w = np.ones(n)
    if alpha <= 0 or n < 2:
        return w
    edge = int(math.floor(alpha * (n - 1) / 2))
    if edge > 0:
        k = np.arange(edge + 1)
        ramp = 0.5 * (1 + np.cos(np.pi * (2 * k / (alpha * (n - 1)) - 1)))
        w[:edge + 1] = ramp
        w[-(edge + 1):] = ramp[::-1]
    return w


def butterworth_band(f, low, high, order=4):
    """|H(f)| of a Butterworth band-pass (high-pass at low, low-pass at high)."""
    f = np.asarray(f, dtype=float)
    with np.errstate(divide="ignore"):
        hp = 1 / np.sqrt(1 + (low / np.where(f > 0, f, np.inf)) ** (2 * order))
    hp[f <= 0] = 0
    lp = 1 / np.sqrt(1 + (f / high) ** (2 * order))
    return hp * lp


def amplitude_spectrum(t, signal, t_start=None, band=(0.1, 100.0), alpha=0.1):
    """|A(f)| [signal unit x s] of signal(t) from t_start to its end.

    The record is resampled at its median step if uneven, windowed (Tukey)
    and band-passed in the frequency domain. Returns (f, amplitude)."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(signal, dtype=float)
    if t_start is not None:
        keep = t >= t_start
        t, x = t[keep], x[keep]
    if len(t) < 8 or not np.all(np.isfinite(x)):
        raise ValueError(f"{len(t)} samples, or values that are not finite")
    dt = float(np.median(np.diff(t)))
    grid = t[0] + dt * np.arange(int(round((t[-1] - t[0]) / dt)) + 1)
    x = np.interp(grid, t, x)
    x = (x - x.mean()) * tukey(len(x), alpha)
    spectrum = np.fft.rfft(x) * dt
    f = np.fft.rfftfreq(len(x), dt)
    return f, np.abs(spectrum) * butterworth_band(f, *band)


def smooth_octave(f, amplitude, fraction=1 / 3):
    """The amplitude averaged over +-fraction/2 octave around each f > 0."""
    out = np.full_like(amplitude, np.nan)
    for i, fi in enumerate(f):
        if fi <= 0:
            continue
        window = (f >= fi * 2 ** (-fraction / 2)) & (f <= fi * 2 ** (fraction / 2))
        out[i] = amplitude[window].mean()
    return out


def critical_frequency(f, amplitude, low_band, drop=0.5, fraction=1 / 3, f_max=math.inf):
    """f_crit: the first frequency above the low band where the spectrum,
    smoothed over `fraction` octave, falls below `drop` x its mean level in
    the low band (for a Brune spectrum 1 / (1 + (f / f_c)^2) and drop 1/2,
    f_crit = f_c). NaN if it does not below f_max (the band-pass's upper
    corner: a fall beyond it is the filter's)."""
    smooth = smooth_octave(f, amplitude, fraction)
    in_low = (f >= low_band[0]) & (f <= low_band[1])
    if not in_low.any():
        return math.nan
    level = float(np.nanmean(smooth[in_low]))
    above = np.nonzero((f > low_band[1]) & (smooth < drop * level))[0]
    if len(above) == 0 or f[above[0]] > f_max:
        return math.nan
    i = above[0]
    # Interpolate in log f between the last sample above the level and i.
    f0, f1, a0, a1 = f[i - 1], f[i], smooth[i - 1], smooth[i]
    target = drop * level
    if a0 == a1 or f0 <= 0:
        return float(f1)
    s = (a0 - target) / (a0 - a1)
    return float(math.exp(math.log(f0) + s * (math.log(f1) - math.log(f0))))


# --- fracture traces ----------------------------------------------------------

def read_fractures(output, threshold=0.01):
    """(segments [n, 4] as x0, y0, x1, y1 [m], D_T [n]) of fractures.csv with
    D >= threshold."""
    with open(os.path.join(output, "fractures.csv")) as f:
        rows = [r for r in csv.DictReader(f) if float(r["D"]) >= threshold]
    seg = np.array([[float(r[k]) for k in ("x0", "y0", "x1", "y1")] for r in rows]).reshape(-1, 4)
    return seg, np.array([float(r["D_T"]) for r in rows])


def fracture_type(d_t):
    """'tensile' (D_T >= 0.9), 'shear' (D_T <= 0.1) or 'mixed' (the paper's)."""
    return "tensile" if d_t >= 0.9 else ("shear" if d_t <= 0.1 else "mixed")


def fracture_density(segments, cell, x_range, y_range, r0=1.0):
    """P21 = (trace length in a square cell / cell area) * R_0 on the grid of
    cells of side `cell` covering x_range x y_range (lengths in the
    segments' unit; r0 in the same unit). Each segment is cut exactly at the
    grid lines and each piece added to the cell holding its midpoint.
    Returns (x edges, y edges, P21 [ny, nx])."""
    xe = np.arange(x_range[0], x_range[1] + 0.5 * cell, cell)
    ye = np.arange(y_range[0], y_range[1] + 0.5 * cell, cell)
    length = np.zeros((len(ye) - 1, len(xe) - 1))
    for x0, y0, x1, y1 in segments:
        cuts = [0.0, 1.0]
        for edges, a, b in ((xe, x0, x1), (ye, y0, y1)):
            if b != a:
                s = (edges - a) / (b - a)
                cuts.extend(s[(s > 0) & (s < 1)])
        cuts = np.unique(cuts)
        total = math.hypot(x1 - x0, y1 - y0)
        for s0, s1 in zip(cuts[:-1], cuts[1:]):
            sm = 0.5 * (s0 + s1)
            xm, ym = x0 + sm * (x1 - x0), y0 + sm * (y1 - y0)
            i = int(math.floor((xm - xe[0]) / cell))
            j = int(math.floor((ym - ye[0]) / cell))
            if 0 <= i < length.shape[1] and 0 <= j < length.shape[0]:
                length[j, i] += (s1 - s0) * total
    return xe, ye, length / cell ** 2 * r0


def orientation_degrees(segments):
    """Angle of each trace to the fault (the x axis), in [0, 180) degrees."""
    seg = np.asarray(segments, dtype=float).reshape(-1, 4)
    angle = np.degrees(np.arctan2(seg[:, 3] - seg[:, 1], seg[:, 2] - seg[:, 0]))
    return np.mod(angle, 180.0)


def rose(segments, d_t, bins=18):
    """Length-weighted orientation histograms per type, each normalised by
    the total length of all types (the paper's Figure 10). Returns (bin
    edges [deg], {type: fractions})."""
    seg = np.asarray(segments, dtype=float).reshape(-1, 4)
    lengths = np.hypot(seg[:, 2] - seg[:, 0], seg[:, 3] - seg[:, 1])
    angles = orientation_degrees(seg)
    edges = np.linspace(0, 180, bins + 1)
    total = lengths.sum()
    result = {}
    for name in ("tensile", "shear", "mixed"):
        mask = np.array([fracture_type(v) == name for v in d_t], dtype=bool)
        h, _ = np.histogram(angles[mask], bins=edges, weights=lengths[mask])
        result[name] = h / total if total > 0 else h
    return edges, result


# --- command line ------------------------------------------------------------

def station_record(output, station, component):
    t, x = [], []
    with open(os.path.join(output, "stations", "stations.csv")) as f:
        for r in csv.DictReader(f):
            if int(r["station"]) == station:
                if component not in r:
                    sys.exit(f"stations.csv has no column {component} (Record acceleration?)")
                t.append(float(r["t"]))
                x.append(float(r[component]))
    if not t:
        sys.exit(f"station {station} is not in stations.csv")
    return np.array(t), np.array(x)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("spectrum")
    s.add_argument("output")
    s.add_argument("--station", type=int, required=True)
    s.add_argument("--component", default="ay")
    s.add_argument("--t-start", type=float)
    s.add_argument("--low-band", help="f1:f2 [Hz] of the low-frequency level")
    d = sub.add_parser("density")
    d.add_argument("output")
    d.add_argument("--r0", type=float, required=True)
    d.add_argument("--cell", type=float, default=0.2, help="[R_0]")
    d.add_argument("--threshold", type=float, default=0.01)
    r = sub.add_parser("rose")
    r.add_argument("output")
    r.add_argument("--bins", type=int, default=18)
    r.add_argument("--threshold", type=float, default=0.01)
    a = p.parse_args()
    if a.command == "spectrum":
        t, x = station_record(a.output, a.station, a.component)
        f, amp = amplitude_spectrum(t, x, a.t_start)
        low = [float(v) for v in a.low_band.split(":")] if a.low_band else [0.2, 2.0]
        fc = critical_frequency(f, amp, low, f_max=100.0)
        with open(os.path.join(a.output, "spectrum.csv"), "w") as out:
            out.write("f,amplitude\n")
            for fi, ai in zip(f, amp):
                out.write(f"{fi:.8g},{ai:.8g}\n")
        print(f"figure: f_crit: {fc:.4g} Hz")
    elif a.command == "density":
        seg, _ = read_fractures(a.output, a.threshold)
        if len(seg) == 0:
            sys.exit("no fracture with D >= threshold")
        seg = seg / a.r0
        lo = np.floor(seg.reshape(-1, 2).min(axis=0) / a.cell) * a.cell
        hi = np.ceil(seg.reshape(-1, 2).max(axis=0) / a.cell) * a.cell
        xe, ye, p21 = fracture_density(seg, a.cell, (lo[0], hi[0]), (lo[1], hi[1]))
        with open(os.path.join(a.output, "density.csv"), "w") as out:
            out.write("x_R0,y_R0,P21\n")
            for j in range(p21.shape[0]):
                for i in range(p21.shape[1]):
                    out.write(f"{0.5 * (xe[i] + xe[i + 1]):.6g},{0.5 * (ye[j] + ye[j + 1]):.6g},{p21[j, i]:.6g}\n")
        print(f"figure: P21_max: {p21.max():.4g}")
        print(f"figure: P21_mean_over_damaged_cells: {p21[p21 > 0].mean():.4g}")
    else:
        seg, d_t = read_fractures(a.output, a.threshold)
        edges, result = rose(seg, d_t, a.bins)
        with open(os.path.join(a.output, "rose.csv"), "w") as out:
            out.write("angle_min_deg,angle_max_deg,tensile,shear,mixed\n")
            for k in range(a.bins):
                out.write(f"{edges[k]:g},{edges[k + 1]:g},{result['tensile'][k]:.6g},"
                          f"{result['shear'][k]:.6g},{result['mixed'][k]:.6g}\n")
        for name in ("tensile", "shear", "mixed"):
            print(f"figure: fraction_{name}: {result[name].sum():.4g}")


if __name__ == "__main__":
    main()
