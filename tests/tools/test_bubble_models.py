"""Checks of tools/bubble_models.py against its closed forms (run by ctest)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import bubble_models  # noqa: E402


class BubbleModels(unittest.TestCase):
    def test_leakage_without_leak_is_davidson_harrison(self):
        # With U_mf = 0 the integrated model must reproduce the closed-form detachment.
        _, d_dh, t_dh = bubble_models.davidson_harrison(0.015, 10.0)
        _, d_lk, t_lk = bubble_models.leakage(0.015, 10.0, 0.0)
        self.assertAlmostEqual(t_lk / t_dh, 1.0, delta=2e-3)
        self.assertAlmostEqual(d_lk[-1] / d_dh[-1], 1.0, delta=2e-3)

    def test_davidson_harrison_detaches_when_risen_one_radius(self):
        t, d, t_detach = bubble_models.davidson_harrison(0.015, 10.0)
        rise = bubble_models.G * t_detach ** 2 / (4 * (1 + bubble_models.ADDED_MASS_CYLINDER))
        radius = math.sqrt(0.015 * 10.0 * t_detach / math.pi)
        self.assertAlmostEqual(rise, radius, delta=1e-12)

    def test_leakage_gives_smaller_bubbles_and_faster_injection_larger(self):
        sizes = []
        for v in (5.0, 10.0, 20.0):
            _, d_dh, _ = bubble_models.davidson_harrison(0.015, v)
            _, d_lk, _ = bubble_models.leakage(0.015, v, 0.08)
            self.assertLess(d_lk[-1], d_dh[-1])
            sizes.append(d_lk[-1])
        self.assertLess(sizes[0], sizes[1])
        self.assertLess(sizes[1], sizes[2])


if __name__ == "__main__":
    unittest.main()
