#!/usr/bin/python3
"""The paper's case study from one command: run the scenes, then draw the figures.

  case_study.py run OUTPUT [--depths 2:10] [--S 1.0,0.7] [--damage both|yes|no]
                [--ranks 2] [--build build] [--set "Section/key=value" ...]
                [--no-stations] [--no-energy]
      runs prm/case-study/z<d>km-S<S>-<damage|no-damage>.prm into
      OUTPUT/<scene>/ with the postprocessors the figures read (fault,
      energy budget, near-field stations, and for the damage scenes
      fractures and fracture statistics). Resumable: a finished scene
      (OUTPUT/<scene>/done.txt) is skipped, an interrupted one continues from
      its newest checkpoint (one every 10 minutes of wall time). One progress
      line per scene: scene, wall time, ETA for the study. Each scene's log
      is OUTPUT/<scene>/log.txt; OUTPUT/scenes.csv gets a row per finished
      scene (cells, steps, wall time, fracture count).
  case_study.py figures OUTPUT
      draws into OUTPUT/figures/ (PNG and PDF, the numbers in a CSV beside
      each) every figure whose scenes have run; figures/README.txt lists
      what was drawn and what was left out for want of which scene.

The near-field stations: a line at y = -0.5 R_0 from x = 0 to 40 R_0 every
R_0, and x = 12.4 R_0 (the paper's station) at y = -0.5, -1 and -2 R_0, with
the fault-normal velocity and acceleration at 200 Hz (Sampling interval
0.005 s). numpy and matplotlib from Debian.
"""
import argparse
import csv
import glob
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import damage_zone_width  # noqa: E402
import energy_budget  # noqa: E402
import paper_analyses  # noqa: E402
import rupture_velocity  # noqa: E402

STATION_LINES = "0, -0.5, 40, -0.5, 1"
STATION_POINTS = "12.4, -0.5; 12.4, -1; 12.4, -2"
SAMPLING = 0.005  # s: 200 Hz, for the 0.1-100 Hz band


# --- the study's scenes -------------------------------------------------------

def scene_names(depths, s_values, damage):
    kinds = {"both": (True, False), "yes": (True,), "no": (False,)}[damage]
    return [f"z{d}km-S{s}-{'damage' if k else 'no-damage'}" for d in depths for s in s_values for k in kinds]


def parse_depths(text):
    if ":" in text:
        a, b = (int(v) for v in text.split(":"))
        return list(range(a, b + 1))
    return [int(v) for v in text.split(",")]


# The scene whose bulk stress the potential-failure figure reads (VTU every
# 10th output step: t = 0, 20, 40 R_0 / c_s; the figure takes 40, when the
# fronts are near 30 R_0).
SNAPSHOT_SCENE = "z2km-S1.0-no-damage"
SNAPSHOT_TIME = 40  # R_0 / c_s


def postprocessor_sets(damaged, stations, energy, snapshots=False):
    names = ["fault"] + (["energy budget"] if energy else []) + (["stations"] if stations else [])
    names += ["fractures", "fracture statistics"] if damaged else []
    names += ["visualization"] if snapshots else []
    sets = [f"Postprocessors/List of postprocessors={', '.join(names)}"]
    if snapshots:
        sets += ["Postprocessors/visualization/Every n output steps=10"]
    if stations:
        sets += [f"Postprocessors/stations/Lines={STATION_LINES}",
                 f"Postprocessors/stations/Points={STATION_POINTS}",
                 "Postprocessors/stations/Record acceleration=true",
                 f"Postprocessors/stations/Sampling interval={SAMPLING}"]
    return sets


def newest_checkpoint(directory):
    files = sorted(glob.glob(os.path.join(directory, "checkpoints", "checkpoint-*.h5")))
    return files[-1] if files else None


def command(a, scene, out):
    prm = os.path.join(HERE, "..", "prm", "case-study", scene + ".prm")
    cmd = (["mpirun", "-np", str(a.ranks)] if a.ranks > 1 else []) + [os.path.join(a.build, "fracas"), prm]
    sets = postprocessor_sets("no-damage" not in scene, not a.no_stations, not a.no_energy,
                              snapshots=scene == SNAPSHOT_SCENE)
    sets += ["Checkpoint/Wall time interval=600"] + a.set
    for s in sets:
        cmd += ["--set", s]
    cmd += ["--output", out]
    checkpoint = newest_checkpoint(out)
    return cmd + (["--restart", checkpoint] if checkpoint else [])


def log_figures(log_text):
    """cells, steps, wall [s] and R_0, c_s, c_p [SI] from a run's log."""
    def grab(pattern, cast=float):
        m = re.search(pattern, log_text, re.M)
        return cast(m.group(1)) if m else math.nan
    stress = re.search(r"^Initial stress: sigma_xx0 = (\S+) MPa, sigma_yy0 = (\S+) MPa, sigma_xy0 = (\S+) MPa",
                       log_text, re.M)
    # R_0 from the scene constants (6 digits) if printed, else the depth model's line (4).
    r0 = grab(r"^Scene constants: .*\bR0 = ([0-9.e+-]+)")
    return {"cells": grab(r"Distributed: \d+ rank\(s\), (\d+) cells", int),
            "steps": grab(r"^Done: (\d+) steps", int),
            "r0": r0 if math.isfinite(r0) else grab(r"R_0 = ([0-9.e+-]+) m, L_c"),
            "sigma0": [float(v) * 1e6 for v in stress.groups()] if stress else [math.nan] * 3,
            "cs": grab(r"c_s = ([0-9.e+-]+) m/s"),
            "cp": grab(r"c_p = ([0-9.e+-]+) m/s")}


