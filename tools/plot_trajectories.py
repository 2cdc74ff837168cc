#!/usr/bin/python3
"""Trajectories of tracked SDPH particles from a LAMMPS dump (the paper's Figs. 15a, 16a).

    tools/plot_trajectories.py bed.dump --ids 4321 4420 --dt 5e-5 -o trajectories.png

Each tracked particle's path is drawn over the bed, coloured by time.  With --temp-column,
a second panel shows the particles' temperature against time (Figs. 15b, 16b).
"""

import argparse
import sys

import numpy as np

import lammps_dump


def trajectories(path, ids, fields=("x", "y")):
    """{id: {"step": array, field: array, ...}} for the tracked atom IDs."""
    tracks = {i: {"step": []} | {f: [] for f in fields} for i in ids}
    for frame in lammps_dump.frames(path):
        atom_ids = frame["id"].astype(int)
        for i in ids:
            rows = np.nonzero(atom_ids == i)[0]
            if len(rows) == 0:
                continue
            tracks[i]["step"].append(frame.timestep)
            for f in fields:
                tracks[i][f].append(frame[f][rows[0]])
    return {i: {k: np.asarray(v) for k, v in t.items()} for i, t in tracks.items()}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("--ids", type=int, nargs="+", required=True)
    parser.add_argument("--dt", type=float, required=True, help="LAMMPS time step (s)")
    parser.add_argument("--temp-column", default=None, help="dump column with the grain temperature")
    parser.add_argument("-o", "--output", default="trajectories.png")
    args = parser.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fields = ("x", "y") + ((args.temp_column,) if args.temp_column else ())
    tracks = trajectories(args.dump, args.ids, fields)
    panels = 2 if args.temp_column else 1
    fig, axes = plt.subplots(1, panels, figsize=(5 * panels, 5), squeeze=False)
    for i, track in tracks.items():
        if len(track["step"]) == 0:
            print(f"atom {i} not found in {args.dump}", file=sys.stderr)
            return 1
        t = track["step"] * args.dt
        axes[0][0].plot(track["x"], track["y"], "-", lw=0.8)
        points = axes[0][0].scatter(track["x"], track["y"], c=t, s=6, label=f"atom {i}")
        if args.temp_column:
            axes[0][1].plot(t, track[args.temp_column], label=f"atom {i}")
    fig.colorbar(points, ax=axes[0][0], label="t (s)")
    axes[0][0].set_xlabel("x (m)")
    axes[0][0].set_ylabel("y (m)")
    axes[0][0].set_aspect("equal")
    axes[0][0].legend()
    if args.temp_column:
        axes[0][1].set_xlabel("t (s)")
        axes[0][1].set_ylabel("T_s (K)")
        axes[0][1].legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
