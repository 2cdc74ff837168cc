#!/usr/bin/python3
"""Porosity snapshots of an SDPH bed from a LAMMPS dump (the paper's Fig. 7).

    tools/plot_porosity.py bed.dump --rho-column c_sdph[1] --rho-s 3060 --dt 5e-5 \
        --times 0.05 0.1 0.15 0.2 0.25 0.3 -o porosity.png

The gas fraction at each SDPH particle is alpha_g = 1 - rho / rho_s (PHYSICS.md section 1);
each panel shows it on the particles nearest to the requested time, with the bubble
contour alpha_g = 0.85 drawn from a triangulation of the particle positions.
"""

import argparse
import sys

import numpy as np

import lammps_dump


def snapshots(path, times, dt):
    """The frame nearest to each requested time."""
    best = {t: None for t in times}
    for frame in lammps_dump.frames(path):
        t_frame = frame.timestep * dt
        for t in times:
            if best[t] is None or abs(t_frame - t) < abs(best[t].timestep * dt - t):
                best[t] = frame
    return best


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("--rho-column", required=True, help="dump column with the SPH density rho")
    parser.add_argument("--rho-s", type=float, required=True, help="grain material density")
    parser.add_argument("--dt", type=float, required=True, help="LAMMPS time step (s)")
    parser.add_argument("--times", type=float, nargs="+", default=[0.05, 0.1, 0.15, 0.2, 0.25, 0.3])
    parser.add_argument("--contour", type=float, default=0.85)
    parser.add_argument("-o", "--output", default="porosity.png")
    args = parser.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri

    shots = snapshots(args.dump, args.times, args.dt)
    fig, axes = plt.subplots(1, len(args.times), figsize=(2.6 * len(args.times), 4.5), squeeze=False)
    for ax, t in zip(axes[0], args.times):
        frame = shots[t]
        if frame is None:
            print(f"no frame in {args.dump}", file=sys.stderr)
            return 1
        alpha_g = 1.0 - frame[args.rho_column] / args.rho_s
        tri = mtri.Triangulation(frame["x"], frame["y"])
        image = ax.tricontourf(tri, alpha_g, levels=np.linspace(0.3, 1.0, 15), cmap="viridis")
        if alpha_g.min() < args.contour < alpha_g.max():
            ax.tricontour(tri, alpha_g, levels=[args.contour], colors="w", linewidths=0.8)
        ax.set_xlim(frame.box[0])
        ax.set_ylim(frame.box[1])
        ax.set_title(f"t = {frame.timestep * args.dt:.2f} s")
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.colorbar(image, ax=axes[0].tolist(), label="alpha_g", shrink=0.8)
    fig.savefig(args.output, dpi=150)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