def count_fractures(out):
    path = os.path.join(out, "fractures.csv")
    if not os.path.exists(path):
        return ""
    with open(path) as f:
        return sum(1 for r in csv.DictReader(f) if float(r["D"]) >= 0.01)


def run_scene(a, scene, out):
    os.makedirs(out, exist_ok=True)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    start = time.time()
    with open(os.path.join(out, "log.txt"), "a") as log:
        status = subprocess.call(command(a, scene, out), stdout=log, stderr=subprocess.STDOUT, env=env)
    wall = time.time() - start
    if status != 0:
        sys.exit(f"case_study: {scene} failed (exit {status}); see {out}/log.txt. Run again to continue it.")
    info = log_figures(open(os.path.join(out, "log.txt")).read())
    with open(os.path.join(out, "done.txt"), "w") as f:
        f.write(f"wall_s={wall:.1f}\n")
    row = [scene, info["cells"], info["steps"], f"{wall:.1f}", count_fractures(out)]
    table = os.path.join(a.output, "scenes.csv")
    new = not os.path.exists(table)
    with open(table, "a") as f:
        if new:
            f.write("scene,cells,steps,wall_s,fractures\n")
        f.write(",".join(str(v) for v in row) + "\n")
    return wall


def run(a):
    scenes = scene_names(parse_depths(a.depths), a.S.split(","), a.damage)
    walls = []
    for k, scene in enumerate(scenes, 1):
        out = os.path.join(a.output, scene)
        if os.path.exists(os.path.join(out, "done.txt")):
            print(f"[{k}/{len(scenes)}] {scene}: done before, skipped", flush=True)
            continue
        walls.append(run_scene(a, scene, out))
        left = len(scenes) - k
        eta = left * sum(walls) / len(walls)
        print(f"[{k}/{len(scenes)}] {scene}: {walls[-1]:.0f} s wall; study ETA {eta:.0f} s ({left} left)",
              flush=True)


# --- figures ------------------------------------------------------------------

class Figures:
    """Draws each figure it can; remembers what it drew and what it could not."""

    def __init__(self, output):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        self.plt = plt
        self.output = output
        self.directory = os.path.join(output, "figures")
        os.makedirs(self.directory, exist_ok=True)
        self.drawn, self.missing = [], []
        self.scenes = sorted(d for d in os.listdir(output)
                             if os.path.exists(os.path.join(output, d, "done.txt")))
        self.info = {s: log_figures(open(os.path.join(output, s, "log.txt")).read()) for s in self.scenes}

    def path(self, scene, *parts):
        return os.path.join(self.output, scene, *parts)

    def s1_damage_cases(self, figure):
        """The S = 1.0 damage scenes by depth, or [] and the figure marked as
        not drawn."""
        cases = self.depths("1.0")
        if not cases:
            self.skip(figure, "no S = 1.0 damage scene has run")
        return cases

    def depths(self, s_value="1.0", kind="damage"):
        found = [(int(m.group(1)), s) for s in self.scenes
                 for m in [re.match(rf"z(\d+)km-S{re.escape(s_value)}-{kind}$", s)] if m]
        return sorted(found)

    def save(self, fig, name, header, rows):
        for ext in ("png", "pdf"):
            fig.savefig(os.path.join(self.directory, f"{name}.{ext}"), dpi=110, bbox_inches="tight")
        self.plt.close(fig)
        with open(os.path.join(self.directory, f"{name}.csv"), "w") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(header)
            w.writerows(rows)
        self.drawn.append(name)

    def skip(self, name, why):
        self.missing.append((name, why))

    def write_readme(self):
        with open(os.path.join(self.directory, "README.txt"), "w") as f:
            f.write("Figures drawn by contrib/case_study.py figures (PNG, PDF, CSV each):\n")
            for n in self.drawn:
                f.write(f"  {n}\n")
            f.write("Not drawn:\n")
            for n, why in self.missing:
                f.write(f"  {n}: {why}\n")


def fracture_networks(F):
    cases = F.depths("1.0") + F.depths("0.7")
    if not cases:
        return F.skip("fracture_networks", "no damage scene has run")
    fig, axes = F.plt.subplots(len(cases), 1, figsize=(12, 2.2 * len(cases)), squeeze=False)
    colours = {"tensile": "tab:red", "shear": "tab:blue", "mixed": "0.6"}
    rows = []
    for ax, (depth, scene) in zip(axes[:, 0], cases):
        r0 = F.info[scene]["r0"]
        seg, d_t = paper_analyses.read_fractures(F.path(scene))
        counts = {}
        for name, colour in colours.items():
            pick = [i for i, v in enumerate(d_t) if paper_analyses.fracture_type(v) == name]
            counts[name] = len(pick)
            for i in pick:
                ax.plot(seg[i, [0, 2]] / r0, seg[i, [1, 3]] / r0, color=colour, lw=0.5)
        ax.set_aspect("equal")
        ax.set_title(f"{scene}: {len(d_t)} fractures (D >= 0.01)", fontsize=8)
        ax.set_ylabel("y / R_0")
        rows.append([scene, depth, len(d_t), counts["tensile"], counts["shear"], counts["mixed"]])
    axes[-1, 0].set_xlabel("x / R_0")
    F.save(fig, "fracture_networks", ["scene", "depth_km", "fractures", "tensile", "shear", "mixed"], rows)


