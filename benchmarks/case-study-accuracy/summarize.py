#!/usr/bin/python3
"""The rows and figures of benchmarks/case-study-accuracy (see run).

  summarize.py WORK NAME H BAND ROOT   one CSV row for the runs NAME (h = H R_0, band BAND R_0)
  summarize.py --figures CSV DIR    figures.txt and case-study-accuracy.png
"""
import csv
import math
import os
import re
import subprocess
import sys


def figures_of(command):
    """The `figure: name: value` lines of a command's output, and its text."""
    text = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    return dict(re.findall(r"^figure: (\S+): (\S+)", text, re.M)), text


def log_numbers(path):
    log = open(path).read()
    cells = int(re.search(r"Distributed: \d+ rank\(s\), (\d+) cells", log).group(1))
    steps = int(re.search(r"^Done: (\d+) steps", log, re.M).group(1))
    r0 = float(re.search(r"R_0 = ([0-9.e+-]+) m, L_c", log).group(1))
    cs = float(re.search(r"c_s = ([0-9.e+-]+) m/s", log).group(1))
    return cells, steps, r0, cs


def wall(out):
    start, end = (float(v) for v in open(os.path.join(out, "done")).read().split())
    return end - start


def last_row(path):
    with open(path) as f:
        return list(csv.DictReader(f))[-1]


def row(work, name, h, band, root):
    damage, twin = (os.path.join(work, f"{name}-{k}") for k in ("damage", "no-damage"))
    cells, steps, r0, cs = log_numbers(damage + ".log")
    contrib = os.path.join(root, "contrib")
    v, _ = figures_of(["/usr/bin/python3", os.path.join(contrib, "rupture_velocity.py"), damage,
                       "--r0", str(r0), "--cs", str(cs), "--x-min", "3"])
    w, text = figures_of(["/usr/bin/python3", os.path.join(contrib, "damage_zone_width.py"), damage,
                          "--r0", str(r0), "--along", "5:20", "--band", band])
    se = re.search(r"^figure: damage_zone_width_5_20_R0: \S+ R_0 \(s\.e\. ([0-9.eE+-]+)", text, re.M).group(1)
    stats = last_row(os.path.join(damage, "statistics.csv"))
    e, et = last_row(os.path.join(damage, "energy.csv")), last_row(os.path.join(twin, "energy.csv"))
    with open(os.path.join(damage, "energy.csv")) as f:
        worst = max(abs(float(r["rel_residual"])) for r in csv.DictReader(f))
    eta, eta_twin = float(e["eta_r"]), float(et["eta_r"])
    values = [name, h, band, cells, steps, f"{wall(damage):.1f}", f"{wall(twin):.1f}",
              v.get("supershear_transition_right", "nan"), v.get("supershear_transition_left", "nan"),
              w["damage_zone_width_5_20_R0"], se, w["columns_at_band_edge"], stats["fracture_fraction_tensile"],
              stats["fracture_fraction_shear"], stats["fractures_activated"],
              f"{float(e['EG_off']) / float(e['EG_on']):.4f}", f"{eta:.4f}", f"{eta_twin:.4f}",
              f"{1 - eta / eta_twin:.4f}", f"{worst:.2e}"]
    csv.writer(sys.stdout, lineterminator="\n").writerow(values)


def figures(path, directory):
    rows = list(csv.DictReader(open(path)))
    lines = []
    for r in rows:
        tag = r["run"]
        lines.append(f"figure: {tag}_wall: {r['wall_s']} s ({r['cells']} cells, {r['steps']} steps; "
                     f"twin {r['twin_wall_s']} s; 2 ranks, energy budget on)")
        lines.append(f"figure: {tag}_transition: {r['transition_right_R0']} / {r['transition_left_R0']} R_0"
                     " (right / left; nan: none)")
        lines.append(f"figure: {tag}_width: {float(r['width_R0']):.3f} R_0 (s.e. {float(r['width_se_R0']):.3f};"
                     f" along-fault, 5-20 R_0, extensional side; {r['columns_at_band_edge']} of 60 columns"
                     f" at the {r['band_R0']} R_0 band's edge)")
        lines.append(f"figure: {tag}_tensile_shear: {float(r['tensile']):.3f} / {float(r['shear']):.3f}"
                     f" - (by length; {r['fractures']} fractures)")
        lines.append(f"figure: {tag}_EG_off_over_EG_on: {r['EG_off_over_EG_on']} -")
        lines.append(f"figure: {tag}_eta_r: {r['eta_r']} - (twin {r['twin_eta_r']}, Delta eta_r "
                     f"{r['delta_eta_r']}; largest |residual| {r['rel_residual_max']})")
    with open(os.path.join(directory, "figures.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    wall_s = [float(r["wall_s"]) for r in rows]
    panels = [("width_R0", "along-fault width [R_0]"), ("tensile", "tensile fraction"),
              ("EG_off_over_EG_on", "E_G^off / E_G^on"), ("eta_r", "eta_r")]
    fig, axes = plt.subplots(1, len(panels), figsize=(14, 3.2))
    for ax, (key, label) in zip(axes, panels):
        ax.plot(wall_s, [float(r[key]) for r in rows], "o-")
        for r, x in zip(rows, wall_s):
            ax.annotate(r["run"], (x, float(r[key])), fontsize=7)
        ax.set_xlabel("wall time, 2 ranks [s]")
        ax.set_ylabel(label)
    fig.suptitle("2 km, S = 1.0 with damage: headline numbers against wall time "
                 "(extrinsic insertion, the case study's numerics)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "case-study-accuracy.png"), dpi=120)


if __name__ == "__main__":
    if sys.argv[1] == "--figures":
        figures(sys.argv[2], sys.argv[3])
    else:
        row(*sys.argv[1:6])
