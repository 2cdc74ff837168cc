#!/usr/bin/python3
"""Temperature maps and histories of examples/bubble-orifice-hot (paper Figs. 13-16).

  plot_heat.py gasmap gas/hot.pvd [--times 0.05 0.1 0.2] [--out gas_temperature.png]
      gas temperature maps from the VTK series of fix fvm/gas (energy yes): Fig. 13
  plot_heat.py particlemap bed.dump [--steps N ...] [--dt 5e-5 --t0 0.05] [--out ...]
      particle temperature maps from a dump with the columns x y and the temperature
      (c_ts, or the column named by --column): Fig. 14
  plot_heat.py history tracked.txt [--out tracked.png]
      trajectories and temperature rise of the tracked particles A and B: Figs. 15-16
"""

import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lammps_dump  # noqa: E402


def read_vti_cells(path, name):
    """Cell array `name` of one .vti piece as (extent, values reshaped [k][j][i])."""
    root = ET.parse(path).getroot()
    piece = root.find("ImageData/Piece")
    ext = [int(v) for v in piece.get("Extent").split()]
    for arr in piece.iter("DataArray"):
        if arr.get("Name") == name:
            vals = np.array(arr.text.split(), dtype=float)
            shape = (max(ext[5] - ext[4], 1), ext[3] - ext[2], ext[1] - ext[0])
            return ext, vals.reshape(shape)
    raise KeyError(f"{path}: no cell array {name}")


def read_grid(pvti, name="temperature"):
    """Whole-grid cell field (2-D: [j][i]) and the grid geometry of a .pvti file."""
    root = ET.parse(pvti).getroot()
    img = root.find("PImageData")
    whole = [int(v) for v in img.get("WholeExtent").split()]
    origin = [float(v) for v in img.get("Origin").split()]
    spacing = [float(v) for v in img.get("Spacing").split()]
    field = np.zeros((max(whole[5], 1), whole[3], whole[1]))
    base = os.path.dirname(pvti)
    for piece in img.findall("Piece"):
        ext, vals = read_vti_cells(os.path.join(base, piece.get("Source")), name)
        field[ext[4]:ext[4] + vals.shape[0], ext[2]:ext[3], ext[0]:ext[1]] = vals
    return field[0], origin, spacing, whole


def read_pvd(pvd):
    """(time, pvti path) of a .pvd series."""
    root = ET.parse(pvd).getroot()
    base = os.path.dirname(pvd)
    return [(float(d.get("timestep")), os.path.join(base, d.get("file")))
            for d in root.iter("DataSet")]


def pick(series, times):
    if not times:
        return series[-4:] if len(series) > 4 else series
    return [min(series, key=lambda s: abs(s[0] - t)) for t in times]


def gasmap(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    chosen = pick(read_pvd(args.series), args.times)
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.2 * len(chosen), 4.5), squeeze=False)
    for ax, (t, path) in zip(axes[0], chosen):
        field, origin, spacing, whole = read_grid(path)
        extent = [origin[0], origin[0] + spacing[0] * whole[1],
                  origin[1], origin[1] + spacing[1] * whole[3]]
        im = ax.imshow(field, origin="lower", extent=extent, cmap="inferno", aspect="equal")
        ax.set_title(f"t = {t - args.t0:.3f} s, max {field.max():.1f} K")
        ax.set_xlabel("x (m)")
        fig.colorbar(im, ax=ax, label="T_g (K)")
        print(f"gas t {t - args.t0:.4f} s: T_g min {field.min():.3f} K max {field.max():.3f} K")
    axes[0][0].set_ylabel("y (m)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


def particlemap(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    frames = [f for f in lammps_dump.frames(args.dump)
              if not args.steps or f.timestep in args.steps]
    if not args.steps:
        frames = frames[-4:]
    fig, axes = plt.subplots(1, len(frames), figsize=(3.2 * len(frames), 4.5), squeeze=False)
    for ax, f in zip(axes[0], frames):
        t = f.timestep * args.dt - args.t0
        sc = ax.scatter(f["x"], f["y"], c=f[args.column], s=2, cmap="inferno")
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.3f} s, max {f[args.column].max():.2f} K")
        ax.set_xlabel("x (m)")
        fig.colorbar(sc, ax=ax, label="T_s (K)")
        print(f"particles step {f.timestep} (t {t:.4f} s): T_s min {f[args.column].min():.4f} K "
              f"max {f[args.column].max():.4f} K")
    axes[0][0].set_ylabel("y (m)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


def history(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    d = np.loadtxt(args.tracked, comments="#", ndmin=2)
    t = d[:, 0]
    fig, axes = plt.subplots(2, 2, figsize=(8, 7))
    for col, (name, ix, iy, it) in enumerate((("A", 1, 2, 3), ("B", 4, 5, 6))):
        axes[0][col].plot(d[:, ix], d[:, iy], "-")
        axes[0][col].set_title(f"particle {name}: trajectory")
        axes[0][col].set_xlabel("x (m)")
        axes[0][col].set_ylabel("y (m)")
        axes[1][col].plot(t, d[:, it], "-")
        axes[1][col].set_title(f"particle {name}: temperature")
        axes[1][col].set_xlabel("t (s)")
        axes[1][col].set_ylabel("T_s (K)")
        print(f"particle {name}: T {d[0, it]:.4f} K -> {d[-1, it]:.4f} K over t {t[0]:.3f}..{t[-1]:.3f} s")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    g = sub.add_parser("gasmap")
    g.add_argument("series")
    g.add_argument("--times", type=float, nargs="*", default=[])
    g.add_argument("--t0", type=float, default=0.0, help="time of the jump (subtracted)")
    g.add_argument("--out", default="gas_temperature.png")
    m = sub.add_parser("particlemap")
    m.add_argument("dump")
    m.add_argument("--steps", type=int, nargs="*", default=[])
    m.add_argument("--dt", type=float, default=5e-5)
    m.add_argument("--t0", type=float, default=0.0)
    m.add_argument("--column", default="c_ts")
    m.add_argument("--out", default="particle_temperature.png")
    h = sub.add_parser("history")
    h.add_argument("tracked")
    h.add_argument("--out", default="tracked.png")
    args = p.parse_args(argv)
    {"gasmap": gasmap, "particlemap": particlemap, "history": history}[args.what](args)


if __name__ == "__main__":
    main()
