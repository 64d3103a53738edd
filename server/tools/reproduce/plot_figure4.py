#!/usr/bin/python3
"""Draws the paper's Figure 4 (Delta phi1 against c1 = c2 = c3) from figure4.csv.

Usage: plot_figure4.py figure4.csv figure4.png

Left: r = 0.025 m, M0 = 0 (the paper's Figure 4) under both presets.
Right: the same curves with r = 0.05 m (item 5) and with M0 = 100 N m (item 6);
runs that lock (the plate stops before the bottom) are marked with x.
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    1: "1: Dl = 0 (Db = 0)",
    2: "2: Dl = -0.1 mm, Db = 0",
    3: "3: Dl = -0.1 mm, Db = 0.5 m",
    4: "4: Dl = +0.1 mm, Db = 0.5 m",
    5: "5: Dl = +0.1 mm, Db = 0",
}


def main(src, dst):
    data = defaultdict(lambda: ([], [], []))
    with open(src, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["figure"], int(row["curve"]), row["preset"])
            c, d, s = data[key]
            c.append(float(row["stiffness_n_per_m"]) / 1e8)
            d.append(float(row["delta_phi1_percent"]))
            s.append(row["status"])
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.2), sharey=False)
    colors = {1: "k", 2: "tab:blue", 3: "tab:green", 4: "tab:orange", 5: "tab:red"}
    for curve in range(1, 6):
        for preset, style in (("paper_reproduction", "-"), ("as_printed", ":")):
            c, d, _ = data[("figure4", curve, preset)]
            left.plot(c, d, style, color=colors[curve], marker="o" if style == "-" else None, markersize=3,
                      label=LABELS[curve] if preset == "paper_reproduction" else None)
        for fam, style in (("figure4_r050", "-"), ("figure4_m0_100", "--")):
            c, d, s = data[(fam, curve, "paper_reproduction")]
            right.plot(c, d, style, color=colors[curve])
            locked = [(x, y) for x, y, st in zip(c, d, s) if st != "ok"]
            if locked:
                right.plot(*zip(*locked), "x", color=colors[curve], markersize=6)
    left.set_title("Figure 4: D = 0.1, r = 0.025 m, M0 = 0\n(solid: paper_reproduction, dotted: as_printed)")
    right.set_title("r = 0.05 m (solid, x = friction locking) and M0 = 100 N m (dashed)\npaper_reproduction preset")
    for ax in (left, right):
        ax.set_xlabel("c1 = c2 = c3  [1e8 N/m]")
        ax.set_ylabel("Delta phi1  [%]")
        ax.grid(True, alpha=0.3)
    left.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
