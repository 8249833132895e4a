#!/usr/bin/env python3
"""Checks of the energy budget (postprocessor `energy budget`, OUTPUT/energy.csv).

  energy_budget_check.py OUTPUT [options]

--max-rel-residual R   the balance recomputed from the terms, over each row's
                       largest term, <= R in every row (the code's own
                       residual and scale are not used)
--positive T1,T2       these terms are > 0 at the end (an effect adds its term)
--zero T1,T2           these terms are exactly 0 in every row
--fault-energy         E_G^on = 1/2 (tau_p - tau_r) D_c x (fault length that
                       slid beyond D_c) and E_H^on = tau_r x integral of the
                       final slip, each within --rtol-fault, from
                       OUTPUT/fault/point_state.csv (one point per fault
                       vertex: each face pair counted once); needs
                       --strength-drop, --critical-slip, --residual-traction
--cohesive G_IC,G_IIC  the mode I + mode II cohesive work of the fully broken
                       fractures (OUTPUT/fractures.csv, D = 1): G_IC x length
                       for the tensile ones (D_T >= 0.99), G_IIC x length
                       for the shear ones (D_T <= 0.01), within
                       --rtol-cohesive; at least min(G) x length for each
                       mixed-mode one
--kinetic-from-vtu RHO E_K recomputed from the velocity field of the VTU output
                       (OUTPUT/solution.pvd: each cell's own three nodes, the
                       code's lumped mass rho A / 3 per node, float32 as
                       written), in the cells whose centroid is inside V_0
                       (--volume), minus its value at t = 0, against the EK
                       column of the row at each output time, within
                       --rtol-kinetic of the largest E_K
--source-work FX,FY,F0,T0
                       E_source against the work of the Ricker point force
                       F(t) = (FX, FY) (1 - 2 a) exp(-a), a = (pi F0 (t - T0))^2,
                       on the velocity a station at the source point recorded
                       at every step (OUTPUT/stations/stations.csv, station 0;
                       trapezoidal in time), within --rtol-source
--volume HL,HW         V_0 = |x| <= HL, |y| <= HW [m] (default: every cell)
--same-as OTHER        every term of every row equals OTHER's (a run on another
                       number of ranks) within --rtol-same of the row's scale

A check that has nothing to compare fails (no rows, a NaN, no fault point
beyond D_c, no broken fracture).
"""
import argparse
import csv
import math
import os
import sys

TERMS = ["dW", "EK", "ER", "ES0", "EG_on", "EG_off", "EH_on", "EH_off", "E_viscous", "E_springs",
         "E_dashpot", "E_absorbed", "E_source", "E_nucleation", "L", "residual", "rel_residual"]
failures = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


def read_rows(directory):
    path = os.path.join(directory, "energy.csv")
    if not os.path.exists(path):
        check(False, f"missing file {path}")
        return []
    with open(path) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    check(len(rows) >= 2, f"{path}: {len(rows)} rows (at least 2)")
    missing = [t for t in TERMS if rows and t not in rows[0]]
    check(not missing, f"energy.csv has every term column (missing: {missing})")
    bad = sum(1 for r in rows for t in TERMS if t in r and not math.isfinite(r[t]))
    check(bad == 0, f"every term finite in every row ({bad} not)")
    return rows


LEFT = ["ER", "EK", "EG_on", "EG_off", "EH_on", "EH_off", "E_viscous", "E_springs", "E_dashpot",
        "E_absorbed"]


def recomputed_residual(r):
    """The balance from the terms themselves (not the code's residual column):
    E_R + E_K + E_G + E_H + numerical terms + Delta W + E_S0^0 - inputs."""
    return sum(r[t] for t in LEFT) + r["dW"] + r["ES0"] - r["E_source"] - r["E_nucleation"]


def own_scale(r):
    """The check's own normalisation of a row: its largest term (the code's
    rel_residual divides by a scale of its own; it is not used here)."""
    return max(abs(r[t]) for t in LEFT + ["dW", "ES0", "E_source", "E_nucleation"])


