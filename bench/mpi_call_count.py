#!/usr/bin/env python3
"""MPI calls per gas step from two runs under bench/mpi_call_count.c (bench/mpi_call_count.sh).

    mpi_call_count.py RUN0 RUN1 LMP NP EVERY

RUN0, RUN1: folders of two runs that agree up to RUN0's end (RUN1 runs on); each holds
log.lammps and count.<rank>.  LMP: the executable (its call stacks are resolved with
addr2line -i, inlined frames included).  EVERY: the gas interval (fix fvm/gas every).
Prints per rank the calls of each kind per gas step of RUN1 beyond RUN0, split by phase
(the innermost frame of a known function), and the synchronisations: reductions (the
collectives) and waits (Wait, Waitall, Waitany, Recv, Sendrecv: the completions of a halo
or ghost exchange).  The last column, the wall time inside the calls over the whole
longer run (settling included), is a timing: indicative only on a shared machine.
"""
import collections
import re
import subprocess
import sys

COLLECTIVES = {"Allreduce", "Reduce", "Bcast", "Barrier", "Allgather", "Allgatherv", "Gather",
               "Gatherv", "Scatterv", "Alltoall", "Alltoallv", "Scan", "Exscan"}
WAITS = {"Wait", "Waitall", "Waitany", "Recv", "Sendrecv"}

# (regex on the demangled function name, phase), tried on each frame from the innermost out;
# the first match names the phase of the call
PHASES = [
    (r"GasSolver::(pcg|vcycle|smooth|solve_direct_coarse|factor_direct_coarse|coarse_operators)\b",
     "gas: pressure CG + multigrid"),
    (r"GasSolver::pressure_correction\b", "gas: pressure correction, rest"),
    (r"GasSolver::solve_momentum\b", "gas: momentum BiCGStab"),
    (r"GasSolver::build_hierarchy|GasSolver::setup_direct_coarse", "gas: multigrid set-up"),
    (r"GasSolver::step\b", "gas: SIMPLEC loop, rest"),
    (r"GasEnergy::", "gas: energy"),
    (r"GasSpecies::", "gas: species"),
    (r"KEpsilon|Turbulence", "gas: turbulence"),
    (r"FixFVMGas::advance_gas\b", "fix fvm/gas: gas step, rest"),
    (r"FixFVMGas::", "fix fvm/gas: coupling, checks"),
    (r"ComputeFVMBubble::", "compute fvm/bubble"),
    (r"PairSDPHKTGF::", "pair sdph/ktgf"),
    (r"FixWallPenalty::", "fix wall/penalty"),
    (r"FixSDPHDt::", "fix sdph/dt"),
    (r"LAMMPS_NS::(Comm\w*|Irregular)::", "LAMMPS comm"),
    (r"LAMMPS_NS::(Neighbor|NPair\w*|NBin\w*|NStencil\w*)::", "LAMMPS neighbor"),
    (r"LAMMPS_NS::(Thermo|Output|Compute\w*|Variable|Finish)::", "LAMMPS thermo/output"),
    (r"LAMMPS_NS::(Fix\w*)::", "LAMMPS other fixes"),
]


def read_counts(path):
    totals, stacks, seconds, slots = {}, collections.Counter(), collections.Counter(), {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0].startswith("#"):
                continue
            if w[0] == "total":
                totals[w[1]] = int(w[2])
            elif w[0] == "stack":
                key = (w[1], tuple(w[5:]))
                stacks[key] += int(w[2])
                seconds[key] += float(w[3])
                slots[int(w[4])] = key
            elif w[0] == "stacks_dropped":
                sys.exit(f"mpi_call_count: {path}: {w[1]} stacks dropped (raise kSlots)")
    return totals, stacks, seconds, slots


def read_trace(path):
    """the synchronising calls in order: (stack slot, seconds)"""
    with open(path) as f:
        return [(int(a), float(b)) for a, b in (line.split() for line in f)]


def steps_run(log):
    """steps of all runs in the log (the 'Loop time ... for N steps' lines)"""
    text = open(log).read()
    return sum(int(n) for n in re.findall(r"^Loop time of \S+ on \d+ procs for (\d+) steps", text,
                                          re.M))


def symbolize(lmp, offsets):
    """offset -> the function names at it, innermost (inlined) first"""
    offsets = sorted(offsets)
    names = {}
    for k in range(0, len(offsets), 2000):
        chunk = offsets[k:k + 2000]
        out = subprocess.run(["addr2line", "-f", "-i", "-C", "-a", "-e", lmp] +
                             ["0x" + o for o in chunk], capture_output=True, text=True,
                             check=True).stdout.splitlines()
        cur = None
        i = 0
        while i < len(out):
            line = out[i]
            if line.startswith("0x"):
                cur = format(int(line, 16), "x")
                names[cur] = []
                i += 1
                continue
            names[cur].append(line)    # function, then file:line
            i += 2
    return names


def phase_of(frames, names):
    for off in frames:
        for fn in names.get(off, []):
            for pattern, phase in PHASES:
                if re.search(pattern, fn):
                    return phase
    return "other"


