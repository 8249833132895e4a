#!/usr/bin/env python3
"""The potential failure area of a run (Okubo et al. 2019, appendix D.2).

Reads the bulk VTU series of a run (postprocessor `visualization`: the
stress change per cell), adds the initial stress and evaluates per cell

  d_MC = tau_max / (C cos(phi) - sigma_m sin(phi)),  tan(phi) = f_s,

the closeness to Mohr-Coulomb failure with cohesion C = C_II^p (>= 1: an
optimally oriented plane through the cell fails), and the largest principal
stress against the tensile strength C_I^p (>= 1: a plane normal to it opens).
Plane strain, tension positive. For a no-damage run this measures how far
from the fault the elastic stress field would break intact planes: the
extent a damage zone can reach by the rupture's stress field alone, without
the stress concentrations of fractures already broken.

Prints, per band of |x| (in R_0) and per side (extensional: x y tau0 < 0), the largest |y| (in R_0) at
which either criterion was reached in any snapshot, and `figure:` lines.

Usage: potential_failure.py OUTPUT_DIR --sigma0=SXX,SYY,SXY --r0 R0
       [--cohesion 29.49e6] [--tensile 8e6] [--fs 0.6] [--bins 5,10,15,20,25]
"""
import argparse
import base64
import glob
import math
import re
import struct
import sys

import numpy as np


def decode(text, dtype):
    raw = base64.b64decode("".join(text.split()))
    (n_bytes,) = struct.unpack("<Q", raw[:8])
    return np.frombuffer(raw[8:8 + n_bytes], dtype=dtype)


def read_piece(file_name):
    text = open(file_name).read()
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)"[^>]*format="binary">\s*(\S+)\s*</DataArray>',
                         text):
        kind = {"Float32": "<f4", "Float64": "<f8", "Int64": "<i8", "UInt8": "u1"}[m.group(1)]
        arrays[m.group(2)] = decode(m.group(3), kind)
    time = float(re.search(r'Name="TIME"[^>]*>([^<]+)<', text).group(1))
    return time, arrays


def snapshots(directory):
    by_step = {}
    for name in glob.glob(f"{directory}/vtu/solution_*.*.vtu"):
        step = re.search(r"solution_(\d+)\.\d+\.vtu$", name).group(1)
        by_step.setdefault(step, []).append(name)
    if not by_step:
        sys.exit(f"FAIL: no vtu/solution_*.vtu in {directory} (list the visualization postprocessor)")
    for step in sorted(by_step):
        pieces = [read_piece(f) for f in sorted(by_step[step])]
        centroid = np.concatenate([p[1]["Points"].reshape(-1, 3, 3)[:, :, :2].mean(axis=1) for p in pieces])
        stress = {k: np.concatenate([p[1][k] for p in pieces]) for k in ("stress_xx", "stress_yy", "stress_xy")}
        yield pieces[0][0], centroid, stress


def closeness_to_failure(sxx, syy, sxy, cohesion, phi):
    """d_MC = tau_max / (C cos(phi) - sigma_m sin(phi)) per cell (tension
    positive; >= 1: an optimally oriented plane fails)."""
    mean = 0.5 * (sxx + syy)
    radius = np.sqrt((0.5 * (sxx - syy)) ** 2 + sxy ** 2)
    return radius / (cohesion * math.cos(phi) - mean * math.sin(phi))


def largest_principal(sxx, syy, sxy):
    """The largest (most tensile) principal stress per cell."""
    return 0.5 * (sxx + syy) + np.sqrt((0.5 * (sxx - syy)) ** 2 + sxy ** 2)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--sigma0", required=True, metavar="SXX,SYY,SXY",
                        help="initial stress [Pa], comma-separated (the run's 'Initial stress:' line); "
                             "write --sigma0=-17.93e6,-33.32e6,13.33e6")
    parser.add_argument("--r0", type=float, required=True, help="R_0 [m]")
    parser.add_argument("--cohesion", type=float, default=29.49e6, help="C_II^p [Pa]")
    parser.add_argument("--tensile", type=float, default=8e6, help="C_I^p [Pa]")
    parser.add_argument("--fs", type=float, default=0.6, help="f_s [-]")
    parser.add_argument("--bins", default="5,10,15,20,25", help="x stations [R_0]; each band +-1 R_0")
    a = parser.parse_args()
    a.sigma0 = [float(v) for v in a.sigma0.split(",")]
    if len(a.sigma0) != 3:
        sys.exit("FAIL: --sigma0 needs three values SXX,SYY,SXY")
    phi = math.atan(a.fs)
    stations = [float(s) for s in a.bins.split(",")]
    # side +1: extensional (x y tau0 < 0), -1: compressional
    reach = {(s, side): 0.0 for s in stations for side in (-1, 1)}
    initial_dmc = None
    n_snapshots = 0
    for time, centroid, ds in snapshots(a.output):
        n_snapshots += 1
        sxx = a.sigma0[0] + ds["stress_xx"]
        syy = a.sigma0[1] + ds["stress_yy"]
        sxy = a.sigma0[2] + ds["stress_xy"]
        dmc = closeness_to_failure(sxx, syy, sxy, a.cohesion, phi)
        tensile = largest_principal(sxx, syy, sxy) / a.tensile
        if initial_dmc is None:
            initial_dmc = float(np.median(dmc))
        failed = (dmc >= 1) | (tensile >= 1)
        x, y = centroid[:, 0] / a.r0, centroid[:, 1] / a.r0
        for s in stations:
            for side in (-1, 1):
                m = failed & (np.abs(np.abs(x) - s) <= 1) & (np.sign(-x * y * a.sigma0[2]) == side)
                if m.any():
                    reach[(s, side)] = max(reach[(s, side)], float(np.abs(y[m]).max()))
    print(f"{n_snapshots} snapshots; d_MC of the initial state {initial_dmc:.3f}")
    print("|x| [R_0]  compressional [R_0]  extensional [R_0]  (largest |y| where d_MC >= 1 or sigma_max >= C_I^p)")
    for s in stations:
        print(f"{s:6.1f}  {reach[(s, -1)]:8.2f}  {reach[(s, 1)]:8.2f}")
    for s in stations:
        print(f"figure: failure_reach_extensional_at_{s:g}_R0: {reach[(s, 1)]:.2f} R_0")
        print(f"figure: failure_reach_compressional_at_{s:g}_R0: {reach[(s, -1)]:.2f} R_0")
    print(f"figure: snapshots: {n_snapshots} -")


if __name__ == "__main__":
    main()
