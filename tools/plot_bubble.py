#!/usr/bin/python3
"""Figures of a bubble-orifice run (examples/bubble-orifice/bed.in), PNG files.

  plot_bubble.py diameter bubble.txt [more.txt ...] --vinj 10 --umf 0.08 -o diameter.png
      D_e(t) of compute fvm/bubble (the series file of bed.in) with the 2-D Davidson-Harrison
      and leakage models of tools/bubble_models.py (orifice 15 mm)
  plot_bubble.py porosity gas/bed.pvd --t0 0.05 -o porosity.png
      alpha_g of the gas grid (VTK files of fix fvm/gas) at t = 0.05 ... 0.30 s after the
      jump, with the alpha_g = 0.85 contour (the paper's Fig. 7)
  plot_bubble.py velocity gas/bed.pvd bed.dump --t0 0.05 --dt 5e-5 --time 0.15 -o vel.png
      gas velocity (grid) and particle velocity (dump) around the bubble (Figs. 11-12)
  plot_bubble.py tracks bed.dump --t0 0.05 --dt 5e-5 -o tracks.png
      trajectories of two particles picked at the jump: one above the orifice (x = 0.285 m,
      y = 0.15 m) and one beside it (x = 0.385 m, y = 0.05 m) (Figs. 15a, 16a)
"""

import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bubble_models  # noqa: E402
import lammps_dump  # noqa: E402


