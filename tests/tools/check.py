#!/usr/bin/env python3
"""Test driver for fracas's ctest tests (standard library only).

Subcommands (the command to test follows `--`):
  expect-error --pattern REGEX -- CMD...   CMD must fail (exit 1, no crash) and
                                           its stderr must match REGEX
  figures --expected FILE --select REGEX [--rtol R] [--atol A] -- CMD...
                                           the stdout lines matching REGEX must
                                           equal FILE, numbers to the tolerances
  mesh -- CMD...                           mesh checks on CMD's screen output
  partition --area A -- CMD...             2-rank checks on CMD's screen output
  output --dir DIR --cells N --steps K -- CMD...
                                           the VTU/PVTU/PVD series and statistics
  topology-differs -- CMD1 --next CMD2         two meshes differ in topology
  same-statistics --columns C1,C2 --rtol R DIR1 DIR2
                                           statistics.csv of two runs agree
  same-csv [--rtol R | --atol A] FILE1 FILE2  two CSV files agree (NaN = NaN)
  run --clean DIR -- CMD...                removes DIR, then runs CMD (a run
                                           that later tests read: no stale files)
  expect-failure --pattern REGEX -- SETUP... --next CMD...
                                           the set-up commands succeed, CMD then
                                           fails with exit code 1, no traceback,
                                           and a FAIL line matching REGEX
  front --at T:X,... --rtol R [--below-speed C --over T0:T1] DIR
                                           the right and left rupture fronts at
                                           times T within R of X, and their mean
                                           speed over [T0, T1] below C
  live-progress --timeout S -- CMD...      CMD's first progress line arrives
                                           through a pipe while CMD still runs
  finite-run [--end-time T --max-speed V --rtol R --max-interpenetration M] DIR
                                           a hard case stayed finite and bounded
  damage-case --min-share S --over A:B --r0 R0 --cs CS DAMAGE_DIR TWIN_DIR
                                           fractures mostly on the extensional
                                           side, none in the high-cohesion twin,
                                           the damage run slower over A-B R_0
  mesh-dependency --rtol R --atol D --r0 R0 [--along A:B] [--band W --band-margin M --max-at-edge F]
                  [--length-rtol L] DIR_A DIR_B
                                           two meshes of one damage case agree
                                           (the along-fault width over A-B R_0,
                                           at most F of its columns at the band)
  damage-plate --plate-mode one|two --fracture-energy G [--sigma S --fs F --fd F --dc D] [--extrinsic] DIR
                                           every breakable interface broke (D >=
                                           0.99), the mode's cohesive work is G x
                                           the broken length; in mode two also the
                                           friction's fracture energy and heat
"""
import argparse
import base64
import csv
import math
import os
import re
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

failures = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


def run(command, expect_success=True):
    result = subprocess.run(command, capture_output=True, text=True)
    if expect_success and result.returncode != 0:
        print(result.stdout)
        print(result.stderr, file=sys.stderr)
        sys.exit(f"command failed with exit code {result.returncode}: {' '.join(command)}")
    return result


def number(pattern, text, group=1):
    match = re.search(pattern, text)
    if not match:
        sys.exit(f"pattern not found in output: {pattern}")
    return match.group(group)


def expect_error(args, command):
    result = run(command, expect_success=False)
    print(result.stderr.strip())
    check(result.returncode == 1, f"exit code 1 (got {result.returncode})")
    check(re.search(args.pattern, result.stderr, re.S) is not None,
          f"the message names <{args.pattern}>")
    check("Stacktrace" not in result.stderr and "internal error" not in result.stderr,
          "a clean message, no stack trace")


def tokens(line):
    return re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[^\s\d.+-]+|\S", line)


def is_number(token):
    try:
        float(token)
        return True
    except ValueError:
        return False


def figures(args, command):
    result = run(command)
    selected = [l for l in result.stdout.splitlines() if re.search(args.select, l)]
    with open(args.expected) as f:
        expected = [l.rstrip("\n") for l in f if l.strip()]
    check(len(selected) == len(expected), f"{len(expected)} lines selected (got {len(selected)})")
    for got, want in zip(selected, expected):
        g, w = tokens(got), tokens(want)
        same = len(g) == len(w)
        for a, b in zip(g, w):
            if is_number(a) and is_number(b):
                x, y = float(a), float(b)
                same = same and abs(x - y) <= args.atol + args.rtol * abs(y)
            else:
                same = same and a == b
        check(same, f"'{got}' matches '{want}' (rtol {args.rtol}, atol {args.atol})")


def mesh(args, command):
    out = run(command).stdout
    print("\n".join(l for l in out.splitlines() if l.startswith("Mesh")))
    rel = float(number(r"fault length relative error = (\S+),", out))
    check(rel <= 1e-12, f"total fault-edge length equals the fault length to 1e-12 (error {rel})")
    two, total = map(int, re.search(r"fault edges seen from two cells = (\d+) of (\d+)", out).groups())
    check(total > 0 and two == total, f"every fault edge has two cells ({two} of {total})")
    check("S_0 closed = yes" in out, "S_0 is closed")
    two, total = map(int, re.search(r"S_0 edges seen from two cells = (\d+) of (\d+)", out).groups())
    check(total > 0 and two == total, f"every S_0 edge has two cells ({two} of {total})")
    n_fault_interfaces = int(number(r"Interfaces: (\d+) fault", out))
    check(n_fault_interfaces == total_fault_edges(out),
          "the distributed mesh has one fault interface per fault edge")
    length = float(number(r"fault length = (\S+) m", out))
    expected = args.fault_length
    if expected:
        check(abs(length - expected) <= 1e-12 * expected,
              f"fault length from the distributed interfaces {length} m = {expected} m")
    angle = float(number(r"minimum angle = (\S+) deg", out))
    check(angle > 20, f"minimum angle {angle} deg > 20 deg")