def main():
    run0, run1, lmp, np, every = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(
        sys.argv[5])
    s0, s1 = steps_run(f"{run0}/log.lammps"), steps_run(f"{run1}/log.lammps")
    gas_steps = s1 // every - s0 // every
    if gas_steps <= 0:
        sys.exit(f"mpi_call_count: no gas steps between the runs ({s0} and {s1} steps)")
    counts = [[read_counts(f"{run}/count.{r}") for r in range(np)] for run in (run0, run1)]
    offsets = set()
    for per_run in counts:
        for _, stacks, _, _ in per_run:
            for _, frames in stacks:
                offsets.update(frames)
    names = symbolize(lmp, offsets)
    print(f"mpi_call_count: {gas_steps} gas steps ({s1 - s0} steps, steps {s0}-{s1}) of the "
          f"longer run beyond the shorter; per gas step:")
    for r in range(np):
        by_phase = collections.defaultdict(collections.Counter)
        wall = collections.Counter()    # seconds inside the calls in the longer run, per phase
        for sign, per_run in ((-1, counts[0]), (1, counts[1])):
            for (call, frames), n in per_run[r][1].items():
                phase = phase_of(frames, names)
                by_phase[phase][call] += sign * n
                if sign > 0:
                    wall[phase] += per_run[r][2][(call, frames)]
        calls = sorted({c for p in by_phase.values() for c in p if p[c]})
        head = f"{'rank ' + str(r) + ' phase':34s}" + "".join(f"{c:>10s}" for c in calls) + \
            f"{'reduct.':>9s}{'waits':>8s}{'syncs':>8s}{'s in MPI':>10s}"
        print(head)
        total, wall_gas, wall_all = collections.Counter(), 0.0, 0.0
        for phase in sorted(by_phase, key=lambda p: (p.startswith("LAMMPS") or p == "other", p)):
            c = by_phase[phase]
            if not any(c.values()):
                continue
            total.update(c)
            wall_all += wall[phase]
            if phase.startswith(("gas:", "fix fvm/gas")):
                wall_gas += wall[phase]
            red = sum(v for k, v in c.items() if k in COLLECTIVES) / gas_steps
            wait = sum(v for k, v in c.items() if k in WAITS) / gas_steps
            print(f"{phase:34s}" + "".join(f"{c[k] / gas_steps:10.2f}" for k in calls) +
                  f"{red:9.2f}{wait:8.2f}{red + wait:8.2f}{wall[phase]:10.3f}")
        gas = collections.Counter()
        for phase, c in by_phase.items():
            if phase.startswith(("gas:", "fix fvm/gas")):
                gas.update(c)
        for label, c, w in (("all fix fvm/gas", gas, wall_gas), ("all", total, wall_all)):
            red = sum(v for k, v in c.items() if k in COLLECTIVES) / gas_steps
            wait = sum(v for k, v in c.items() if k in WAITS) / gas_steps
            print(f"{label:34s}" + "".join(f"{c[k] / gas_steps:10.2f}" for k in calls) +
                  f"{red:9.2f}{wait:8.2f}{red + wait:8.2f}{w:10.3f}")


    trace_split(run0, run1, np, counts, names, gas_steps)


def trace_split(run0, run1, np, counts, names, gas_steps):
    """Latency against imbalance from the traces (MPI_CALL_COUNT_TRACE=1): per synchronising
    call of the gas steps between the runs, the shorter of the ranks' times is the call's own
    cost, the rest of each rank's time is its wait for the other."""
    try:
        first = [read_trace(f"{run0}/count.{r}.trace") for r in range(np)]
        trace = [read_trace(f"{run1}/count.{r}.trace") for r in range(np)]
    except FileNotFoundError:
        return
    n0, n1 = len(first[0]), len(trace[0])
    if any(len(t) != n0 for t in first) or any(len(t) != n1 for t in trace):
        print("mpi_call_count: the ranks' traces differ in length: no latency/imbalance split")
        return
    slots = [counts[1][r][3] for r in range(np)]
    own = collections.Counter()
    extra = [collections.Counter() for _ in range(np)]
    syncs = collections.Counter()
    for k in range(n0, n1):
        keys = [slots[r].get(trace[r][k][0]) for r in range(np)]
        if any(key is None for key in keys):
            print(f"mpi_call_count: call {k} has no stack: no latency/imbalance split")
            return
        # LAMMPS's borders may order a Sendrecv and a Wait differently on the two sides of
        # an exchange: the same phase is enough
        phases = {phase_of(key[1], names) for key in keys}
        if len(phases) > 1:
            print(f"mpi_call_count: call {k} differs between the ranks ({sorted(phases)}): no "
                  "latency/imbalance split")
            return
        phase = phases.pop()
        times = [trace[r][k][1] for r in range(np)]
        low = min(times)
        own[phase] += low
        syncs[phase] += 1
        for r in range(np):
            extra[r][phase] += times[r] - low
    print("mpi_call_count: time in the synchronisations per gas step (us; a timing: indicative "
          "only on a shared machine): the shorter of the ranks' times per call (latency, transfer) "
          "and each rank's wait beyond it (for the other rank)")
    print(f"{'phase':34s}{'syncs':>8s}{'own':>10s}" +
          "".join(f"{'wait r' + str(r):>10s}" for r in range(np)))
    rows = sorted(syncs, key=lambda p: (p.startswith("LAMMPS") or p == "other", p))
    for label, sel in [(p, [p]) for p in rows] + [
            ("all fix fvm/gas", [p for p in rows if p.startswith(("gas:", "fix fvm/gas"))]),
            ("all", rows)]:
        print(f"{label:34s}{sum(syncs[p] for p in sel) / gas_steps:8.2f}"
              f"{1e6 * sum(own[p] for p in sel) / gas_steps:10.1f}" +
              "".join(f"{1e6 * sum(extra[r][p] for p in sel) / gas_steps:10.1f}"
                      for r in range(np)))


if __name__ == "__main__":
    main()
