#!/usr/bin/env python3
"""Plots of a wfc_bench_attributes run, read from its attributes.csv.

usage: python3 bench/plot_attributes.py [ATTRIBUTES_CSV] [--out DIR]

Writes into DIR (default: the CSV's directory):
  attributes_bpv.png     bits per vertex of each attribute, wfc against Draco,
                         one panel per kind (normal, texcoord, color, generic);
                         below the diagonal wfc is smaller
  attributes_decode.png  decode time with every attribute, wfc against Draco,
                         one point per mesh; below the diagonal wfc is faster

Both codecs are measured on the same input in the same run (ATTRIBUTES.md);
the plots add nothing the CSV does not hold. Constant attributes (one value
at every vertex) are drawn hollow: ATTRIBUTES.md leaves them out of its means.
Needs matplotlib (pip install matplotlib).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KINDS = ["normal", "texcoord", "color", "generic"]
SOURCE_STYLE = {"corpus": ("#08519c", "o"), "generated": ("#de2d26", "s")}


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def diagonal(ax, values):
    lo, hi = min(values), max(values)
    ax.plot([lo, hi], [lo, hi], color="#969696", linewidth=0.8, zorder=0)


def plot_bpv(rows, out):
    attributes = [r for r in rows if r["row"] == "attribute"]
    fig, axes = plt.subplots(1, len(KINDS), figsize=(4 * len(KINDS), 4.2))
    for ax, kind in zip(axes, KINDS):
        mine = [r for r in attributes if r["kind"] == kind]
        values = []
        for source, (colour, marker) in SOURCE_STYLE.items():
            for constant in ("0", "1"):
                pts = [r for r in mine if r["source"] == source and r["constant"] == constant]
                if not pts:
                    continue
                xs = [float(r["draco_bpv"]) for r in pts]
                ys = [float(r["wfc_bpv"]) for r in pts]
                values += xs + ys
                ax.scatter(xs, ys, marker=marker, s=22, label=f"{source}{' (constant)' if constant == '1' else ''}",
                           facecolors="none" if constant == "1" else colour, edgecolors=colour)
        if values:
            diagonal(ax, values)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.legend(fontsize=7, loc="upper left")
        ax.set_title(f"{kind} ({len(mine)})")
        ax.set_xlabel("Draco cl 7, bits per vertex")
        ax.set_ylabel("wfc level 7, bits per vertex")
        ax.grid(True, which="both", alpha=0.25)
    fig.suptitle("Attribute bits per vertex at draco_encoder's default bits (below the diagonal: wfc smaller)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "attributes_bpv.png"), dpi=110)
    plt.close(fig)


def plot_decode(rows, out):
    streams = [r for r in rows if r["row"] == "stream" and r["attribute"] == "(all)"]
    fig, ax = plt.subplots(figsize=(5.5, 5))
    values = []
    for source, (colour, marker) in SOURCE_STYLE.items():
        pts = [r for r in streams if r["source"] == source]
        xs = [float(r["draco_decode_ms"]) for r in pts]
        ys = [float(r["wfc_decode_ms"]) for r in pts]
        values += xs + ys
        ax.scatter(xs, ys, marker=marker, s=24, color=colour, label=f"{source} ({len(pts)})")
    if values:
        diagonal(ax, values)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Draco cl 7 decode, ms")
    ax.set_ylabel("wfc level 7 decode, ms")
    ax.set_title("Decode time with every attribute (below the diagonal: wfc faster)", fontsize=9)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "attributes_decode.png"), dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("csv", nargs="?", default=os.path.join(here, "attributes.csv"))
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    out = args.out or os.path.dirname(os.path.abspath(args.csv))
    rows = rows_of(args.csv)
    plot_bpv(rows, out)
    plot_decode(rows, out)
    print(f"plot_attributes: wrote attributes_bpv.png and attributes_decode.png to {out}")


if __name__ == "__main__":
    main()