def residual_check(rows, bound):
    """The balance recomputed from the terms in every row, over the row's
    largest term. (The code's residual column is only compared with the same
    sum, a consistency check of the file, not a check of the physics.)"""
    last = rows[-1]
    own = recomputed_residual(last)
    check(abs(own - last["residual"]) <= 1e-9 * own_scale(last),
          f"consistency: the residual column is the balance of the terms ({own:.6e} against "
          f"{last['residual']:.6e} J/m)")
    judged = [(abs(recomputed_residual(r)) / own_scale(r), r["t"]) for r in rows if own_scale(r) > 0]
    check(len(judged) >= 2, f"{len(judged)} rows with energy to judge (of {len(rows)})")
    worst, when = max(judged) if judged else (math.nan, math.nan)
    print(f"figure: rel_residual_end: {own / own_scale(last):.3e} -")
    print(f"figure: rel_residual_max: {worst:.3e} - (at t = {when:.4g} s, over {len(judged)} rows)")
    print(f"figure: input: {-(last['dW'] + last['ES0']) + last['E_source'] + last['E_nucleation']:.6e} J/m")
    check(worst <= bound, f"relative residual (over each row's largest term) in every row: largest "
          f"{worst:.3e} at t = {when:.4g} s (bound {bound:g})")


def fault_check(args, rows):
    path = os.path.join(args.output, "fault", "point_state.csv")
    if not os.path.exists(path):
        check(False, f"missing file {path}")
        return
    with open(path) as f:
        points = sorted((float(r["x"]), float(r["slip_path"]), float(r["slip"])) for r in csv.DictReader(f))
    xs = [p[0] for p in points]
    # Vertex points: each stands for half of each neighbouring edge.
    weights = [0.5 * ((xs[min(i + 1, len(xs) - 1)] - xs[i]) + (xs[i] - xs[max(i - 1, 0)]))
               for i in range(len(xs))]
    beyond = sum(w for w, p in zip(weights, points) if p[1] >= args.critical_slip)
    slip_integral = sum(w * abs(p[2]) for w, p in zip(weights, points))
    check(beyond > 0 and all(map(math.isfinite, (beyond, slip_integral))),
          f"{len(points)} fault points, {beyond:.6g} m slid beyond D_c")
    expected_g = 0.5 * args.strength_drop * args.critical_slip * beyond
    expected_h = args.residual_traction * slip_integral
    last = rows[-1]
    for name, value, expected in (("EG_on", last["EG_on"], expected_g), ("EH_on", last["EH_on"], expected_h)):
        error = (value - expected) / expected if expected else math.inf
        print(f"figure: {name}_error: {error:.3e} - ({value:.6e} against {expected:.6e} J/m)")
        check(abs(error) <= args.rtol_fault, f"{name} within {100 * args.rtol_fault:g} % of the exact value "
              f"({100 * error:+.3f} %)")


def cohesive_check(args, rows):
    """Pure-mode broken fractures dissipate G_IC (D_T >= 0.99) or G_IIC
    (D_T <= 0.01) per unit length, exactly by the law; a mixed-mode one at
    least min(G_IC, G_IIC): with cohesion (1 - D) C_i in each mode and D =
    sqrt(D_I^2 + D_II^2), W = 2 int (1 - D) (G_IC dD_I + G_IIC dD_II) >= G_min,
    up to sqrt(2) G on a straight path in (D_I, D_II)."""
    path = os.path.join(args.output, "fractures.csv")
    if not os.path.exists(path):
        check(False, f"missing file {path}")
        return
    g_one, g_two = (float(v) for v in args.cohesive.split(","))
    with open(path) as f:
        broken = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f) if float(r["D"]) >= 1.0]
    check(broken and all(math.isfinite(r["G_I"] + r["G_II"]) for r in broken),
          f"{len(broken)} fully broken fractures (D = 1), each with its cohesive work")
    groups = (("tensile", g_one, [r for r in broken if r["D_T"] >= 0.99]),
              ("shear", g_two, [r for r in broken if r["D_T"] <= 0.01]))
    check(sum(len(g[2]) for g in groups) > 0, "pure-mode broken fractures to compare")
    for name, g, group in groups:
        if not group:
            print(f"no pure {name} fracture")
            continue
        work = sum((r["G_I"] + r["G_II"]) * r["length"] for r in group)
        expected = g * sum(r["length"] for r in group)
        error = (work - expected) / expected
        print(f"figure: cohesive_work_error_{name}: {error:.3e} - ({len(group)} fractures)")
        check(abs(error) <= args.rtol_cohesive,
              f"pure {name} fractures: mode I + mode II work = G x length within "
              f"{100 * args.rtol_cohesive:g} % ({100 * error:+.3f} %)")
    mixed = [r for r in broken if 0.01 < r["D_T"] < 0.99]
    if mixed:
        ratios = [(r["G_I"] + r["G_II"]) / min(g_one, g_two) for r in mixed]
        total = sum((r["G_I"] + r["G_II"]) * r["length"] for r in mixed) / (
            min(g_one, g_two) * sum(r["length"] for r in mixed))
        print(f"figure: mixed_mode_work_over_G: {total:.4f} - (aggregate; per fracture "
              f"{min(ratios):.4f} to {max(ratios):.4f}, {len(mixed)} fractures)")
        check(min(ratios) >= 1 - 1e-3, f"every mixed-mode fracture dissipates at least G_min "
              f"(smallest {min(ratios):.5f} G_min)")


