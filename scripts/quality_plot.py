#!/usr/bin/python3
"""Plot an `easel quality` CSV: RMSE against frame time (log-log), one marker per knob, the
Pareto front joined. Usage: quality_plot.py ladder.csv out.png [title]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")  # headless
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    rows = read(sys.argv[1])
    if not rows:
        sys.exit(f"{sys.argv[1]}: no ladder rows")
    fig, ax = plt.subplots(figsize=(7, 5), dpi=110)
    markers = "osD^v<>p*h"
    for i, knob in enumerate(sorted({r["knob"] for r in rows})):
        pts = [r for r in rows if r["knob"] == knob]
        ax.scatter([float(r["ms"]) for r in pts], [max(float(r["rmse"]), 1e-9) for r in pts],
                   marker=markers[i % len(markers)], label=knob, s=36)
        for r in pts:
            ax.annotate(r["setting"], (float(r["ms"]), max(float(r["rmse"]), 1e-9)), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
    front = sorted((r for r in rows if r["pareto"] == "1"), key=lambda r: float(r["ms"]))
    ax.plot([float(r["ms"]) for r in front], [max(float(r["rmse"]), 1e-9) for r in front], "k--",
            lw=1, label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("GPU frame time (ms, median)")
    ax.set_ylabel("RMSE against the CPU reference at step 1/16")
    ax.set_title(sys.argv[3] if len(sys.argv) > 3 else sys.argv[1], fontsize=9)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(sys.argv[2])


if __name__ == "__main__":
    main()
