#!/usr/bin/env python3
"""The frictional work at each fault point against the slip-weakening integral (standard library only).

frictional_work_check.py OUTPUT_DIR --static FS --dynamic FD --critical-slip DC --normal-stress SIGMA [--rtol R]

fault/point_state.csv holds, per integration point: `dissipated', the work
of the total traction on the jump, summed by the code from the forces it
applied to the cells [J/m^2]; the slip beyond the elastic-loading spring and
its path s; and the kinematic integrals I1 = int |sigma_n| ds and
I2 = int |sigma_n| min(s, D_c) ds. Linear slip weakening dissipates
    W = f_s I1 - (f_s - f_d) / D_c I2,
which under a constant normal stress is the textbook
    W = 1/2 (f_s - f_d) |sigma_n| D_c + f_d |sigma_n| s.
Checks at every point that slid beyond D_c (at least --min-points of them):
W >= 0, and W equals the integral within rtol. The constant-stress form is
printed as a figure too, with the largest deviation of the final normal
traction from sigma_n (the discrete fault's normal traction is not constant).
The work stored in the stiff spring, (T_end^2 - T_0^2) / 2k, is part of
`dissipated' but below 1e-4 of W here. A friction law with a sign error
(W < 0) or an energy source (less work than the integral) fails.
"""
import argparse
import csv
import math
import os
import sys


def constant_stress_work(static, dynamic, critical_slip, normal_stress, slip):
    sigma = abs(normal_stress)
    return 0.5 * (static - dynamic) * sigma * critical_slip + dynamic * sigma * abs(slip)


def history_work(static, dynamic, critical_slip, row):
    return static * row["normal_slip_integral"] - (static - dynamic) / critical_slip * row["normal_weakening_integral"]


COLUMNS = ("slip", "slip_path", "normal_traction", "dissipated", "normal_slip_integral", "normal_weakening_integral")


def check(rows, static, dynamic, critical_slip, normal_stress, rtol, min_points, out=print):
    """rows: dicts with COLUMNS (floats or strings). Returns the list of failures."""
    failures = []

    def verdict(ok, message):
        out(("ok:   " if ok else "FAIL: ") + message)
        if not ok:
            failures.append(message)

    points = [{c: float(r[c]) for c in COLUMNS} for r in rows]
    nan = sum(1 for r in points if any(math.isnan(v) for v in r.values()))
    verdict(nan == 0, f"{len(points)} points, {nan} with a NaN")
    slid = [r for r in points if r["slip_path"] >= critical_slip]
    verdict(len(slid) >= min_points, f"{len(slid)} points slid beyond D_c = {critical_slip} m (at least {min_points})")
    if not slid:
        return failures
    negative = [r for r in slid if not r["dissipated"] >= 0]
    verdict(not negative, f"work >= 0 at every point beyond D_c ({len(negative)} below 0, "
                          f"least {min(r['dissipated'] for r in slid):.6g} J/m^2)")
    errors = [(r["dissipated"] - history_work(static, dynamic, critical_slip, r)) /
              abs(history_work(static, dynamic, critical_slip, r)) for r in slid]
    worst = max(errors, key=abs)
    out(f"figure: frictional_work_worst_relative_error: {worst:.3e} - (over {len(slid)} points)")
    out(f"figure: frictional_work_mean_relative_error: {sum(errors) / len(errors):.3e} -")
    out(f"figure: frictional_work_sum_over_points: {sum(r['dissipated'] for r in slid):.6g} J/m^2")
    verdict(abs(worst) <= rtol, f"work = f_s int|sigma_n|ds - (f_s - f_d)/D_c int|sigma_n|min(s,D_c)ds within {rtol:g} "
                                f"at every point beyond D_c (worst {worst:.3e})")
    constant = [(r["dissipated"] - constant_stress_work(static, dynamic, critical_slip, normal_stress, r["slip_path"])) /
                constant_stress_work(static, dynamic, critical_slip, normal_stress, r["slip_path"]) for r in slid]
    out(f"figure: frictional_work_constant_stress_form_worst_relative_error: {max(constant, key=abs):.3e} - "
        f"({sum(1 for e in constant if abs(e) > rtol)} points beyond {rtol:g}; "
        f"the form 1/2 (f_s - f_d) |sigma_n| D_c + f_d |sigma_n| s with sigma_n = {normal_stress:g} Pa)")
    normal = max(abs(r["normal_traction"] + abs(normal_stress)) / abs(normal_stress) for r in slid)
    out(f"figure: normal_traction_worst_relative_deviation: {normal:.3e} - (final, at the points beyond D_c)")
    return failures


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output")
    p.add_argument("--static", type=float, required=True, help="f_s [-]")
    p.add_argument("--dynamic", type=float, required=True, help="f_d [-]")
    p.add_argument("--critical-slip", type=float, required=True, help="D_c [m]")
    p.add_argument("--normal-stress", type=float, required=True, help="sigma_n [Pa]")
    p.add_argument("--rtol", type=float, default=0.01)
    p.add_argument("--min-points", type=int, default=1)
    a = p.parse_args()
    path = os.path.join(a.output, "fault", "point_state.csv")
    if not os.path.isfile(path):
        print(f"FAIL: missing file {path}")
        sys.exit(1)
    with open(path) as f:
        rows = list(csv.DictReader(f))
    absent = [c for c in COLUMNS if rows and c not in rows[0]]
    if not rows or absent:
        print(f"FAIL: {path} is empty or lacks {absent}")
        sys.exit(1)
    failures = check(rows, a.static, a.dynamic, a.critical_slip, a.normal_stress, a.rtol, a.min_points)
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
