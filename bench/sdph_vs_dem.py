#!/usr/bin/python3
"""Summary of bench/sdph_vs_dem.sh: per run the cost (wall and CPU time, grain- or
particle-steps per second), D_e(t), the detachment, the bed pressure drop before the jump
and max |D_e - D_e(DEM)| over the growth, the cost ratio DEM/SDPH, and a plot of D_e(t).
Usage: sdph_vs_dem.py OUT PPC...  (OUT holds log.dem, dem_bubble.txt, log.sdphP,
sdph_bubbleP.txt; DEM_REF=path/dem_bubble.txt also compares the DEM with another DEM run,
e.g. at another gas step)."""
import os
import re
import sys

import numpy as np


def read_log(path):
    text = open(path).read()
    # each run's Loop line and its CPU use (none after "run N post no": the zero-step runs
    # of the adaptive in.sdph, CPU 0 for their microseconds)
    runs = re.findall(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms"
                      r"\n\n(?:([\d.]+)% CPU use)?", text)
    loops = [(float(a), int(b), int(c), int(d)) for a, b, c, d, _ in runs if int(c) > 0]
    cpu = [float(e) if e else float("nan") for _, _, c, _, e in runs if int(c) > 0]
    # average seconds per section over the ranks, summed over the runs
    sections = {}
    for name, avg in re.findall(r"^(Pair|Neigh|Comm|Output|Modify|Other) +\|[^|]*\| +([\d.eE+-]+)",
                                text, re.M):
        sections[name] = sections.get(name, 0.0) + float(avg)
    before = re.search(r"^JETBED \S+ before jump: dp ([\d.eE+-]+) Pa carried/weight ([\d.eE+-]+)", text, re.M)
    head = re.search(r"^JETBED model .*$", text, re.M).group(0)
    # a run stopped before the jump's print (or its log not flushed) has no such line
    dp, carried = (float(before.group(1)), float(before.group(2))) if before else (np.nan, np.nan)
    gas = re.search(r"^JETBED \S+ before jump: .* gas/weight ([\d.eE+-]+)", text, re.M)
    # in.sdph's result line gives the simulated time (its adaptive step varies)
    simulated = re.search(r"^JETBED \S+ result: .* simulated ([\d.eE+-]+) s", text, re.M)
    adaptive = re.search(r"^JETBED sdph adaptive: fix sdph/dt (\S+) (\S+) (\S+), limit on the fill (\S+) s",
                         text, re.M)
    return {"loops": loops, "cpu": cpu, "dp": dp, "carried": carried, "head": head,
            "sections": sections, "gas": float(gas.group(1)) if gas else np.nan,
            "simulated": float(simulated.group(1)) if simulated else None,
            "adaptive": adaptive.groups() if adaptive else None}


