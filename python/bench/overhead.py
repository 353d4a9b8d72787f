#!/usr/bin/env python3
"""What a Python call of rampart costs over the same work from C++ (docs/python.md, "Overhead").

For each operation, the C++ reference (rampart._rampart._reference_timings, python/src/reference.cpp)
and this script time the same call on the same inputs, reading its result (every feature's pose and
score; every strategy state's values; the mission log as a dict / as JSON). Both run in this one
process (the same library, allocator and caches), in alternating blocks so that a change of machine
load affects both alike. The table gives the medians and the Python overhead.

    PYTHONPATH=build/python python3 python/bench/overhead.py [--repeats 20] [--blocks 3]
"""

import argparse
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
    a = p.parse_args()
    cpp, py = {}, {}
    for _ in range(a.blocks):
        for k, v in rampart._rampart._reference_timings(ROOT, a.repeats).items():
            cpp.setdefault(k, []).extend(v)
        for k, v in python_block(a.repeats).items():
            py.setdefault(k, []).extend(v)
    print(f"{'operation':<22} {'C++ ms':>10} {'Python ms':>10} {'overhead':>9}  (medians of "
          f"{a.blocks} x {a.repeats} runs; run: {a.blocks} x {max(1, a.repeats // 10)})")
    for k in py:
        c = statistics.median(cpp[k.split(" ")[0]])
        q = statistics.median(py[k])
        print(f"{k:<22} {1000 * c:>10.2f} {1000 * q:>10.2f} {100 * (q - c) / c:>+8.1f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
