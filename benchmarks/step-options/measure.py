#!/usr/bin/python3
"""Measures one part of benchmarks/step-options (a JSON row), or draws the table.

  measure.py plane|tpv3|twin|damage WORK ROOT WALL_S   -> one JSON object
  measure.py table RESULTS OPTION...                   -> step-options.csv, figure lines
"""
import csv
import json
import math
import os
import re
import subprocess
import sys

SEM2DPACK_TRANSITION = 25.7  # R_0, benchmarks/supershear-transition/README.md


def grab(pattern, text, cast=float):
    m = re.search(pattern, text, re.M)
    if not m:
        raise SystemExit(f"measure.py: '{pattern}' not in the log")
    return cast(m.group(1))


def figures(text):
    return {k: float(v) for k, v in re.findall(r"^figure: (\S+): (\S+)", text, re.M)}


def common(log, wall):
    return {"cells": grab(r"Distributed: \d+ rank\(s\), (\d+) cells", log, int),
            "steps": grab(r"Done: (\d+) steps", log, int),
            "dt_s": grab(r"Time step: dt = (\S+) s", log),
            "wall_s": round(wall, 1)}


def last_row(path):
    return list(csv.DictReader(open(path)))[-1]


def plane(work, root, wall):
    log = open(f"{work}/log").read()
    r = last_row(f"{work}/out/statistics.csv")
    c_s = grab(r"Material: .* c_s = (\S+) m/s", log)
    row = common(log, wall)
    row.update(plane_l2_error=float(r["relative_l2_error"]),
               plane_speed_error_percent=100 * (float(r["centroid_x"]) / float(r["time"]) - c_s) / c_s)
    return row


def tpv3(work, root, wall):
    log = open(f"{work}/log").read()
    cmp = subprocess.run(["/usr/bin/python3", f"{root}/tests/fault/tpv3_compare.py", f"{work}/out",
                          f"{root}/tests/data/tpv3-2d", "--x-min-km", "1.5"],
                         capture_output=True, text=True).stdout
    fig = figures(cmp)
    row = common(log, wall)
    row.update(tpv3_rms_own_percent=max(fig["rupture_time_rms_own_points_x>0"], fig["rupture_time_rms_own_points_x<0"]),
               tpv3_zigzag_ms=max(fig["rupture_time_zigzag_x>0"], fig["rupture_time_zigzag_x<0"]),
               tpv3_own_points=cmp.count("own fault points: "))
    return row


def scene_constants(log):
    return (grab(r"R_0 = ([0-9.e+]+) m, L_c", log), grab(r"^Material: .* c_s = ([0-9.e+]+) m/s", log))


def twin(work, root, wall):
    log = open(f"{work}/log").read()
    r0, cs = scene_constants(log)
    v = subprocess.run(["/usr/bin/python3", f"{root}/contrib/rupture_velocity.py", f"{work}/out", "--r0", str(r0),
                        "--cs", str(cs), "--x-min", "3"], capture_output=True, text=True).stdout
    fig = figures(v)
    row = common(log, wall)
    row.update(transition_right_R0=fig.get("supershear_transition_right", math.nan),
               transition_left_R0=fig.get("supershear_transition_left", math.nan))
    return row


def damage(work, root, wall):
    log = open(f"{work}/log").read()
    r0, cs = scene_constants(log)
    end_time = grab(r"steps to (\S+) s", log)
    r = last_row(f"{work}/out/statistics.csv")
    w = subprocess.run(["/usr/bin/python3", f"{root}/contrib/damage_zone_width.py", f"{work}/out", "--r0", str(r0),
                        "--along", "5:20", "--band", "4"], capture_output=True, text=True).stdout
    fig = figures(w)
    n_fractures = sum(1 for _ in open(f"{work}/out/fractures.csv")) - 1 if os.path.exists(
        f"{work}/out/fractures.csv") else 0
    row = common(log, wall)
    row.update(steps_per_simulated_s=round(row["steps"] / end_time),
               fractures=n_fractures,
               tensile_fraction=float(r.get("fracture_fraction_tensile", "nan")),
               shear_fraction=float(r.get("fracture_fraction_shear", "nan")),
               along_fault_width_R0=fig.get("damage_zone_width_5_20_R0", math.nan),
               budget_rel_residual=float(r.get("budget_rel_residual", "nan")))
    return row


