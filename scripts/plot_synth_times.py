#!/usr/bin/env python3
"""Time against size for the three generated families of the slugs suite, as an SVG (no plotting
library needed).

    scripts/plot_synth_times.py RESULTS.tsv OUT.svg

RESULTS.tsv: one row per specification, tab-separated: the .slugsin name, rampart's CPU seconds (or
">60" for a run stopped at the limit) and the verdict. slugs' recorded seconds and the bit counts come
from tests/data/slugs/expected.tsv. Size is the number of encoding bits (inputs + outputs); a run
stopped at the 60 s limit is drawn at 60 s as an open marker. The y axis is logarithmic.
"""
import math
import os
import sys

FAMILIES = [("moving_obstacle", "moving_obstacle N×N"),
            ("factory_assembly", "factory_assembly"),
            ("cinderella_stepmother", "cinderella_stepmother")]
LIMIT = 60.0


def read_tsv(path):
    with open(path, encoding="utf-8") as f:
        return [line.rstrip("\n").split("\t") for line in f if line.strip()]


def seconds(text):
    """(seconds, stopped at the limit)"""
    if text.startswith(">"):
        return LIMIT, True
    return float(text), False


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    here = os.path.dirname(os.path.abspath(__file__))
    expected = read_tsv(os.path.join(here, "..", "tests", "data", "slugs", "expected.tsv"))[1:]
    ours = {}
    for i, row in enumerate(read_tsv(sys.argv[1])):
        if len(row) < 2:
            sys.exit(f"{sys.argv[1]}:{i + 1}: expected 'spec<TAB>seconds<TAB>verdict'")
        try:
            ours[row[0]] = seconds(row[1])
        except ValueError:
            sys.exit(f"{sys.argv[1]}:{i + 1}: '{row[1]}' is not a number of seconds or '>60'")
    series = []  # per family: (bits, slugs (s, stopped), rampart (s, stopped) or None)
    for prefix, _ in FAMILIES:
        pts = []
        for row in expected:
            if not row[0].startswith(prefix):
                continue
            bits = int(row[5]) + int(row[6])
            pts.append((bits, seconds(row[4]), ours.get(row[0])))
        pts.sort(key=lambda p: p[0])
        series.append(pts)

    pw, ph, ml, mr, mt, mb = 300, 240, 60, 15, 40, 45
    width = ml + len(FAMILIES) * (pw + mr) + 10
    height = mt + ph + mb + 30
    lo, hi = 0.01, 100.0
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>']

    def y_of(s):
        s = min(max(s, lo), hi)
        return mt + ph * (math.log10(hi) - math.log10(s)) / (math.log10(hi) - math.log10(lo))

    for k, ((_, title), pts) in enumerate(zip(FAMILIES, series)):
        x0 = ml + k * (pw + mr)
        bits = [p[0] for p in pts]
        bmin, bmax = min(bits) - 1, max(bits) + 1

        def x_of(b, x0=x0, bmin=bmin, bmax=bmax):
            return x0 + pw * (b - bmin) / (bmax - bmin)

        out.append(f'<rect x="{x0}" y="{mt}" width="{pw}" height="{ph}" fill="none" stroke="#888"/>')
        out.append(f'<text x="{x0 + pw / 2}" y="{mt - 10}" text-anchor="middle" '
                   f'font-size="13">{title}</text>')
        for e in range(-2, 3):
            y = y_of(10.0 ** e)
            out.append(f'<line x1="{x0}" y1="{y:.1f}" x2="{x0 + pw}" y2="{y:.1f}" stroke="#eee"/>')
            if k == 0:
                out.append(f'<text x="{x0 - 5}" y="{y + 4:.1f}" text-anchor="end">{10.0 ** e:g}</text>')
        ylim = y_of(LIMIT)
        out.append(f'<line x1="{x0}" y1="{ylim:.1f}" x2="{x0 + pw}" y2="{ylim:.1f}" '
                   f'stroke="#c00" stroke-dasharray="4,3"/>')
        step = 5 if bmax - bmin <= 40 else 10
        for b in range(int(math.ceil(bmin / step)) * step, bmax + 1, step):
            out.append(f'<text x="{x_of(b):.1f}" y="{mt + ph + 14}" text-anchor="middle">{b}</text>')
        out.append(f'<text x="{x0 + pw / 2}" y="{mt + ph + 30}" text-anchor="middle">'
                   f'encoding bits (inputs + outputs)</text>')
        for idx, colour, shape in ((1, "#1f77b4", "circle"), (2, "#ff7f0e", "square")):
            prev = None
            for p in pts:
                if p[idx] is None:
                    continue
                s, stopped = p[idx]
                x, y = x_of(p[0]), y_of(s)
                if prev and not stopped and not prev[2]:
                    out.append(f'<line x1="{prev[0]:.1f}" y1="{prev[1]:.1f}" x2="{x:.1f}" '
                               f'y2="{y:.1f}" stroke="{colour}" stroke-opacity="0.5"/>')
                prev = (x, y, stopped)
                fill = "white" if stopped else colour
                if shape == "circle":
                    out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="{fill}" '
                               f'stroke="{colour}"/>')
                else:
                    out.append(f'<rect x="{x - 3.5:.1f}" y="{y - 3.5:.1f}" width="7" height="7" '
                               f'fill="{fill}" stroke="{colour}"/>')
    out.append(f'<text x="18" y="{mt + ph / 2}" text-anchor="middle" '
               f'transform="rotate(-90 18 {mt + ph / 2})">CPU seconds (log)</text>')
    ly = height - 10
    out.append(f'<circle cx="{ml + 5}" cy="{ly - 4}" r="4" fill="#1f77b4"/>'
               f'<text x="{ml + 14}" y="{ly}">slugs (recorded)</text>')
    out.append(f'<rect x="{ml + 126}" y="{ly - 7.5}" width="7" height="7" fill="#ff7f0e"/>'
               f'<text x="{ml + 138}" y="{ly}">rampart</text>')
    out.append(f'<circle cx="{ml + 210}" cy="{ly - 4}" r="4" fill="white" stroke="#555"/>'
               f'<text x="{ml + 219}" y="{ly}">open: stopped at the 60 s limit (dashed)</text>')
    out.append("</svg>")
    tmp = sys.argv[2] + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
    os.replace(tmp, sys.argv[2])


if __name__ == "__main__":
    main()
