#!/usr/bin/env python3
"""The rate-limited cohesion at every point: the damage D of each activated
fracture point, read from the fractures VTU series (fractures.pvd: its
`damage' cell data at every output), may between two outputs dt apart grow
no faster than the law allows, dD/dt <= (D_static - D) / tau_c <= (1 - D) /
tau_c, i.e.

    1 - D(t + dt) >= (1 - D(t)) exp(-dt / tau_c)     (Float32 output: -2e-6).

Usage: rate_limit_check.py OUTPUT --tau TAU [--min-damage 0.5]
Fails on a missing or unreadable file, a NaN, no pair of outputs to compare,
or no point that damaged beyond --min-damage (nothing would be tested).
"""
import argparse
import base64
import math
import os
import re
import struct
import sys

failures = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


def data_array(text, name):
    """The values of a binary (base64, UInt64 header) DataArray by name."""
    m = re.search(r'<DataArray type="(\w+)" Name="%s"[^>]*format="binary">\s*([A-Za-z0-9+/=]*)\s*</DataArray>'
                  % re.escape(name), text)
    if m is None:
        raise ValueError(f"no DataArray {name}")
    raw = base64.b64decode(m.group(2))
    size = struct.unpack("<Q", raw[:8])[0]
    code = {"Float32": "f", "Float64": "d", "Int64": "q", "UInt8": "B"}[m.group(1)]
    count = size // struct.calcsize(code)
    return struct.unpack("<%d%s" % (count, code), raw[8:8 + size])


def read_piece(path):
    """{midpoint (rounded to 1 mm): D} of one VTU piece."""
    with open(path) as f:
        text = f.read()
    points = data_array(text, "Points")
    connectivity = data_array(text, "connectivity")
    damage = data_array(text, "damage")
    result = {}
    for c, d in enumerate(damage):
        a, b = connectivity[2 * c], connectivity[2 * c + 1]
        key = (round(0.5 * (points[3 * a] + points[3 * b]), 3), round(0.5 * (points[3 * a + 1] + points[3 * b + 1]), 3))
        result[key] = d
    return result


def read_series(directory):
    pvd = os.path.join(directory, "fractures.pvd")
    if not os.path.exists(pvd):
        check(False, f"missing file {pvd}")
        return []
    with open(pvd) as f:
        entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', f.read())
    series = []
    for time, name in entries:
        pvtu = os.path.join(directory, name)
        with open(pvtu) as f:
            pieces = re.findall(r'<Piece Source="([^"]+)"', f.read())
        state = {}
        for piece in pieces:
            state.update(read_piece(os.path.join(os.path.dirname(pvtu), piece)))
        series.append((float(time), state))
    return series


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--tau", type=float, required=True, help="tau_c [s]")
    parser.add_argument("--min-damage", type=float, default=0.5)
    args = parser.parse_args()
    series = read_series(args.output)
    check(len(series) >= 3, f"{len(series)} outputs of the fractures (at least 3)")
    compared, violations, worst, largest = 0, 0, 0.0, 0.0
    for (t0, before), (t1, after) in zip(series, series[1:]):
        factor = math.exp(-(t1 - t0) / args.tau)
        for key, d1 in after.items():
            d0 = before.get(key, 0.0)
            if not (math.isfinite(d0) and math.isfinite(d1)):
                check(False, f"a non-finite damage at {key}, t = {t1:g} s")
                continue
            compared += 1
            largest = max(largest, d1)
            excess = (1 - d0) * factor - (1 - d1)
            worst = max(worst, excess)
            if excess > 2e-6:
                violations += 1
    print(f"figure: compared_point_steps: {compared} -")
    print(f"figure: largest_damage: {largest:.6f} -")
    print(f"figure: worst_excess: {worst:.3e} - (of 1 - D over the bound)")
    check(compared > 0, f"{compared} point-output pairs compared")
    check(largest >= args.min_damage, f"a point damaged to {largest:.4f} (at least {args.min_damage:g})")
    check(violations == 0, f"D grew faster than (1 - D) / tau_c allows at {violations} of {compared} "
          f"point-output pairs (worst excess {worst:.3e})")
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