def type_fractions(F):
    cases = F.s1_damage_cases("type_fractions")
    if not cases:
        return
    rows = []
    for depth, scene in cases:
        seg, d_t = paper_analyses.read_fractures(F.path(scene))
        lengths = [math.hypot(s[2] - s[0], s[3] - s[1]) for s in seg]
        total = sum(lengths) or math.nan
        share = {n: sum(l for l, v in zip(lengths, d_t) if paper_analyses.fracture_type(v) == n) / total
                 for n in ("tensile", "shear", "mixed")}
        rows.append([depth, share["tensile"], share["shear"], share["mixed"]])
    fig, ax = F.plt.subplots(figsize=(5, 3.5))
    for k, (name, colour) in enumerate((("tensile", "tab:red"), ("shear", "tab:blue"), ("mixed", "0.5"))):
        ax.plot([r[0] for r in rows], [r[1 + k] for r in rows], "o-", color=colour, label=name)
    ax.set_xlabel("depth [km]")
    ax.set_ylabel("fraction of trace length")
    ax.legend()
    F.save(fig, "type_fractions", ["depth_km", "tensile", "shear", "mixed"], rows)


def fracture_density(F):
    cases = F.s1_damage_cases("fracture_density")
    if not cases:
        return
    maps = {}
    for depth, scene in cases:
        seg, _ = paper_analyses.read_fractures(F.path(scene))
        seg = seg / F.info[scene]["r0"]
        maps[depth] = paper_analyses.fracture_density(seg, 0.2, (-40, 40), (-4, 4))
    reference = max(cases)[0]
    norm = maps[reference][2].max() or math.nan
    fig, axes = F.plt.subplots(len(cases), 1, figsize=(12, 1.6 * len(cases)), squeeze=False)
    rows = []
    for ax, (depth, _) in zip(axes[:, 0], cases):
        xe, ye, p21 = maps[depth]
        image = ax.pcolormesh(xe, ye, p21 / norm, vmin=0, vmax=1, cmap="viridis", rasterized=True)
        ax.set_aspect("equal")
        ax.set_title(f"{depth} km: P21 / max at {reference} km", fontsize=8)
        damaged = p21[p21 > 0]
        rows.append([depth, p21.max() / norm, (damaged.mean() / norm) if damaged.size else 0.0])
    fig.colorbar(image, ax=axes[:, 0].tolist(), shrink=0.6)
    F.save(fig, "fracture_density", ["depth_km", "P21_max_normalised", "P21_mean_over_damaged_cells_normalised"],
           rows)


def rose_diagrams(F):
    cases = F.s1_damage_cases("rose_diagrams")
    if not cases:
        return
    import numpy as np
    fig, axes = F.plt.subplots(1, len(cases), subplot_kw={"projection": "polar"},
                               figsize=(3 * len(cases), 3), squeeze=False)
    rows = []
    for ax, (depth, scene) in zip(axes[0], cases):
        seg, d_t = paper_analyses.read_fractures(F.path(scene))
        edges, result = paper_analyses.rose(seg, d_t, bins=18)
        centres = np.radians(0.5 * (edges[:-1] + edges[1:]))
        bottom = np.zeros(len(centres))
        for name, colour in (("tensile", "tab:red"), ("shear", "tab:blue"), ("mixed", "0.6")):
            ax.bar(centres, result[name], width=np.radians(10), bottom=bottom, color=colour)
            bottom += result[name]
        planes = potential_planes(F.info[scene])
        top = max(bottom.max(), 1e-9)
        for angle, style in zip(planes, ("r--", "b:", "b:")):
            ax.plot([math.radians(angle)] * 2, [0, top], style, lw=1)
        ax.set_thetamax(180)
        ax.set_title(f"{depth} km (dashed: sigma_1, dotted: Mohr-Coulomb planes)", fontsize=6)
        for k in range(len(centres)):
            rows.append([depth, edges[k], edges[k + 1], result["tensile"][k], result["shear"][k], result["mixed"][k],
                         *planes])
    F.save(fig, "rose_diagrams", ["depth_km", "angle_min_deg", "angle_max_deg", "tensile", "shear", "mixed",
                                  "sigma1_deg", "mohr_coulomb_plane_1_deg", "mohr_coulomb_plane_2_deg"], rows)


def potential_planes(info, static_friction=0.6):
    """The potential planes of the initial stress, in degrees from the fault
    (0-180, the rose's convention): the sigma_1 direction (a tensile crack
    opens along it) and the two Mohr-Coulomb planes at sigma_1 +- (45 -
    phi / 2), tan(phi) = f_s."""
    sxx, syy, sxy = info["sigma0"]
    sigma1 = math.degrees(0.5 * math.atan2(2 * sxy, sxx - syy)) + 90  # the most compressive axis
    half = 45 - 0.5 * math.degrees(math.atan(static_friction))
    return [a % 180 for a in (sigma1, sigma1 - half, sigma1 + half)]