def same_check(args, rows):
    other = read_rows(args.same_as)
    check(len(other) == len(rows), f"{len(rows)} and {len(other)} rows")
    worst = 0.0
    for a, b in zip(rows, other):
        scale = max(abs(a[t]) for t in TERMS if t not in ("L", "rel_residual"))
        for t in TERMS:
            if t == "rel_residual":
                continue
            reference = scale if t != "L" else max(abs(a[t]), 1.0)
            worst = max(worst, abs(a[t] - b[t]) / max(reference, 1e-300))
    print(f"figure: largest_difference_between_runs: {worst:.3e} - (relative to each row's largest term)")
    check(worst <= args.rtol_same, f"every term the same within {args.rtol_same:g} of the row's scale")


def vtu_kinetic_energy(path, density, volume):
    """sum over cells inside V_0 of rho A / 3 * 1/2 sum |v_node|^2 (a .vtu piece)."""
    import base64
    import struct
    import xml.etree.ElementTree as ET
    piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")
    n_points = int(piece.get("NumberOfPoints"))

    def floats(array):
        raw = base64.b64decode(array.text.strip())
        (n_bytes,) = struct.unpack("<Q", raw[:8])
        return struct.unpack(f"<{n_bytes // 4}f", raw[8:8 + n_bytes])
    xyz = floats(piece.find("Points/DataArray"))
    velocity = floats(next(a for a in piece.findall("PointData/DataArray") if a.get("Name") == "velocity"))
    energy, cells = 0.0, 0
    for c in range(n_points // 3):
        p = [xyz[9 * c + 3 * k: 9 * c + 3 * k + 2] for k in range(3)]
        if volume:
            x, y = sum(q[0] for q in p) / 3, sum(q[1] for q in p) / 3
            if abs(x) > volume[0] or abs(y) > volume[1]:
                continue
        area = 0.5 * abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]))
        v2 = sum(velocity[9 * c + 3 * k] ** 2 + velocity[9 * c + 3 * k + 1] ** 2 for k in range(3))
        energy += density * area / 3 * 0.5 * v2
        cells += 1
    return energy, cells


def kinetic_check(args, rows):
    """The EK column against E_K recomputed from the VTU velocities."""
    import xml.etree.ElementTree as ET
    pvd = os.path.join(args.output, "solution.pvd")
    if not os.path.exists(pvd):
        check(False, f"missing {pvd} (list `visualization')")
        return
    volume = [float(v) for v in args.volume.split(",")] if args.volume else None
    series = []
    for dataset in ET.parse(pvd).getroot().findall("Collection/DataSet"):
        t = float(dataset.get("timestep"))
        pvtu = os.path.join(args.output, dataset.get("file"))
        pieces = [os.path.join(os.path.dirname(pvtu), p.get("Source"))
                  for p in ET.parse(pvtu).getroot().findall("PUnstructuredGrid/Piece")]
        parts = [vtu_kinetic_energy(p, args.kinetic_from_vtu, volume) for p in pieces]
        series.append((t, sum(e for e, _ in parts), sum(n for _, n in parts)))
    e0 = series[0][1] if series and series[0][0] == 0 else None
    check(e0 is not None, "the VTU series starts at t = 0")
    if e0 is None:
        return
    by_time = {r["t"]: r for r in rows}
    scale = max(abs(e - e0) for _, e, _ in series)
    compared, worst = 0, 0.0
    for t, e, cells in series:
        row = min(rows, key=lambda r: abs(r["t"] - t))
        if abs(row["t"] - t) > 1e-9 * max(1.0, abs(t)):
            continue
        worst = max(worst, abs((e - e0) - row["EK"]) / scale if scale > 0 else math.inf)
        compared += 1
    del by_time
    print(f"figure: kinetic_from_vtu_worst: {worst:.3e} - ({compared} outputs, {series[-1][2]} cells in V_0)")
    check(compared >= 3 and scale > 0, f"E_K compared at {compared} output times (at least 3), largest {scale:.4e} J/m")
    check(worst <= args.rtol_kinetic,
          f"EK equals the VTU velocities' kinetic energy within {args.rtol_kinetic:g} of its largest value "
          f"in every output row (worst {worst:.3e})")


