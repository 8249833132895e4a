#!/usr/bin/env python3
"""The paper's energy-budget analysis (Okubo et al. 2019, section 5, Figures
16-17) from two runs of the same scene with the `energy budget` postprocessor:
one with off-fault damage and its no-damage twin.

  energy_budget.py DAMAGE_OUTPUT TWIN_OUTPUT --r0 R0 [--out DIR]

Reads OUTPUT/energy.csv of each. Prints, at every output step of the damage
run (and the twin's row at the same time): the ruptured length L (of the
fault inside V_0) in R_0, the seismic efficiency of each
eta_r = (E_R + E_K) / (E_R + E_K + E_G^on + E_G^off), the reduction
Delta eta_r = 1 - eta_r^damage / eta_r^elastic, E_G^off / E_G^on and
D_c^eff; then `figure:` lines at the end, with the twin also taken when its
rupture first reached the damage run's final length (the paper compares
the runs at equal rupture length; a slower damage run is shorter at the
same time). Writes DIR/energy_budget.png: the
paper's Figure 16b style, each term of the damage run as a fraction of the
energy released -(Delta W + E_S0^0) against L / R_0 (stacked), and
E_G^off / E_G^on against L / R_0; and DIR/energy_budget.csv with the table.
"""
import argparse
import csv
import math
import os


def read(directory):
    with open(os.path.join(directory, "energy.csv")) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def efficiency(r):
    radiated = r["ER"] + r["EK"]
    total = radiated + r["EG_on"] + r["EG_off"]
    return radiated / total if total > 0 else math.nan


def at_time(rows, t):
    return min(rows, key=lambda r: abs(r["t"] - t))


def at_length(rows, length):
    """Each column when the rupture first reached @p length, interpolated
    linearly between the two output rows around it (None if it never did):
    the paper compares the runs at equal rupture length."""
    for before, after in zip(rows, rows[1:]):
        if before["L"] < length <= after["L"]:
            w = (length - before["L"]) / (after["L"] - before["L"])
            return {k: (1 - w) * before[k] + w * after[k] for k in after}
    return None


STACK = [("ER", "E_R radiated"), ("EK", "E_K kinetic"), ("EG_on", "E_G^on"), ("EG_off", "E_G^off"),
         ("EH_on", "E_H on the fault"), ("EH_off", "E_H off the fault"), ("E_viscous", "damping"),
         ("E_springs", "springs"), ("E_dashpot", "interface dashpots")]


def plot(table, rows, r0, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    used = [r for r in rows if r["L"] > 0 and -(r["dW"] + r["ES0"]) > 0]
    if not used:
        print("nothing to plot (no rupture inside V_0)")
        return
    length = [r["L"] / r0 for r in used]
    released = [-(r["dW"] + r["ES0"]) for r in used]
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 4.2), gridspec_kw={"width_ratios": [1.3, 1]})
    bottom = [0.0] * len(used)
    for key, label in STACK:
        share = [r.get(key, 0.0) / e for r, e in zip(used, released)]
        a.fill_between(length, bottom, [x + y for x, y in zip(bottom, share)], label=label, step=None)
        bottom = [x + y for x, y in zip(bottom, share)]
    a.plot(length, bottom, "k-", lw=0.8, label="sum (1 = balance)")
    a.set_xlabel("ruptured length L / R_0")
    a.set_ylabel("fraction of -(Delta W + E_S0^0)")
    a.set_ylim(0, 1.1)
    a.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    a.set_title("damage run: energy budget")
    b.plot([t["L_R0"] for t in table], [t["EG_off_over_EG_on"] for t in table], "o-")
    b.set_xlabel("ruptured length L / R_0")
    b.set_ylabel("E_G^off / E_G^on")
    b.set_title("off-fault against on-fault fracture energy")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("damage")
    parser.add_argument("twin")
    parser.add_argument("--r0", type=float, required=True, help="R_0 [m]")
    parser.add_argument("--out", default=".")
    args = parser.parse_args()
    damage, twin = read(args.damage), read(args.twin)
    table = []
    print(f"{'t [s]':>8} {'L/R0':>7} {'eta_D':>7} {'eta_C':>7} {'d_eta':>7} {'EGoff/EGon':>10} {'Dc_eff [m]':>10}")
    for r in damage:
        if r["L"] <= 0:
            continue
        c = at_time(twin, r["t"])
        eta_d, eta_c = efficiency(r), efficiency(c)
        row = {"t": r["t"], "L_R0": r["L"] / args.r0, "eta_damage": eta_d, "eta_elastic": eta_c,
               "delta_eta": 1 - eta_d / eta_c if eta_c > 0 else math.nan,
               "EG_off_over_EG_on": r["EG_off"] / r["EG_on"] if r["EG_on"] > 0 else math.nan,
               "Dc_eff": r["Dc_eff"], "rel_residual": r["rel_residual"]}
        table.append(row)
        print(f"{row['t']:8.3f} {row['L_R0']:7.2f} {eta_d:7.4f} {eta_c:7.4f} {row['delta_eta']:7.4f} "
              f"{row['EG_off_over_EG_on']:10.4f} {row['Dc_eff']:10.4g}")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "energy_budget.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(table[0].keys()) if table else ["t"])
        writer.writeheader()
        writer.writerows(table)
    if table:
        last = table[-1]
        print(f"figure: ruptured_length: {last['L_R0']:.3f} R_0")
        print(f"figure: eta_r_damage: {last['eta_damage']:.4f} -")
        print(f"figure: eta_r_no_damage: {last['eta_elastic']:.4f} -")
        print(f"figure: delta_eta_r: {last['delta_eta']:.4f} -")
        print(f"figure: EG_off_over_EG_on: {last['EG_off_over_EG_on']:.4f} -")
        print(f"figure: Dc_eff: {last['Dc_eff']:.5g} m")
        print(f"figure: largest_rel_residual: {max(abs(t['rel_residual']) for t in table):.3e} -")
        # At equal ruptured length (the runs differ in speed): each run when its
        # rupture first reached 0.95 of the shorter final length (before
        # either stops at the fault's end).
        length = 0.95 * min(damage[-1]["L"], twin[-1]["L"])
        d, c = at_length(damage, length), at_length(twin, length)
        if d is not None and c is not None:
            eta_d, eta_c = efficiency(d), efficiency(c)
            print(f"figure: equal_length: {length / args.r0:.2f} R_0 (damage run at t = {d['t']:.4g} s, "
                  f"twin at {c['t']:.4g} s)")
            print(f"figure: eta_r_at_equal_length: {eta_d:.4f} / {eta_c:.4f} - (damage / no damage)")
            print(f"figure: delta_eta_r_at_equal_length: {1 - eta_d / eta_c:.4f} -")
            print(f"figure: EG_off_over_EG_on_at_equal_length: {d['EG_off'] / d['EG_on']:.4f} -")
    plot(table, damage, args.r0, os.path.join(args.out, "energy_budget.png"))


if __name__ == "__main__":
    main()