def rayleigh_speed(cs, cp):
    """The Rayleigh wave speed [m/s] (the root of the Rayleigh equation)."""
    k = (cs / cp) ** 2
    lo, hi = 0.5, 1.0
    for _ in range(100):
        x = 0.5 * (lo + hi)  # c / c_s
        c2 = x * x
        f = (2 - c2) ** 2 - 4 * math.sqrt(max(1 - c2, 0)) * math.sqrt(max(1 - c2 * k, 0))
        lo, hi = (lo, x) if f > 0 else (x, hi)
    return 0.5 * (lo + hi) * cs


def slip_rate_xt(F):
    cases = [s for s in ("z2km-S1.0-no-damage", "z2km-S1.0-damage", "z2km-S0.7-no-damage", "z2km-S0.7-damage")
             if s in F.scenes]
    if not cases:
        return F.skip("slip_rate_xt", "no 2 km scene has run")
    import numpy as np
    fig, axes = F.plt.subplots(1, len(cases), figsize=(4 * len(cases), 4), squeeze=False)
    rows = []
    for ax, scene in zip(axes[0], cases):
        info = F.info[scene]
        r0, cs, cp = info["r0"], info["cs"], info["cp"]
        t, x, v = np.loadtxt(F.path(scene, "fault", "slip_rate_xt.csv"), delimiter=",", skiprows=1, unpack=True)
        times, xs = np.unique(t), np.unique(x)
        field = np.full((len(times), len(xs)), np.nan)
        field[np.searchsorted(times, t), np.searchsorted(xs, x)] = v
        ax.pcolormesh(xs / r0, times * cs / r0, np.log10(np.maximum(field, 1e-3)), vmin=-3, vmax=1, cmap="magma",
                      rasterized=True)
        cr = rayleigh_speed(cs, cp)
        times_x = rupture_velocity.read_times(F.path(scene), "t_slip_rate")
        # The wave-speed slopes from the front at x = 3 R_0 (out of the
        # nucleation patch), to the end of the fault data.
        anchor = min(((x, t) for x, t in times_x if x >= 3 * r0 and math.isfinite(t)), default=None)
        x_end, t_top = xs.max() / r0, times.max() * cs / r0
        if anchor:
            xa, ta = anchor[0] / r0, anchor[1] * cs / r0
            for speed, name in ((cs, "c_s"), (cr, "c_R"), (cp, "c_p")):
                x_out = min(x_end, xa + (t_top - ta) * speed / cs)  # where it leaves the plot
                t_out = ta + (x_out - xa) * cs / speed
                ax.plot([xa, x_out], [ta, t_out], "w--", lw=0.7)
                ax.text(x_out, t_out, name, color="w", fontsize=7, ha="right", va="top")
        prof, _ = rupture_velocity.side_profile(times_x, 1, r0, 0.5)
        tr = rupture_velocity.transition(prof, cs, 3 * r0, 2 * r0)
        if math.isfinite(tr):
            ax.axvline(tr / r0, color="c", lw=0.8)
        ax.set_xlim(0, x_end)
        ax.set_ylim(0, t_top)
        ax.set_title(f"{scene}\ntransition {tr / r0:.1f} R_0" if math.isfinite(tr) else f"{scene}\nno transition",
                     fontsize=8)
        ax.set_xlabel("x / R_0")
        rows.append([scene, tr / r0, cr / cs])
    axes[0, 0].set_ylabel("t c_s / R_0")
    F.save(fig, "slip_rate_xt", ["scene", "transition_right_R0", "c_R_over_c_s"], rows)


def rupture_speed(F):
    cases = [s for s in F.scenes if s.startswith("z2km-")]
    if not cases:
        return F.skip("rupture_velocity", "no 2 km scene has run")
    fig, ax = F.plt.subplots(figsize=(7, 4))
    rows = []
    for scene in cases:
        info = F.info[scene]
        prof, _ = rupture_velocity.side_profile(rupture_velocity.read_times(F.path(scene), "t_slip_rate"), 1,
                                                info["r0"], 0.5)
        finite = [(x / info["r0"], min(v / info["cs"], 2.0)) for x, v, _ in prof if math.isfinite(v)]
        ax.plot([p[0] for p in finite], [p[1] for p in finite], label=scene, lw=0.8)
        rows += [[scene, x, v] for x, v in finite]
    info = F.info[cases[0]]
    cr = rayleigh_speed(info["cs"], info["cp"]) / info["cs"]
    ax.axhspan(cr, 1.0, color="0.85", label="forbidden c_R < v < c_s")
    ax.axhline(info["cp"] / info["cs"], color="k", ls=":", lw=0.7)
    ax.set_xlabel("x / R_0")
    ax.set_ylabel("v_r / c_s (capped at 2)")
    ax.legend(fontsize=7)
    F.save(fig, "rupture_velocity", ["scene", "x_R0", "speed_over_cs"], rows)