def total_fault_edges(out):
    return int(number(r"(\d+) fault edges", out))


def partition(args, command):
    out = run(command).stdout
    print("\n".join(l for l in out.splitlines() if l.startswith(("Distributed", "Partition", "Interfaces"))))
    ranks = int(number(r"Distributed: (\d+) rank", out))
    check(ranks == 2, "runs on 2 ranks")
    area = float(number(r"area = (\S+) m\^2\n", out + "\n"))
    check(abs(area - args.area) <= 1e-12 * args.area, f"cell areas sum to the domain area ({area} m^2)")
    faces, seen, matched = map(int, re.search(
        r"Partition: (\d+) faces between ranks, seen (\d+) times .*?, (\d+) matched", out).groups())
    check(faces > 0, f"{faces} faces lie between the ranks")
    check(seen == 2 * faces, f"each is seen from both ranks ({seen} = 2 x {faces})")
    check(matched == seen, f"each is matched with its ghost neighbour ({matched} of {seen})")


def decode_array(text):
    raw = base64.b64decode(text.strip())
    (n_bytes,) = struct.unpack("<Q", raw[:8])
    return raw[8:8 + n_bytes], n_bytes


def check_vtu(path, expected_point_fields, expected_cell_fields):
    root = ET.parse(path).getroot()  # raises on malformed XML
    piece = root.find("UnstructuredGrid/Piece")
    n_cells = int(piece.get("NumberOfCells"))
    n_points = int(piece.get("NumberOfPoints"))
    ok = n_points == 3 * n_cells
    point_fields = {a.get("Name"): a for a in piece.findall("PointData/DataArray")}
    cell_fields = {a.get("Name"): a for a in piece.findall("CellData/DataArray")}
    ok = ok and set(point_fields) == set(expected_point_fields) and set(cell_fields) == set(expected_cell_fields)
    for name, array in point_fields.items():
        data, n_bytes = decode_array(array.text)
        ok = ok and n_bytes == 4 * 3 * n_points and len(data) == n_bytes
        values = struct.unpack(f"<{3 * n_points}f", data)
        ok = ok and all(math.isfinite(v) for v in values)
    for name, array in cell_fields.items():
        data, n_bytes = decode_array(array.text)
        ok = ok and n_bytes == 4 * n_cells
    return ok, n_cells


