#!/usr/bin/env python3
"""Plot the floor load / bed weight of in.settle from its log (log.lammps by default)."""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

path = sys.argv[1] if len(sys.argv) > 1 else "log.lammps"
times, ratios = [], []
with open(path) as log:
    columns = None
    for line in log:
        words = line.split()
        if words[:2] == ["Step", "Time"]:
            columns = words
            continue
        if columns and len(words) == len(columns):
            try:
                values = [float(w) for w in words]
            except ValueError:
                columns = None
                continue
            times.append(values[columns.index("Time")])
            ratios.append(values[columns.index("v_ratio")])
        elif columns:
            columns = None
plt.plot(times, ratios, "o-")
plt.axhline(1.0, color="k", lw=0.5)
plt.xlabel("time (s)")
plt.ylabel("floor load / bed weight")
plt.savefig("floor_load.png", dpi=120)
print("wrote floor_load.png")
