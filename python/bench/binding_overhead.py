"""Measures the Python binding against the C++ API, and two Python threads against one.

    python python/bench/binding_overhead.py --cxx /tmp/time_codec [--faces 1000000] [--repeat 5]

1. One large generated mesh (a torus, ~1M faces by default), saved as binary PLY: the median
   encode and decode time through wfc.encode / wfc.decode (float32 and uint32 arrays in,
   bytes out; float32/uint32 arrays out) against the C++ program time_codec.cpp on the same
   file (wfc::encode / wfc::decode on a wfc::Mesh). The difference is the binding's cost:
   copying the arrays into a wfc::Mesh, the bytes object, the capsules.
2. Threads: the same set of meshes encoded (and decoded) by one thread, then by two threads of
   one process (concurrent.futures); the speed-up shows that the GIL is released.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import wfc

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
from meshes import torus  # noqa: E402


def median_seconds(fn, repeat, clock=time.perf_counter):
    times = []
    for _ in range(repeat):
        t = clock()
        fn()
        times.append(clock() - t)
    return statistics.median(times)


def cpu_seconds(fn, repeat):
    # CPU time of this thread, as time_codec measures: the codec runs on the calling thread
    # (the GIL released), and other jobs on a shared machine disturb it far less than wall time.
    return median_seconds(fn, repeat, time.thread_time)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--cxx", required=True, help="the time_codec program built from time_codec.cpp")
    p.add_argument("--faces", type=int, default=1_000_000)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--thread-meshes", type=int, default=16, help="meshes of the thread test")
    args = p.parse_args()

    n = int(round((args.faces / 4) ** 0.5))
    v, f = torus(2 * n, n)
    with tempfile.TemporaryDirectory(prefix="py-overhead-") as d:
        path = os.path.join(d, "torus.ply")
        wfc.save(path, wfc.Mesh(v, f))
        mesh = wfc.load(path)
        out = subprocess.run([args.cxx, path, str(args.repeat)], check=True, capture_output=True, text=True).stdout
        cxx_enc, cxx_dec, cxx_bytes = out.split()
    cxx_enc, cxx_dec = float(cxx_enc), float(cxx_dec)
    data = wfc.encode(mesh.vertices, mesh.faces)
    assert len(data) == int(cxx_bytes), "the binding and the C++ program wrote different streams"
    py_enc = cpu_seconds(lambda: wfc.encode(mesh.vertices, mesh.faces), args.repeat)
    py_dec = cpu_seconds(lambda: wfc.decode(data), args.repeat)
    v64, f64 = mesh.vertices.astype(np.float64), mesh.faces.astype(np.int64)
    py_enc64 = cpu_seconds(lambda: wfc.encode(v64, f64), args.repeat)
    print(f"mesh: {mesh.vertex_count} vertices, {mesh.face_count} faces, {len(data)} bytes; "
          f"median CPU time of {args.repeat}; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"encode: C++ {cxx_enc * 1e3:.1f} ms, Python {py_enc * 1e3:.1f} ms "
          f"(+{(py_enc - cxx_enc) * 1e3:.1f} ms, {100 * (py_enc / cxx_enc - 1):+.1f}%); "
          f"float64/int64 input {py_enc64 * 1e3:.1f} ms")
    print(f"decode: C++ {cxx_dec * 1e3:.1f} ms, Python {py_dec * 1e3:.1f} ms "
          f"(+{(py_dec - cxx_dec) * 1e3:.1f} ms, {100 * (py_dec / cxx_dec - 1):+.1f}%)")

    meshes = [torus(160 + 8 * k, 80 + 4 * k) for k in range(args.thread_meshes)]  # ~51k-80k faces each
    streams = [wfc.encode(mv, mf) for mv, mf in meshes]
    faces = sum(len(mf) for _, mf in meshes)
    for name, job, items in (("encode", lambda m: wfc.encode(*m), meshes), ("decode", wfc.decode, streams)):
        rates, busy = {}, {}
        for threads in (1, 2):
            def run():
                with ThreadPoolExecutor(threads) as pool:
                    list(pool.map(job, items))
            cpu0, wall = time.process_time(), median_seconds(run, 3)
            rates[threads] = faces / wall
            busy[threads] = (time.process_time() - cpu0) / (3 * wall)  # cores kept busy (CPU s / wall s)
        print(f"{name} threads: 1 thread {rates[1] / 1e6:.2f} M faces/s, 2 threads {rates[2] / 1e6:.2f} M faces/s, "
              f"speed-up {rates[2] / rates[1]:.2f}x, cores busy {busy[1]:.2f} vs {busy[2]:.2f} "
              f"({len(items)} meshes, {faces} faces; load average {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
