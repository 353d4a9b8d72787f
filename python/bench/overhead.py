#!/usr/bin/env python3
"""What a Python call of rampart costs over the same work from C++ (docs/python.md, "Overhead").

For each operation, the C++ reference (rampart._rampart._Reference, python/src/reference.cpp) and
this script time the same call on the same inputs, reading its result (every feature's pose and
score; every strategy state's values, or for "synth (unread)" the number of states only; the mission
log as a dict / as JSON). Both run in this one
process (the same library, allocator and caches).

The measure is the CPU time of the process (time.process_time, CLOCK_PROCESS_CPUTIME_ID in C++:
every thread of it, since the searches and missions run worker threads), which other programs on a
loaded machine inflate far less than wall time: while this process waits for a core its clock does
not run. The calls come in pairs, one from C++ and one from Python back to back (which goes first
alternates), many pairs per operation in short interleaved blocks, so that what changes on the
machine meanwhile (frequency, caches shared with other programs) changes both calls of a pair
alike. The overhead is the median of the paired differences (Python - C++), relative to the C++
median, with a distribution-free 95 % confidence interval (order statistics of the differences);
the same is shown for wall time.

The allocator is fixed for both (MALLOC_MMAP_THRESHOLD_, MALLOC_TRIM_THRESHOLD_: freed memory stays in
the heap; the script re-runs itself with them unless --system-malloc): with glibc's defaults a call's
time depends on what the process freed before it (a synthesis allocates BuDDy's tables afresh, ~90 MB,
and pays their page faults whenever glibc had returned such blocks to the kernel), which would charge
the order of the calls to one side or the other.

    PYTHONPATH=build/python python3 python/bench/overhead.py [--pairs 40] [--blocks 8]
        [--operations synth,run]
"""

import argparse
import math
import os
import pathlib
import statistics
import sys
import time

import rampart

ROOT = pathlib.Path(__file__).resolve().parents[2]

# each operation, and how many of its pairs a block holds relative to --pairs (a mission is ~1 s)
OPERATIONS = [("load_map", "load_map", 1.0), ("regions", "regions", 1.0),
              ("characterize", "characterize", 1.0),
              ("characterize (arrays)", "characterize", 1.0), ("synth", "synth", 1.0),
              ("synth (unread)", "synth_unread", 1.0), ("run", "run", 0.1)]


def python_calls():
    """{operation: the Python call}, on inputs prepared as the C++ reference prepares them."""
    office_file = ROOT / "data/real/freiburg1_360.bt"
    office = rampart.load_map(office_file, z_max=1.5)
    regions = rampart.regions(office)
    ledge = rampart.templates(ROOT / "tests/characterize/data/ledge-750.yaml")
    spec = ROOT / "tests/data/synth/counter.structuredslugs"
    scenario = ROOT / "data/scenarios/no-build.yaml"

    def characterize_objects():
        c = rampart.characterize(office, regions=regions, templates=ledge)
        return sum(f.pose[0] + f.score for f in c.features)

    def characterize_arrays():
        c = rampart.characterize(office, regions=regions, templates=ledge)
        return float((c.poses[:, 0] + c.scores).sum())

    def synth():
        r = rampart.synth(spec)
        return sum(sum(s["values"].values()) for s in r["strategy"]["states"])

    def synth_unread():
        return len(rampart.synth(spec)["strategy"]["states"])

    return {
        "load_map": lambda: rampart.load_map(office_file, z_max=1.5).heights[0, 0],
        "regions": lambda: len(rampart.regions(office)),
        "characterize": characterize_objects,
        "characterize (arrays)": characterize_arrays,
        "synth": synth,
        "synth (unread)": synth_unread,
        "run": lambda: len(rampart.run(scenario, 1)),
    }


def timed(work):
    """(wall s, process CPU s) of one call."""
    c0, t0 = time.process_time(), time.perf_counter()
    work()
    return time.perf_counter() - t0, time.process_time() - c0


