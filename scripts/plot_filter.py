#!/usr/bin/python3
"""Plots of `tele3d eval filter` from its CSV files (thesis Fig. 3.5 and 3.6).

usage: plot_filter.py DIR
  DIR/hist_fit.csv -> DIR/hist_fit.png  deviation from the fitted surface, raw / bilateral / msda
  DIR/hist_gt.csv  -> DIR/hist_gt.png   deviation from the exact ground-truth surface (synthetic)
  DIR/profile.csv  -> DIR/profile.png   depth along the scanline, one panel per method
Missing CSV files are skipped. Needs matplotlib (Debian: python3-matplotlib).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SHOWN = ["none", "bilateral-kinfu", "msda"]  # Fig. 3.6 columns: raw / bilateral / ours
LABEL = {"none": "raw", "bilateral-kinfu": "bilateral (KinFu)", "msda": "msda (ours)"}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def shown(columns):
    cols = [c for c in SHOWN if c in columns]
    return cols if cols else [c for c in columns][:3]


def histogram(dir_, name, title):
    path = os.path.join(dir_, name + ".csv")
    if not os.path.exists(path):
        return
    head, rows = read_csv(path)
    lo = [float(r[0]) for r in rows]
    hi = [float(r[1]) for r in rows]
    methods = shown(head[2:])
    fig, axes = plt.subplots(1, len(methods), figsize=(4 * len(methods), 3.2), sharey=True)
    if len(methods) == 1:
        axes = [axes]
    for ax, m in zip(axes, methods):
        k = head.index(m)
        counts = [int(r[k]) for r in rows]
        ax.bar(lo, counts, width=[h - l for l, h in zip(lo, hi)], align="edge",
               color="#4c72b0", edgecolor="none")
        ax.set_title(LABEL.get(m, m))
        ax.set_xlabel("deviation (mm)")
    axes[0].set_ylabel("pixels")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(dir_, name + ".png"), dpi=110)
    plt.close(fig)


def profile(dir_):
    path = os.path.join(dir_, "profile.csv")
    if not os.path.exists(path):
        return
    head, rows = read_csv(path)
    cols = [c[:-3] for c in head[1:] if c.endswith("_mm") and c != "gt_mm"]
    methods = shown(cols)
    inreg = [r[-1] == "1" for r in rows]
    xs = [int(r[0]) for r, ok in zip(rows, inreg) if ok]
    fig, axes = plt.subplots(len(methods), 1, figsize=(8, 2.2 * len(methods)), sharex=True,
                             sharey=True)
    if len(methods) == 1:
        axes = [axes]
    gt_k = head.index("gt_mm") if "gt_mm" in head else None
    for ax, m in zip(axes, methods):
        k = head.index(m + "_mm")
        pts = [(int(r[0]), float(r[k])) for r, ok in zip(rows, inreg) if ok and r[k] != ""]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], lw=0.8, color="#c44e52")
        if gt_k is not None:
            g = [(int(r[0]), float(r[gt_k])) for r, ok in zip(rows, inreg) if ok and r[gt_k] != ""]
            ax.plot([p[0] for p in g], [p[1] for p in g], lw=0.6, color="k", alpha=0.6,
                    label="ground truth")
            ax.legend(loc="upper right", fontsize=7)
        ax.set_ylabel("depth (mm)")
        ax.set_title(LABEL.get(m, m), fontsize=9)
    axes[-1].set_xlabel("x (pixels)")
    if xs:
        axes[-1].set_xlim(min(xs), max(xs))
    fig.tight_layout()
    fig.savefig(os.path.join(dir_, "profile.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    histogram(d, "hist_fit", "deviation from the fitted surface")
    histogram(d, "hist_gt", "deviation from the ground-truth surface")
    profile(d)


if __name__ == "__main__":
    main()
