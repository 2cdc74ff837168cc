"""Summary of bench/bubble_speed_error.sh: bubble_speed_error.py OUT FINEST REF RES..."""
import os
import re
import sys

import numpy as np


def last_run(log):
    """Loop time, steps, atoms and the timing breakdown of the last run in a LAMMPS log."""
    text = open(log).read()
    loops = re.findall(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    wall, procs, steps, atoms = loops[-1]
    tail = text[text.rfind("Loop time of"):]
    sections = {}
    for name in ("Pair", "Neigh", "Comm", "Output", "Modify", "Other"):
        m = re.search(r"^%s\s*\|.*?\|\s*([\d.eE+-]+)\s*\|.*\|\s*([\d.]+)\s*$" % name, tail, re.M)
        if m is None:
            m = re.search(r"^%s\s*\|\s*\|\s*([\d.eE+-]+)\s*\|\s*\|\s*\|\s*([\d.]+)" % name, tail, re.M)
        if m:
            sections[name] = (float(m.group(1)), float(m.group(2)))
    cpu = re.findall(r"([\d.]+)% CPU use", text)
    sections["CPU use"] = (float(cpu[-1]) if cpu else float("nan"), 0.0)
    return float(wall), int(procs), int(steps), int(atoms), sections


def lost_atoms(log):
    """Atoms lost over the log (thermo_modify lost warn): first count minus last count."""
    counts = [int(m) for m in re.findall(r"Loop time of [\d.eE+-]+ on \d+ procs for \d+ steps with (\d+) atoms", open(log).read())]
    created = re.search(r"BUBBLE case \S+ res \S+ vinj \S+ umf \S+ atoms (\d+)", open(log).read())
    first = int(created.group(1)) if created else counts[0]
    return first - counts[-1]


def series(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    return data[:, 0], data[:, 1]


def de_errors(tf, df, t, d, tmax=0.25):
    """D_e(t) of a run (t, d) against the finest run (tf, df), at the finest run's samples up
    to tmax, the run's series interpolated: the largest difference over all of them; and,
    with the time from which the run itself reports a bubble, the largest over the samples
    from then on.  compute fvm/bubble reports D_e = 0 until the bubble covers min/size (two
    cells of the run's own grid), so the first maximum is mostly the onset on the coarser
    grid, the second the bubble's size once both runs see it."""
    mask = tf <= tmax + 1e-9
    diff = np.abs(np.interp(tf, t, d) - df)
    seen = t[d > 0]
    if seen.size == 0:
        return float(np.max(diff[mask])), float("nan"), float("nan")
    onset = float(seen[0])
    after = mask & (tf >= onset - 1e-9)
    return float(np.max(diff[mask])), float(np.max(diff[after])), onset


def main(out, finest, ref, resolutions):
    tf, df = series(os.path.join(out, "bubble_res%s.txt" % finest))
    rows = []
    for r in resolutions:
        wall, procs, steps, atoms, sec = last_run(os.path.join(out, "log.res%s.np1" % r))
        t, d = series(os.path.join(out, "bubble_res%s.txt" % r))
        err, err_seen, onset = de_errors(tf, df, t, d)
        rows.append((r, atoms, wall, atoms * steps / wall, err, err_seen))
        lost = lost_atoms(os.path.join(out, "log.res%s.np1" % r))
        seen = "" if r == finest else (
            "; from t = %.3f s, when its grid first sees the bubble: %.4f m" % (onset, err_seen))
        print("bubble scene res %s: %d atoms, %d steps on %d rank: wall %.1f s (%.1f%% CPU use), "
              "%.3g particle-steps/s, max |D_e - D_e(res %s)| over t <= 0.25 s = %.4f m%s%s"
              % (r, atoms, steps, procs, wall, sec["CPU use"][0], atoms * steps / wall, finest, err,
                 seen, ", %d atoms left the box" % lost if lost else ""))
    for np_ in (1, 2):
        log = os.path.join(out, "log.res%s.np%d" % (ref, np_))
        wall, procs, steps, atoms, sec = last_run(log)
        parts = ", ".join("%s %.1f s (%.1f%%)" % (k, v[0], v[1]) for k, v in sec.items() if k != "CPU use")
        parts += ", %.1f%% CPU use" % sec["CPU use"][0]
        print("reference run res %s on %d rank(s): %d steps (%.2f s simulated), wall %.1f s: %s" %
              (ref, procs, steps, steps * 5e-5, wall, parts))
    w1 = last_run(os.path.join(out, "log.res%s.np1" % ref))[0]
    w2 = last_run(os.path.join(out, "log.res%s.np2" % ref))[0]
    print("1 -> 2 ranks speed-up of the reference run: %.2f" % (w1 / w2))
    alone_log = os.path.join(out, "log.alone")
    if os.path.exists(alone_log):
        alone, _, steps_short, _, _ = last_run(alone_log)
        both = [last_run(os.path.join(out, "log.pair_%s" % k))[0] for k in "ab"]
        ceiling = 2.0 * alone / max(both)
        print("machine: %d steps of res %s on 1 rank alone %.2f s, two copies at once %.2f s and "
              "%.2f s: a 2-rank run can be at most %.2f x faster here (2 x alone / slower copy); "
              "the reference run reached %.0f%% of that" % (steps_short, ref, alone, both[0], both[1],
                                                            ceiling, 100.0 * (w1 / w2) / ceiling))
    alternating = []
    for k in (1, 2, 3):
        logs = [os.path.join(out, "log.alt%d.np%d" % (k, n)) for n in (1, 2)]
        if all(os.path.exists(f) for f in logs):
            alternating.append((last_run(logs[0])[0], last_run(logs[1])[0]))
    if alternating:
        ratios = sorted(a / b for a, b in alternating)
        print("1 -> 2 ranks speed-up, %d alternating pairs of %d-step runs: %s (1 rank / 2 ranks, s); "
              "median %.2f" % (len(alternating), last_run(os.path.join(out, "log.alt1.np1"))[2],
                               ", ".join("%.2f/%.2f" % p for p in alternating),
                               ratios[len(ratios) // 2]))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 4))
        others = [row for row in rows if row[0] != finest]
        ax.loglog([w for _, _, w, _, _, _ in others], [e for _, _, _, _, e, _ in others], "o",
                  color="C0", label="all t <= 0.25 s")
        ax.loglog([w for _, _, w, _, _, _ in others], [e for _, _, _, _, _, e in others], "s",
                  color="C1", mfc="none", label="once its grid sees the bubble")
        for r, atoms, wall, rate, err, err_seen in others:    # both markers of a run share x
            ax.annotate("res %s" % r, (wall, err_seen), textcoords="offset points", xytext=(4, -10))
        ax.legend(fontsize=8)
        ax.set_xlabel("wall time of 0.30 s simulated, 1 rank (s)")
        ax.set_ylabel("max |D_e - D_e(finest)| (m)")
        ax.set_title("bubble scene: error vs wall time")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "bubble_speed_error.png"), dpi=120)
        print("plot: %s" % os.path.join(out, "bubble_speed_error.png"))
    except ImportError:
        pass


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:])
