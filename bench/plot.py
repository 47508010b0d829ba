#!/usr/bin/env python3
"""Plots of a wfc_bench run, read from its results.csv.

usage: python3 bench/plot.py [RESULTS_CSV] [--out DIR]

Writes into DIR (default: the CSV's directory):
  pareto.png        bits per vertex against decode speed, one point per codec
                    (the summary's meshes; a second row for the generated
                    families when the run had them), per-mesh points faint
  bpv_per_mesh.png  bits per vertex of every mesh, meshes sorted by face count
  scaling.png       encode/decode time and heap peak against mesh size (q 14)

Needs matplotlib (pip install matplotlib). Averages follow RESULTS.md: mean
bits per vertex, geometric-mean speed, over corpus meshes with at least 1000
faces (or all meshes with 1000 faces when the run had no corpus).
"""
import argparse
import csv
import math
import os
import sys
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

SUMMARY_MIN_FACES = 1000
FAMILY_COLOURS = {
    "wfc": ["#08519c", "#3182bd", "#6baed6", "#006d2c", "#31a354", "#74c476", "#54278f", "#756bb1"],
    "draco": ["#a50f15", "#de2d26", "#fb6a4a"],
    "meshopt": ["#c51b7d"],
    "naive": ["#636363"],
}
RECONSTRUCTION_MARKERS = ["o", "s", "D", "^", "v"]


def number(row, key):
    value = row.get(key, "")
    try:
        return float(value)
    except ValueError:
        return None


