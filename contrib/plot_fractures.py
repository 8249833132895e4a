#!/usr/bin/python3
"""The off-fault fracture network of a run (numpy and matplotlib from Debian).

plot_fractures.py OUTPUT_DIR [--r0 R0] [--threshold 0.01]
  fracture_network.png  the traces of fractures.csv with D >= threshold,
                        tensile (D_T >= 0.9) red, shear (<= 0.1) blue, mixed
                        grey (the paper's Figure 6 colours); axes in R_0 if
                        --r0 [m] is given
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output")
    p.add_argument("--r0", type=float, default=1.0, help="length unit of the axes [m]")
    p.add_argument("--threshold", type=float, default=0.01)
    a = p.parse_args()
    with open(os.path.join(a.output, "fractures.csv")) as f:
        rows = [r for r in csv.DictReader(f) if float(r["D"]) >= a.threshold]
    groups = {"tensile": ([], "tab:red"), "shear": ([], "tab:blue"), "mixed": ([], "0.6")}
    for r in rows:
        dt = float(r["D_T"])
        name = "tensile" if dt >= 0.9 else ("shear" if dt <= 0.1 else "mixed")
        groups[name][0].append([(float(r["x0"]) / a.r0, float(r["y0"]) / a.r0),
                                (float(r["x1"]) / a.r0, float(r["y1"]) / a.r0)])
    fig, ax = plt.subplots(figsize=(12, 4))
    for name in ("mixed", "shear", "tensile"):
        segments, colour = groups[name]
        if segments:
            ax.add_collection(LineCollection(segments, colors=colour, linewidths=0.6,
                                             label=f"{name} ({len(segments)})"))
    ax.axhline(0, color="k", lw=1)
    ax.autoscale()
    ax.set_aspect("equal")
    unit = "R_0" if a.r0 != 1.0 else "m"
    ax.set_xlabel(f"x [{unit}]")
    ax.set_ylabel(f"y [{unit}]")
    ax.set_title(f"Off-fault fractures, D >= {a.threshold:g}")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.output, "fracture_network.png"), dpi=130)


if __name__ == "__main__":
    main()