def read_series(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    return data


def read_vti(path):
    """(nx, ny, origin, spacing, {name: array (ny, nx) or (ny, nx, 3)}) of a 2-D .vti piece."""
    text = open(path).read()
    ext = [int(v) for v in re.search(r'WholeExtent="([^"]+)"', text).group(1).split()]
    origin = [float(v) for v in re.search(r'Origin="([^"]+)"', text).group(1).split()]
    spacing = [float(v) for v in re.search(r'Spacing="([^"]+)"', text).group(1).split()]
    nx, ny = ext[1] - ext[0], ext[3] - ext[2]
    fields = {}
    for m in re.finditer(r'<DataArray[^>]*Name="(\w+)"([^>]*)>(.*?)</DataArray>', text, re.S):
        values = np.array(m.group(3).split(), float)
        comps = 3 if "NumberOfComponents=\"3\"" in m.group(2) else 1
        fields[m.group(1)] = values.reshape(ny, nx, comps) if comps == 3 else values.reshape(ny, nx)
    return nx, ny, origin, spacing, fields


def grid_at(pvd, time):
    """Fields of the VTK step nearest to `time` (the .pvd series of fix fvm/gas, one rank)."""
    text = open(pvd).read()
    entries = [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]
    t, f = min(entries, key=lambda e: abs(e[0] - time))
    piece = os.path.join(os.path.dirname(pvd), f)
    if piece.endswith(".pvti"):
        sources = re.findall(r'Source="([^"]+)"', open(piece).read())
        if len(sources) != 1:
            raise SystemExit(f"{piece}: {len(sources)} pieces; run on one rank for these plots")
        piece = os.path.join(os.path.dirname(piece), sources[0])
    return t, read_vti(piece)


def frame_at(dump, step):
    best = None
    for frame in lammps_dump.frames(dump):
        if best is None or abs(frame.timestep - step) < abs(best.timestep - step):
            best = frame
    return best


def plot_diameter(args, plt):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for path in args.series:
        data = read_series(path)
        ax.plot(data[:, 0], data[:, 1], label=os.path.basename(path))
        det = data[data[:, 5] > 0.5]
        if len(det):
            ax.plot(det[0, 6], det[0, 7], "ko")
    t, d, td = bubble_models.davidson_harrison(0.015, args.vinj, t_end=0.4)
    ax.plot(t, d, "--", label=f"Davidson-Harrison (t_d = {td:.3f} s)")
    t, d, td = bubble_models.leakage(0.015, args.vinj, args.umf, t_end=0.4)
    ax.plot(t, d, ":", label=f"leakage at U_mf (t_d = {td:.3f} s)")
    ax.set_xlabel("t after the jump (s)")
    ax.set_ylabel("D_e (m)")
    ax.set_xlim(0, 0.4)
    ax.legend(fontsize=7)
    ax.set_title(f"bubble at the orifice, v_inj = {args.vinj} m/s (dot: detachment)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)


def plot_porosity(args, plt):
    times = args.times
    fig, axes = plt.subplots(1, len(times), figsize=(2.2 * len(times), 4.2), squeeze=False)
    image = None
    for ax, t in zip(axes[0], times):
        tt, (nx, ny, o, h, f) = grid_at(args.pvd, t + args.t0)
        x = o[0] + h[0] * np.arange(nx + 1)
        y = o[1] + h[1] * np.arange(ny + 1)
        image = ax.pcolormesh(x, y, f["alpha_g"], vmin=0.35, vmax=1.0, cmap="viridis")
        xc, yc = 0.5 * (x[1:] + x[:-1]), 0.5 * (y[1:] + y[:-1])
        ax.contour(xc, yc, f["alpha_g"], levels=[0.85], colors="w", linewidths=0.7)
        ax.set_ylim(0, 0.7)
        ax.set_aspect("equal")
        ax.set_title(f"{tt - args.t0:.2f} s", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.colorbar(image, ax=axes[0].tolist(), label="alpha_g", shrink=0.8)
    fig.savefig(args.output, dpi=130)


def plot_velocity(args, plt):
    tt, (nx, ny, o, h, f) = grid_at(args.pvd, args.time + args.t0)
    frame = frame_at(args.dump, round((args.time + args.t0) / args.dt))
    xc = o[0] + h[0] * (np.arange(nx) + 0.5)
    yc = o[1] + h[1] * (np.arange(ny) + 0.5)
    fig, axes = plt.subplots(1, 2, figsize=(9, 5))
    window = (0.285 - 0.15, 0.285 + 0.15, 0.0, 0.4)
    ax = axes[0]
    ax.pcolormesh(o[0] + h[0] * np.arange(nx + 1), o[1] + h[1] * np.arange(ny + 1), f["alpha_g"],
                  vmin=0.35, vmax=1.0, cmap="Greys_r")
    X, Y = np.meshgrid(xc, yc)
    sel = (X > window[0]) & (X < window[1]) & (Y > window[2]) & (Y < window[3])
    ax.quiver(X[sel], Y[sel], f["velocity"][..., 0][sel], f["velocity"][..., 1][sel], color="r")
    ax.set_title(f"gas velocity, t = {tt - args.t0:.3f} s")
    ax = axes[1]
    x, y = frame["x"], frame["y"]
    s = (x > window[0]) & (x < window[1]) & (y > window[2]) & (y < window[3])
    ax.contour(xc, yc, f["alpha_g"], levels=[0.85], colors="k", linewidths=0.8)
    ax.quiver(x[s], y[s], frame["vx"][s], frame["vy"][s], color="b")
    ax.set_title(f"particle velocity, t = {frame.timestep * args.dt - args.t0:.3f} s")
    for ax in axes:
        ax.set_xlim(window[0], window[1])
        ax.set_ylim(window[2], window[3])
        ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)


def plot_tracks(args, plt):
    all_frames = [fr.sorted_by("id") for fr in lammps_dump.frames(args.dump)]
    first = all_frames[0]
    picks = {"above the orifice": (0.285, 0.15), "beside the orifice": (0.385, 0.05)}
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    for label, (px, py) in picks.items():
        k = int(np.argmin((first["x"] - px) ** 2 + (first["y"] - py) ** 2))
        atom = first["id"][k]
        t, xs, ys = [], [], []
        for fr in all_frames:
            j = np.searchsorted(fr["id"], atom)
            t.append(fr.timestep * args.dt - args.t0)
            xs.append(fr["x"][j])
            ys.append(fr["y"][j])
        axes[0].plot(xs, ys, "-o", ms=2, label=f"{label} (id {int(atom)})")
        axes[1].plot(t, ys, label=f"y, {label}")
        axes[1].plot(t, xs, "--", label=f"x, {label}")
    axes[0].set_xlabel("x (m)")
    axes[0].set_ylabel("y (m)")
    axes[0].set_aspect("equal")
    axes[0].legend(fontsize=7)
    axes[1].set_xlabel("t after the jump (s)")
    axes[1].set_ylabel("position (m)")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    p = sub.add_parser("diameter")
    p.add_argument("series", nargs="+")
    p.add_argument("--vinj", type=float, default=10.0)
    p.add_argument("--umf", type=float, default=0.08)
    p = sub.add_parser("porosity")
    p.add_argument("pvd")
    p.add_argument("--times", type=float, nargs="+", default=[0.05, 0.1, 0.15, 0.2, 0.25, 0.3])
    p = sub.add_parser("velocity")
    p.add_argument("pvd")
    p.add_argument("dump")
    p.add_argument("--time", type=float, default=0.15)
    p = sub.add_parser("tracks")
    p.add_argument("dump")
    for p in sub.choices.values():
        p.add_argument("--t0", type=float, default=0.05, help="time of the jump (bed.in settle)")
        p.add_argument("--dt", type=float, default=5e-5)
        p.add_argument("-o", "--output", default=None)
    args = parser.parse_args(argv)
    if args.output is None:
        args.output = args.what + ".png"
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    {"diameter": plot_diameter, "porosity": plot_porosity, "velocity": plot_velocity,
     "tracks": plot_tracks}[args.what](args, plt)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
