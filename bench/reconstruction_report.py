#!/usr/bin/env python3
"""Reconstruction report (issue: face reconstruction beyond the paper).

For every mesh of a corpus directory and each reconstruction, runs the wfc CLI:
`wfc check --json` for the counts (candidates, per-stage/per-rule results,
false triangles accepted, faces missed, corrections, decision bits, time) and
`wfc encode` + `wfc info --json` for what the corrections and decisions cost
in the stream. Writes a Markdown report and a CSV.

    bench/reconstruction_report.py --corpus ../shared/corpus --wfc build/codec/wfc \
        --out bench/RECONSTRUCTION.md --csv bench/reconstruction.csv
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import time

METHODS = ["paper", "propagate"]
MESH_EXTENSIONS = (".ply", ".obj", ".off", ".stl")


def run_json(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def measure(wfc, path, method, tmp):
    check = run_json([wfc, "check", "-i", path, "-q", "14", "--reconstruct=" + method, "--json"])
    stream = os.path.join(tmp, "m.wfc")
    subprocess.run([wfc, "encode", "-i", path, "-o", stream, "-q", "14", "--reconstruct=" + method, "--quiet"],
                   check=True, capture_output=True)
    info = run_json([wfc, "info", "-i", stream, "--json"])
    s = info["streams"]
    return {
        "candidates": check["candidates"],
        "faces": check["triangles"],
        "stage1": check["accepted_stage1"], "stage2": check["accepted_stage2"],
        "stage3": check["accepted_stage3"], "stage4_rejected": check["rejected_stage4"],
        "false_accepted": check["false_accepted"], "faces_missed": check["faces_missed"],
        "duplicate_copies": check["duplicate_copies"],
        "reconstruction_errors": check["false_accepted"] + check["faces_missed"],
        "removed": check["removed"], "added": check["added"], "explicit": check["explicit"],
        "corrections": check["corrections"], "decisions": check["decisions"],
        "listed_edges": check["listed_edges"],
        "correction_bytes": s["correction"]["bytes"], "hint_bytes": s["hint"]["bytes"],
        "total_bytes": info["total_bytes"], "seconds": check["seconds"],
    }


def closed_genus0(corpus):
    """Files the corpus MANIFEST lists as closed, edge-manifold, genus 0; None without a MANIFEST."""
    path = os.path.join(corpus, "MANIFEST.tsv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return {r["file"] for r in rows if r.get("genus_or_euler") == "g=0" and r.get("boundary_edges") == "0"
            and r.get("nonmanifold_edges") == "0"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--wfc", default="build/codec/wfc")
    ap.add_argument("--out", default="bench/RECONSTRUCTION.md")
    ap.add_argument("--csv", default="bench/reconstruction.csv")
    ap.add_argument("--speed", help="wfc_reconstruction_speed binary: adds the throughput table")
    ap.add_argument("--speed-mesh", default="bunny_adaptive.off", help="corpus mesh to subdivide for --speed")
    args = ap.parse_args()

    files = sorted(f for f in os.listdir(args.corpus) if f.lower().endswith(MESH_EXTENSIONS))
    if args.speed and not os.path.isabs(args.speed_mesh) and not os.path.exists(args.speed_mesh):
        args.speed_mesh = os.path.join(args.corpus, args.speed_mesh)
    rows = []
    start = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for i, name in enumerate(files):
            path = os.path.join(args.corpus, name)
            row = {"file": name}
            for method in METHODS:
                try:
                    for k, v in measure(args.wfc, path, method, tmp).items():
                        row[method + "_" + k] = v
                except subprocess.CalledProcessError as e:
                    row[method + "_error"] = (e.stderr or b"").decode(errors="replace").strip()[:200]
            rows.append(row)
            done = i + 1
            eta = (time.time() - start) / done * (len(files) - done)
            print(f"[{done}/{len(files)}] {name} (about {eta:.0f} s left)", file=sys.stderr)

    keys = ["file"] + sorted({k for r in rows for k in r if k != "file"})
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)

    ok = [r for r in rows if "paper_corrections" in r and "propagate_corrections" in r]
    tot = {m: {k: sum(r[m + "_" + k] for r in ok) for k in
               ("corrections", "decisions", "listed_edges", "correction_bytes", "hint_bytes", "false_accepted", "faces_missed",
                "duplicate_copies", "reconstruction_errors", "explicit",
                "faces", "candidates", "seconds")} for m in METHODS}
    lines = ["# Face reconstruction report", "",
             f"Corpus: `{args.corpus}` ({len(files)} meshes, {len(ok)} measured), q = 14, "
             f"command: `bench/reconstruction_report.py --corpus {args.corpus} --wfc {args.wfc}`.", "",
             "*Corrections* are triangles the encoder must send because the reconstruction got them wrong "
             "(removed false triangles, added missed faces, faces with a repeated vertex, extra copies of "
             "duplicate faces). *Decisions* are the propagating reconstruction's one-bit answers where the "
             "edge graph left it stuck. Bytes are the stored correction and hint streams, as `wfc info` reports them (the hint stream carries the listed edge face counts and the decision bits). "
             "Time is 3-cycle listing plus reconstruction, one run, as measured by `wfc check`.", "",
             "## Totals", "",
             "| | paper | propagate | paper / propagate |", "| --- | ---: | ---: | ---: |"]
    for k, label in (("corrections", "corrections (triangles)"),
                     ("reconstruction_errors", "reconstruction errors: false triangles accepted + faces missed"),
                     ("false_accepted", "false triangles accepted"), ("faces_missed", "faces missed"),
                     ("duplicate_copies", "extra copies of duplicate faces (in corrections, any method)"),
                     ("explicit", "faces with a repeated vertex (in corrections, any method)"), ("decisions", "decision bits"),
                     ("listed_edges", "edges with listed face counts"),
                     ("correction_bytes", "correction stream bytes"), ("hint_bytes", "hint stream bytes")):
        a, b = tot["paper"][k], tot["propagate"][k]
        ratio = f"{a / b:.1f}" if b else ("-" if a == 0 else "inf")
        lines.append(f"| {label} | {a} | {b} | {ratio} |")
    pb = tot["paper"]["correction_bytes"] + tot["paper"]["hint_bytes"]
    qb = tot["propagate"]["correction_bytes"] + tot["propagate"]["hint_bytes"]
    lines.append(f"| correction + hint streams, bytes | {pb} | {qb} | {pb / qb:.1f} |" if qb else
                 f"| correction + hint streams, bytes | {pb} | {qb} | - |")
    tp, tq = tot["paper"]["seconds"], tot["propagate"]["seconds"]
    if tp > 0 and tq > 0:
        lines.append(f"| candidates per second, whole corpus (listing + reconstruction) | "
                     f"{tot['paper']['candidates'] / tp / 1e6:.1f} M/s | {tot['propagate']['candidates'] / tq / 1e6:.1f} M/s | |")
    closed = closed_genus0(args.corpus)
    if closed is not None:
        need = [r["file"] for r in ok if r["file"] in closed and r["propagate_corrections"] > 0]
        need_paper = [r["file"] for r in ok if r["file"] in closed and r["paper_corrections"] > 0]
        lines += ["", f"Closed manifold genus-0 meshes of the corpus (MANIFEST: g=0, no border or non-manifold edge): "
                  f"{len(closed)}. Needing corrections: paper {len(need_paper)}"
                  + (f" ({', '.join(need_paper)})" if need_paper else "")
                  + f", propagate {len(need)}" + (f" ({', '.join(need)})" if need else "") + "."]
    if args.speed:
        lines += ["", "## Throughput against size", "",
                  "Loop-subdivided `" + args.speed_mesh + "` (OpenMesh), canonical vertex order as in a stream; "
                  "graph = building the edge graph from the decoded edge list, listing = 3-cycles, then each "
                  "reconstruction; median of 5 runs on one core; full decode = `wfc::decode` of the whole stream. "
                  f"Command: `{args.speed} {args.speed_mesh}`.", ""]
        lines += subprocess.run([args.speed, args.speed_mesh], check=True, capture_output=True,
                                text=True).stdout.strip().split("\n")
    lines += ["", "## Per mesh", "",
              "| mesh | faces | candidates | paper: stage 1/2/3 accepted, 4 rejected | paper: false acc. / missed | "
              "paper: corrections (bytes) | propagate: false acc. / missed | propagate: corrections (bytes) | "
              "propagate: decisions / listed edges (hint bytes) | time paper / propagate (ms) |",
              "| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows:
        if r not in ok:
            lines.append(f"| {r['file']} | error: {r.get('paper_error') or r.get('propagate_error')} |")
            continue
        p = lambda k: r["paper_" + k]
        q = lambda k: r["propagate_" + k]
        lines.append(
            f"| {r['file']} | {p('faces')} | {p('candidates')} | {p('stage1')}/{p('stage2')}/{p('stage3')}, "
            f"{p('stage4_rejected')} | {p('false_accepted')} / {p('faces_missed')} | {p('corrections')} "
            f"({p('correction_bytes')}) | {q('false_accepted')} / {q('faces_missed')} | {q('corrections')} "
            f"({q('correction_bytes')}) | {q('decisions')} / {q('listed_edges')} ({q('hint_bytes')}) | "
            f"{1e3 * p('seconds'):.2f} / {1e3 * q('seconds'):.2f} |")
    with open(args.out, "w") as f:
        f.write("\n".join(l for l in lines if l is not None) + "\n")
    print(f"wrote {args.out} and {args.csv}", file=sys.stderr)


if __name__ == "__main__":
    main()