def transition_against_depth(F):
    """Every scene's supershear transition (per side; the first x >= 3 R_0
    from which the speed stays above c_s over 2 R_0, 1 R_0 fits) and its
    median rupture speed over 10 <= |x| < 20 R_0 (the median: a fit across
    the transition's kink gives a few huge speeds), against depth."""
    found = [(int(m.group(1)), m.group(2), m.group(3) == "damage", s) for s in F.scenes
             for m in [re.match(r"z(\d+)km-S([0-9.]+)-(damage|no-damage)$", s)] if m]
    if not found:
        return F.skip("transition_against_depth", "no case-study scene has run")
    import numpy as np
    rows = []
    for depth, ratio, damaged, scene in sorted(found):
        info = F.info[scene]
        r0, cs = info["r0"], info["cs"]
        times = rupture_velocity.read_times(F.path(scene), "t_slip_rate")
        row = [scene, depth, ratio, int(damaged)]
        speeds = []
        for sign in (1, -1):
            prof, _ = rupture_velocity.side_profile(times, sign, r0, 0.5)
            row.append(rupture_velocity.transition(prof, cs, 3 * r0, 2 * r0) / r0)
            within = [v for x, v, _ in prof if 10 * r0 <= x < 20 * r0 and math.isfinite(v)]
            speeds.append(float(np.median(within)) / cs if within else math.nan)
        rows.append(row + speeds)
    fig, (ax1, ax2) = F.plt.subplots(1, 2, figsize=(10, 3.8))
    for ratio, damaged, style in (("1.0", 0, "o-"), ("1.0", 1, "o--"), ("0.7", 0, "s-"), ("0.7", 1, "s--")):
        group = [r for r in rows if r[2] == ratio and r[3] == damaged]
        label = f"S = {ratio}, {'damage' if damaged else 'no damage'}"
        ax1.plot([r[1] for r in group], [0.5 * (r[4] + r[5]) for r in group], style, label=label)
        ax2.plot([r[1] for r in group], [0.5 * (r[6] + r[7]) for r in group], style, label=label)
    ax1.set_xlabel("depth [km]")
    ax1.set_ylabel("transition x / R_0 (mean of the sides)")
    ax2.set_xlabel("depth [km]")
    ax2.set_ylabel("median rupture speed 10-20 R_0 / c_s")
    ax1.legend(fontsize=7)
    F.save(fig, "transition_against_depth",
           ["scene", "depth_km", "S", "damage", "transition_right_R0", "transition_left_R0",
            "speed_10_20_right_over_cs", "speed_10_20_left_over_cs"], rows)


def energy_ratio(F):
    cases = F.depths("1.0")
    have = [(d, s) for d, s in cases if os.path.exists(F.path(s, "energy.csv"))]
    if not have:
        return F.skip("energy_ratio", "no S = 1.0 damage scene with energy.csv")
    fig, (ax1, ax2) = F.plt.subplots(1, 2, figsize=(10, 4))
    rows = []
    for depth, scene in have:
        r0 = F.info[scene]["r0"]
        budget = energy_budget.read(F.path(scene))
        pts = [(r["L"] / r0, r["EG_off"] / r["EG_on"]) for r in budget if r["EG_on"] > 0]
        ax1.plot([p[0] for p in pts], [p[1] for p in pts], label=f"{depth} km")
        twin = scene.replace("-damage", "-no-damage")
        eta = energy_budget.efficiency(budget[-1])
        eta_twin = (energy_budget.efficiency(energy_budget.read(F.path(twin))[-1])
                    if os.path.exists(F.path(twin, "energy.csv")) else math.nan)
        rows.append([depth, pts[-1][1] if pts else math.nan, eta, eta_twin, 1 - eta / eta_twin])
    ax1.set_xlabel("ruptured length L / R_0")
    ax1.set_ylabel("E_G^off / E_G^on")
    ax1.legend(fontsize=7)
    ax2.plot([r[0] for r in rows], [r[2] for r in rows], "o-", label="eta_r with damage")
    ax2.plot([r[0] for r in rows], [r[3] for r in rows], "s--", label="eta_r without")
    ax2.set_xlabel("depth [km]")
    ax2.set_ylabel("eta_r at the end")
    ax2.legend(fontsize=7)
    F.save(fig, "energy_ratio", ["depth_km", "EG_off_over_EG_on_end", "eta_r_damage", "eta_r_no_damage",
                                 "delta_eta_r"], rows)


def damage_zone(F):
    cases = F.s1_damage_cases("damage_zone_width")
    if not cases:
        return
    rows = []
    for depth, scene in cases:
        points = damage_zone_width.midpoints(F.path(scene), 0.01, F.info[scene]["r0"])
        row = [depth]
        for station in (5, 10, 20):
            row.append(damage_zone_width.envelope(points, 1, station - 0.25, 0.5, -1))
            mean, error, _, _, _ = damage_zone_width.along_fault_width(points, station - 2.5, station + 2.5)
            row += [mean, error]
        rows.append(row)
    fig, ax = F.plt.subplots(figsize=(5, 3.5))
    for k, station in enumerate((5, 10, 20)):
        ax.errorbar([r[0] for r in rows], [r[2 + 3 * k] for r in rows], yerr=[r[3 + 3 * k] for r in rows],
                    fmt="o-", label=f"x = {station} R_0 (mean over +-2.5 R_0)")
        ax.plot([r[0] for r in rows], [r[1 + 3 * k] for r in rows], "x", color=f"C{k}")
    ax.set_xlabel("depth [km]")
    ax.set_ylabel("damage-zone width / R_0 (extensional side)")
    ax.legend(fontsize=7)
    header = ["depth_km"]
    for station in (5, 10, 20):
        header += [f"single_column_x{station}_R0", f"mean_x{station}_R0", f"error_x{station}_R0"]
    F.save(fig, "damage_zone_width", header, rows)


