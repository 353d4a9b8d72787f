#!/usr/bin/env python3
"""Totals of a bench/synth_side_by_side.sh table, per family, for the specs slugs solved.

    bench/synth_side_by_side_summary.py OUT.tsv

Per family (small examples, cinderella_stepmother, factory_assembly, moving_obstacle) and in total:
slugs' recorded seconds, each binary's CPU seconds (a run stopped at the limit counts as the limit),
the largest peak memory, and how many specs are more than 0.05 s slower than slugs; then the ratio of
each total to slugs', the median per-spec ratio, and any verdict that differs from the expected one.
"""
import statistics
import sys

FAMILIES = ["cinderella_stepmother", "factory_assembly", "moving_obstacle"]


def family(spec):
    for f in FAMILIES:
        if spec.startswith(f):
            return f
    return "small examples"


def secs(text):
    return float(text[1:]) if text.startswith(">") else float(text)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open(sys.argv[1], encoding="utf-8") as f:
        rows = [line.rstrip("\n").split("\t") for line in f][1:]
    fams = {}
    mismatches = []
    ratios = {"base": [], "new": []}
    for r in rows:
        spec, slugs, expected = r[0], r[1], r[2]
        base = (r[3], int(r[4]), r[5])
        new = (r[6], int(r[7]), r[8])
        for name, (s, _, v) in (("base", base), ("new", new)):
            if expected in ("realizable", "unrealizable") and v != expected and not s.startswith(">"):
                mismatches.append(f"{spec}: {name} says {v}, expected {expected}")
        if slugs.startswith(">"):
            continue
        sl = float(slugs)
        d = fams.setdefault(family(spec), {"n": 0, "slugs": 0.0, "base": 0.0, "new": 0.0,
                                           "base_mb": 0, "new_mb": 0, "base_slow": 0, "new_slow": 0})
        d["n"] += 1
        d["slugs"] += sl
        for name, (s, mb, _) in (("base", base), ("new", new)):
            t = secs(s)
            d[name] += t
            d[name + "_mb"] = max(d[name + "_mb"], mb)
            if t > sl + 0.05:
                d[name + "_slow"] += 1
            ratios[name].append(t / sl)
    tot = {k: 0 for k in ("n", "slugs", "base", "new", "base_slow", "new_slow")}
    tot["base_mb"] = tot["new_mb"] = 0
    print("family\tspecs\tslugs s\tbase s\tnew s\tbase MB\tnew MB\tslower than slugs+0.05 (base/new)")
    for name in ["small examples"] + FAMILIES:
        d = fams.get(name)
        if not d:
            continue
        print(f"{name}\t{d['n']}\t{d['slugs']:.2f}\t{d['base']:.2f}\t{d['new']:.2f}\t{d['base_mb']}\t"
              f"{d['new_mb']}\t{d['base_slow']}/{d['new_slow']}")
        for k in tot:
            tot[k] = max(tot[k], d[k]) if k.endswith("_mb") else tot[k] + d[k]
    print(f"total\t{tot['n']}\t{tot['slugs']:.2f}\t{tot['base']:.2f}\t{tot['new']:.2f}\t"
          f"{tot['base_mb']}\t{tot['new_mb']}\t{tot['base_slow']}/{tot['new_slow']}")
    if tot["slugs"] > 0:
        print(f"ratio to slugs: base {tot['base'] / tot['slugs']:.3f}, new {tot['new'] / tot['slugs']:.3f}; "
              f"median per-spec ratio: base {statistics.median(ratios['base']):.3f}, "
              f"new {statistics.median(ratios['new']):.3f}")
    print("verdict mismatches:", len(mismatches))
    for m in mismatches:
        print("  " + m)


if __name__ == "__main__":
    main()
