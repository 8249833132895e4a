#!/usr/bin/python3
"""The plot and figures of benchmarks/accuracy-vs-cost from its CSV.

summarize.py CSV REFERENCE_DIR RESULTS_DIR   (writes accuracy-vs-cost.png)
"""
import csv, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1])))
sem = [r for r in csv.DictReader(l for l in open(os.path.join(sys.argv[2], "sem2dpack_convergence.csv"))
                                  if not l.startswith("#"))
       if r["run"].startswith("g") and float(r["rms_ttau_vs_finest_s"]) > 0 and "_" not in r["run"]]
# The mean reference rupture time over 0-15 km, the unit of tests/fault/tpv3_compare.py.
ref = [l.split(",") for l in open(os.path.join(sys.argv[2], "rupture_time.csv")) if l[0].isdigit()]
taus = [float(r[2]) for r in ref if 0 <= float(r[0]) <= 15000]
mean_time = sum(taus) / len(taus)
fig, ax = plt.subplots(figsize=(7.5, 5.5))
settings = []
for r in rows:
    if r["setting"] not in settings:
        settings.append(r["setting"])
for s in settings:
    rs = [r for r in rows if r["setting"] == s]
    ax.loglog([float(r["wall_s"]) for r in rs], [float(r["own_points_rms_percent"]) for r in rs], "o-", label=f"fracas: {s}")
    for r in rs:
        ax.annotate(f"{r['h_m']} m", (float(r["wall_s"]), float(r["own_points_rms_percent"])), fontsize=7)
ax.loglog([float(r["wall_s"]) for r in sem], [100 * float(r["rms_ttau_vs_finest_s"]) / mean_time for r in sem],
          "k^--", label="SEM2DPACK: its error against its own finest run, serial code (not like for like)")
for level in (1.0, 0.1):
    ax.axhline(level, color="grey", lw=0.5)
ax.set_xlabel("wall time of the whole run [s] (fracas on 2 ranks, the tie on 1)")
ax.set_ylabel(f"RMS rupture-time error at the own points [% of {mean_time:.2f} s]")
ax.set_title("TPV3-2D: accuracy against cost")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=6)
fig.tight_layout()
fig.savefig(os.path.join(sys.argv[3], "accuracy-vs-cost.png"), dpi=120)

print()
base = [r for r in rows if r["setting"] == "split nodes"]
e = [float(r["own_points_rms_percent"]) for r in base]
h = [float(r["h_m"]) for r in base]
for i in range(len(h) - 1):
    print(f"figure: split_nodes_convergence_exponent_{h[i]:g}_to_{h[i + 1]:g}: "
          f"{math.log(e[i] / e[i + 1]) / math.log(h[i] / h[i + 1]):.2f} -")
for level in (1.0, 0.5, 0.1):
    ok = [r for r in rows if float(r["own_points_rms_percent"]) <= level]
    if ok:
        best = min(ok, key=lambda r: float(r["wall_s"]))
        print(f"figure: cheapest_below_{level:g}_percent: {best['wall_s']} s ({best['setting']}, h = {best['h_m']} m, "
              f"{best['own_points_rms_percent']} % at the own points)")
    else:
        print(f"figure: cheapest_below_{level:g}_percent: none reached")
# The tie (1 rank) against SEM2DPACK's serial runs at equal error: SEM2DPACK's
# wall time interpolated (log-log) at the tie's error, over the tie's.
sem_points = sorted((100 * float(r["rms_ttau_vs_finest_s"]) / mean_time, float(r["wall_s"])) for r in sem)
for r in [r for r in rows if r["setting"].startswith("tie")]:
    err = float(r["own_points_rms_percent"])
    ratio = math.nan
    for (e0, w0), (e1, w1) in zip(sem_points, sem_points[1:]):
        if e0 <= err <= e1:
            t = math.log(err / e0) / math.log(e1 / e0)
            ratio = math.exp(math.log(w0) + t * math.log(w1 / w0)) / float(r["wall_s"])
    print(f"figure: tie_h{r['h_m']}_sem2dpack_wall_at_equal_error_over_tie: {ratio:.3g} - "
          f"({err} % in {r['wall_s']} s on 1 rank; SEM2DPACK's error against its own finest run, "
          f"not like for like)")
for r in rows:
    print(f"figure: {r['setting'].replace(' ', '_').replace(',', '')}_h{r['h_m']}: {r['own_points_rms_percent']} % "
          f"in {r['wall_s']} s (interpolated {r['rupture_rms_percent']} %, zigzag {r['zigzag_ms']} ms, "
          f"worst peak slip rate {r['worst_peak_rate_error_percent']} %, off-fault RMS {r['offfault_rms_percent']} %, "
          f"content above 4 Hz within a factor {r['offfault_hf_factor']})")