def output(args, command):
    run(command)
    point_fields = ["displacement", "velocity"]
    cell_fields = ["stress_xx", "stress_yy", "stress_xy", "rank"]
    pvd = os.path.join(args.dir, "solution.pvd")
    check(os.path.isfile(pvd), "solution.pvd exists")
    datasets = ET.parse(pvd).getroot().findall("Collection/DataSet")
    check(len(datasets) == args.steps, f"the PVD indexes {args.steps} output steps (got {len(datasets)})")
    times = [float(d.get("timestep")) for d in datasets]
    check(times == sorted(times) and len(set(times)) == len(times), "PVD times increase")
    all_ok = True
    for d in datasets:
        pvtu = os.path.join(args.dir, d.get("file"))
        root = ET.parse(pvtu).getroot()
        names = {a.get("Name") for a in root.findall("PUnstructuredGrid/PPointData/PDataArray")} | \
                {a.get("Name") for a in root.findall("PUnstructuredGrid/PCellData/PDataArray")}
        all_ok = all_ok and names == set(point_fields + cell_fields)
        total = 0
        pieces = root.findall("PUnstructuredGrid/Piece")
        for p in pieces:
            ok, n = check_vtu(os.path.join(os.path.dirname(pvtu), p.get("Source")), point_fields, cell_fields)
            all_ok = all_ok and ok
            total += n
        all_ok = all_ok and total == args.cells and len(pieces) == args.ranks
    check(all_ok, f"every PVTU and VTU is well-formed XML with {args.cells} cells in {args.ranks} piece(s) "
                  f"and the fields {point_fields + cell_fields}")
    with open(os.path.join(args.dir, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == args.steps, f"statistics.csv has one row per output step ({len(rows)})")
    check(all(r["time"] and r["step"] for r in rows), "statistics.csv rows carry time and step")


def topology_differs(args, commands):
    outs = [run(c).stdout for c in commands]
    hashes = [number(r"topology hash = (\w+)", o) for o in outs]
    cells = [int(number(r"Mesh: (\d+) cells", o)) for o in outs]
    print(f"cells {cells}, hashes {hashes}")
    check(hashes[0] != hashes[1], "the two meshes differ in topology (connectivity hash)")
    check(cells[0] != cells[1], "the two meshes differ in cell count")


def last_row(directory):
    with open(os.path.join(directory, "statistics.csv")) as f:
        return list(csv.DictReader(f))[-1]


def convergence(args, command):
    """Runs COMMAND at each element size; checks speed, order and the errors."""
    sizes = [float(h) for h in args.sizes.split(",")]
    rows = []
    for h in sizes:
        out = f"{args.dir}-h{h:g}"
        run(command + ["--set", f"Mesh/Rectangle/Fault element size={h}",
                       "--set", f"Mesh/Rectangle/Far element size={h}", "--output", out])
        rows.append(last_row(out))
    errors = [float(r["relative_l2_error"]) for r in rows]
    speeds = [float(r["centroid_x"]) / float(r["time"]) for r in rows]
    print("h [m]      relative L2 error   pulse speed [m/s]   speed error")
    for h, e, c in zip(sizes, errors, speeds):
        print(f"{h:<10g} {e:<19.6g} {c:<19.6g} {abs(c - args.speed) / args.speed:.3%}")
    orders = [math.log(errors[i] / errors[i + 1]) / math.log(sizes[i] / sizes[i + 1])
              for i in range(len(sizes) - 1)]
    print("convergence order: " + ", ".join(f"{o:.3f}" for o in orders))
    speed_error = abs(speeds[-1] - args.speed) / args.speed
    check(speed_error <= args.max_speed_error,
          f"finest pulse speed {speeds[-1]:.2f} m/s within {args.max_speed_error:.2%} of {args.speed} m/s "
          f"({speed_error:.3%})")
    order = orders[0] if args.order_pair == "first" else orders[-1]
    check(order >= args.min_order, f"order of the {args.order_pair} pair {order:.3f} >= {args.min_order}")
    if args.expected_errors:
        for e, want in zip(errors, [float(x) for x in args.expected_errors.split(",")]):
            check(abs(e - want) <= args.rtol * want, f"error {e:.6g} = stored {want:.6g} (rtol {args.rtol})")


def same_csv(args):
    """Two CSV files of the same shape agree: to rtol of each column's largest
    value, or to atol absolutely; a NaN must face a NaN."""
    tables = []
    for name in args.dirs:
        with open(name) as f:
            tables.append([r for r in csv.reader(f)])
    check(len(tables[0]) == len(tables[1]) and len(tables[0]) > 2, f"same number of rows ({len(tables[0])})")
    header, a, b = tables[0][0], tables[0][1:], tables[1][1:]
    check(header == tables[1][0], f"same columns {header}")
    worst = worst_abs = 0.0
    nan_mismatch = compared = 0
    for column in range(len(header)):
        x = [float(r[column]) for r in a]
        y = [float(r[column]) for r in b]
        finite = [(p, q) for p, q in zip(x, y) if not (math.isnan(p) or math.isnan(q))]
        nan_mismatch += sum(1 for p, q in zip(x, y) if math.isnan(p) != math.isnan(q))
        compared += len(finite)
        if not finite:
            # A column NaN in both runs compares nothing: two runs that never
            # ruptured must not agree by default.
            check(False, f"column {header[column]}: no finite value to compare")
            continue
        scale = max(max(abs(p) for p, _ in finite), 1e-300)
        difference = max(abs(p - q) for p, q in finite)
        worst, worst_abs = max(worst, difference / scale), max(worst_abs, difference)
    check(nan_mismatch == 0, f"NaN in the same places ({nan_mismatch} differ)")
    print(f"{compared} values compared")
    if args.atol > 0:
        check(worst_abs <= args.atol, f"all values agree to {args.atol:g} (worst {worst_abs:.3g})")
    else:
        check(worst <= args.rtol, f"all columns agree to {args.rtol} of their largest value (worst {worst:.3g})")


NEWLINE = b"\n"


def same_bytes(args):
    """Two files are byte for byte the same (and not empty)."""
    a, b = (open(name, "rb").read() for name in args.dirs)
    first = next((k for k, (x, y) in enumerate(zip(a, b)) if x != y), None)
    if first is None and len(a) != len(b):
        first = min(len(a), len(b))
    rows = a.count(NEWLINE)
    check(rows > 1, f"{args.dirs[0]} has {rows} rows")
    where = "" if first is None else f" (they differ from byte {first}, row {a[:first].count(NEWLINE) + 1})"
    check(first is None, f"{args.dirs[0]} and {args.dirs[1]} are identical" + where)


def run_clean(args, command):
    """Removes the output directory, then runs the command (its output shown)."""
    import shutil
    shutil.rmtree(args.clean, ignore_errors=True)
    result = subprocess.run(command)
    check(result.returncode == 0, f"{' '.join(command[:1])} exited with {result.returncode}")
    check(os.path.isdir(args.clean), f"the run wrote {args.clean}")


def expect_failure(args, commands):
    """The set-up commands succeed; the last fails for the named reason."""
    for command in commands[:-1]:
        run(command)
    result = run(commands[-1], expect_success=False)
    print(result.stdout)
    print(result.stderr, file=sys.stderr)
    check(result.returncode == 1, f"the check exits with 1 (got {result.returncode})")
    check("Traceback" not in result.stderr, "it fails by a check, not by a crash")
    check(re.search("^FAIL: .*" + args.pattern, result.stdout, re.M) is not None,
          f"a FAIL line names <{args.pattern}>")


def front(args):
    """Rupture fronts of statistics.csv at given times, and their mean speed."""
    with open(os.path.join(args.dirs[0], "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    at = {float(r["time"]): (-float(r["rupture_front_left"]), float(r["rupture_front_right"])) for r in rows}

    def fronts(t):
        nearest = min(at, key=lambda u: abs(u - t))
        check(abs(nearest - t) <= 0.02, f"a statistics row at t = {t} s (nearest {nearest:.5f} s)")
        return at[nearest] if abs(nearest - t) <= 0.02 else (math.nan, math.nan)

    for item in args.at.split(","):
        t, x = (float(v) for v in item.split(":"))
        for side, value in zip(("left", "right"), fronts(t)):
            check(abs(value - x) <= args.rtol * x,
                  f"{side} front at {t:g} s: {value:.0f} m within {100 * args.rtol:g} % of {x:.0f} m")
    if args.below_speed:
        t0, t1 = (float(v) for v in args.over.split(":"))
        for k, side in enumerate(("left", "right")):
            speed = (fronts(t1)[k] - fronts(t0)[k]) / (t1 - t0)
            check(speed < args.below_speed,
                  f"{side} front's mean speed over [{t0:g}, {t1:g}] s {speed:.0f} m/s < {args.below_speed:g} m/s")


def damage_plate(args):
    """The plate tests of the cohesive law: breakage, and the energies against
    the exact answers for the broken length and the measured slip."""
    with open(os.path.join(args.dirs[0], "statistics.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    with open(os.path.join(args.dirs[0], "fractures.csv")) as f:
        fractures = list(csv.DictReader(f))
    total = float(last["breakable_length"])
    broken = sum(float(r["length"]) for r in fractures if float(r["D"]) >= 0.99)
    check(total > 0 and len(fractures) > 0, f"{len(fractures)} fractures on {total:g} m of breakable length")
    check(abs(broken - total) <= 1e-9 * total, f"every breakable interface broke: {broken:g} m with D >= 0.99 "
                                               f"of {total:g} m")
    types = [float(r["D_T"]) for r in fractures]
    if args.plate_mode == "one":
        check(min(types) >= 0.9, f"all tensile (D_T >= 0.9; least {min(types):.3g})")
    else:
        check(max(types) <= 0.1, f"all shear (D_T <= 0.1; largest {max(types):.3g})")
    column = "breakable_mode_one" if args.plate_mode == "one" else "breakable_mode_two"
    work = float(last[column])
    expected = args.fracture_energy * broken
    print(f"figure: cohesive_work: {work:.6g} J/m (G x broken length {expected:.6g} J/m); "
          f"viscous {float(last['viscous_dissipation']):.4g} J/m, total interface work "
          f"{float(last['breakable_work']):.6g} J/m")
    check(abs(work - expected) <= 0.01 * expected,
          f"mode {args.plate_mode} cohesive work {work:.6g} J/m = G_{'I' if args.plate_mode == 'one' else 'II'}C x "
          f"{broken:g} m = {expected:.6g} J/m within 1 % ({(work - expected) / expected:.2e})")
    if args.extrinsic:
        # Inserted at the peak: no elastic loading stores or takes work, so
        # the interfaces' whole work is the cohesion's (the intrinsic law
        # adds its loading's 4/3 C_I^p^2 / k_n per length in mode I).
        total = float(last["breakable_work"])
        check(abs(total - work) <= 1e-3 * work,
              f"extrinsic: the interfaces' whole work {total:.6g} J/m is the cohesive work within 1e-3 "
              f"({(total - work) / work:.2e}): no loading energy")
    if args.plate_mode == "two":
        slip = sum(float(r["length"]) * float(r["slip"]) for r in fractures)
        heat, friction = float(last["breakable_heat"]), float(last["breakable_frictional_work"])
        heat_expected = args.fd * args.sigma * slip
        fracture_expected = 0.5 * (args.fs - args.fd) * args.sigma * args.dc * broken
        print(f"figure: frictional_heat: {heat:.6g} J/m (f_d |sigma| x measured slip {heat_expected:.6g} J/m)")
        check(abs(heat - heat_expected) <= 0.01 * heat_expected,
              f"heat = f_d |sigma_n| x the measured slip within 1 % ({(heat - heat_expected) / heat_expected:.2e})")
        check(abs(friction - heat - fracture_expected) <= 0.01 * fracture_expected,
              f"friction's fracture energy {friction - heat:.6g} J/m = 1/2 (f_s - f_d) |sigma_n| D_c x length "
              f"= {fracture_expected:.6g} J/m within 1 %")


def statistics_rows(directory):
    with open(os.path.join(directory, "statistics.csv")) as f:
        return list(csv.DictReader(f))


def finite_run(args):
    """A hard case: the run reached its end, every statistic stayed finite, the
    largest particle speed and the energy residual are printed and bounded."""
    rows = statistics_rows(args.dirs[0])
    check(len(rows) > 1, f"{len(rows)} statistics rows")
    bad = [k for r in rows for k, v in r.items() if v is not None and v != "" and not math.isfinite(float(v))]
    check(not bad, f"every statistic finite ({len(bad)} not: {sorted(set(bad))[:5]})")
    speed = max(float(r["max_speed"]) for r in rows)
    residual = max(abs(float(r["energy_balance_residual"])) for r in rows)
    print(f"figure: max_particle_speed: {speed:.6g} m/s")
    print(f"figure: max_energy_residual: {residual:.3e} -")
    if args.end_time:
        check(float(rows[-1]["time"]) >= args.end_time * (1 - 1e-6),
              f"reached t = {float(rows[-1]['time']):.5g} s (end {args.end_time:g} s)")
    check(speed <= args.max_speed, f"max particle speed {speed:.4g} <= {args.max_speed:g} m/s")
    check(residual <= args.rtol, f"energy residual {residual:.3e} <= {args.rtol:g}")
    if args.max_interpenetration is not None:
        overlap = max(float(r["max_interpenetration"]) for r in rows)
        print(f"figure: max_interpenetration: {overlap:.4g} m")
        check(overlap <= args.max_interpenetration,
              f"interpenetration {overlap:.4g} m <= {args.max_interpenetration:g} m")


def rupture_time_at(directory, x):
    """t_slip_rate at |x| on each side, interpolated between the run's own points."""
    with open(os.path.join(directory, "fault", "rupture_time.csv")) as f:
        rows = sorted((float(r["x"]), float(r["t_slip_rate"])) for r in csv.DictReader(f))
    xs, ts = [r[0] for r in rows], [r[1] for r in rows]

    def at(value):
        for i in range(len(xs) - 1):
            if xs[i] <= value <= xs[i + 1]:
                return ts[i] + (ts[i + 1] - ts[i]) * (value - xs[i]) / (xs[i + 1] - xs[i])
        return math.nan
    return at(x), at(-x)


def damage_case(args):
    """The low-resolution case study: fractures mostly on the extensional side,
    the high-cohesion twin with none, and a slower rupture with damage."""
    damage, twin = args.dirs
    last = statistics_rows(damage)[-1]
    share = float(last["fracture_extensional_share"])
    print(f"figure: fracture_length: {float(last['fracture_length']):.6g} m")
    print(f"figure: fracture_extensional_share: {share:.4f} -")
    print(f"figure: fracture_fraction_tensile: {float(last['fracture_fraction_tensile']):.4f} -")
    check(float(last["fracture_length"]) > 0, "the damage run activated fractures")
    check(share >= args.min_share, f"extensional share {share:.3f} >= {args.min_share:g}")
    twin_last = statistics_rows(twin)[-1]
    check(float(twin_last["fractures_activated"]) == 0,
          f"the high-cohesion twin activated {float(twin_last['fractures_activated']):g} interfaces (0 expected)")
    a, b = (float(v) * args.r0 for v in args.over.split(":"))
    for name, directory in (("damage", damage), ("twin", twin)):
        print(f"{name}: t_r at {a / args.r0:g} and {b / args.r0:g} R_0: {rupture_time_at(directory, a)}, "
              f"{rupture_time_at(directory, b)}")
    for side in (0, 1):
        speeds = []
        for directory in (damage, twin):
            ta, tb = rupture_time_at(directory, a)[side], rupture_time_at(directory, b)[side]
            # A NaN rupture time (never reached) is no speed, not an infinite one.
            finite = math.isfinite(ta) and math.isfinite(tb)
            speeds.append(((b - a) / (tb - ta) / args.cs if tb > ta else math.inf) if finite else math.nan)
        label = "x > 0" if side == 0 else "x < 0"
        print(f"figure: mean_rupture_speed_{'right' if side == 0 else 'left'}: damage {speeds[0]:.4f}, "
              f"no damage {speeds[1]:.4f} c_s over {args.over} R_0")
        check(math.isfinite(speeds[0]) and not math.isnan(speeds[1]) and speeds[0] < speeds[1],
              f"{label}: the damage run is slower over {args.over} R_0 ({speeds[0]:.3f} < {speeds[1]:.3f} c_s)")


def damage_zone_width_module():
    """contrib/damage_zone_width.py, the users' analysis, so the check measures what they measure."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
    import damage_zone_width
    return damage_zone_width


def along_fault_widths(args):
    """The along-fault damage-zone width of each run [R_0]: mean, s.e., columns, columns at the band edge."""
    width = damage_zone_width_module()
    start, stop = (float(v) for v in args.along.split(":"))
    band = args.band / args.r0 if args.band is not None else None
    result = []
    for d in args.dirs:
        points = width.midpoints(d, 0.01, args.r0)
        mean, error, count, at_edge, tips = width.along_fault_width(points, start, stop, band=band,
                                                                    margin=args.band_margin / args.r0)
        print(f"figure: damage_zone_width_{start:g}_{stop:g}_R0: {mean:.4f} R_0 (s.e. {error:.4f}, tips "
              f"{tips[0]:.3f} / {tips[1]:.3f}, {count} columns, {at_edge} at the band edge) in {d}")
        result.append((mean, error, count, at_edge))
    return result


def mesh_dependency(args):
    """The same damage case on two meshes: type fractions within 0.1, the
    orientation histograms within an L1 distance, the extensional share and
    the along-fault damage-zone width within a relative tolerance that the
    width's sampling error can resolve, with the width set by the physics,
    not by the edge of the breakable band."""
    a, b = (statistics_rows(d)[-1] for d in args.dirs)
    for column in ("fracture_fraction_tensile", "fracture_fraction_shear", "fracture_fraction_mixed"):
        x, y = float(a[column]), float(b[column])
        check(abs(x - y) <= 0.1, f"{column}: {x:.3f} and {y:.3f} within 0.1")
    if args.length_rtol is not None:
        # The population's size (a mesh change moves it with the cell size;
        # a numerical knob should not move it).
        x, y = float(a["fracture_length"]), float(b["fracture_length"])
        check(min(x, y) > 0 and abs(x - y) <= args.length_rtol * max(x, y),
              f"fracture lengths {x:.4g} and {y:.4g} m within {100 * args.length_rtol:g} %")
    x, y = float(a["fracture_extensional_share"]), float(b["fracture_extensional_share"])
    check(x > 0 and abs(x - y) <= args.rtol * max(x, y),
          f"fracture_extensional_share: {x:.4g} and {y:.4g} within {100 * args.rtol:g} %")
    # The single-column widths (x = 5, 10, 20 R_0) are one sample each of a
    # fluctuating envelope (the two tips of one run differ by factors 2-4):
    # printed, judged through the along-fault width below.
    for column in sorted(k for k in a if k.startswith("damage_zone_width_")):
        print(f"figure: {column}: {float(a[column]):.4g} / {float(b[column]):.4g} m (one column, not judged)")
    (wa, ea, na, edge_a), (wb, eb, nb, edge_b) = along_fault_widths(args)
    combined = math.hypot(ea, eb)
    tolerance = args.rtol * max(wa, wb)
    print(f"figure: damage_zone_width_difference: {abs(wa - wb):.4f} R_0 (combined s.e. {combined:.4f}, "
          f"tolerance {tolerance:.4f})")
    check(na == nb and na > 0 and min(wa, wb) > 0, f"{na} and {nb} envelope columns compared, widths > 0")
    check(abs(wa - wb) <= tolerance, f"along-fault damage-zone widths {wa:.3f} and {wb:.3f} R_0 within "
          f"{100 * args.rtol:g} %")
    check(combined < tolerance, f"their combined standard error {combined:.3f} R_0 resolves the tolerance "
          f"{tolerance:.3f} R_0")
    if args.band is not None:  # a width at the band's edge measures the band
        for at_edge, count in ((edge_a, na), (edge_b, nb)):
            check(at_edge <= args.max_at_edge * count,
                  f"{at_edge} of {count} columns end within {args.band_margin:g} m of the breakable band's edge "
                  f"(at most {100 * args.max_at_edge:g} %: the band does not set the width)")
    histograms = []
    for d in args.dirs:
        with open(os.path.join(d, "fracture_orientation.csv")) as f:
            histograms.append([float(r["all_fractures"]) for r in csv.DictReader(f)])
    distance = sum(abs(p - q) for p, q in zip(*histograms))
    print(f"figure: orientation_histogram_l1_distance: {distance:.4f} -")
    check(len(histograms[0]) == 18 and distance <= args.atol,
          f"orientation histograms (18 bins, each summing to 1) within an L1 distance of {args.atol:g} "
          f"({distance:.3f})")


def live_progress(args, command):
    """The first progress line reaches a pipe while the run is alive (flushed)."""
    import select
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    deadline = args.timeout
    import time
    start = time.monotonic()
    line = ""
    try:
        while time.monotonic() - start < deadline:
            ready, _, _ = select.select([process.stdout], [], [], 0.5)
            if ready:
                line = process.stdout.readline()
                if line.startswith("t = ") or not line:
                    break
        alive = process.poll() is None
    finally:
        process.kill()
        process.wait()
    check(line.startswith("t = "), f"a progress line arrived within {deadline:g} s: <{line.strip()}>")
    check(alive, "while the run was still going")



def parse_every_output(directory):
    """Every CSV under @p directory has whole, numeric rows of its header's
    width; the PVDs list only PVTUs whose pieces are whole VTUs. One check
    per file; returns (CSV files, rows, PVD datasets) checked."""
    n_csv = n_rows = n_sets = 0
    for root, _, files in os.walk(directory):
        for name in sorted(files):
            path = os.path.join(root, name)
            if name.endswith(".csv"):
                with open(path) as f:
                    text = f.read()
                lines = text.splitlines()
                width = len(lines[0].split(",")) if lines else 0
                bad = [k for k, line in enumerate(lines[1:], 2)
                       if len(line.split(",")) != width
                       or not all(is_number(x) for x in line.split(","))]
                check(text.endswith("\n") and width > 0 and not bad,
                      f"{path}: {len(lines) - 1} whole numeric rows of {width} columns"
                      + (f" (bad rows {bad[:5]})" if bad else ""))
                n_csv += 1
                n_rows += len(lines) - 1
            elif name.endswith(".pvd"):
                datasets = ET.parse(path).getroot().findall("Collection/DataSet")  # raises when malformed
                problems = []
                for d in datasets:
                    pvtu = os.path.join(root, d.get("file"))
                    if not os.path.isfile(pvtu):
                        problems.append(f"{d.get('file')} missing")
                        continue
                    for piece in ET.parse(pvtu).getroot().findall("PUnstructuredGrid/Piece"):
                        vtu = os.path.join(os.path.dirname(pvtu), piece.get("Source"))
                        grid = ET.parse(vtu).getroot().find("UnstructuredGrid/Piece")
                        for array in grid.findall("PointData/DataArray") + grid.findall("CellData/DataArray"):
                            data, n_bytes = decode_array(array.text)
                            if len(data) != n_bytes:
                                problems.append(f"{vtu}: {array.get('Name')} truncated")
                check(not problems, f"{path}: {len(datasets)} datasets, every PVTU and VTU whole"
                      + (f" ({problems[:3]})" if problems else ""))
                n_sets += len(datasets)
    return n_csv, n_rows, n_sets


def outputs_parse(args):
    """Every output file of each directory parses (parse_every_output)."""
    for directory in args.dirs:
        try:
            n_csv, n_rows, n_sets = parse_every_output(directory)
        except ET.ParseError as error:
            check(False, f"{directory}: every XML file parses ({error})")
            continue
        print(f"{directory}: checked {n_csv} CSV files ({n_rows} rows) and {n_sets} PVD datasets")


def killed_run_parses(args, command):
    """Start a run, send it SIGTERM (it stops at a step it names, writing
    that step's output and the end-of-run files) or SIGKILL (it dies where it
    is) once its PVD lists --steps outputs (it writes at every step, so a kill
    lands while it writes), and check that every file it left parses."""
    import shutil
    import signal
    from signal_ranks import signal_ranks
    import time
    shutil.rmtree(args.dir, ignore_errors=True)
    log = open(args.dir.rstrip("/") + ".log", "w")
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    pvd = os.path.join(args.dir, args.pvd)
    start, listed = time.monotonic(), 0
    try:
        while time.monotonic() - start < args.timeout and process.poll() is None:
            try:
                listed = len(ET.parse(pvd).getroot().findall("Collection/DataSet"))
            except (OSError, ET.ParseError):
                listed = 0  # not there yet (a reader may race the rename)
            if listed >= args.steps:
                break
            time.sleep(0.05)
        alive = process.poll() is None
        signal_ranks(process, command, signal.SIGKILL if args.signal == "KILL" else signal.SIGTERM)
        code = process.wait(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
    check(alive and listed >= args.steps, f"the run was alive with {listed} outputs listed when signalled")
    log.close()
    print(f"run ended with {code} after SIG{args.signal}")
    if args.signal == "TERM":
        stopped = re.search(r"^Stopped by signal 15 at t = .*$", open(log.name).read(), re.M)
        check(stopped is not None, "the run stopped at a step it named and wrote that step's output"
              + (f" (<{stopped.group(0)}>)" if stopped else ""))
    try:
        n_csv, n_rows, n_sets = parse_every_output(args.dir)
    except ET.ParseError as error:
        check(False, f"every XML file parses ({error})")
        return
    print(f"checked {n_csv} CSV files ({n_rows} rows) and {n_sets} PVD datasets")
    check(n_csv >= args.min_files, f"at least {args.min_files} CSV files were left (got {n_csv})")
    check(n_sets >= args.steps, f"the PVDs list at least {args.steps} datasets (got {n_sets})")


def energy_drift(args):
    """total_energy of statistics.csv: drift below rtol, no growing trend."""
    with open(os.path.join(args.dirs[0], "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    steps = [float(r["step"]) for r in rows]
    energy = [float(r["total_energy"]) for r in rows]
    e0 = energy[0]
    drift = max(abs(e - e0) for e in energy) / e0
    n = len(energy)
    mean_s, mean_e = sum(steps) / n, sum(energy) / n
    slope = sum((s - mean_s) * (e - mean_e) for s, e in zip(steps, energy)) / sum((s - mean_s) ** 2 for s in steps)
    trend = slope * (steps[-1] - steps[0]) / e0
    half = n // 2
    first = max(abs(e - e0) for e in energy[:half]) / e0
    second = max(abs(e - e0) for e in energy[half:]) / e0
    print(f"{int(steps[-1])} steps: max relative drift {drift:.3g}, linear trend over the run {trend:.3g}, "
          f"max deviation first half {first:.3g}, second half {second:.3g}")
    check(steps[-1] >= args.steps, f"ran {int(steps[-1])} >= {args.steps} steps")
    check(drift < args.rtol, f"energy drift {drift:.3g} < {args.rtol}")
    check(abs(trend) < 0.1 * args.rtol, f"no growing trend (linear trend {trend:.3g} < {0.1 * args.rtol})")


def column_bound(args):
    """The last (or max) value of a statistics column is below a bound."""
    with open(os.path.join(args.dirs[0], "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    values = [abs(float(r[args.columns])) if args.abs else float(r[args.columns]) for r in rows]
    # Every row must be finite (max() would drop a NaN that is not first).
    bad = sum(1 for v in values if not math.isfinite(v))
    check(values and bad == 0, f"{args.columns}: {len(values)} rows, {bad} not finite")
    if bad or not values:
        return
    value = max(values) if args.use_max else values[-1]
    reference = float(rows[0][args.reference]) if args.reference else 1.0
    if args.reference_max:
        reference = max(float(r[args.reference]) for r in rows)
    ratio = value / reference
    if args.at_least is not None:
        check(math.isfinite(ratio) and ratio >= args.at_least,
              f"{'max' if args.use_max else 'final'} {args.columns} = {ratio:.4g} >= {args.at_least}")
        return
    check(math.isfinite(ratio) and ratio <= args.rtol,
          f"{'max' if args.use_max else 'final'} {args.columns} / {args.reference or '1'} = {ratio:.4g} <= {args.rtol}")


def topology_same(args, commands):
    outs = [run(c).stdout for c in commands]
    hashes = [number(r"topology hash = (\w+)", o) for o in outs]
    faults = [number(r"(\d+) fault edges", o) for o in outs]
    s0 = [number(r"(\d+) S_0 edges", o) for o in outs]
    print(f"hashes {hashes}, fault edges {faults}, S_0 edges {s0}")
    check(hashes[0] == hashes[1], "the same connectivity")
    check(faults[0] == faults[1] and s0[0] == s0[1], "the same fault and S_0 edges")


def same_statistics(args):
    tables = []
    for d in args.dirs:
        with open(os.path.join(d, "statistics.csv")) as f:
            tables.append(list(csv.DictReader(f)))
    check(len(tables[0]) == len(tables[1]) and len(tables[0]) > 1, "same number of rows")
    worst, bad = 0.0, 0
    for a, b in zip(*tables):
        for column in args.columns.split(","):
            x, y = float(a[column]), float(b[column])
            if not (math.isfinite(x) and math.isfinite(y)):
                bad += 1
                continue
            scale = max(abs(x), abs(y), 1e-300)
            worst = max(worst, abs(x - y) / scale)
    check(bad == 0, f"every value of {args.columns} finite in both runs ({bad} not)")
    check(worst <= args.rtol, f"columns {args.columns} agree to {args.rtol} relative (worst {worst:.3g})")


def main():
    argv = sys.argv[1:]
    commands, rest = [], argv
    if "--" in argv:
        i = argv.index("--")
        rest, tail = argv[:i], argv[i + 1:]
        current = []
        for a in tail:
            if a == "--next":
                commands.append(current)
                current = []
            else:
                current.append(a)
        commands.append(current)
    parser = argparse.ArgumentParser()
    parser.add_argument("mode")
    parser.add_argument("--pattern")
    parser.add_argument("--expected")
    parser.add_argument("--select")
    parser.add_argument("--rtol", type=float, default=0.0)
    parser.add_argument("--atol", type=float, default=0.0)
    parser.add_argument("--area", type=float)
    parser.add_argument("--dir")
    parser.add_argument("--cells", type=int)
    parser.add_argument("--steps", type=int)
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--columns")
    parser.add_argument("--fault-length", type=float)
    parser.add_argument("--sizes")
    parser.add_argument("--speed", type=float)
    parser.add_argument("--max-speed-error", type=float, default=0.005)
    parser.add_argument("--min-order", type=float, default=1.0)
    parser.add_argument("--expected-errors")
    parser.add_argument("--order-pair", default="last")
    parser.add_argument("--reference")
    parser.add_argument("--reference-max", action="store_true")
    parser.add_argument("--use-max", action="store_true")
    parser.add_argument("--abs", action="store_true")
    parser.add_argument("--at-least", type=float)
    parser.add_argument("--clean")
    parser.add_argument("--at")
    parser.add_argument("--below-speed", type=float)
    parser.add_argument("--over")
    parser.add_argument("--timeout", type=float, default=60)
    parser.add_argument("--pvd", default="solution.pvd")
    parser.add_argument("--signal", choices=["TERM", "KILL"], default="TERM")
    parser.add_argument("--min-files", type=int, default=1)
    parser.add_argument("--plate-mode", choices=["one", "two"])
    parser.add_argument("--extrinsic", action="store_true",
                        help="damage-plate: the law inserted at the peak (no loading energy)")
    parser.add_argument("--end-time", type=float)
    parser.add_argument("--max-speed", type=float, default=math.inf)
    parser.add_argument("--max-interpenetration", type=float)
    parser.add_argument("--min-share", type=float, default=0.5)
    parser.add_argument("--band", type=float, help="half-width of the breakable band [m]")
    parser.add_argument("--band-margin", type=float, default=0.0, help="[m]")
    parser.add_argument("--along", default="5:20", help="along-fault window A:B [R_0]")
    parser.add_argument("--max-at-edge", type=float, default=0.15)
    parser.add_argument("--length-rtol", type=float, default=None,
                        help="mesh-dependency: also the fracture lengths within this fraction")
    parser.add_argument("--r0", type=float)
    parser.add_argument("--cs", type=float)
    parser.add_argument("--fracture-energy", type=float)
    parser.add_argument("--sigma", type=float, default=0)
    parser.add_argument("--fs", type=float, default=0)
    parser.add_argument("--fd", type=float, default=0)
    parser.add_argument("--dc", type=float, default=0)
    parser.add_argument("dirs", nargs="*")
    args = parser.parse_intermixed_args(rest)
    command = commands[0] if commands else []
    modes = {
        "expect-error": lambda: expect_error(args, command),
        "figures": lambda: figures(args, command),
        "mesh": lambda: mesh(args, command),
        "partition": lambda: partition(args, command),
        "output": lambda: output(args, command),
        "topology-differs": lambda: topology_differs(args, commands),
        "topology-same": lambda: topology_same(args, commands),
        "same-statistics": lambda: same_statistics(args),
        "same-csv": lambda: same_csv(args),
        "same-bytes": lambda: same_bytes(args),
        "run": lambda: run_clean(args, command),
        "expect-failure": lambda: expect_failure(args, commands),
        "front": lambda: front(args),
        "live-progress": lambda: live_progress(args, command),
        "killed-run-parses": lambda: killed_run_parses(args, command),
        "outputs-parse": lambda: outputs_parse(args),
        "damage-plate": lambda: damage_plate(args),
        "finite-run": lambda: finite_run(args),
        "damage-case": lambda: damage_case(args),
        "mesh-dependency": lambda: mesh_dependency(args),
        "convergence": lambda: convergence(args, command),
        "energy-drift": lambda: energy_drift(args),
        "column-bound": lambda: column_bound(args),
    }
    try:
        modes[args.mode]()
    except FileNotFoundError as error:  # an output the check needs is missing: a failed check
        check(False, f"missing file {error.filename}")
    except KeyError as error:  # a column the check needs is missing (its postprocessor was off)
        check(False, f"missing column {error}")
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
