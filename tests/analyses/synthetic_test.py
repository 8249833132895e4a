#!/usr/bin/env python3
"""The paper's analyses (contrib/paper_analyses.py) on synthetic data with
known answers: f_crit of Brune spectra, P21 of regular networks, the rose of
traces at known angles. Prints each comparison; exits 1 on any failure."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "contrib"))
import paper_analyses as pa  # noqa: E402

failed = []


def check(ok, text):
    print(("ok:   " if ok else "FAIL: ") + text)
    if not ok:
        failed.append(text)


# f_crit: the Brune pulse (2 pi f_c)^2 t exp(-2 pi f_c t) has the amplitude
# spectrum 1 / (1 + (f / f_c)^2): half its low-frequency level at f_c.
dt = 1e-3
t = np.arange(0, 20, dt)
for fc in (2.0, 5.0, 20.0):
    tau = np.clip(t - 2.0, 0, None)
    s = (2 * math.pi * fc) ** 2 * tau * np.exp(-2 * math.pi * fc * tau)
    f, amp = pa.amplitude_spectrum(t, s, t_start=0.0)
    got = pa.critical_frequency(f, amp, (0.2, 0.2 * fc), f_max=100)
    check(abs(got - fc) <= 0.1 * fc, f"Brune f_c = {fc} Hz: f_crit = {got:.4g} Hz (within 10 %)")
# A flat spectrum (a spike) falls only at the band-pass's 100 Hz corner,
# which is the filter's: NaN, not a number made up.
spike = np.zeros_like(t)
spike[len(t) // 2] = 1 / dt
f, amp = pa.amplitude_spectrum(t, spike)
got = pa.critical_frequency(f, amp, (0.2, 2.0), f_max=100)
check(math.isnan(got), f"a spike's flat spectrum has no f_crit (got {got})")
check(abs(amp[(f > 1) & (f < 50)].mean() - 1) < 0.02, "the spike's amplitude is 1 inside the pass band")

# P21: horizontal traces every 0.1 R_0 give 2 x 0.2 / 0.04 = 10 in every
# 0.2 R_0 cell; traces at 45 deg, 0.1 / sqrt(2) R_0 apart, cross each cell
# in whole periods: P21 = sqrt(2) / 0.1 = 14.142 (clipped at cell edges).
lines = [(-1.0, y, 1.0, y) for y in np.arange(-0.95, 1.0, 0.1)]
_, _, p21 = pa.fracture_density(np.array(lines), 0.2, (-1, 1), (-1, 1))
check(p21.shape == (10, 10) and np.allclose(p21, 10, rtol=1e-9),
      f"horizontal traces: P21 {p21.min():.6g}..{p21.max():.6g} over {p21.size} cells (10)")
diag = []
for c in np.arange(-4, 4.0001, 0.1):  # y = x + c, long enough to cross the grid
    diag.append((-3.0, -3.0 + c, 3.0, 3.0 + c))
_, _, p21 = pa.fracture_density(np.array(diag), 0.2, (-1, 1), (-1, 1))
want = math.sqrt(2) / 0.1
check(np.allclose(p21, want, rtol=1e-6),
      f"45 deg traces: P21 {p21.min():.6g}..{p21.max():.6g} over {p21.size} cells ({want:.6g})")
_, _, p21 = pa.fracture_density(np.array(lines), 0.2, (-1, 1), (-1, 1), r0=2.0)
check(np.allclose(p21, 20, rtol=1e-9), "P21 scales with R_0 (lengths in m, R_0 = 2: 20)")

# Rose: tensile traces at 30 deg (lengths 3), shear at 120 and 150 deg
# (1 each), mixed at 75 deg (1); 18 bins of 10 deg.
segments, d_t = [], []
for angle, length, kind in ((30.5, 3.0, 1.0), (120.5, 1.0, 0.0), (150.5, 1.0, 0.0), (75.5, 1.0, 0.5)):
    a = math.radians(angle)
    segments.append((0, 0, length * math.cos(a), length * math.sin(a)))
    d_t.append(kind)
# The same traces drawn the other way round have the same orientation.
segments.append((math.cos(math.radians(30.5)), math.sin(math.radians(30.5)), 0, 0))
d_t.append(1.0)
edges, result = pa.rose(np.array(segments), np.array(d_t), bins=18)
total = 3 + 1 + 1 + 1 + 1
check(abs(result["tensile"][3] - 4 / total) < 1e-12 and abs(result["tensile"].sum() - 4 / total) < 1e-12,
      f"tensile: {result['tensile'][3]:.4g} in 30-40 deg ({4 / total:.4g}), nothing elsewhere")
check(abs(result["shear"][12] - 1 / total) < 1e-12 and abs(result["shear"][15] - 1 / total) < 1e-12,
      "shear: 1/7 in 120-130 and in 150-160 deg")
check(abs(result["mixed"][7] - 1 / total) < 1e-12, "mixed: 1/7 in 70-80 deg")
check(abs(sum(r.sum() for r in result.values()) - 1) < 1e-12, "the fractions sum to 1")

if failed:
    sys.exit(f"FAIL: {len(failed)} check(s) failed")
print("all checks passed")
