#!/usr/bin/env python3
"""What a Python call of rampart costs over the same work from C++ (docs/python.md, "Overhead").

For each operation, the C++ reference (rampart._rampart._reference_timings, python/src/reference.cpp)
and this script time the same call on the same inputs, reading its result (every feature's pose and
score; every strategy state's values; the mission log as a dict / as JSON). Both run in this one
process (the same library, allocator and caches), in alternating blocks so that a change of machine
load affects both alike. The table gives the fastest and the median call of each, and the Python
overhead of both (on a loaded machine the fastest is the better estimate of the work itself).

The allocator is fixed for both (MALLOC_MMAP_THRESHOLD_, MALLOC_TRIM_THRESHOLD_: freed memory stays in
the heap; the script re-runs itself with them unless --system-malloc): with glibc's defaults a call's
time depends on what the process freed before it (a synthesis allocates BuDDy's tables afresh, ~90 MB,
and pays their page faults whenever glibc had returned such blocks to the kernel), which would charge
the order of the calls to one side or the other.

    PYTHONPATH=build/python python3 python/bench/overhead.py [--repeats 20] [--blocks 3]
"""

import argparse
import os
import pathlib
import statistics
import sys
import time

import rampart

ROOT = pathlib.Path(__file__).resolve().parents[2]


def timed(repeats, work):
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        work()
        out.append(time.perf_counter() - t0)
    return out


def python_block(repeats):
    office_file = ROOT / "data/real/freiburg1_360.bt"
    office = rampart.load_map(office_file, z_max=1.5)
    regions = rampart.regions(office)
    ledge = rampart.templates(ROOT / "tests/characterize/data/ledge-750.yaml")
    spec = ROOT / "tests/data/synth/counter.structuredslugs"

    def characterize_objects():
        c = rampart.characterize(office, regions=regions, templates=ledge)
        return sum(f.pose[0] + f.score for f in c.features)

    def characterize_arrays():
        c = rampart.characterize(office, regions=regions, templates=ledge)
        return float((c.poses[:, 0] + c.scores).sum())

    def synth():
        r = rampart.synth(spec)
        return sum(sum(s["values"].values()) for s in r["strategy"]["states"])

    return {
        "load_map": timed(repeats, lambda: rampart.load_map(office_file, z_max=1.5).heights[0, 0]),
        "regions": timed(repeats, lambda: len(rampart.regions(office))),
        "characterize": timed(repeats, characterize_objects),
        "characterize (arrays)": timed(repeats, characterize_arrays),
        "synth": timed(repeats, synth),
        "run": timed(max(1, repeats // 10),
                     lambda: len(rampart.run(ROOT / "data/scenarios/no-build.yaml", 1))),
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=20)
    p.add_argument("--blocks", type=int, default=3)
    p.add_argument("--system-malloc", action="store_true",
                   help="keep glibc's default allocator settings (noisier)")
    a = p.parse_args()
    if not a.system_malloc and "MALLOC_MMAP_THRESHOLD_" not in os.environ:
        env = dict(os.environ, MALLOC_MMAP_THRESHOLD_=str(2 ** 31 - 1),
                   MALLOC_TRIM_THRESHOLD_=str(2 ** 62))
        os.execve(sys.executable, [sys.executable, *sys.argv], env)
    cpp, py = {}, {}
    for _ in range(a.blocks):
        for k, v in rampart._rampart._reference_timings(ROOT, a.repeats).items():
            cpp.setdefault(k, []).extend(v)
        for k, v in python_block(a.repeats).items():
            py.setdefault(k, []).extend(v)
    print(f"{'operation':<22} {'C++ ms':>17} {'Python ms':>17} {'overhead':>17}")
    print(f"{'':<22} {'min':>8} {'median':>8} {'min':>8} {'median':>8} {'min':>8} {'median':>8}"
          f"   ({a.blocks} blocks of {a.repeats} calls, run: of {max(1, a.repeats // 10)})")
    for k in py:
        c = cpp[k.split(" ")[0]]
        q = py[k]
        cmin, cmed, qmin, qmed = min(c), statistics.median(c), min(q), statistics.median(q)
        print(f"{k:<22} {1000 * cmin:>8.2f} {1000 * cmed:>8.2f} {1000 * qmin:>8.2f} "
              f"{1000 * qmed:>8.2f} {100 * (qmin - cmin) / cmin:>+7.1f}% "
              f"{100 * (qmed - cmed) / cmed:>+7.1f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