def near_field_spectra(F):
    cases = [s for s in ("z2km-S1.0-damage", "z2km-S1.0-no-damage") if os.path.exists(F.path(s, "stations"))]
    if not cases:
        return F.skip("near_field_spectra", "no 2 km S = 1.0 scene with stations")
    import numpy as np
    fig, (ax1, ax2) = F.plt.subplots(1, 2, figsize=(10, 4))
    rows = []
    for scene in cases:
        r0, cp = F.info[scene]["r0"], F.info[scene]["cp"]
        data = np.genfromtxt(F.path(scene, "stations", "stations.csv"), delimiter=",", names=True)
        for station in np.unique(data["station"]).astype(int):
            rec = data[data["station"] == station]
            x, y = rec["x"][0] / r0, rec["y"][0] / r0
            if abs(y + 0.5) > 0.01:  # (the stations sit at the nearest node)
                continue
            arrival = math.hypot(x, y) * r0 / cp  # the first (P) arrival from the hypocentre
            f, amp = paper_analyses.amplitude_spectrum(rec["t"], rec["ay"], t_start=arrival)
            fc = paper_analyses.critical_frequency(f, amp, (0.2, 2.0), f_max=100.0)
            rows.append([scene, x, y, fc])
            if abs(x - 12.4) < 0.01:
                ax2.loglog(f[1:], amp[1:], label=scene, lw=0.7)
        line = [r for r in rows if r[0] == scene]
        ax1.plot([r[1] for r in line], [r[3] for r in line], "o-", label=scene)
    ax1.set_xlabel("x / R_0 (y = -0.5 R_0)")
    ax1.set_ylabel("f_crit [Hz]")
    ax1.legend(fontsize=7)
    ax2.set_xlabel("f [Hz]")
    ax2.set_ylabel("|A_y| [m/s] at x = 12.4 R_0")
    ax2.legend(fontsize=7)
    F.save(fig, "near_field_spectra", ["scene", "x_R0", "y_R0", "f_crit_Hz"], rows)


def energy_against_depth(F):
    """D_c^eff and Delta eta_r = 1 - eta_r / eta_r^twin at the end, per depth (S = 1.0)."""
    have = [(d, s) for d, s in F.depths("1.0") if os.path.exists(F.path(s, "energy.csv"))]
    if not have:
        return F.skip("energy_against_depth", "no S = 1.0 damage scene with energy.csv")
    rows = []
    for depth, scene in have:
        end = energy_budget.read(F.path(scene))[-1]
        twin = F.path(scene.replace("-damage", "-no-damage"))
        eta_twin = (energy_budget.efficiency(energy_budget.read(twin)[-1])
                    if os.path.exists(os.path.join(twin, "energy.csv")) else math.nan)
        rows.append([depth, end["Dc_eff"], 1 - energy_budget.efficiency(end) / eta_twin])
    fig, (ax1, ax2) = F.plt.subplots(1, 2, figsize=(9, 3.5))
    ax1.plot([r[0] for r in rows], [r[1] for r in rows], "o-")
    ax1.set_xlabel("depth [km]")
    ax1.set_ylabel("D_c^eff [m]")
    ax2.plot([r[0] for r in rows], [r[2] for r in rows], "o-")
    ax2.set_xlabel("depth [km]")
    ax2.set_ylabel("Delta eta_r = 1 - eta_r / eta_r^no damage")
    F.save(fig, "energy_against_depth", ["depth_km", "Dc_eff_m", "delta_eta_r"], rows)


def stacked_budget(F):
    """The paper's Figure 16 layout: every term of the budget, numerical ones
    included, as a share of -(Delta W + E_S0^0), against the ruptured length."""
    scene = "z2km-S1.0-damage"
    if not os.path.exists(F.path(scene, "energy.csv")):
        return F.skip("stacked_budget", f"{scene} with energy.csv has not run")
    r0 = F.info[scene]["r0"]
    used = [r for r in energy_budget.read(F.path(scene)) if r["L"] > 0 and -(r["dW"] + r["ES0"]) > 0]
    if not used:
        return F.skip("stacked_budget", f"{scene}: no rupture inside V_0")
    fig, ax = F.plt.subplots(figsize=(8, 4))
    length = [r["L"] / r0 for r in used]
    bottom = [0.0] * len(used)
    rows = [[L] for L in length]
    for key, label in energy_budget.STACK:
        share = [r.get(key, 0.0) / -(r["dW"] + r["ES0"]) for r in used]
        top = [b + x for b, x in zip(bottom, share)]
        ax.fill_between(length, bottom, top, label=label)
        bottom = top
        for row, x in zip(rows, share):
            row.append(x)
    ax.plot(length, bottom, "k-", lw=0.8, label="sum (1 = balance)")
    ax.set_xlabel("ruptured length L / R_0")
    ax.set_ylabel("share of -(Delta W + E_S0^0)")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    F.save(fig, "stacked_budget", ["L_R0"] + [k for k, _ in energy_budget.STACK], rows)


def station_records(F, scene):
    import numpy as np
    data = np.genfromtxt(F.path(scene, "stations", "stations.csv"), delimiter=",", names=True)
    r0 = F.info[scene]["r0"]
    return {int(k): data[data["station"] == k] for k in np.unique(data["station"])}, r0


