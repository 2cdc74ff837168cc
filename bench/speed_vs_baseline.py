#!/usr/bin/env python3
"""Summary of bench/speed_vs_baseline.sh: per pair the wall times and ratio, medians with
their spread, 1 -> 2 ranks, D_e(t) against the baseline, timing breakdowns, 3-D speed.

    speed_vs_baseline.py OUT PAIRS
"""
import re
import statistics
import sys

out, pairs = sys.argv[1], int(sys.argv[2])
SECTIONS = ("Pair", "Neigh", "Comm", "Modify")


def run_dir(scene, side, np, k):
    return f"{out}/{scene}.{side}.np{np}.{k}"


def wall(d):
    with open(f"{d}/wall") as f:
        return float(f.read())


def log_text(d):
    with open(f"{d}/log.lammps") as f:
        return f.read()


def breakdown(d):
    """LAMMPS's section times (avg over ranks) summed over the runs of the log."""
    total = dict.fromkeys(SECTIONS, 0.0)
    for line in log_text(d).splitlines():
        m = re.match(r"^(\w+)\s*\|\s*[\d.e+-]+\s*\|\s*([\d.e+-]+)\s*\|", line)
        if m and m.group(1) in total:
            total[m.group(1)] += float(m.group(2))
    return total


def series(d):
    """(t, D_e, detached, t_detach) rows of the bubble series file of the run."""
    rows = []
    with open(f"{d}/bubble.txt") as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.append((v[0], v[1], v[5], v[6]))
    return rows


def spread(values):
    return f"median {statistics.median(values):.2f} (range {min(values):.2f}-{max(values):.2f}, {len(values)} pairs)"


for np in (2, 1):
    ratios = []
    for k in range(1, pairs + 1):
        b, c = wall(run_dir("bubble", "base", np, k)), wall(run_dir("bubble", "current", np, k))
        ratios.append(b / c)
        print(f"bubble res 1, {np} rank(s), pair {k}: baseline {b:.1f} s, current {c:.1f} s, speed-up {b / c:.2f}")
    print(f"bubble res 1, {np} rank(s): speed-up {spread(ratios)}")
for side in ("base", "current"):
    r = [wall(run_dir("bubble", side, 1, k)) / wall(run_dir("bubble", side, 2, k)) for k in range(1, pairs + 1)]
    print(f"bubble res 1, {side}: 1 -> 2 ranks speed-up {spread(r)}")

def interpolate(rows, t):
    """D_e of a series at time t, linear between its samples."""
    for (t0, d0, *_), (t1, d1, *_) in zip(rows, rows[1:]):
        if t0 <= t <= t1:
            return d0 + (d1 - d0) * (t - t0) / (t1 - t0) if t1 > t0 else d1
    return None


def detachment(rows):
    return next((td for t, de, det, td in rows if det > 0), -1.0)


def spacing(rows):
    return max(b[0] - a[0] for a, b in zip(rows, rows[1:]))


# D_e(t) of every run against the baseline's 1-rank run of the same round, at the run's own
# thermo samples (an adaptive timestep puts them off the baseline's: its series is interpolated)
for np in (1, 2):
    worst, samples, lines = 0.0, 0, []
    for k in range(1, pairs + 1):
        ref = series(run_dir("bubble", "base", 1, k))
        for side in ("base", "current"):
            if side == "base" and np == 1:
                continue
            rows = series(run_dir("bubble", side, np, k))
            for t, de, det, td in rows:
                if 0.05 - 1e-9 <= t <= 0.30 + 1e-9:
                    de_ref = interpolate(ref, t)
                    if de_ref is not None:
                        worst = max(worst, abs(de - de_ref))
                        samples += 1
            tdet, tdet_ref = detachment(rows), detachment(ref)
            sample = max(spacing(rows), spacing(ref))
            within = "within" if abs(tdet - tdet_ref) <= sample + 1e-9 else "NOT within"
            lines.append(f"{side} np{np} round {k}: detached at {tdet:.4g} s (baseline np1 {tdet_ref:.4g} s, "
                         f"{within} one sample of {sample:.4g} s)")
    if samples == 0:
        sys.exit(f"no D_e samples in 0.05-0.30 s for {np} rank(s)")
    print(f"D_e, {np} rank(s): max |D_e - D_e(baseline, 1 rank)| over 0.05-0.30 s = {1000 * worst:.2f} mm "
          f"({samples} samples); " + "; ".join(lines))

for np in (1, 2):
    for side in ("base", "current"):
        times = [breakdown(run_dir("bubble", side, np, k)) for k in range(1, pairs + 1)]
        walls = [wall(run_dir("bubble", side, np, k)) for k in range(1, pairs + 1)]
        med = {s: statistics.median(t[s] for t in times) for s in SECTIONS}
        print(f"bubble res 1, {side}, {np} rank(s), medians: wall {statistics.median(walls):.1f} s, " +
              ", ".join(f"{s} {med[s]:.1f} s" for s in SECTIONS))

rates = {"base": [], "current": []}
for k in range(1, pairs + 1):
    for side in rates:
        d = run_dir("bed3d", side, 2, k)
        text = log_text(d)
        m = re.search(r"Loop time of ([\d.e+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
        rates[side].append(int(m.group(2)) * int(m.group(3)) / float(m.group(1)))
    print(f"3-D bed, 2 ranks, pair {k}: baseline {rates['base'][-1]:.3g}, current {rates['current'][-1]:.3g} particle-steps/s")
r3 = [c / b for b, c in zip(rates["base"], rates["current"])]
print(f"3-D bed, 2 ranks: {m.group(3)} atoms, current/baseline particle-steps/s {spread(r3)}")