def print_pour(out):
    """The DEM pour of in.dem (start pour, no gas), run once: its cost and the bed."""
    try:
        text = open(f"{out}/log.pour").read()
    except FileNotFoundError:
        return
    loops = re.findall(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps", text)
    cpu = re.findall(r"([\d.]+)% CPU use", text)
    bed = re.search(r"^JETBED dem poured: (.*)$", text, re.M)
    if not loops or not bed:
        return
    wall, nprocs, steps = float(loops[0][0]), int(loops[0][1]), int(loops[0][2])
    print(f"DEM pour (once, no gas): {steps} steps on {nprocs} ranks: wall {wall:.1f} s, CPU "
          f"{wall * float(cpu[0]) / 100 * nprocs:.1f} s; {bed.group(1)}")


def read_series(path):
    rows = [list(map(float, line.split())) for line in open(path)
            if line.strip() and not line.startswith("#")]
    return np.array(rows)


def cost(log):
    """Wall and CPU seconds (all ranks) of the runs in the log, their steps, the ranks, and
    the wall and CPU seconds per simulated second (the settling and the jet alike: a run
    cut short keeps the settling run's Loop time).  The simulated time is the result
    line's (in.sdph), else steps x dt (a fixed step)."""
    walls = [w for w, _, _, _ in log["loops"]]
    nprocs = log["loops"][0][1]
    cpus = [w * c / 100 * nprocs for w, c in zip(walls, log["cpu"])]
    steps = sum(s for _, _, s, _ in log["loops"])
    simulated = log["simulated"]
    if simulated is None:
        simulated = steps * float(re.search(r" dt (\S+)", log["head"]).group(1))
    return sum(walls), sum(cpus), steps, nprocs, sum(walls) / simulated, sum(cpus) / simulated


def breakdown(log):
    sec = log["sections"]
    total = sum(sec.values())
    return ", ".join(f"{k} {v:.1f} s ({100 * v / total:.0f} %)" for k, v in sec.items() if k != "Output")


def detachment(series):
    det = series[:, 3] > 0.5
    if not det.any():
        return None, None
    k = int(np.argmax(det))
    return series[k, 4], series[k, 5]


def errors(ref, window, series, de_ref):
    """|D_e - D_e(ref)| at the reference's samples in the window (series interpolated):
    max, max / de_ref, mean, and max from t = 0.01 s (after the onset)."""
    if not window.any():
        return (float("nan"),) * 4
    t = ref[window, 0]
    diff = np.abs(np.interp(t, series[:, 0], series[:, 1]) - ref[window, 1])
    late = diff[t >= 0.01 - 1e-9]
    return (diff.max(), diff.max() / de_ref if de_ref > 0 else float("nan"), diff.mean(),
            late.max() if late.size else float("nan"))


def print_table(rows):
    """D_e (mm) every 10 ms after the jump, the series interpolated."""
    end = min(r[1][-1, 0] for r in rows)
    times = np.arange(0.01, end + 1e-9, 0.01)
    print("D_e (mm) at t (s) =   " + " ".join(f"{t:5.2f}" for t in times))
    for name, r in rows:
        print(f"  {name:18s}  " + " ".join(f"{1000 * np.interp(t, r[:, 0], r[:, 1]):5.1f}"
                                          for t in times))


def main():
    out, ppcs = sys.argv[1], sys.argv[2:]
    dem_log = read_log(f"{out}/log.dem")
    dem = read_series(f"{out}/dem_bubble.txt")
    atoms = dem_log["loops"][0][3]
    wall, cpu, steps, np_, wall_s, cpu_s = cost(dem_log)
    tdet, dedet = detachment(dem)
    t_growth = tdet if tdet is not None else dem[-1, 0]
    det_text = (f"detached at t = {tdet:.4g} s with D_e {dedet:.4g} m" if tdet is not None
                else f"not detached by t = {dem[-1, 0]:.3g} s")
    print(f"DEM: {atoms} grains, {steps} steps (logged runs) on {np_} ranks: wall {wall:.1f} s, "
          f"CPU {cpu:.1f} s ({wall_s:.0f} s wall, {cpu_s:.0f} s CPU per simulated second), "
          f"{atoms * steps / wall:.3g} grain-steps/s; dp before the jump {dem_log['dp']:.1f} Pa "
          f"(carried/weight {dem_log['carried']:.4f}, the gas alone {dem_log['gas']:.4f}); {det_text}")
    print_pour(out)
    print(f"DEM timing (mean over ranks): {breakdown(dem_log)}; CPU use "
          + "/".join(f"{c:.0f}%" for c in dem_log["cpu"]))
    print("DEM D_e(t): " + " ".join(f"{t:.3f}:{d:.4f}" for t, d in dem[:, :2]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    curve = []
    table = [("DEM", dem)]
    ax.plot(dem[:, 0], dem[:, 1] * 1000, "k-o", ms=3, label=f"CFD-DEM ({atoms} grains)")
    window = (dem[:, 0] > 0) & (dem[:, 0] <= t_growth + 1e-9)
    de_ref = dem[window, 1].max() if window.any() else 0.0
    for p in ppcs:
        log = read_log(f"{out}/log.sdph{p}")
        s = read_series(f"{out}/sdph_bubble{p}.txt")
        n = log["loops"][0][3]
        w, c, st, npp, ws, cs = cost(log)
        spacing = re.search(r"spacing (\S+)", log["head"]).group(1)
        gpp = atoms / n
        td, dd = detachment(s)
        dtext = (f"detached at t = {td:.4g} s with D_e {dd:.4g} m" if td is not None
                 else f"not detached by t = {s[-1, 0]:.3g} s")
        err, rel, mean_err, err_late = errors(dem, window, s, de_ref)
        print(f"SDPH ppc {p}: spacing {float(spacing) * 1000:.3g} mm, {n} particles "
              f"({gpp:.1f} DEM grains per particle), {st} steps on {npp} ranks: wall {w:.1f} s, "
              f"CPU {c:.1f} s ({ws:.1f} s wall, {cs:.1f} s CPU per simulated second), "
              f"{n * st / w:.3g} particle-steps/s; dp before the jump {log['dp']:.1f} Pa "
              f"(carried/weight {log['carried']:.4f}); {dtext}; max |D_e - D_e(DEM)| over "
              f"0 < t <= {t_growth:.3g} s = {err:.4f} m ({100 * rel:.1f} % of the DEM's "
              f"largest D_e {de_ref:.4f} m; from t = 0.01 s {err_late:.4f} m, "
              f"{100 * err_late / de_ref:.1f} %; mean {mean_err:.4f} m); cost ratio DEM/SDPH "
              f"per simulated second: wall {wall_s / ws:.0f}x, CPU {cpu_s / cs:.0f}x")
        if log["adaptive"]:
            every, frac, dtmax, limit0 = log["adaptive"]
            print(f"SDPH ppc {p} adaptive step: fix sdph/dt every {every}, fraction {frac}, "
                  f"dtmax {float(dtmax):.3g} s (gas step at most {int(every) * float(dtmax):.3g} s); "
                  f"limit on the fill {float(limit0):.3g} s; {st} steps, mean step "
                  f"{log['simulated'] / st:.3g} s")
        curve.append((ws, err, gpp, err_late, mean_err))
        print(f"SDPH ppc {p} timing (mean over ranks): {breakdown(log)}; CPU use "
              + "/".join(f"{c:.0f}%" for c in log["cpu"]))
        # the paper's bed (2.46 million grains of 285 um, 0.5 m deep; 8800 SDPH particles at
        # 5e-5 s) from the measured wall seconds per grain-step and per particle-step; the DEM
        # step scaled as t_c ~ d / sqrt(H) (kn from the bed's load at a fixed overlap)
        dem_dt = 8e-6 * (285e-6 / 1e-3) * (0.06 / 0.5) ** 0.5
        dem_paper = wall / (atoms * steps) * 2.46e6 * 0.35 / dem_dt
        sdph_paper = w / (n * st) * 8800 * 0.35 / 5e-5
        print(f"SDPH ppc {p} extrapolated to the paper's bed (0.35 s simulated): DEM "
              f"{dem_paper / 86400:.3g} days ({2.46e6 * 0.35 / dem_dt:.3g} grain-steps at "
              f"{wall / (atoms * steps) * 1e6:.3g} us), SDPH {sdph_paper / 60:.3g} min "
              f"({8800 * 0.35 / 5e-5:.3g} particle-steps at {w / (n * st) * 1e6:.3g} us): "
              f"ratio {dem_paper / sdph_paper:.3g}x")
        print(f"SDPH ppc {p} D_e(t): " + " ".join(f"{t:.3f}:{d:.4f}" for t, d in s[:, :2]))
        ax.plot(s[:, 0], s[:, 1] * 1000, "-", label=f"SDPH {float(spacing) * 1000:.3g} mm "
                f"({gpp:.0f} grains/particle)")
        table.append((f"ppc {p}", s))
    ref_path = os.environ.get("DEM_REF")
    if ref_path:    # the DEM at another gas step (e.g. the bench's earlier OUT)
        ref = read_series(ref_path)
        rwin = (ref[:, 0] > 0) & (ref[:, 0] <= t_growth + 1e-9)
        rref = ref[rwin, 1].max()
        err, rel, mean_err, err_late = errors(ref, rwin, dem, rref)
        print(f"DEM against DEM_REF ({ref_path}): max |D_e - D_e(ref)| over 0 < t <= "
              f"{t_growth:.3g} s = {err:.4f} m ({100 * rel:.1f} % of the reference's largest "
              f"D_e {rref:.4f} m; from t = 0.01 s {err_late:.4f} m, {100 * err_late / rref:.1f} %; "
              f"mean {mean_err:.4f} m)")
        ax.plot(ref[:, 0], ref[:, 1] * 1000, "k:", label="CFD-DEM, DEM_REF")
        table.insert(1, ("DEM_REF", ref))
    print_table(table)
    ax.set_xlabel("t after the jump (s)")
    ax.set_ylabel("bubble D_e (mm, per unit depth)")
    ax.set_title("jet-bubbling bed: SDPH against CFD-DEM (examples/jet-bed)")
    ax.legend(fontsize=8)
    # the error against the cost, three ways: the max over the growth (set by the onset, the
    # first 2 ms samples), the max from 0.01 s on, and the mean
    costs = [c[0] for c in curve]
    for k, (style, label) in enumerate([("b-o", "max over the growth"),
                                        ("g-s", "max from t = 0.01 s"),
                                        ("r-^", "mean")]):
        ax2.semilogx(costs, [c[[1, 3, 4][k]] * 1000 for c in curve], style, label=label)
    for c in curve:
        ax2.annotate(f"{c[2]:.0f} grains/particle", (c[0], c[1] * 1000), fontsize=7,
                     xytext=(3, 4), textcoords="offset points")
    ax2.axvline(wall_s, color="k", ls="--", label=f"CFD-DEM: {wall_s:.0f} s per simulated s")
    ax2.set_ylim(bottom=0)
    ax2.set_xlabel("wall seconds per simulated second (each run on its ranks, see the table)")
    ax2.set_ylabel("|D_e - D_e(DEM)| (mm)")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/sdph_vs_dem.png", dpi=120)


if __name__ == "__main__":
    main()
