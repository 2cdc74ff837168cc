"""Checks of the D_e error measures of bench/bubble_speed_error.py on synthetic series (ctest)."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "bench"))
import bubble_speed_error  # noqa: E402


class DeErrors(unittest.TestCase):
    def setUp(self):
        # the finest run: D_e = 0.4 t, sampled every 5 ms
        self.tf = np.round(np.arange(0.0, 0.3001, 0.005), 6)
        self.df = 0.4 * self.tf
        # a coarser run, sampled every 10 ms: no bubble before 0.05 s (below its grid's
        # min/size), then 5 mm smaller than the finest run; far off after 0.25 s
        self.t = np.round(np.arange(0.0, 0.3001, 0.01), 6)
        self.d = np.where(self.t < 0.05 - 1e-9, 0.0, 0.4 * self.t - 0.005)
        self.d[self.t > 0.27] = 1.0

    def test_onset_dominates_the_plain_maximum(self):
        err, err_seen, onset = bubble_speed_error.de_errors(self.tf, self.df, self.t, self.d)
        # the largest difference up to 0.25 s: t = 0.04 s, where the run still reports 0
        self.assertAlmostEqual(err, 0.4 * 0.04, places=12)
        self.assertAlmostEqual(onset, 0.05, places=12)
        # from the onset on the run is 5 mm off everywhere (the far-off tail is after 0.25 s)
        self.assertAlmostEqual(err_seen, 0.005, places=12)

    def test_window_end_is_respected(self):
        err, err_seen, _ = bubble_speed_error.de_errors(self.tf, self.df, self.t, self.d,
                                                        tmax=0.29)
        self.assertGreater(err_seen, 0.5)    # the tail after 0.27 s is inside the window now
        self.assertGreater(err, 0.5)

    def test_a_run_without_a_bubble_has_no_onset(self):
        err, err_seen, onset = bubble_speed_error.de_errors(self.tf, self.df, self.t,
                                                            np.zeros_like(self.t))
        self.assertAlmostEqual(err, 0.4 * 0.25, places=12)
        self.assertTrue(math.isnan(err_seen) and math.isnan(onset))

    def test_the_finest_run_against_itself_is_exact(self):
        err, err_seen, onset = bubble_speed_error.de_errors(self.tf, self.df, self.tf, self.df)
        self.assertEqual(err, 0.0)
        self.assertEqual(err_seen, 0.0)
        self.assertAlmostEqual(onset, 0.005, places=12)


if __name__ == "__main__":
    unittest.main()
