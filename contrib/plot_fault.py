#!/usr/bin/python3
"""Plots of a fracas run's main fault (numpy and matplotlib from Debian).

plot_fault.py OUTPUT_DIR [--reference DIR]
  fault_slip_rate_xt.png   slip rate in the x-t plane (fault/slip_rate_xt.csv)
  fault_rupture_time.png   rupture times t_peak_strength and t_slip_rate, and final slip,
                           with the SEM2DPACK reference of TPV3-2D if --reference is given
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load(path):
    """A CSV with '#' comment lines and a header row, as a dict of arrays."""
    with open(path) as f:
        rows = [line.strip().split(",") for line in f if line.strip() and not line.startswith("#")]
    header, data = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    return {name: data[:, k] for k, name in enumerate(header)}


def plot_xt(out):
    d = load(os.path.join(out, "fault", "slip_rate_xt.csv"))
    times, xs = np.unique(d["t"]), np.unique(d["x"])
    field = np.full((len(times), len(xs)), np.nan)
    ti = np.searchsorted(times, d["t"])
    xi = np.searchsorted(xs, d["x"])
    field[ti, xi] = d["slip_rate"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    mesh = ax.pcolormesh(xs / 1e3, times, field, shading="auto", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="slip rate [m/s]")
    ax.set_xlabel("x [km]")
    ax.set_ylabel("t [s]")
    ax.set_title("Slip rate on the fault")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fault_slip_rate_xt.png"), dpi=120)


def plot_rupture(out, reference):
    t = load(os.path.join(out, "fault", "rupture_time.csv"))
    s = load(os.path.join(out, "fault", "final_slip.csv"))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(t["x"] / 1e3, t["t_peak_strength"], ".", ms=2, label="fracas t_peak_strength")
    a1.plot(t["x"] / 1e3, t["t_slip_rate"], ".", ms=2, label="fracas t_slip_rate")
    a2.plot(s["x"] / 1e3, s["slip"], ".", ms=2, label="fracas")
    if reference:
        r = load(os.path.join(reference, "rupture_time.csv"))
        f = load(os.path.join(reference, "final_slip.csv"))
        for sign in (1, -1):
            a1.plot(sign * r["x_m"] / 1e3, r["t_tau_s"], "k-", lw=0.8, label="SEM2DPACK" if sign > 0 else None)
            a2.plot(sign * f["x_m"] / 1e3, f["slip_m"], "k-", lw=0.8, label="SEM2DPACK" if sign > 0 else None)
    a1.set_ylabel("rupture time [s]")
    a2.set_ylabel("final slip [m]")
    a2.set_xlabel("x [km]")
    a1.legend(fontsize=8)
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fault_rupture_time.png"), dpi=120)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--reference")
    a = p.parse_args()
    plot_xt(a.output)
    plot_rupture(a.output, a.reference)
    print(f"wrote {a.output}/fault_slip_rate_xt.png and {a.output}/fault_rupture_time.png")


if __name__ == "__main__":
    main()