COLUMNS = ["option", "plane_l2_error", "plane_speed_error_percent", "tpv3_rms_own_percent", "tpv3_zigzag_ms",
           "tpv3_steps", "tpv3_wall_s", "transition_right_R0", "transition_left_R0", "twin_steps", "twin_wall_s",
           "damage_dt_s", "steps_per_simulated_s", "fractures", "tensile_fraction", "shear_fraction",
           "along_fault_width_R0", "budget_rel_residual", "damage_wall_s"]


def table(results, options):
    rows = []
    for option in options:
        folder = os.path.join(results, "runs", re.sub(r"[^A-Za-z0-9.]", "_", option))
        part = {}
        for name in ("plane", "tpv3", "twin", "damage"):
            path = os.path.join(folder, f"{name}.csv")
            part[name] = json.load(open(path)) if os.path.exists(path) else {}
        p, t, tw, d = part["plane"], part["tpv3"], part["twin"], part["damage"]
        rows.append({"option": option, "plane_l2_error": p.get("plane_l2_error"),
                     "plane_speed_error_percent": p.get("plane_speed_error_percent"),
                     "tpv3_rms_own_percent": t.get("tpv3_rms_own_percent"), "tpv3_zigzag_ms": t.get("tpv3_zigzag_ms"),
                     "tpv3_steps": t.get("steps"), "tpv3_wall_s": t.get("wall_s"),
                     "transition_right_R0": tw.get("transition_right_R0"),
                     "transition_left_R0": tw.get("transition_left_R0"), "twin_steps": tw.get("steps"),
                     "twin_wall_s": tw.get("wall_s"), "damage_dt_s": d.get("dt_s"),
                     "steps_per_simulated_s": d.get("steps_per_simulated_s"), "fractures": d.get("fractures"),
                     "tensile_fraction": d.get("tensile_fraction"), "shear_fraction": d.get("shear_fraction"),
                     "along_fault_width_R0": d.get("along_fault_width_R0"),
                     "budget_rel_residual": d.get("budget_rel_residual"), "damage_wall_s": d.get("wall_s")})
    with open(os.path.join(results, "step-options.csv"), "w") as out:
        w = csv.DictWriter(out, COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else (f"{v:.4g}" if isinstance(v, float) else v)) for k, v in r.items()})
    print()
    for r in rows:
        name = re.sub(r"[^A-Za-z0-9.]+", "_", r["option"]).strip("_")
        fmt = lambda k, f="{:.3g}": "n/a" if r[k] is None else f.format(r[k])
        print(f"figure: {name}: plane L2 {fmt('plane_l2_error')}; TPV3 RMS {fmt('tpv3_rms_own_percent')} %, zigzag "
              f"{fmt('tpv3_zigzag_ms')} ms in {fmt('tpv3_steps', '{}')} steps; twin turns at "
              f"{fmt('transition_right_R0', '{:.2f}')} / {fmt('transition_left_R0', '{:.2f}')} R_0 (SEM2DPACK "
              f"{SEM2DPACK_TRANSITION}) in {fmt('twin_wall_s', '{}')} s; damage: dt {fmt('damage_dt_s')} s, "
              f"{fmt('steps_per_simulated_s', '{}')} steps/s, {fmt('fractures', '{}')} fractures, tensile / shear "
              f"{fmt('tensile_fraction', '{:.2f}')} / {fmt('shear_fraction', '{:.2f}')}, width "
              f"{fmt('along_fault_width_R0', '{:.2f}')} R_0, residual {fmt('budget_rel_residual')}, "
              f"{fmt('damage_wall_s', '{}')} s")
    # One line per measured quantity as well (stable names for the READMEs).
    units = {"plane_l2_error": "relative", "tpv3_rms_own_percent": "%", "tpv3_zigzag_ms": "ms",
             "transition_right_R0": "R_0", "transition_left_R0": "R_0", "twin_steps": "steps",
             "twin_wall_s": "s", "steps_per_simulated_s": "1/s", "fractures": "fractures",
             "tensile_fraction": "by length", "shear_fraction": "by length", "along_fault_width_R0": "R_0",
             "budget_rel_residual": "relative", "damage_wall_s": "s"}
    for r in rows:
        name = re.sub(r"[^A-Za-z0-9.]+", "_", r["option"]).strip("_")
        for key, unit in units.items():
            if r[key] is not None:
                value = f"{r[key]:.4g}" if isinstance(r[key], float) else r[key]
                print(f"figure: {name}_{key}: {value} {unit}")


def main():
    if sys.argv[1] == "table":
        return table(sys.argv[2], sys.argv[3:])
    name, work, root, wall = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    print(json.dumps({"plane": plane, "tpv3": tpv3, "twin": twin, "damage": damage}[name](work, root, wall)))


if __name__ == "__main__":
    main()