def record_section(F):
    """Fault-normal acceleration at x = 12.4 R_0, y = -0.5, -1, -2 R_0, and the
    spectrogram at y = -0.5 R_0 (normalised by its maximum over time per
    frequency, as the paper's Figure 12)."""
    scene = "z2km-S1.0-damage"
    if not os.path.exists(F.path(scene, "stations", "stations.csv")):
        return F.skip("record_section", f"{scene} with stations has not run")
    import numpy as np
    records, r0 = station_records(F, scene)
    chosen = sorted((rec["y"][0] / r0, rec) for rec in records.values() if abs(rec["x"][0] / r0 - 12.4) < 0.01)
    if not chosen:
        return F.skip("record_section", "no station at x = 12.4 R_0")
    fig, (ax1, ax2) = F.plt.subplots(2, 1, figsize=(8, 6))
    rows = []
    for k, (y, rec) in enumerate(sorted(chosen, key=lambda c: -c[0])):
        peak = np.abs(rec["ay"]).max() or 1.0
        ax1.plot(rec["t"], rec["ay"] / peak + 2 * k, lw=0.6, label=f"y = {y:.1f} R_0 (peak {peak:.3g} m/s^2)")
        rows.append([y, peak])
    ax1.set_xlabel("t [s]")
    ax1.set_ylabel("a_y / peak (offset)")
    ax1.legend(fontsize=7)
    near = min(chosen, key=lambda c: abs(c[0] + 0.5))[1]
    dt = float(np.median(np.diff(near["t"])))
    width = max(16, int(round(0.5 / dt)))
    hop = max(1, width // 8)
    starts = list(range(0, len(near) - width, hop))
    if starts:
        window = paper_analyses.tukey(width, 0.5)
        power = np.array([np.abs(np.fft.rfft(near["ay"][i:i + width] * window)) for i in starts]).T
        power /= np.maximum(power.max(axis=1, keepdims=True), 1e-300)
        f = np.fft.rfftfreq(width, dt)
        ax2.pcolormesh(near["t"][starts] + 0.5 * width * dt, f, power, cmap="viridis", shading="auto", rasterized=True)
        ax2.set_yscale("symlog", linthresh=1.0)
        ax2.set_ylim(0.5, min(100.0, f[-1]))
    ax2.set_xlabel("t [s]")
    ax2.set_ylabel("f [Hz] (y = -0.5 R_0)")
    F.save(fig, "record_section", ["y_R0", "peak_acceleration_m_s2"], rows)


def high_frequency_with_distance(F):
    """The near-field radiation's high-frequency content against distance
    from the fault: at x = 12.4 R_0, y = -0.5, -1, -2 R_0, the RMS of the
    band-passed, Tukey-windowed amplitude spectrum (paper_analyses) of the
    fault-normal acceleration over 20-100 Hz and over 0.5-5 Hz, with damage
    and in the twin, and their ratios (the paper: enhanced up to ~2 R_0)."""
    pair = ("z2km-S1.0-damage", "z2km-S1.0-no-damage")
    if not all(os.path.exists(F.path(s, "stations", "stations.csv")) for s in pair):
        return F.skip("high_frequency_with_distance", "needs both 2 km S = 1.0 scenes with stations")
    import numpy as np

    def band_levels(scene):
        records, r0 = station_records(F, scene)
        cp = F.info[scene]["cp"]
        levels = {}
        for rec in records.values():
            x, y = rec["x"][0] / r0, rec["y"][0] / r0
            if abs(x - 12.4) > 0.01:
                continue
            f, amp = paper_analyses.amplitude_spectrum(rec["t"], rec["ay"], t_start=math.hypot(x, y) * r0 / cp)
            rms = [float(np.sqrt(np.mean(amp[(f >= lo) & (f <= hi)] ** 2))) for lo, hi in ((20, 100), (0.5, 5))]
            levels[round(y, 2)] = rms
        return levels

    damaged, twin = band_levels(pair[0]), band_levels(pair[1])
    rows = [[y, *damaged[y], *twin[y], damaged[y][0] / twin[y][0], damaged[y][1] / twin[y][1]]
            for y in sorted(damaged, reverse=True) if y in twin]
    fig, ax = F.plt.subplots(figsize=(5, 3.5))
    ax.semilogy([-r[0] for r in rows], [r[5] for r in rows], "o-", label="20-100 Hz")
    ax.semilogy([-r[0] for r in rows], [r[6] for r in rows], "s--", label="0.5-5 Hz")
    ax.axhline(1, color="k", lw=0.5)
    ax.set_xlabel("distance from the fault -y / R_0 (x = 12.4 R_0)")
    ax.set_ylabel("spectral level, damage / twin")
    ax.legend(fontsize=7)
    F.save(fig, "high_frequency_with_distance",
           ["y_R0", "hf_damage", "lf_damage", "hf_twin", "lf_twin", "hf_ratio", "lf_ratio"], rows)


def potential_failure_area(F):
    """The potential failure area of the elastic twin (2 km, S = 1.0) at
    t = SNAPSHOT_TIME R_0 / c_s: I_1 / I_1^init and d_MC / d_MC^init per cell (the
    initial stress plus the VTU's stress change; d_MC with C_II^p and f_s,
    contrib/potential_failure.py), under the damage run's fractures
    activated by then. CSV: per x band (+-1 R_0) the largest |y| where d_MC
    >= 1 or the largest principal stress reaches C_I^p, per side."""
    twin, damaged = SNAPSHOT_SCENE, SNAPSHOT_SCENE.replace("no-damage", "damage")
    if not glob.glob(F.path(twin, "vtu", "solution_*.vtu")):
        return F.skip("potential_failure", f"{twin} has no VTU snapshots (run it with this script's run)")
    import numpy as np
    import potential_failure
    info = F.info[twin]
    r0, cs = info["r0"], info["cs"]
    sxx0, syy0, sxy0 = info["sigma0"]
    chosen = min(potential_failure.snapshots(F.path(twin)), key=lambda s: abs(s[0] * cs / r0 - SNAPSHOT_TIME))
    time, centroid, ds = chosen
    sxx, syy, sxy = sxx0 + ds["stress_xx"], syy0 + ds["stress_yy"], sxy0 + ds["stress_xy"]
    scene_constants = re.search(r"CIIp = ([0-9.e+-]+)", open(F.path(twin, "log.txt")).read())
    cohesion, tensile, phi = float(scene_constants.group(1)) if scene_constants else 29.49e6, 8e6, math.atan(0.6)
    dmc = potential_failure.closeness_to_failure(sxx, syy, sxy, cohesion, phi)
    ratio_dmc = dmc / potential_failure.closeness_to_failure(sxx0, syy0, sxy0, cohesion, phi)
    ratio_i1 = (sxx + syy) / (sxx0 + syy0)
    x, y = centroid[:, 0] / r0, centroid[:, 1] / r0
    near = (np.abs(x) < 40) & (np.abs(y) < 5)
    failed = (dmc >= 1) | (potential_failure.largest_principal(sxx, syy, sxy) >= tensile)
    segments = []
    if os.path.exists(F.path(damaged, "fractures.csv")):
        with open(F.path(damaged, "fractures.csv")) as f:
            segments = [[(float(r["x0"]) / r0, float(r["y0"]) / r0), (float(r["x1"]) / r0, float(r["y1"]) / r0)]
                        for r in csv.DictReader(f) if float(r["D"]) >= 0.01 and float(r["t_activation"]) <= time]
    from matplotlib.collections import LineCollection
    fig, axes = F.plt.subplots(2, 1, figsize=(13, 4.5))
    for ax, field, label, limits in ((axes[0], ratio_i1, "I_1 / I_1^init", (0.5, 1.5)),
                                     (axes[1], ratio_dmc, "d_MC / d_MC^init", (0, 2.5))):
        image = ax.tripcolor(x[near], y[near], field[near], vmin=limits[0], vmax=limits[1], cmap="RdBu_r",
                             shading="gouraud", rasterized=True)
        ax.add_collection(LineCollection(segments, colors="k", linewidths=0.3))
        ax.set_aspect("equal")
        ax.set_xlim(-40, 40)
        ax.set_ylim(-5, 5)
        ax.set_ylabel("y / R_0")
        fig.colorbar(image, ax=ax, label=label, shrink=0.8)
    axes[0].set_title(f"{twin} at t = {time * cs / r0:.1f} R_0 / c_s; lines: {damaged}'s fractures by then "
                      f"({len(segments)})", fontsize=8)
    axes[1].set_xlabel("x / R_0")
    rows = []
    for station in (5, 10, 15, 20, 25, 30, 35):
        row = [station, time * cs / r0]
        for side in (1, -1):  # extensional (x y tau0 < 0), compressional
            m = failed & (np.abs(np.abs(x) - station) <= 1) & (np.sign(-x * y * sxy0) == side)
            row.append(float(np.abs(y[m]).max()) if m.any() else 0.0)
        rows.append(row)
    F.save(fig, "potential_failure", ["x_R0", "t_R0_over_cs", "reach_extensional_R0", "reach_compressional_R0"],
           rows)


def figures(a):
    F = Figures(a.output)
    for draw in (fracture_networks, type_fractions, fracture_density, rose_diagrams, damage_zone, slip_rate_xt,
                 rupture_speed, transition_against_depth, energy_ratio, energy_against_depth, stacked_budget, near_field_spectra,
                 record_section, high_frequency_with_distance, potential_failure_area):
        draw(F)
    F.write_readme()
    print(f"case_study: {len(F.drawn)} figures in {F.directory} ({', '.join(F.drawn)}); "
          f"{len(F.missing)} not drawn (figures/README.txt)")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("output")
    r.add_argument("--depths", default="2:10", help="A:B (every km) or a list, e.g. 2,6,10 [km]")
    r.add_argument("--S", default="1.0,0.7")
    r.add_argument("--damage", default="both", choices=("both", "yes", "no"))
    r.add_argument("--ranks", type=int, default=2)
    r.add_argument("--build", default="build")
    r.add_argument("--set", action="append", default=[], help="passed to every scene")
    r.add_argument("--no-stations", action="store_true")
    r.add_argument("--no-energy", action="store_true")
    f = sub.add_parser("figures")
    f.add_argument("output")
    a = p.parse_args()
    if a.command == "run":
        a.build = os.path.abspath(a.build)
        os.makedirs(a.output, exist_ok=True)
        run(a)
    else:
        figures(a)


if __name__ == "__main__":
    main()