def median_ci(values, confidence=0.95):
    """The median of values and a distribution-free confidence interval for it: the order
    statistics k and n+1-k with k the largest rank for which P(Binomial(n, 1/2) < k) <= alpha/2."""
    v = sorted(values)
    n = len(v)
    alpha = 1 - confidence
    k, below = 0, 0.0
    while True:
        p = math.comb(n, k) / 2 ** n  # P(X = k)
        if below + p > alpha / 2:
            break
        below += p
        k += 1
    if k == 0:  # too few values for the interval
        return statistics.median(v), -math.inf, math.inf
    return statistics.median(v), v[k - 1], v[n - k]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--pairs", type=int, default=40, help="pairs per operation and block")
    p.add_argument("--blocks", type=int, default=8)
    p.add_argument("--operations", default=",".join(name for name, _, _ in OPERATIONS),
                   help="comma-separated operations to time (default: all)")
    p.add_argument("--system-malloc", action="store_true",
                   help="keep glibc's default allocator settings (noisier)")
    a = p.parse_args()
    if not a.system_malloc and "MALLOC_MMAP_THRESHOLD_" not in os.environ:
        env = dict(os.environ, MALLOC_MMAP_THRESHOLD_=str(2 ** 31 - 1),
                   MALLOC_TRIM_THRESHOLD_=str(2 ** 62))
        os.execve(sys.executable, [sys.executable, *sys.argv], env)
    chosen = a.operations.split(",")
    unknown = sorted(set(chosen) - {name for name, _, _ in OPERATIONS})
    if unknown:
        p.error(f"--operations: unknown {', '.join(unknown)} "
                f"(known: {', '.join(name for name, _, _ in OPERATIONS)})")
    operations = [o for o in OPERATIONS if o[0] in chosen]
    reference = rampart._rampart._Reference(ROOT)
    calls = python_calls()
    pairs = {name: [] for name, _, _ in operations}  # [(C++ (wall, cpu), Python (wall, cpu))]
    for name, op, _ in operations:  # warm-up, not counted: first reads of files, first allocations
        reference.time(op)
        timed(calls[name])
    for block in range(a.blocks):
        for name, op, share in operations:
            for i in range(max(1, round(a.pairs * share))):
                if (i + block) % 2 == 0:
                    c = reference.time(op)
                    q = timed(calls[name])
                else:
                    q = timed(calls[name])
                    c = reference.time(op)
                pairs[name].append((c, q))
    with open("/proc/loadavg") as f:
        load = f.read().split()[:3]
    print(f"{a.blocks} blocks; per block {a.pairs} pairs of calls (run: "
          f"{max(1, round(a.pairs * 0.1))}); load average at the end {' '.join(load)}")
    print(f"{'':<22} {'CPU ms (median)':>17} {'CPU overhead':>26} {'wall overhead':>26}")
    print(f"{'operation':<22} {'C++':>8} {'Python':>8} {'median':>8} {'95% interval':>17} "
          f"{'median':>8} {'95% interval':>17} {'pairs':>6}")
    for name, _, _ in operations:
        ps = pairs[name]
        out = {}
        for k, what in ((1, "cpu"), (0, "wall")):
            c = [x[0][k] for x in ps]
            q = [x[1][k] for x in ps]
            cmed = statistics.median(c)
            med, lo, hi = median_ci([qi - ci for ci, qi in zip(c, q)])
            out[what] = (cmed, statistics.median(q), 100 * med / cmed, 100 * lo / cmed,
                         100 * hi / cmed)
        cc, qc, m, lo, hi = out["cpu"]
        _, _, mw, low, hiw = out["wall"]
        print(f"{name:<22} {1000 * cc:>8.2f} {1000 * qc:>8.2f} {m:>+7.1f}% "
              f"[{lo:>+6.1f}%, {hi:>+6.1f}%] {mw:>+7.1f}% [{low:>+6.1f}%, {hiw:>+6.1f}%] "
              f"{len(ps):>6}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
