#!/usr/bin/env python3
"""Unit test of tests/fault/frictional_work_check.py: it passes the work of a correct
slip-weakening law and fails laws with a sign error or an energy source.

Each synthetic point slips monotonically (uneven increments, as a dynamic
rupture does) to a final slip beyond D_c; its work is summed as the code sums
it, trapezoidal in the slip: sum 1/2 (T_n + T_n+1) (s_n+1 - s_n).
"""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fault"))
import frictional_work_check  # noqa: E402

FS, FD, DC, SIGMA = 0.677, 0.525, 0.4, -120e6


def friction(slip):
    return FS - (FS - FD) * min(slip, DC) / DC


def normal(slip):
    """A normal stress that varies by +-3 % along the slip history, as the discrete fault's does."""
    return SIGMA * (1 + 0.03 * math.sin(3 * slip))


def strength(slip):
    return friction(slip) * -normal(slip)


def point(final_slip, traction, steps=4000):
    """A point's row after slipping to final_slip under traction(slip), summed as the code sums."""
    slips = [final_slip * (k / steps) ** 1.5 for k in range(steps + 1)]
    trapezoid = lambda f: sum(0.5 * (f(a) + f(b)) * (b - a) for a, b in zip(slips, slips[1:]))
    return {"slip": final_slip, "slip_path": final_slip, "normal_traction": normal(final_slip),
            "dissipated": trapezoid(traction),
            "normal_slip_integral": trapezoid(lambda s: -normal(s)),
            "normal_weakening_integral": trapezoid(lambda s: -normal(s) * min(s, DC))}


def rows(traction):
    return [point(s, traction) for s in (0.45, 1.0, 2.5, 5.0, 8.0)]


def failures(traction, points=None):
    return frictional_work_check.check(points or rows(traction), FS, FD, DC, SIGMA, 0.01, 5, out=lambda *_: None)


class FrictionalWorkCheck(unittest.TestCase):
    def test_correct_law_passes(self):
        self.assertEqual(failures(strength), [])

    def test_sign_error_fails(self):
        self.assertTrue(any("work >= 0" in f for f in failures(lambda s: -strength(s))))

    def test_energy_source_fails(self):
        # A residual friction 0.02 below f_d: the fault gives back energy it should dissipate.
        weaker = lambda s: strength(s) - 0.02 * -normal(s) * min(s, DC) / DC
        self.assertTrue(any("within" in f for f in failures(weaker)))

    def test_missing_weakening_energy_fails(self):
        # Friction that drops to f_d at once: no fracture energy.
        self.assertTrue(any("within" in f for f in failures(lambda s: FD * -normal(s))))

    def test_half_the_work_fails(self):
        self.assertTrue(any("within" in f for f in failures(lambda s: 0.5 * strength(s))))

    def test_too_few_points_fail(self):
        self.assertTrue(frictional_work_check.check([point(0.2, strength)], FS, FD, DC, SIGMA, 0.01, 1,
                                                    out=lambda *_: None))

    def test_nan_fails(self):
        r = rows(strength)
        r[2]["dissipated"] = math.nan
        self.assertTrue(any("NaN" in f for f in failures(None, r)))


if __name__ == "__main__":
    unittest.main()
