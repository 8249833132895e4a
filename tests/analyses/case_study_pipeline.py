#!/usr/bin/env python3
"""The case-study pipeline end to end on a tiny study: contrib/case_study.py
runs two 2 km, S = 1.0 scenes (with and without damage) at very low
resolution (h = 0.2 R_0, a 1 R_0 band, a 60 x 50 R_0 box, 14 R_0 / c_s, a
longer weak patch so that the rupture runs away), runs them again (both must
be skipped as done), draws the figures, and checks that every figure is
written as PNG, PDF and CSV with the columns it names and at least one row
of numbers (NaN allowed only where the figure says "none", e.g. no
transition). Usage: case_study_pipeline.py BUILD_DIR OUTPUT_DIR"""
import csv
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "contrib", "case_study.py")
TINY = ["Mesh/Rectangle/Fault element size=0.2", "Mesh/Rectangle/Band half-width=1",
        "Mesh/Rectangle/Far element size=8", "Mesh/Rectangle/x min=-30", "Mesh/Rectangle/x max=30",
        "Mesh/Rectangle/y min=-25", "Mesh/Rectangle/y max=25", "Mesh/Rectangle/Fault length=40",
        "Mesh/Rectangle/S0 half-length=14", "Mesh/Rectangle/S0 half-width=3", "Time/End time=14*R0/cs",
        "Postprocessors/stations/Lines=0, -0.5, 20, -0.5, 1",
        "Interfaces/slip weakening/Nucleation/weak patch/Length=1.6*Lc"]
# Every figure and the columns its CSV must have (the figure list of issue 21
# that the pipeline draws today).
EXPECTED = {
    "fracture_networks": ["scene", "depth_km", "fractures", "tensile", "shear", "mixed"],
    "type_fractions": ["depth_km", "tensile", "shear", "mixed"],
    "fracture_density": ["depth_km", "P21_max_normalised", "P21_mean_over_damaged_cells_normalised"],
    "rose_diagrams": ["depth_km", "angle_min_deg", "angle_max_deg", "tensile", "shear", "mixed"],
    "damage_zone_width": ["depth_km", "single_column_x5_R0", "mean_x5_R0", "error_x5_R0"],
    "slip_rate_xt": ["scene", "transition_right_R0", "c_R_over_c_s"],
    "rupture_velocity": ["scene", "x_R0", "speed_over_cs"],
    "energy_ratio": ["depth_km", "EG_off_over_EG_on_end", "eta_r_damage", "eta_r_no_damage", "delta_eta_r"],
    "near_field_spectra": ["scene", "x_R0", "y_R0", "f_crit_Hz"],
    "energy_against_depth": ["depth_km", "Dc_eff_m", "delta_eta_r"],
    "stacked_budget": ["L_R0", "ER", "EK", "EG_on", "EG_off", "EH_on", "EH_off", "E_viscous", "E_springs",
                       "E_dashpot"],
    "record_section": ["y_R0", "peak_acceleration_m_s2"],
    "transition_against_depth": ["scene", "depth_km", "S", "damage", "transition_right_R0", "transition_left_R0",
                                 "speed_10_20_right_over_cs", "speed_10_20_left_over_cs"],
    "potential_failure": ["x_R0", "t_R0_over_cs", "reach_extensional_R0", "reach_compressional_R0"],
    "high_frequency_with_distance": ["y_R0", "hf_damage", "lf_damage", "hf_twin", "lf_twin", "hf_ratio",
                                     "lf_ratio"],
}
MAY_BE_NAN = {("slip_rate_xt", "transition_right_R0"), ("near_field_spectra", "f_crit_Hz"),
              ("transition_against_depth", "transition_right_R0"), ("transition_against_depth", "transition_left_R0"),
              ("transition_against_depth", "speed_10_20_right_over_cs"),
              ("transition_against_depth", "speed_10_20_left_over_cs")}


def main():
    build, out = sys.argv[1], sys.argv[2]
    shutil.rmtree(out, ignore_errors=True)
    run = [sys.executable, SCRIPT, "run", out, "--depths", "2", "--S", "1.0", "--ranks", "1", "--build", build]
    for s in TINY:
        run += ["--set", s]
    failed = []

    def check(ok, text):
        print(("ok:   " if ok else "FAIL: ") + text, flush=True)
        if not ok:
            failed.append(text)

    first = subprocess.run(run, capture_output=True, text=True)
    print(first.stdout + first.stderr)
    check(first.returncode == 0 and first.stdout.count("study ETA") == 2, "the study ran its 2 scenes")
    again = subprocess.run(run, capture_output=True, text=True)
    check(again.returncode == 0 and again.stdout.count("done before, skipped") == 2,
          "run again: both scenes skipped as done")
    drawn = subprocess.run([sys.executable, SCRIPT, "figures", out], capture_output=True, text=True)
    print(drawn.stdout + drawn.stderr)
    check(drawn.returncode == 0, "figures exits 0")
    figures = os.path.join(out, "figures")
    for name, columns in EXPECTED.items():
        files = [os.path.join(figures, f"{name}.{ext}") for ext in ("png", "pdf", "csv")]
        if not all(os.path.exists(f) and os.path.getsize(f) > 0 for f in files):
            check(False, f"{name}: PNG, PDF and CSV written")
            continue
        rows = list(csv.DictReader(open(files[2])))
        have = list(rows[0].keys()) if rows else []
        missing = [c for c in columns if c not in have]
        bad = [(c, r[c]) for r in rows for c in columns if c in have and c not in ("scene",)
               and (name, c) not in MAY_BE_NAN and not math.isfinite(float(r[c]))]
        check(rows and not missing and not bad,
              f"{name}: {len(rows)} rows, columns {'all there' if not missing else 'missing ' + str(missing)}"
              f"{', not finite: ' + str(bad[:3]) if bad else ''}")
    if failed:
        sys.exit(f"FAIL: {len(failed)} check(s) failed")
    print("all checks passed")


if __name__ == "__main__":
    main()
