#!/usr/bin/python3
"""Summary table of bubble series files (bed.in's `series`): D_e at detachment, detachment
time, largest D_e at the orifice before detachment.  bubble_summary.py FILE..."""

import os
import sys

import numpy as np


def summary(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    t, de, detached = data[:, 0], data[:, 1], data[:, 5]
    before = detached < 0.5
    dmax = de[before].max() if before.any() else float("nan")
    tmax = t[before][np.argmax(de[before])] if before.any() else float("nan")
    if (~before).any():
        k = np.argmax(~before)
        return data[k, 6], data[k, 7], dmax, tmax, t[-1]
    return float("nan"), float("nan"), dmax, tmax, t[-1]


def main(paths):
    print("%-12s %14s %14s %14s %12s %8s" % ("run", "t_detach (s)", "D_e,det (m)", "D_e,max (m)",
                                               "at t (s)", "t_end"))
    for p in paths:
        td, dd, dmax, tmax, tend = summary(p)
        name = os.path.splitext(os.path.basename(p))[0]
        print("%-12s %14.3f %14.4f %14.4f %12.3f %8.2f" % (name, td, dd, dmax, tmax, tend))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
