#!/usr/bin/python3
"""Gas-fraction maps of the jet-bed runs of bench/sdph_vs_dem.sh side by side: rows DEM and
SDPH at each PPC, columns the times after the jump.  Reads the fix fvm/gas VTK pieces
(prefix_STEP_RANK.vti, ascii); the DEM slab's grid is averaged over its depth (y).
Usage: jet_bed_porosity.py OUT "PPC..." "T..." PNG   (the jump at DEM_SETTLE and SDPH_SETTLE
from the environment, default 0.1 s as the bench's; each map is the VTK output nearest in
time to the jump + T, from the grid's .pvd collection, so the adaptive SDPH step of
DTADAPT works too; the title gives the output's own time)."""
import glob
import os
import re
import sys

import numpy as np


def nearest_output(prefix, time):
    """The step and time of the VTK output of the .pvd collection nearest to time (s)."""
    try:
        text = open(f"{prefix}.pvd").read()
    except FileNotFoundError:
        return None, None
    outs = [(float(t), int(n)) for t, n in
            re.findall(r'timestep="([^"]+)" part="0" file="[^"]*_(\d+)\.pvti"', text)]
    if not outs:
        return None, None
    t, n = min(outs, key=lambda o: abs(o[0] - time))
    return n, t


def grid(prefix, step):
    pieces = sorted(glob.glob(f"{prefix}_{step}_*.vti"))
    if not pieces:
        return None
    cells = {}
    for path in pieces:
        text = open(path).read()
        ext = [int(v) for v in re.search(r'Piece Extent="([^"]+)"', text).group(1).split()]
        block = re.search(r'Name="alpha_g" format="ascii">\n(.*?)</DataArray>', text, re.S)
        vals = np.array([float(v) for v in block.group(1).split()])
        nx, ny, nz = ext[1] - ext[0], ext[3] - ext[2], ext[5] - ext[4]
        cells[tuple(ext)] = vals.reshape(nz, ny, nx)
    xmax = max(e[1] for e in cells)
    ymax = max(e[3] for e in cells)
    zmax = max(e[5] for e in cells)
    full = np.zeros((zmax, ymax, xmax))
    for e, v in cells.items():
        full[e[4]:e[5], e[2]:e[3], e[0]:e[1]] = v
    # 2-D runs: one z layer, vertical y; 3-D slab: average over the depth y, vertical z
    return full[0] if zmax == 1 else full.mean(axis=1)


def main():
    out, ppcs, times, png = sys.argv[1], sys.argv[2].split(), [float(t) for t in sys.argv[3].split()], sys.argv[4]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dem_settle = float(os.environ.get("DEM_SETTLE", "0.1"))
    sdph_settle = float(os.environ.get("SDPH_SETTLE", "0.1"))
    rows = [("CFD-DEM", f"{out}/dem_gas", dem_settle)]
    for p in ppcs:
        rows.append((f"SDPH ppc {p}", f"{out}/sdph{p}_gas", sdph_settle))
    fig, axes = plt.subplots(len(rows), len(times), figsize=(2.0 * len(times), 2.6 * len(rows)),
                             squeeze=False)
    for r, (name, prefix, settle) in enumerate(rows):
        for c, t in enumerate(times):
            ax = axes[r][c]
            step, tout = nearest_output(prefix, settle + t)
            g = grid(prefix, step) if step is not None else None
            ax.set_xticks([])
            ax.set_yticks([])
            if g is None:
                ax.set_title(f"{name}\nt = {t:g} s: none", fontsize=7)
                continue
            im = ax.imshow(g, origin="lower", extent=(0, 60, 0, 120), vmin=0.35, vmax=1.0,
                           cmap="viridis")
            ax.contour(np.linspace(2.5, 57.5, g.shape[1]), np.linspace(2.5, 117.5, g.shape[0]),
                       g, levels=[0.85], colors="w", linewidths=0.8)
            ax.set_ylim(0, 90)
            ax.set_title(f"{name}, t = {tout - settle:.3g} s", fontsize=7)
    fig.colorbar(im, ax=axes, shrink=0.6, label="alpha_g (contour 0.85)")
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