def source_check(args, rows):
    """E_source against sum F(t) . v(x_s, t) dt from the station at the source."""
    fx, fy, f0, t0 = (float(v) for v in args.source_work.split(","))
    path = os.path.join(args.output, "stations", "stations.csv")
    if not os.path.exists(path):
        check(False, f"missing {path} (a station at the source point, every step)")
        return
    with open(path) as f:
        samples = [(float(r["t"]), float(r["vx"]), float(r["vy"])) for r in csv.DictReader(f) if r["station"] == "0"]

    def power(t, vx, vy):
        a = (math.pi * f0 * (t - t0)) ** 2
        return (fx * vx + fy * vy) * (1 - 2 * a) * math.exp(-a)
    work = sum(0.5 * (b[0] - a[0]) * (power(*a) + power(*b)) for a, b in zip(samples, samples[1:]))
    steps = len(samples) - 1
    code = rows[-1]["E_source"]
    covered = samples and abs(samples[-1][0] - rows[-1]["t"]) <= 1e-9 * max(1.0, rows[-1]["t"])
    check(steps >= 100 and covered, f"{steps} station samples up to the last row's time")
    relative = abs(code - work) / abs(work) if work != 0 else math.inf
    print(f"figure: source_work_from_station: {work:.6e} J/m (code {code:.6e}, {relative:.2e} apart)")
    check(relative <= args.rtol_source,
          f"E_source equals the Ricker force's work on the source point's velocity within {args.rtol_source:g} "
          f"({relative:.3e})")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--max-rel-residual", type=float)
    parser.add_argument("--positive", default="")
    parser.add_argument("--zero", default="")
    parser.add_argument("--fault-energy", action="store_true")
    parser.add_argument("--strength-drop", type=float)
    parser.add_argument("--critical-slip", type=float)
    parser.add_argument("--residual-traction", type=float)
    parser.add_argument("--rtol-fault", type=float, default=0.02)
    parser.add_argument("--cohesive")
    parser.add_argument("--rtol-cohesive", type=float, default=0.02)
    parser.add_argument("--kinetic-from-vtu", type=float, metavar="RHO")
    parser.add_argument("--volume")
    parser.add_argument("--source-work")
    parser.add_argument("--rtol-source", type=float, default=2e-3)
    parser.add_argument("--rtol-kinetic", type=float, default=1e-5)
    parser.add_argument("--same-as")
    parser.add_argument("--rtol-same", type=float, default=1e-10)
    args = parser.parse_args()
    rows = read_rows(args.output)
    if rows:
        last = rows[-1]
        print("end: " + ", ".join(f"{t} {last[t]:.6e}" for t in TERMS))
        if args.max_rel_residual is not None:
            residual_check(rows, args.max_rel_residual)
        for term in filter(None, args.positive.split(",")):
            print(f"figure: {term}: {last[term]:.6e} J/m")
            check(last[term] > 0, f"{term} > 0 at the end ({last[term]:.4e})")
        for term in filter(None, args.zero.split(",")):
            nonzero = sum(1 for r in rows if r[term] != 0)
            check(nonzero == 0, f"{term} exactly 0 in every row ({nonzero} rows not)")
        if args.fault_energy:
            fault_check(args, rows)
        if args.cohesive:
            cohesive_check(args, rows)
        if args.same_as:
            same_check(args, rows)
        if args.kinetic_from_vtu:
            kinetic_check(args, rows)
        if args.source_work:
            source_check(args, rows)
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