def load(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def codec_styles(rows):
    """Colour and marker per codec: colour by family and level, marker by wfc reconstruction."""
    codecs = OrderedDict()
    for r in rows:
        codecs.setdefault(r["codec"], (r["family"], r["reconstruction"]))
    reconstructions = sorted({rec for fam, rec in codecs.values() if fam == "wfc"})
    used = defaultdict(int)
    styles = {}
    for name, (family, rec) in codecs.items():
        palette = FAMILY_COLOURS.get(family, ["#000000"])
        colour = palette[used[family] % len(palette)]
        used[family] += 1
        marker = RECONSTRUCTION_MARKERS[reconstructions.index(rec) % len(RECONSTRUCTION_MARKERS)] if family == "wfc" else {
            "draco": "X", "meshopt": "P", "naive": "*"}.get(family, "o")
        styles[name] = (colour, marker)
    return styles


def usable(r):
    # Same rule as RESULTS.md: the codec ran, wfc was exact, and it was timed.
    if r["verdict"].startswith(("FAIL", "error")):
        return False
    return number(r, "decode_ms") is not None and number(r, "bytes") is not None


def summary_rows(rows, q, families=False):
    """The summary's meshes (corpus, or without a corpus every mesh but the large and family ones), or the families."""
    have_corpus = any(r["source"] == "corpus" for r in rows)

    def chosen(r):
        if families:
            return r["source"] == "family"
        return r["source"] == "corpus" if have_corpus else r["source"] not in ("family", "large")
    return [r for r in rows if int(r["q"]) == q and int(r["faces"]) >= SUMMARY_MIN_FACES and usable(r) and chosen(r)
            and r.get("keep_order", "0") != "1"]


def geomean(values):
    values = [v for v in values if v and v > 0]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else float("nan")


def plain_ticks(ax):
    """Log axes labelled 2, 5, 10, 20 instead of 2x10^0."""
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(matplotlib.ticker.FuncFormatter(
            lambda v, _: f"{v:g}" if f"{v:.1e}"[0] in "25" else ""))


def plot_pareto(rows, styles, qs, out):
    panel_sets = [False] + ([True] if any(r["source"] == "family" for r in rows) else [])
    fig, axes = plt.subplots(len(panel_sets), len(qs), figsize=(7 * len(qs), 6 * len(panel_sets)), squeeze=False)
    for (ax, q, families) in [(axes[i][j], q, f) for i, f in enumerate(panel_sets) for j, q in enumerate(qs)]:
        chosen = summary_rows(rows, q, families)
        if not chosen:
            ax.set_visible(False)
            continue
        by_codec = OrderedDict()
        for r in chosen:
            by_codec.setdefault(r["codec"], []).append(r)
        points = []
        for codec, rs in by_codec.items():
            colour, marker = styles[codec]
            xs = [number(r, "decode_mtri_s") for r in rs]
            ys = [number(r, "bpv") for r in rs]
            ax.scatter(xs, ys, s=8, color=colour, marker=marker, alpha=0.15, linewidths=0)
            x, y = geomean(xs), sum(ys) / len(ys)
            points.append((x, y, codec))
            ax.scatter([x], [y], s=90, color=colour, marker=marker, edgecolors="black", linewidths=0.6, label=codec,
                       zorder=3)
            if not codec.startswith("wfc"):  # wfc points cluster; the legend names them
                ax.annotate(codec, (x, y), textcoords="offset points", xytext=(6, 4), fontsize=7)
        # Pareto front: no other codec is both smaller and faster.
        front = sorted([p for p in points if not any(o[0] >= p[0] and o[1] <= p[1] and o != p for o in points)])
        if len(front) > 1:
            ax.plot([p[0] for p in front], [p[1] for p in front], color="black", linewidth=0.8, linestyle="--",
                    zorder=2, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("decode speed, million triangles/s (geometric mean)")
        ax.set_ylabel("bits per vertex (mean)")
        what = "generated family meshes" if families else "meshes"
        ax.set_title(f"q = {q}: {len(set(r['mesh'] for r in chosen))} {what} with >= {SUMMARY_MIN_FACES} faces")
        plain_ticks(ax)
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="center right")
    fig.suptitle("Size against decode speed (lower right is better); faint: single meshes")
    fig.tight_layout(rect=(0, 0, 0.85, 1))
    fig.savefig(os.path.join(out, "pareto.png"), dpi=110)
    plt.close(fig)


def per_mesh_codecs(rows):
    """wfc and Draco at level 7 (and Draco's 10), the other peers: the lines one can still tell apart."""
    keep = []
    for r in rows:
        c = r["codec"]
        if c in keep:
            continue
        if (r["family"] in ("wfc", "draco") and r["level"] in ("7", "10" if r["family"] == "draco" else "7")) or \
                r["family"] not in ("wfc", "draco"):
            keep.append(c)
    return keep


def plot_bpv_per_mesh(rows, styles, qs, out):
    shown = per_mesh_codecs(rows)
    meshes = OrderedDict()
    for r in rows:
        meshes.setdefault(r["mesh"], int(r["faces"]))
    names = sorted(meshes, key=lambda m: (meshes[m], m))
    index = {m: i for i, m in enumerate(names)}
    fig, axes = plt.subplots(len(qs), 1, figsize=(max(10, 0.16 * len(names) + 3), 5 * len(qs)), squeeze=False)
    for ax, q in zip(axes[:, 0], qs):
        by_codec = OrderedDict()
        for r in rows:
            if int(r["q"]) == q and r["codec"] in shown and not r["verdict"].startswith(("FAIL", "error")) and \
                    number(r, "bpv") is not None:
                by_codec.setdefault(r["codec"], []).append(r)
        for codec, rs in by_codec.items():
            colour, marker = styles[codec]
            rs = sorted(rs, key=lambda r: index[r["mesh"]])
            ax.plot([index[r["mesh"]] for r in rs], [number(r, "bpv") for r in rs], color=colour, marker=marker,
                    markersize=3, linewidth=0.7, label=codec)
        fails = [r for r in rows if int(r["q"]) == q and r["verdict"].startswith("FAIL")]
        for r in fails:
            ax.axvline(index[r["mesh"]], color="red", alpha=0.4, linewidth=2)
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.FuncFormatter(
            lambda v, _: f"{v:g}" if f"{v:.1e}"[0] in "25" else ""))
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(names, rotation=90, fontsize=6)
        ax.set_xlim(-1, len(names))
        ax.set_ylabel("bits per vertex")
        ax.set_title(f"q = {q}, meshes sorted by face count; other levels are in results.csv" +
                     (" (red: a wfc FAIL)" if fails else ""))
        ax.grid(True, which="both", axis="y", alpha=0.3)
        ax.legend(fontsize=7, ncol=4, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bpv_per_mesh.png"), dpi=100)
    plt.close(fig)


def plot_scaling(rows, styles, q, out):
    panels = [("encode_ms", "encode time, ms (median)"), ("decode_ms", "decode time, ms (median)"),
              ("encode_peak_bytes", "encode heap peak, MiB"), ("decode_peak_bytes", "decode heap peak, MiB")]
    fig, axes = plt.subplots(2, 2, figsize=(13, 10))
    chosen = [r for r in rows if int(r["q"]) == q and usable(r) and int(r["faces"]) > 0]
    for ax, (key, label) in zip(axes.flat, panels):
        by_codec = OrderedDict()
        for r in chosen:
            by_codec.setdefault(r["codec"], []).append(r)
        for codec, rs in by_codec.items():
            colour, marker = styles[codec]
            pts = sorted((int(r["faces"]), number(r, key)) for r in rs if number(r, key) is not None)
            if key.endswith("bytes"):
                pts = [(f, v / 2**20) for f, v in pts if v > 0]
            if not pts:
                continue
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=10, color=colour, marker=marker, label=codec,
                       alpha=0.8)
            large = [p for p in pts if p[0] >= 200000]
            if len(large) > 1:
                ax.plot([p[0] for p in large], [p[1] for p in large], color=colour, linewidth=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("faces")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes.flat[0].legend(fontsize=7, ncol=2)
    fig.suptitle(f"Time and heap against mesh size, q = {q} (lines join the meshes of 200k faces and more)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                               "results.csv"))
    parser.add_argument("--out", help="output directory (default: the CSV's directory)")
    args = parser.parse_args()
    rows = load(args.csv)
    if not rows:
        sys.exit(f"plot.py: {args.csv} has no rows")
    out = args.out or os.path.dirname(os.path.abspath(args.csv))
    os.makedirs(out, exist_ok=True)
    styles = codec_styles(rows)
    qs = sorted({int(r["q"]) for r in rows})
    plot_pareto(rows, styles, qs, out)
    plot_bpv_per_mesh(rows, styles, qs, out)
    plot_scaling(rows, styles, 14 if 14 in qs else qs[-1], out)
    print(f"plot.py: wrote pareto.png, bpv_per_mesh.png, scaling.png to {out}")


if __name__ == "__main__":
    main()
