#!/usr/bin/env python3
"""Characterize a real scan and draw it: the office OctoMap of TUM RGB-D fr1/360 (data/real/), its
ceiling cut at 1.5 m, searched for 0.75 m ledges (the desks) with the template ledge-750 below.

    PYTHONPATH=build/python python3 examples/python/characterize_scan.py --out office.png

The scan is found beside the shipped templates (rampart.shipped_template_dir()): data/real/ of the
source tree, or share/rampart/real/ of an installed rampart; --map and --template take others.

The picture: the heights (unknown cells white), the traversable regions outlined, every accepted
feature's centre as a dot, and for each group its best feature as an arrow from its first end (the
floor) to its second (the desk top). Runs headless (matplotlib's Agg backend).
"""

import argparse
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rampart  # noqa: E402

# data/ of the source tree, or PREFIX/share/rampart installed: the parent of the shipped templates
DATA = os.path.dirname(os.fspath(rampart.shipped_template_dir()))

# the edge of an office desk about 0.75 m above the floor: floor columns, one don't-care column over
# the edge (real edges are ragged in a 2 cm OctoMap), then desk-top columns; 50 mm cells
# (tests/characterize/data/ledge-750.yaml)
LEDGE_750 = """\
name: ledge-750
kind: ledge
structure: ramp-750
description: "desk edge 0.60-0.90 m above the floor"
cell_size_m: 0.05
unknown_likelihood: 0.7
functions:
  F: {type: band, low_m: -0.05, high_m: 0.05, width_m: 0.01}
  T: {type: band, low_m: 0.60, high_m: 0.90, width_m: 0.01}
  ".": {type: constant, value: 1.0}
grid:
  - FFFF.TTTT
  - FFFF.TTTT
  - FFFF.TTTT
reference: [0, 1]
ends: [[0, 1], [8, 1]]
"""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default=os.path.join(DATA, "real", "freiburg1_360.bt"))
    parser.add_argument("--z-max", type=float, default=1.5, help="ceiling cut, metres")
    parser.add_argument("--template", action="append", default=None,
                        help="template file (default: ledge-750, a 0.75 m desk edge)")
    parser.add_argument("--out", default="characterized.png", help="the PNG to write")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        templates = args.template
        if not templates:
            templates = [os.path.join(tmp, "ledge-750.yaml")]
            with open(templates[0], "w") as f:
                f.write(LEDGE_750)
        # the five lines of docs/python.md
        m = rampart.load_map(args.map, z_max=args.z_max)
        c = rampart.characterize(m, templates=templates)
    for g in c.groups:
        f = c.features[g.members[0]]
        print(f"{g.template}: regions {g.regions[0]} -> {g.regions[1]}, {len(g.members)} features, "
              f"best at ({f.pose[0]:.2f}, {f.pose[1]:.2f}) score {f.score:.3f}")

    fig, ax = plt.subplots(figsize=(8, 8), dpi=100)
    heights = np.ma.masked_invalid(m.heights)
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("white")
    image = ax.imshow(heights, origin="lower", extent=m.extent, cmap=cmap, interpolation="nearest")
    fig.colorbar(image, ax=ax, shrink=0.8, label="height (m)")
    # region outlines: a contour at every change of region id
    cells = c.regions.cell_region
    xs = m.origin[0] + (np.arange(m.size_x) + 0.5) * m.resolution  # cell centres
    ys = m.origin[1] + (np.arange(m.size_y) + 0.5) * m.resolution
    ax.contour(xs, ys, (cells >= 0).astype(float), levels=[0.5], colors="black", linewidths=0.6)
    centres = np.array([f.pose[:2] for f in c.features]).reshape(-1, 2)
    ax.scatter(centres[:, 0], centres[:, 1], s=2, color="red", label=f"{len(c.features)} features")
    for g in c.groups:
        (x0, y0), (x1, y1) = c.features[g.members[0]].ends
        ax.annotate("", xy=(x1, y1), xytext=(x0, y0),
                    arrowprops=dict(arrowstyle="->", color="magenta", linewidth=2))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{os.path.basename(args.map)}: {len(c.regions)} regions, "
                 f"{len(c.features)} features in {len(c.groups)} groups")
    ax.legend(loc="lower left")
    fig.savefig(args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
